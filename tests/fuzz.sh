#!/usr/bin/env bash
# Runs every fuzz target of fuzz/ for a bounded time (FUZZ_SECONDS each, default 25) on the
# stable toolchain: `-s none` needs no sanitizer runtime, and RUSTC_BOOTSTRAP lets cargo-fuzz
# pass its `-Z` flags. New inputs go to a scratch folder; the committed seeds stay as they are.
# Expects cargo-fuzz (see .ci/run) and dist/ (the system_file seeds refer to the packed FMUs).
set -euo pipefail
cd "$(dirname "$0")/../fuzz"

seconds=${FUZZ_SECONDS:-25}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

export RUSTC_BOOTSTRAP=1
cargo fuzz build -s none
for target in $(cargo fuzz list); do
    echo "-- $target (${seconds} s)"
    mkdir -p "$scratch/$target"
    status=0
    cargo fuzz run -s none "$target" "$scratch/$target" "corpus/$target" -- \
        -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
        > "$scratch/$target.log" 2>&1 || status=$?
    grep -E '^stat::(number_of_executed_units|peak_rss_mb)' "$scratch/$target.log" || true
    if [ "$status" -ne 0 ]; then
        # The panic or signal, and where libFuzzer saved the input (fuzz/artifacts/).
        grep -v -E '^(INFO|#[0-9]+|MS:|Dictionary|\s+(at |[0-9]+: ))' "$scratch/$target.log" | tail -40 >&2
        echo "fuzz target $target failed (status $status)" >&2
        exit 1
    fi
done
