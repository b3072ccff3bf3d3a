"""Type stubs of the Python package `quadfmi` (see the docstrings in the package)."""

from __future__ import annotations

import os
from pathlib import Path
from collections.abc import Mapping
from typing import Any, Callable

import numpy as np

from . import fmus as fmus

__version__: str

class QuadfmiError(Exception):
    kind: str
    instance: str | None
    time: float | None
    call: str | None
    log: list[str]
    file: str | None
    line: int | None
    partial: Result | None

class ConfigError(QuadfmiError): ...
class FmuError(QuadfmiError): ...
class LimitError(QuadfmiError): ...

class Interrupted(KeyboardInterrupt):
    """Ctrl-C stopped the run (also when a Unit's code heard it; then ``__cause__`` is its
    KeyboardInterrupt)."""

    partial: Result | None

class Result:
    columns: list[str]
    summary: dict[str, Any] | None
    def __init__(self, columns: list[str], rows: np.ndarray, summary: dict[str, Any] | None = ...) -> None: ...
    @property
    def time(self) -> np.ndarray: ...
    @property
    def values(self) -> np.ndarray: ...
    def __len__(self) -> int: ...
    def __contains__(self, name: str) -> bool: ...
    def __getitem__(self, name: str) -> np.ndarray: ...
    def names(self) -> list[str]: ...
    def to_structured(self) -> np.ndarray: ...
    def to_pandas(self) -> Any: ...
    def to_html(self, title: str = ...) -> str: ...
    def view(self, path: str | os.PathLike[str] | None = ..., *, open_browser: bool = ..., title: str = ...) -> Path: ...
    def _repr_html_(self) -> str: ...

class Unit:
    inputs: dict[str, Any]
    outputs: dict[str, Any]
    def step(self, t: float, dt: float, inputs: dict[str, Any]) -> dict[str, Any] | None: ...

class System:
    master: dict[str, Any]
    instances: dict[str, dict[str, Any]]
    units: dict[str, tuple[Unit, float]]
    connections: list[dict[str, Any]]
    records: list[str] | None
    limits: dict[str, Any]
    signals: dict[str, dict[str, Any]]
    output: str | None
    base_dir: Path
    def __init__(
        self,
        *,
        stop: float | None = ...,
        base_step: float | None = ...,
        start_time: float | None = ...,
        algorithm: str | None = ...,
        record_interval: float | None = ...,
        tolerance: float | None = ...,
        output: str | None = ...,
        base_dir: str | os.PathLike[str] | None = ...,
    ) -> None: ...
    @classmethod
    def load(
        cls, path: str | os.PathLike[str], *, ssd: str | None = ..., parameter_set: str | None = ...
    ) -> System: ...
    def add(
        self,
        name: str,
        fmu: str | os.PathLike[str] | Unit,
        period: float | None = ...,
        start: Mapping[str, Any] | None = ...,
    ) -> System: ...
    def set_start(self, path: str, value: Any) -> System: ...
    def connect(self, source: str, target: str, *, factor: float | None = ..., offset: float | None = ...) -> System: ...
    def record(self, *names: str) -> System: ...
    def limit(self, path: str, bound: float | tuple[float, float]) -> System: ...
    def to_toml(self) -> str: ...
    def save(self, path: str | os.PathLike[str]) -> Path: ...
    def native(self) -> Any: ...

def run(
    system: System | str | os.PathLike[str],
    *,
    stop: float | None = ...,
    algorithm: str | None = ...,
    start: Mapping[str, Any] | None = ...,
    record: str | list[str] | None = ...,
    record_interval: float | None = ...,
    limits: dict[str, float | tuple[float, float]] | None = ...,
    progress: bool | Callable[[float], Any] = ...,
    profile: bool = ...,
) -> Result: ...

class Simulation:
    ended: bool
    terminated_by: str | None
    def __init__(
        self,
        system: System | str | os.PathLike[str],
        *,
        stop: float | None = ...,
        algorithm: str | None = ...,
        start: Mapping[str, Any] | None = ...,
        record: str | list[str] | None = ...,
        record_interval: float | None = ...,
        limits: dict[str, float | tuple[float, float]] | None = ...,
    ) -> None: ...
    @property
    def time(self) -> float:
        """Never waits: from another thread (or a Unit's step) while the simulation advances,
        the time of the last recorded row."""
    @property
    def stop_time(self) -> float: ...
    @property
    def columns(self) -> list[str]: ...
    def advance(self, until: float) -> float: ...
    def get(self, name: str) -> Any: ...
    def set(self, name: str, value: Any) -> None: ...
    def save_state(self) -> SystemState: ...
    def restore(self, state: SystemState | bytes | str | os.PathLike[str]) -> float: ...
    def result(self) -> Result: ...
    def finish(self) -> Result: ...
    def __enter__(self) -> Simulation: ...
    def __exit__(self, *exc: Any) -> None: ...

class SystemState:
    time: float
    def to_bytes(self) -> bytes: ...
    def save(self, path: str | os.PathLike[str]) -> None: ...
    def release(self) -> None: ...

def inspect(fmu: str | os.PathLike[str]) -> list[dict[str, Any]]: ...
def thesis(
    duration: float | None = ...,
    *,
    fmi: int = ...,
    scenarios: str | os.PathLike[str] | None = ...,
    dist: str | os.PathLike[str] | None = ...,
    report: str | os.PathLike[str] | None = ...,
) -> list[dict[str, Any]]: ...

class StudyResult:
    csv: str
    csv_without_wall_time: str
    out: Path | None
    @property
    def rows(self) -> list[dict[str, str]]: ...
    def failed(self) -> list[dict[str, str]]: ...
    def to_pandas(self) -> Any: ...
    def __len__(self) -> int: ...

class Study:
    path: Path
    def __init__(self, path: str | os.PathLike[str]) -> None: ...
    @property
    def case_count(self) -> int: ...
    def run(
        self,
        *,
        client: Any = ...,
        cases: range | list[int] | None = ...,
        chunk_size: int = ...,
        workers: int | None = ...,
        processes: bool = ...,
        timeout: float | None = ...,
        out: str | os.PathLike[str] | None = ...,
        retries: int = ...,
    ) -> StudyResult: ...
