#!/usr/bin/env bash
# Builds the wheel of the Python package `quadfmi` (release, abi3: one wheel for CPython 3.11
# and later) into the given folder (default: dist/python), with maturin from the given
# Python's environment (default: the repository's .venv). The wheel is what a machine
# without the checkout installs: a cluster's workers, a container image.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-dist/python}
python=${2:-.venv/bin/python}
venv=$("$python" -c 'import sys; print(sys.prefix)')
"$venv/bin/maturin" build --release --quiet --manifest-path python/Cargo.toml --out "$out"
