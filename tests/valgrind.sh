#!/usr/bin/env bash
# Memory check: a short closed-loop run of tests/systems/closed_loop.toml with the FMI 3.0 and
# the FMI 2.0 FMUs under valgrind, and the fmi_calls fuzz seeds (FMI call sequences through the
# C ABI, freeing an instance twice among them) replayed under valgrind. Fails on any invalid
# read or write, use of uninitialised memory, or definitely lost block.
# Expects target/release/cosim, dist/ and the fuzz build of tests/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${VALGRIND_STOP:-1}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
check=(valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite
       --show-leak-kinds=definite --track-origins=yes)

sed 's/-fmi3\.fmu/-fmi2.fmu/' tests/systems/closed_loop.toml > tests/systems/closed_loop_fmi2.valgrind.toml
trap 'rm -rf "$scratch" tests/systems/closed_loop_fmi2.valgrind.toml' EXIT
for system in tests/systems/closed_loop.toml tests/systems/closed_loop_fmi2.valgrind.toml; do
    echo "-- cosim run $system --stop $seconds"
    "${check[@]}" target/release/cosim run "$system" --stop "$seconds" --quiet --output "$scratch/out.csv"
done

replay=$(ls fuzz/target/*/release/fmi_calls)
echo "-- fmi_calls seeds"
"${check[@]}" "$replay" -runs=1 fuzz/corpus/fmi_calls/* 2>&1 | grep -v '^INFO\|^Running\|^Executed\|^\*\*\*' || true
"${check[@]}" "$replay" -runs=1 fuzz/corpus/fmi_calls/* >/dev/null 2>&1
