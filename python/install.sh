#!/usr/bin/env bash
# Builds the Python package `quadfmi` (release) and installs it, editable, into the virtual
# environment of the given Python (default: the repository's .venv), with maturin from it.
# The editable install holds the package only; the wheel (`make wheel`) carries the command
# and the FMUs too.
set -euo pipefail
cd "$(dirname "$0")/.."
python=${1:-.venv/bin/python}
venv=$("$python" -c 'import sys; print(sys.prefix)')
"$python" -c 'import sys; sys.path.insert(0, "python/packaging"); import quadfmi_build, pathlib; quadfmi_build.empty_stage(pathlib.Path.cwd())'
VIRTUAL_ENV="$venv" "$venv/bin/maturin" develop --release --quiet
