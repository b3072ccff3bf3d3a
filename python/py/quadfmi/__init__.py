"""The co-simulation master of the quadrotor FMUs, from Python.

Run any FMI 2.0/3.0 system (a TOML system file, an SSP, or a :class:`System` built in code)
and get the recorded columns as numpy arrays::

    import quadfmi
    result = quadfmi.run("scenarios/geometric_sr.toml", start={"plant.m": 1.2})
    result["plant.x"]          # shape (rows, 3)
    result.to_pandas()         # when pandas is installed

A run releases the GIL for its whole length; runs in several Python threads go in parallel.
:class:`Simulation` runs a system piece by piece with variables read and written between the
pieces, and a :class:`Unit` written in Python joins a system beside FMU instances.
:mod:`quadfmi.fmus` gives the paths of the FMUs installed with the package.
"""

from . import fmus
from ._native import ConfigError, FmuError, Interrupted, LimitError, QuadfmiError, __version__
from ._result import Result
from ._run import Simulation, SystemState, run
from ._study import Study, StudyResult
from ._system import System
from ._tables import inspect, thesis
from ._unit import Unit

fmus._tell_native_code()

__all__ = [
    "ConfigError",
    "FmuError",
    "Interrupted",
    "LimitError",
    "QuadfmiError",
    "Result",
    "Simulation",
    "Study",
    "StudyResult",
    "System",
    "SystemState",
    "Unit",
    "__version__",
    "fmus",
    "inspect",
    "run",
    "thesis",
]
