#!/usr/bin/env bash
# Installs what the tests need and is not there yet, on a Debian machine with a Rust toolchain
# and Python 3.11; does nothing that is already done, so `make test` runs it every time.
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian packages: ecospy needs Intel TBB at run time; the rust-fmi import test
# (tests/rust-fmi) runs bindgen, which needs libclang; tests/valgrind.sh needs valgrind;
# tests/python/test_viewer.py opens pages in Debian's Chromium (playwright downloads no browser).
missing=()
ldconfig -p | grep -q 'libtbb\.so\.12' || missing+=(libtbb12)
dpkg -s libclang-dev >/dev/null 2>&1 || missing+=(libclang-dev)
command -v valgrind >/dev/null 2>&1 || missing+=(valgrind)
[ -x /usr/bin/chromium ] || missing+=(chromium)
command -v chromedriver >/dev/null 2>&1 || missing+=(chromium-driver)
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" -ne 0 ]; then
        echo "the tests need the Debian packages ${missing[*]}: install them as root (apt-get install ${missing[*]})" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq "${missing[@]}"
fi

# Python environment with the pinned third-party FMI tools, redone when the pins change.
requirements=tests/python/requirements.txt
if [ ! -x .venv/bin/python ] || ! cmp -s "$requirements" .venv/requirements.installed; then
    [ -x .venv/bin/python ] || python3 -m venv .venv
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r "$requirements"
    cp "$requirements" .venv/requirements.installed
fi

# Rust tools: clippy checks the unsafe blocks, rustfmt the layout (rustfmt.toml); cargo-fuzz
# runs fuzz/ (tests/fuzz.sh).
cargo clippy --version >/dev/null 2>&1 || rustup component add clippy
cargo fmt --version >/dev/null 2>&1 || rustup component add rustfmt
cargo fuzz --version >/dev/null 2>&1 || cargo install --locked cargo-fuzz@0.13.2

# Rust crates, fetched by cargo from the lock files.
cargo fetch --locked --quiet
cargo fetch --locked --quiet --manifest-path tests/rust-fmi/Cargo.toml
cargo fetch --locked --quiet --manifest-path fuzz/Cargo.toml
