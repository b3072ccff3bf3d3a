"""The build backend of the `quadfmi` distribution: maturin's, with the whole product staged first.

A wheel carries, besides the Python package and its Rust module (built by maturin):

- the ``quadfmi`` command, the same binary as ``cargo install --path cli``, installed beside
  Python as a script (``quadfmi.data/scripts/``);
- the twelve FMUs and the thesis' scenarios (with their vehicle presets) in ``share/quadfmi/{dist,scenarios}`` under the
  installation prefix (``quadfmi.data/data/``), laid out as in the repository.

Everything native is linked against glibc 2.17 with zig (manylinux2014), so that it loads on
RHEL 8, Ubuntu 20.04 and SLES 15 as well. The sdist is the whole workspace: a wheel built
from it is the same wheel.
"""

from __future__ import annotations

import io
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

import maturin
from maturin import get_requires_for_build_sdist, get_requires_for_build_wheel  # noqa: F401

GLIBC = "2.17"
TRIPLE = "x86_64-unknown-linux-gnu"
# Where the wheel's data is staged; [tool.maturin] data in pyproject.toml names it too.
STAGE = Path("target") / "wheel" / "quadfmi.data"
MATURIN_ARGS = ["--zig", "--compatibility", "manylinux2014"]


# maturin, cargo-zigbuild and zig come with the build environment's Python, in its bin/ folder,
# which is not on PATH when that environment is not activated; this process is the backend's own.
os.environ["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")])


def _cargo(*args: str, root: Path) -> None:
    cargo = os.environ.get("CARGO", "cargo")
    print("Running `cargo {}`".format(" ".join(args)), flush=True)
    subprocess.run([cargo, *args], cwd=root, check=True)


def _target_dir(root: Path) -> Path:
    return Path(os.environ.get("CARGO_TARGET_DIR", root / "target"))


def stage(root: Path) -> None:
    """Builds the command and the FMUs for glibc 2.17 and lays them out for the wheel."""
    data = root / STAGE
    shutil.rmtree(data, ignore_errors=True)
    share = data / "data" / "share" / "quadfmi"
    scripts = data / "scripts"
    scripts.mkdir(parents=True)
    _cargo("zigbuild", "--release", "--locked", "--target", f"{TRIPLE}.{GLIBC}", "-p", "quadfmi", root=root)
    binary = _target_dir(root) / TRIPLE / "release" / "quadfmi"
    shutil.copy2(binary, scripts / "quadfmi")
    _cargo("run", "--release", "--locked", "-p", "quadfmi-fmu-package", "--",
           "--glibc", GLIBC, "--out", str(share / "dist"), root=root)
    scenarios = share / "scenarios"
    scenarios.mkdir(parents=True)
    for f in sorted((root / "scenarios").iterdir()):
        if f.is_file() and f.suffix in {".toml", ".md", ".csv"}:
            shutil.copy2(f, scenarios / f.name)
    # The vehicle presets the scenarios' `parameters` name.
    (scenarios / "vehicles").mkdir()
    for f in sorted((root / "scenarios" / "vehicles").glob("*.ssv")):
        shutil.copy2(f, scenarios / "vehicles" / f.name)


def empty_stage(root: Path) -> None:
    """An empty stage, for builds that ship only the Python package (maturin needs the folder)."""
    shutil.rmtree(root / STAGE, ignore_errors=True)
    (root / STAGE).mkdir(parents=True)


def _maturin_config(config_settings):
    args = list(MATURIN_ARGS)
    given = maturin.get_maturin_pep517_args(config_settings)
    return {"maturin.build-args": [*args, *given]}


def _stage_folder_exists() -> None:
    # maturin reads the data folder's name from pyproject.toml for every hook.
    (Path.cwd() / STAGE).mkdir(parents=True, exist_ok=True)


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    _stage_folder_exists()
    return maturin.prepare_metadata_for_build_wheel(metadata_directory, _maturin_config(config_settings))


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    stage(Path.cwd())
    return maturin.build_wheel(wheel_directory, _maturin_config(config_settings), metadata_directory)


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    # An editable install runs the checkout's own build (`make python`): nothing staged.
    empty_stage(Path.cwd())
    return maturin.build_editable(wheel_directory, config_settings, metadata_directory)


get_requires_for_build_editable = get_requires_for_build_wheel
prepare_metadata_for_build_editable = prepare_metadata_for_build_wheel


def _source_files(root: Path) -> list[str]:
    """The files of the workspace: git's list in a checkout, else (an unpacked sdist) every file
    but build output."""
    if (root / ".git").exists():
        listed = subprocess.run(["git", "ls-files", "-z"], cwd=root, check=True, capture_output=True).stdout
        return sorted(p for p in listed.decode().split("\0") if p and (root / p).is_file())
    skip = {"target", "dist", ".venv", "report", "__pycache__"}
    found = []
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if d not in skip]
        for name in filenames:
            path = Path(dirpath, name).relative_to(root)
            if name != "PKG-INFO" or path.parent != Path("."):
                found.append(path.as_posix())
    return sorted(found)


def build_sdist(sdist_directory, config_settings=None):
    """The whole workspace and maturin's PKG-INFO: maturin's own sdist keeps only the Python
    module's crates, from which the command and the FMUs cannot be built."""
    root = Path.cwd()
    _stage_folder_exists()
    with tempfile.TemporaryDirectory() as scratch:
        name = maturin.build_sdist(scratch, config_settings)
        with tarfile.open(Path(scratch) / name) as made:
            base = name[: -len(".tar.gz")]
            member = made.getmember(f"{base}/PKG-INFO")
            pkg_info = made.extractfile(member).read()
    target = Path(sdist_directory) / name
    partial = target.with_name(target.name + ".partial")
    with tarfile.open(partial, "w:gz", format=tarfile.PAX_FORMAT) as out:
        for rel in _source_files(root):
            out.add(root / rel, arcname=f"{base}/{rel}", recursive=False)
        info = tarfile.TarInfo(f"{base}/PKG-INFO")
        info.size = len(pkg_info)
        info.mode = 0o644
        out.addfile(info, io.BytesIO(pkg_info))
    partial.replace(target)
    return name
