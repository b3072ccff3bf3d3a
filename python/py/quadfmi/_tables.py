"""What an FMU offers, and the thesis' table."""

from __future__ import annotations

import os
from typing import Any

from . import _native, fmus


def inspect(fmu: str | os.PathLike) -> list[dict[str, Any]]:
    """The variables of an FMU: one dict each with ``name``, ``value_reference``,
    ``causality``, ``variability``, ``type``, ``unit``, ``display_unit``, ``start`` (as
    written; a list for an array), ``shape`` and ``description``."""
    return _native.inspect(os.fspath(fmu))


def thesis(duration: float | None = None, *, fmi: int = 3, scenarios: str | os.PathLike | None = None,
           dist: str | os.PathLike | None = None,
           report: str | os.PathLike | None = None) -> list[dict[str, Any]]:
    """The thesis' Table 5.2 as ``quadfmi thesis`` computes it: one dict per run and index with
    ``run``, ``controller``, ``condition``, ``augmentation`` (``"none"``, ``"integral"``,
    ``"moment priority"``), ``index`` (``"IAE x"``, ``"IAES"``,
    ``"TPG 1"``, ...), ``unit``, ``ours`` and ``thesis`` (``None`` where the thesis gives none).

    ``duration`` shortens the 30 s runs; ``scenarios`` and ``dist`` locate the system files and
    the packed FMUs (by default those installed with the package, see :mod:`quadfmi.fmus`, else
    the checkout's). ``report`` names a folder to write the report of ``quadfmi thesis`` into
    (Markdown, CSV, SVG figures).
    """
    if scenarios is None and dist is None and fmus._installed_share() is not None:
        scenarios, dist = fmus.scenarios(), fmus.folder()
    return _native.thesis(duration, fmi, None if scenarios is None else os.fspath(scenarios),
                          None if dist is None else os.fspath(dist),
                          None if report is None else os.fspath(report))
