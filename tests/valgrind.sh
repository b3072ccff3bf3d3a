#!/usr/bin/env bash
# Memory check: a short closed-loop run of tests/systems/closed_loop.toml with the FMI 3.0 and
# the FMI 2.0 FMUs under valgrind, and the fmi_calls fuzz seeds (FMI call sequences through the
# C ABI, freeing an instance twice among them) replayed under valgrind. Fails on any invalid
# read or write, use of uninitialised memory, or definitely lost block; runs every check first.
# Expects target/release/quadfmi, dist/ and the fuzz build of tests/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${VALGRIND_STOP:-1}
scratch=$(mktemp -d)
fmi2_system=tests/systems/closed_loop_fmi2.valgrind.toml
trap 'rm -rf "$scratch" "$fmi2_system"' EXIT
check=(valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite
       --show-leak-kinds=definite --track-origins=yes)

# The FMI 2.0 system sits beside the original so that its relative FMU paths hold.
sed 's/-fmi3\.fmu/-fmi2.fmu/' tests/systems/closed_loop.toml > "$fmi2_system"
failed=()
for system in tests/systems/closed_loop.toml "$fmi2_system"; do
    echo "-- quadfmi run $system --stop $seconds"
    "${check[@]}" target/release/quadfmi run "$system" --stop "$seconds" --quiet --output "$scratch/out.csv" \
        || failed+=("$system")
done

replay=$(ls fuzz/target/*/release/fmi_calls)
for seed in fuzz/corpus/fmi_calls/*; do
    echo "-- fmi_calls $seed"
    "${check[@]}" "$replay" -runs=1 "$seed" > "$scratch/log" 2>&1 || failed+=("$seed")
    # libFuzzer's own chatter (and its notes on absent sanitizer hooks) left out.
    grep -v '^INFO:\|^WARNING: Failed to find\|Running 1 inputs\|^Running:\|^Executed\|^\*\*\*\|^$' "$scratch/log" || true
done

if [ ${#failed[@]} -gt 0 ]; then
    echo "valgrind found errors in: ${failed[*]}" >&2
    exit 1
fi
