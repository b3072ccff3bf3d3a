"""The FMUs that ship with the package, by name::

    import quadfmi
    quadfmi.fmus.path("QuadrotorPlant", fmi=3)      # .../share/quadfmi/dist/QuadrotorPlant-fmi3.fmu
    quadfmi.fmus.names()                            # ['GeometricController', 'PidController', ...]

A wheel installs them in ``share/quadfmi/dist/`` under the installation prefix (a virtual
environment, the user's or the system's), beside the thesis' scenarios in
``share/quadfmi/scenarios/``. In a checkout (``make python``) they are the checkout's ``dist/``.
A system file names one without a path as ``fmu = "quadfmi:QuadrotorPlant-fmi3.fmu"``; the
environment variable ``QUADFMI_FMUS``, when set, names the folder to use instead.
"""

from __future__ import annotations

import os
from functools import cache
from importlib import metadata
from pathlib import Path

__all__ = ["folder", "names", "path", "paths", "scenarios"]

_VARIABLE = "QUADFMI_FMUS"
# A file every installation has, to find the installed data folder by.
_MARKER = "share/quadfmi/dist/QuadrotorPlant-fmi3.fmu"


@cache
def _installed_share() -> Path | None:
    """``share/quadfmi`` of the installation, from the distribution's own record of its files."""
    try:
        files = metadata.distribution("quadfmi").files or []
    except metadata.PackageNotFoundError:
        return None
    for f in files:
        if f.as_posix().endswith(_MARKER):
            found = Path(f.locate()).resolve()
            if found.is_file():
                return found.parent.parent
    return None


def _checkout_root() -> Path | None:
    root = Path(__file__).resolve().parents[3]
    return root if (root / "scenarios").is_dir() and (root / "Cargo.toml").is_file() else None


def folder() -> Path:
    """The folder of the shipped FMUs. Raises ``FileNotFoundError`` naming where it looked."""
    looked = []
    named = os.environ.get(_VARIABLE)
    if named:
        if Path(named).is_dir():
            return Path(named)
        looked.append(f"{_VARIABLE}={named}")
    share = _installed_share()
    if share is not None:
        return share / "dist"
    checkout = _checkout_root()
    if checkout is not None and any((checkout / "dist").glob("*.fmu")):
        return checkout / "dist"
    looked.append("the installed package's share/quadfmi/dist")
    if checkout is not None:
        looked.append(f"{checkout / 'dist'} (run `make fmus` there)")
    raise FileNotFoundError("no shipped FMUs: looked in " + ", ".join(looked))


def scenarios() -> Path:
    """The folder of the thesis' scenarios and the SR study that ship with the FMUs."""
    found = folder().parent / "scenarios"
    if not found.is_dir():
        raise FileNotFoundError(f"no scenarios beside the FMUs: {found} does not exist")
    return found


def paths() -> list[Path]:
    """Every shipped FMU file, sorted by name."""
    return sorted(folder().glob("*.fmu"))


def names() -> list[str]:
    """The model names of the shipped FMUs (``QuadrotorPlant``, ``GeometricController``, ...)."""
    return sorted({p.name.split("-fmi")[0] for p in paths()})


def path(model: str, fmi: int = 3, *, scalar: bool = False) -> Path:
    """The FMU of ``model`` for FMI ``fmi`` (2 or 3); ``scalar=True`` gives the FMI 3.0 build
    with one scalar variable per array element, for importers without arrays."""
    if fmi not in (2, 3):
        raise ValueError(f"fmi must be 2 or 3, not {fmi!r}")
    if scalar and fmi != 3:
        raise ValueError("the scalar build exists for FMI 3.0 only")
    suffix = "-fmi3-scalar" if scalar else f"-fmi{fmi}"
    found = folder() / f"{model}{suffix}.fmu"
    if not found.is_file():
        known = ", ".join(names()) or "none"
        raise FileNotFoundError(f"no shipped FMU {found.name} in {found.parent} (models: {known})")
    return found


def _tell_native_code() -> None:
    """Points the Rust side (and the processes it starts) at the installed FMUs, where the
    running Python's prefix does not already lead it there (a user install)."""
    if os.environ.get(_VARIABLE):
        return
    share = _installed_share()
    if share is not None:
        os.environ[_VARIABLE] = str(share / "dist")
