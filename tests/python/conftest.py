"""Shared fixtures for the Python tests: where the repository, the built FMUs, the `quadfmi`
binary and the third-party FMUs are. `tests/run.sh` builds everything before pytest runs."""

import json
import os
import signal
import subprocess
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]

# The Ctrl-C tests send SIGINT to this process. A test runner started in the background of a
# shell without job control, or under nohup, inherits SIGINT ignored, and Python then installs
# no handler of its own: install it, so that those tests do not depend on how pytest started.
signal.signal(signal.SIGINT, signal.default_int_handler)


def _target_dir() -> Path:
    if "CARGO_TARGET_DIR" in os.environ:
        return Path(os.environ["CARGO_TARGET_DIR"])
    meta = subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--no-deps"],
        cwd=REPO_ROOT, capture_output=True, text=True, check=True,
    )
    return Path(json.loads(meta.stdout)["target_directory"])


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO_ROOT


@pytest.fixture(scope="session")
def shared_fmus() -> Path:
    path = REPO_ROOT.parent / "shared" / "fmus"
    if not path.is_dir():
        pytest.fail(f"third-party FMUs not found at {path}")
    return path


@pytest.fixture(scope="session")
def dist() -> Path:
    path = Path(os.environ.get("FMU_DIST", REPO_ROOT / "dist"))
    if not any(path.glob("*.fmu")):
        pytest.fail(f"no FMUs in {path}: run `cargo run --release -p quadfmi-fmu-package` first")
    return path


@pytest.fixture(scope="session")
def quadfmi_bin() -> Path:
    path = Path(os.environ.get("QUADFMI_BIN", _target_dir() / "release" / "quadfmi"))
    if not path.is_file():
        pytest.fail(f"quadfmi binary not found at {path}: run `cargo build --release -p quadfmi` first")
    return path
