#!/usr/bin/env bash
# Runs every test of the project: the Rust tests, then the Python tests that drive the packed
# FMUs and the `quadfmi` binary through third-party FMI tools (fmpy, fmu-manipulation-toolbox,
# libcosimpy, ecospy) and the Python package `quadfmi`. Installs what is missing first (tests/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== Setting up what the tests need"
bash tests/setup.sh

python=${PYTHON:-.venv/bin/python}

echo "== Every Rust file is laid out as rustfmt.toml says"
cargo fmt --all --check
cargo fmt --all --check --manifest-path fuzz/Cargo.toml
cargo fmt --all --check --manifest-path tests/rust-fmi/Cargo.toml

echo "== Rust tests"
cargo test --workspace --quiet

echo "== Clippy finds nothing, and every unsafe block of the FMI import and the isolation says why it is sound"
cargo clippy --workspace --all-targets --quiet -- -D warnings
cargo clippy -p quadfmi-fmi-import -p quadfmi-master -p quadfmi-isolation -p quadfmi-system --all-targets --quiet -- -D warnings -D clippy::undocumented_unsafe_blocks

echo "== Packing the FMUs into dist/ and building quadfmi"
cargo run --release --quiet -p quadfmi-fmu-package -- --out dist
cargo build --release --quiet -p quadfmi

echo "== The wheel: the package, the command and the twelve FMUs, linked for glibc 2.17 (zig), installed into .venv"
rm -rf dist/python
bash python/wheel.sh dist/python "$python"
"$python" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps dist/python/quadfmi-*.whl

echo "== The reference documentation, warnings as errors: Rust (target/doc) and Python (target/doc/python)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
"$python" -W error -m pdoc --output-directory target/doc/python quadfmi

# The interop tests below fly the FMUs the wheel ships (linked for glibc 2.17), not dist/'s.
shipped=$("$python" -c 'import quadfmi; print(quadfmi.fmus.folder())')

echo "== Importing every packed FMU with rust-fmi (its own workspace; needs libclang)"
FMU_DIST="$shipped" cargo test --quiet --manifest-path tests/rust-fmi/Cargo.toml

echo "== Fuzzing every fuzz target for a bounded time (fuzz/, cargo-fuzz on stable)"
bash tests/fuzz.sh

echo "== A short closed-loop run and FMI call sequences under valgrind"
bash tests/valgrind.sh

echo "== Python tests"
FMU_DIST="$shipped" "$python" -m pytest tests/python -q
