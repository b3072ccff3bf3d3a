"""Units written in Python."""

from __future__ import annotations

from typing import Any


class Unit:
    """A unit written in Python, joining a :class:`quadfmi.System` beside FMU instances.

    Declare ``inputs`` and ``outputs`` as ``{name: shape}`` (``()`` for a scalar, ``3`` for a
    vector, ``(3, 3)`` for a matrix; every variable is a float) and write::

        def step(self, t, dt, inputs) -> dict:   # the outputs at t + dt

    ``inputs`` maps each input name to a float or an array of its shape. Optionally::

        def start(self, t, inputs) -> dict:      # the outputs at the start time (else zeros)
        def output(self, t, inputs) -> dict:     # outputs that depend directly on the inputs

    With ``output`` the unit acts like a sampled controller FMU: the master calls it once the
    unit's inputs are set at an instant and passes its result on at once, and ``step`` only
    advances the unit's state (its return value is ignored). ``terminate(self)`` is called at
    the end of a run, if defined.

    Connect it like any instance: ``system.add("ctrl", MyController(), period=0.02)``, then
    ``system.connect("plant.x", "ctrl.x")``. Each call crosses from the master into Python
    (see the package README for what that costs).

    An exception raised in these methods ends the run with a :class:`quadfmi.FmuError` whose
    ``__cause__`` it is; ``KeyboardInterrupt`` (Ctrl-C) ends it with
    :class:`quadfmi.Interrupted`, and ``SystemExit``, ``GeneratorExit`` or any other exception
    that is not an ``Exception`` comes out of the run as itself. The methods may run other
    systems, but not call back into the :class:`quadfmi.Simulation` that is stepping the unit
    (a ``RuntimeError``), except to read its ``time``, ``stop_time`` and ``columns``.
    """

    inputs: dict[str, Any] = {}
    outputs: dict[str, Any] = {}

    def step(self, t: float, dt: float, inputs: dict[str, Any]) -> dict[str, Any] | None:
        raise NotImplementedError("a Unit must define step(t, dt, inputs)")
