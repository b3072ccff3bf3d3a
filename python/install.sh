#!/usr/bin/env bash
# Builds the Python package `quadfmi` (release) and installs it, editable, into the virtual
# environment of the given Python (default: the repository's .venv), with maturin from it.
set -euo pipefail
cd "$(dirname "$0")/.."
python=${1:-.venv/bin/python}
venv=$("$python" -c 'import sys; print(sys.prefix)')
VIRTUAL_ENV="$venv" "$venv/bin/maturin" develop --release --quiet --manifest-path python/Cargo.toml
