"""Runs: whole (:func:`run`) or piece by piece (:class:`Simulation`)."""

from __future__ import annotations

import os
import sys
import time as _time
from collections.abc import Mapping
from typing import Any, Callable

import numpy as np

from . import _native
from ._result import Result
from ._system import System, check_start, flatten


class SystemState:
    """The saved state of a whole :class:`Simulation` (see :meth:`Simulation.save_state`):
    restore it with :meth:`Simulation.restore`, or take its bytes to a run of the same system
    in another process. It lives as long as its simulation runs; :meth:`release` frees the
    units' copies sooner."""

    def __init__(self, simulation: "Simulation", index: int, time: float):
        self._simulation = simulation
        self._index = index
        self.time = time
        """The time the run stood at when it was saved."""

    def to_bytes(self) -> bytes:
        """The state as bytes (through the FMI serialize FMU state calls), which
        :meth:`Simulation.restore` of a run of the same system takes."""
        return self._simulation._sim.state_bytes(self._index)

    def save(self, path: "str | os.PathLike") -> None:
        """Writes :meth:`to_bytes` into a file (the format of ``quadfmi run --state-out``)."""
        data = self.to_bytes()
        with open(path, "wb") as f:
            f.write(data)

    def release(self) -> None:
        """Frees the units' saved copies; the state cannot be restored after."""
        self._simulation._sim.release_state(self._index)

    def __repr__(self) -> str:
        return f"SystemState(time={self.time})"


def _system(system: "System | str | os.PathLike") -> System:
    return system if isinstance(system, System) else System.load(system)


def _starts(start: "Mapping[str, Any] | None") -> list:
    return [(path, flatten(value, f"start[{path!r}]")) for path, value in check_start(start).items()]


def _records(record: "str | list[str] | None") -> list[str] | None:
    return [record] if isinstance(record, str) else None if record is None else list(record)


def _limits(limits: "dict[str, float | tuple[float, float]] | None") -> list:
    return [(path, tuple(r) if isinstance(r, (list, tuple)) else r) for path, r in (limits or {}).items()]


class _ProgressBar:
    """A one-line bar with the time left, on stderr."""

    def __init__(self) -> None:
        self.started = _time.monotonic()
        self.shown = 0.0

    def __call__(self, done: float) -> None:
        now = _time.monotonic()
        if now - self.shown < 0.1 and done < 1.0:
            return
        self.shown = now
        elapsed = now - self.started
        left = elapsed * (1.0 - done) / done if done > 0 else float("nan")
        bar = "#" * int(30 * done)
        sys.stderr.write(f"\r[{bar:<30}] {100 * done:5.1f} %  {left:6.1f} s left")
        sys.stderr.flush()

    def close(self) -> None:
        sys.stderr.write("\r" + " " * 60 + "\r")
        sys.stderr.flush()


def _with_partial(e: BaseException) -> BaseException:
    partial = getattr(e, "partial", None)
    if isinstance(partial, tuple):
        e.partial = Result(*partial)
    return e


def run(system: "System | str | os.PathLike", *, stop: float | None = None, algorithm: str | None = None,
        start: dict[str, Any] | None = None, record: "str | list[str] | None" = None,
        record_interval: float | None = None, limits: "dict[str, float | tuple[float, float]] | None" = None,
        progress: "bool | Callable[[float], Any]" = False, profile: bool = False) -> Result:
    """Runs a system (a :class:`System`, or the path of a TOML or SSP file) from start to stop.

    ``start`` overrides start values (``{"plant.m": 1.2, "plant.x0": [0, 0, -1]}``), ``record``
    replaces the recorded variables, ``limits`` bounds variables at every recorded row
    (``{"plant.x": 100}`` for |x| <= 100 m, ``{"ctrl.Psi": (0, 1)}``; each in place of the
    system's limit on the same variable), the others override the system's master options.
    ``progress=True`` shows a bar on stderr; a callable gets the fraction done. The GIL is
    released for the whole run. ``profile=True`` times every call into every unit:
    ``result.summary["profile"]`` is then a list of dicts, one per unit and FMI function
    (``unit``, ``function``, ``calls``, ``total`` and ``mean`` in s, ``share`` of the wall time),
    then the master's recording and its own share (unit ``"master"``).

    Raises :class:`ConfigError` for a wrong system or override, :class:`FmuError` when a unit
    fails (``e.instance``, ``e.time``, ``e.call``, ``e.log``, and ``e.partial``, the
    :class:`Result` recorded before it), :class:`LimitError` when a value leaves its
    limit (``e.partial`` ends with the row outside it); Ctrl-C raises :class:`Interrupted` (a
    ``KeyboardInterrupt``) with ``e.partial``, also when a :class:`Unit`'s code heard it. An
    exception a unit raises is the ``__cause__`` of the :class:`FmuError`, unless it is not an
    ``Exception`` (``SystemExit``, ``GeneratorExit``): that one comes out as itself, with
    ``e.partial``, once the run has stopped.

    ``start`` is a mapping; each value is a number, bool or str, or a list, tuple or numpy
    array of them (nested only as a regular matrix, row-major). Anything else (a list of
    pairs, a ragged nested list, a dict or ``None`` as a value) raises ``TypeError`` or
    ``ValueError`` naming the key.
    """
    starts = _starts(start)
    native = _system(system).native()
    bar = _ProgressBar() if progress is True else None
    callback = bar if bar is not None else (progress or None)
    try:
        (columns, rows), summary = _native.run(native, stop, algorithm, starts, _records(record),
                                               record_interval, _limits(limits), callback, profile)
    except BaseException as e:
        _with_partial(e)
        raise
    finally:
        if bar is not None:
            bar.close()
    return Result(columns, rows, summary)


class Simulation:
    """A run advanced piece by piece, for loops closed in Python::

        sim = quadfmi.Simulation("closed_loop.toml")
        while not sim.ended:
            x = sim.get("plant.x_meas")              # outputs at sim.time
            sim.set("ctrl.x", x)                     # an unconnected input
            sim.advance(sim.time + 0.02)
        result = sim.finish()

    :meth:`advance` runs on with the GIL released and pauses at ``until`` before anything
    happens at that instant, so inputs written then take part in it exactly as a connection's
    values would. Any variable can be read; only inputs that no connection feeds and tunable
    parameters can be written. Advancing allocates nothing per step.

    From several threads: :attr:`time`, :attr:`stop_time` and :attr:`columns` answer at
    once; any other call made while another thread advances waits (with the GIL released,
    Ctrl-C heard) until that advance pauses. A :class:`Unit` that calls back into the
    simulation stepping it (from ``step``, ``start``, ``output`` or ``terminate``) gets a
    ``RuntimeError`` at once, except for those three.
    """

    def __init__(self, system: "System | str | os.PathLike", *, stop: float | None = None,
                 algorithm: str | None = None, start: dict[str, Any] | None = None,
                 record: "str | list[str] | None" = None, record_interval: float | None = None,
                 limits: "dict[str, float | tuple[float, float]] | None" = None):
        starts = _starts(start)
        native = _system(system).native()
        try:
            self._sim = _native.NativeSimulation(native, stop, algorithm, starts, _records(record),
                                                 record_interval, _limits(limits))
        except BaseException as e:
            _with_partial(e)
            raise
        self.ended = False
        self.terminated_by: str | None = None

    @property
    def time(self) -> float:
        """The time reached. Never waits: read from another thread (or a :class:`Unit`'s
        ``step``) while the simulation advances, it is the time of the last recorded row."""
        return self._sim.time

    @property
    def stop_time(self) -> float:
        return self._sim.stop_time

    @property
    def columns(self) -> list[str]:
        """The recorded column names (without the time)."""
        return self._sim.columns

    def advance(self, until: float) -> float:
        """Runs on to ``until`` (a whole number of base steps; capped at the stop time) and
        returns the time reached. Called again at the stop time, it ends the run."""
        try:
            t, self.ended, self.terminated_by = self._sim.advance(until)
        except BaseException as e:
            _with_partial(e)
            raise
        return t

    def get(self, name: str) -> "float | np.ndarray | Any":
        """A variable's value: a float for a scalar, an array of its shape for a vector or
        matrix (other types as Python values)."""
        values, shape = self._sim.get(name)
        if isinstance(values, np.ndarray):
            return float(values[0]) if not shape and values.size == 1 else values.reshape(shape or (values.size,))
        return values[0] if not shape and len(values) == 1 else values

    def set(self, name: str, value: Any) -> None:
        """Writes an unconnected input or a tunable parameter (arrays are taken row-major)."""
        if isinstance(value, np.ndarray) and value.dtype == np.float64:
            self._sim.set(name, np.ascontiguousarray(value).reshape(-1))
        else:
            self._sim.set(name, flatten(value, f"set({name!r})"))

    def save_state(self) -> "SystemState":
        """Saves the state of the whole paused run: every unit's FMU state (FMI get FMU
        state) and the master's (time, held values, sample grids, rows recorded). Raises,
        naming the unit, if a unit cannot save its state."""
        index, t = self._sim.save_state()
        return SystemState(self, index, t)

    def restore(self, state: "SystemState | bytes | str | os.PathLike") -> float:
        """Goes back to ``state`` and returns its time; the rows recorded after it are
        dropped, and the run goes on from there as it did from the moment it was saved. A
        state of this simulation, or the bytes of one saved from a run of the same system
        (:meth:`SystemState.to_bytes`, also in another process), or a file holding them
        (:meth:`SystemState.save`, ``quadfmi run --state-out``)."""
        if isinstance(state, SystemState):
            if state._simulation is not self:
                raise ValueError("the state was saved from another Simulation: restore its bytes (state.to_bytes()) instead")
            t = self._sim.restore_state(state._index)
        else:
            data = bytes(state) if isinstance(state, (bytes, bytearray, memoryview)) else open(state, "rb").read()
            t = self._sim.restore_bytes(data)
        self.ended, self.terminated_by = False, None
        return t

    def result(self) -> Result:
        """The rows recorded so far."""
        return Result(*self._sim.rows())

    def finish(self) -> Result:
        """Ends the run where it stands and returns its rows."""
        try:
            rows, summary = self._sim.finish()
        except BaseException as e:
            _with_partial(e)
            raise
        return Result(*rows, summary)

    def __enter__(self) -> "Simulation":
        return self

    def __exit__(self, *exc: Any) -> None:
        try:
            self._sim.finish()
        except Exception:
            if exc[0] is None:
                raise
