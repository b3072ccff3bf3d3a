#!/usr/bin/env bash
# Builds the wheel of the distribution `quadfmi` into the given folder (default: dist/python)
# with the given Python's environment (default: the repository's .venv, which has the pinned
# maturin, ziglang and cargo-zigbuild): the package, the `quadfmi` command and the twelve FMUs,
# linked for glibc 2.17 (manylinux2014). With `--sdist`, the sdist too.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-dist/python}
python=${2:-.venv/bin/python}
mkdir -p "$out"
"$python" -m pip wheel --quiet --no-deps --no-build-isolation --wheel-dir "$out" .
