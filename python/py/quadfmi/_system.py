"""A system: FMU instances (and units written in Python), connections, recorded variables and
master options, read from a file or built in code, saved as TOML or SSP."""

from __future__ import annotations

import numbers
import os
import tomllib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from . import _native, _toml
from ._unit import Unit


_EXPECTED = ("a number, bool or str, or a list, tuple or numpy array of them "
             "(nested only as a regular matrix, taken row-major)")


def _scalar(value: Any) -> bool:
    return isinstance(value, (str, numbers.Real))


def _described(shape: tuple[int, ...]) -> str:
    if not shape:
        return "scalars"
    if len(shape) == 1:
        return f"lists of {shape[0]}"
    return "lists of shape " + "x".join(map(str, shape))


_DEEPEST = 32


def _elements(value: Any, where: str, depth: int = 0) -> tuple[tuple[int, ...], list]:
    """The shape and the elements, row-major, of a scalar or a (nested) list or tuple."""
    if depth > _DEEPEST:
        raise ValueError(f"{where}: lists nested more than {_DEEPEST} deep; expected {_EXPECTED}")
    if isinstance(value, np.generic):
        value = value.item()
    if _scalar(value):
        return (), [value]
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "biufUO":
            raise TypeError(f"{where}: an array of {value.dtype} is not a value; expected {_EXPECTED}")
        return _elements(value.tolist(), where, depth)
    if not isinstance(value, (list, tuple)):
        raise TypeError(f"{where}: {type(value).__name__} {value!r:.80} is not a value; expected {_EXPECTED}")
    if not value:
        raise ValueError(f"{where}: an empty list has no value; expected {_EXPECTED}")
    parts = [_elements(item, where, depth + 1) for item in value]
    shapes = list(dict.fromkeys(shape for shape, _ in parts))
    if len(shapes) > 1:
        kinds = " and ".join(_described(s) for s in shapes)
        raise ValueError(f"{where}: a ragged nested list (its items are {kinds}); expected {_EXPECTED}")
    flat = [x for _, elements in parts for x in elements]
    if len({isinstance(x, str) for x in flat}) > 1:
        raise TypeError(f"{where}: {value!r:.80} mixes strings with numbers; expected {_EXPECTED}")
    return (len(value), *shapes[0]), flat


def flatten(value: Any, where: str = "value") -> list:
    """A value as the list of its elements, row-major: a number, bool or str, or a list, tuple
    or numpy array of them, nested only as a regular matrix. Anything else (a dict, None, a
    ragged nested list, an empty list) raises TypeError or ValueError naming ``where``."""
    return _elements(value, where)[1]


def check_start(start: Any, where: str = "start") -> dict[str, Any]:
    """``start`` as a dict of variable name -> value, each value checked (see :func:`flatten`);
    anything but a mapping with str keys raises TypeError."""
    if start is None:
        return {}
    if not isinstance(start, Mapping):
        hint = " (for a list of (name, value) pairs, pass dict(pairs))" if isinstance(start, (list, tuple)) else ""
        raise TypeError(f"{where} must be a mapping of variable name to value, like "
                        f"{{'plant.m': 1.2, 'plant.x0': [0, 0, -1]}}; got {type(start).__name__}{hint}")
    for name, value in start.items():
        if not isinstance(name, str) or not name:
            raise TypeError(f"{where}: the key {name!r} is not a variable name (a non-empty str like 'plant.m')")
        flatten(value, f"{where}[{name!r}]")
    return dict(start)


class System:
    """A co-simulation system.

    Build one in code::

        system = quadfmi.System(stop=30.0, base_step=0.001)
        system.add("plant", "dist/QuadrotorPlant-fmi3.fmu", period=0.001, start={"m": 1.2})
        system.add("ctrl", "dist/GeometricController-fmi3.fmu", period=0.02)
        system.connect("plant.x_meas", "ctrl.x")
        system.record("plant.x", "ctrl.Psi")
        system.save("my_system.toml")

    or read one with :meth:`System.load` (TOML, or SSP: an ``.ssp`` archive, an ``.ssd`` or a
    folder) and change it. FMUs are unpacked and loaded once: running a changed system again
    does not read them again. FMU paths are relative to ``base_dir`` (the file's folder for
    a loaded system, the current folder otherwise).
    """

    def __init__(self, *, stop: float | None = None, base_step: float | None = None, start_time: float | None = None,
                 algorithm: str | None = None, record_interval: float | None = None, tolerance: float | None = None,
                 output: str | None = None, base_dir: str | os.PathLike | None = None):
        self.master: dict[str, Any] = {}
        for k, v in (("start", start_time), ("stop", stop), ("base_step", base_step), ("algorithm", algorithm),
                     ("record_interval", record_interval), ("tolerance", tolerance)):
            if v is not None:
                self.master[k] = v
        self.instances: dict[str, dict[str, Any]] = {}
        self.units: dict[str, tuple[Unit, float]] = {}
        self.connections: list[dict[str, Any]] = []
        self.records: list[str] | None = None
        self.limits: dict[str, Any] = {}
        self.signals: dict[str, dict[str, Any]] = {}
        self.output = output
        self.base_dir = Path(base_dir) if base_dir is not None else Path.cwd()
        self._path: Path | None = None
        self._ssp: dict[str, Any] | None = None
        self._native: Any = None
        self._native_text: str | None = None

    # Reading

    @classmethod
    def load(cls, path: str | os.PathLike, *, ssd: str | None = None, parameter_set: str | None = None) -> "System":
        """Reads a TOML or SSP system; errors raise :class:`quadfmi.ConfigError` naming file and line."""
        path = Path(path)
        native = _native.NativeSystem.load(os.fspath(path), ssd, parameter_set)
        system = cls(base_dir=path.parent)
        system._path = path
        system._native = native
        if native_is_ssp(path):
            system._ssp = {"ssd": ssd, "parameter_set": parameter_set}
            return system
        with open(path, "rb") as f:
            raw = tomllib.load(f)
        system.master = dict(raw.get("master", {}))
        for name, inst in raw.get("instances", {}).items():
            system.instances[name] = {"fmu": inst["fmu"], "period": inst.get("period"),
                                      "start": dict(inst.get("start", {}))}
        for pair in raw.get("connections", []):
            system.connections.append({"from": pair[0], "to": pair[1]})
        for table in raw.get("connection", []):
            system.connections.append(dict(table))
        system.records = list(raw["record"]) if "record" in raw else None
        system.limits = dict(raw.get("limits", {}))
        system.signals = {k: dict(v) for k, v in raw.get("signals", {}).items()}
        system.output = raw.get("output")
        system._native_text = system.to_toml()
        return system

    # Building

    def _editable(self) -> None:
        if self._ssp is not None:
            raise _native.ConfigError(
                f"{self._path}: a system read from SSP is changed through the run's overrides "
                "(start, stop, algorithm, record, record_interval, limits), not edited")

    def add(self, name: str, fmu: "str | os.PathLike | Unit", period: float | None = None,
            start: dict[str, Any] | None = None) -> "System":
        """Adds an instance of an FMU (a path, relative to ``base_dir``), or a :class:`Unit`
        written in Python (which needs a ``period``)."""
        self._editable()
        if name in self.instances or name in self.units:
            raise _native.ConfigError(f"instance '{name}' is defined twice")
        if isinstance(fmu, (str, os.PathLike)):
            start = check_start(start, f"start of instance '{name}'")
            self.instances[name] = {"fmu": os.fspath(fmu), "period": period, "start": start}
        else:
            if period is None:
                raise _native.ConfigError(f"unit '{name}' written in Python needs a period")
            if start:
                raise _native.ConfigError(f"unit '{name}' written in Python takes no start values")
            self.units[name] = (fmu, float(period))
        return self

    def set_start(self, path: str, value: Any) -> "System":
        """Gives ``instance.variable`` a start value (a list or array for a vector)."""
        self._editable()
        flatten(value, f"set_start({path!r})")
        instance, _, variable = path.partition(".")
        if instance not in self.instances:
            raise _native.ConfigError(f"unknown instance '{instance}' in '{path}'")
        self.instances[instance]["start"][variable] = value
        return self

    def connect(self, source: str, target: str, *, factor: float | None = None,
                offset: float | None = None) -> "System":
        """Connects output ``source`` to input ``target`` (``"plant.x_meas"``, ``"ctrl.x"``);
        the target gets ``factor * source + offset`` when either is given."""
        self._editable()
        c: dict[str, Any] = {"from": source, "to": target}
        if factor is not None:
            c["factor"] = float(factor)
        if offset is not None:
            c["offset"] = float(offset)
        self.connections.append(c)
        return self

    def record(self, *names: str) -> "System":
        """Records these variables (by default every output of every instance is recorded)."""
        self._editable()
        self.records = (self.records or []) + list(names)
        return self

    def limit(self, path: str, bound: "float | tuple[float, float]") -> "System":
        """Ends a run with :class:`LimitError` at the first recorded row where variable
        ``path`` is outside ``[-bound, bound]`` (or ``[min, max]`` for a pair)."""
        self._editable()
        self.limits[path] = list(bound) if isinstance(bound, (list, tuple)) else bound
        return self

    # Writing

    def to_toml(self) -> str:
        """The system file of this system (units written in Python are left out)."""
        k, v = _toml.key, _toml.value
        lines: list[str] = []
        pairs = [c for c in self.connections if set(c) == {"from", "to"}]
        if pairs:
            lines.append("connections = [")
            lines += [f"  [{v(c['from'])}, {v(c['to'])}]," for c in pairs]
            lines.append("]")
        if self.records is not None:
            lines.append(f"record = {v(self.records)}")
        if self.output is not None:
            lines.append(f"output = {v(self.output)}")
        for c in self.connections:
            if set(c) != {"from", "to"}:
                lines += ["", "[[connection]]"] + [f"{k(key)} = {v(val)}" for key, val in c.items()]
        if self.limits:
            lines += ["", "[limits]"] + [f"{k(path)} = {v(val)}" for path, val in self.limits.items()]
        if self.master:
            lines += ["", "[master]"] + [f"{k(key)} = {v(val)}" for key, val in self.master.items()]
        for name, inst in self.instances.items():
            lines += ["", f"[instances.{k(name)}]", f"fmu = {v(inst['fmu'])}"]
            if inst.get("period") is not None:
                lines.append(f"period = {v(float(inst['period']))}")
            if inst.get("start"):
                lines += [f"[instances.{k(name)}.start]"]
                lines += [f"{k(var)} = {v(val)}" for var, val in inst["start"].items()]
        for name, signal in self.signals.items():
            lines += ["", f"[signals.{k(name)}]"] + [f"{k(key)} = {v(val)}" for key, val in signal.items()]
        return "\n".join(lines).lstrip("\n") + "\n"

    def save(self, path: str | os.PathLike) -> Path:
        """Writes the system as TOML, or as SSP when ``path`` ends in ``.ssp`` (FMU paths are
        written relative to the new file's folder)."""
        self._editable()
        if self.units:
            names = ", ".join(self.units)
            raise _native.ConfigError(f"units written in Python ({names}) cannot be saved to a system file")
        path = Path(path)
        if path.suffix.lower() == ".ssp":
            self.native().export_ssp(os.fspath(path))
            return path
        path.write_text(self._moved_to(path.parent).to_toml())
        return path

    def _moved_to(self, folder: Path) -> "System":
        """A copy whose FMU and signal paths are relative to ``folder``."""
        def moved(p: str) -> str:
            return os.path.relpath((self.base_dir / p).resolve(), folder.resolve())

        copy = System(base_dir=folder)
        copy.master, copy.connections, copy.records = dict(self.master), list(self.connections), self.records
        copy.limits = dict(self.limits)
        copy.output = self.output
        copy.instances = {name: {**inst, "fmu": moved(inst["fmu"])} for name, inst in self.instances.items()}
        copy.signals = {name: {**s, "file": moved(s["file"])} for name, s in self.signals.items()}
        return copy

    # Running

    def native(self):
        """The loaded system the master runs: the file's own while unchanged, else this
        system's TOML read again (its FMUs stay loaded, so nothing is unpacked twice)."""
        if self._ssp is not None:
            return self._native
        text = self.to_toml()
        if self._native is None or text != self._native_text or self.units:
            path = self._path or (self.base_dir / "system.toml")
            units = [(name, period, unit) for name, (unit, period) in self.units.items()]
            # The new one is read while the old one still holds the FMUs.
            self._native = _native.NativeSystem.parse(os.fspath(path), text, units)
            self._native_text = text
        return self._native

    def __repr__(self) -> str:
        kinds = f"{len(self.instances)} FMU instances" + (f", {len(self.units)} Python units" if self.units else "")
        return f"<quadfmi.System {self._path or '(built in code)'}: {kinds}, {len(self.connections)} connections>"


def native_is_ssp(path: Path) -> bool:
    return path.is_dir() or path.suffix.lower() in (".ssp", ".ssd")
