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
    cargo fuzz run -s none "$target" "$scratch/$target" "corpus/$target" -- \
        -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 2>&1 \
        | grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|==|SUMMARY|thread|Failing input|.*panicked)' || true
    # cargo fuzz exits non-zero on a crash; check it apart from the filtered output.
    if ls artifacts/"$target"/crash-* artifacts/"$target"/timeout-* artifacts/"$target"/oom-* >/dev/null 2>&1; then
        echo "fuzz target $target failed; the input is in fuzz/artifacts/$target/" >&2
        exit 1
    fi
done
