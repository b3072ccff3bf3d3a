"""A controller FMU (FMI 2.0 or 3.0) driven one sample at a time through fmpy: parameters set
before initialisation, then inputs set and outputs read at t = 0, where the sampled controller
recomputes its outputs whenever an input is set. Every message the FMU logs is kept, so that a
test can read why a call was refused."""

from __future__ import annotations

from ctypes import byref

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Slave
from fmpy import calloc, free
from fmpy.logging import addLoggerProxy

INPUTS = ["x", "v", "R", "Omega", "xd", "vd", "ad", "jd", "sd", "b1d", "db1d", "d2b1d"]

# FMI 2.0 messages come through fmpy's native proxy, which formats them and keeps one logger
# for the whole process: a logger freed with its FMU would crash every later FMU that logs.
# So there is one logger for the life of the process, and each instance's messages are told
# apart by its componentEnvironment.
_SINKS: dict[int, list[str]] = {}


def _dispatch(env, instance, status, category, message):
    sink = _SINKS.get(env or 0)
    text = message.decode(errors="replace")
    if sink is None:
        print(f"[{instance.decode(errors='replace')}] {text}")
    else:
        sink.append(text)


_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)


class Refused(Exception):
    """An FMI call returned an error; the message is what the FMU logged for it."""


class ControllerFmu:
    def __init__(self, path, unzipdir, parameters=None):
        self.description = read_model_description(str(path))
        self.version = 3 if self.description.fmiVersion.startswith("3") else 2
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.messages: list[str] = []
        unzipped = extract(str(path), unzipdir=str(unzipdir))
        kind = FMU3Slave if self.version == 3 else FMU2Slave
        identifier = self.description.coSimulation.modelIdentifier
        self.fmu = kind(guid=self.description.guid, unzipDirectory=unzipped, modelIdentifier=identifier,
                        instanceName="ctrl")
        if self.version == 3:
            self.fmu.instantiate(loggingOn=True, logMessage=self._log3)
        else:
            key = id(self.messages)
            _SINKS[key] = self.messages
            self.callbacks = fmi2CallbackFunctions()
            self.callbacks.logger = _LOGGER
            self.callbacks.allocateMemory = _ALLOCATE
            self.callbacks.freeMemory = _FREE
            self.callbacks.componentEnvironment = key
            addLoggerProxy(byref(self.callbacks))
            self.fmu.instantiate(callbacks=self.callbacks, loggingOn=True)
            self.fmu.setupExperiment(startTime=0.0)
        for name, value in (parameters or {}).items():
            self.set(name, value)

    def _log3(self, env, status, category, message):
        self.messages.append(message.decode(errors="replace"))

    def _call(self, function, *args):
        before = len(self.messages)
        try:
            return function(*args)
        except FMICallException as e:
            raise Refused(" | ".join(self.messages[before:]) or str(e)) from e

    def elements(self, name):
        """The value references of a variable's elements (row-major) and its type name."""
        if name in self.variables and self.version == 3:
            v = self.variables[name]
            count = int(np.prod([int(d.start) for d in v.dimensions])) if v.dimensions else 1
            return [v.valueReference], count, v.type
        if name in self.variables:
            v = self.variables[name]
            return [v.valueReference], 1, v.type
        scalars = [v for v in self.description.modelVariables if v.name.startswith(name + "[")]
        if not scalars:
            raise KeyError(name)
        return [v.valueReference for v in scalars], len(scalars), scalars[0].type

    def set(self, name, value):
        vrs, count, kind = self.elements(name)
        values = list(np.ravel(value)) if np.ndim(value) else [value]
        if len(values) != count:
            raise ValueError(f"{name} has {count} elements, {len(values)} given")
        f = self.fmu
        if kind in ("Float64", "Real"):
            setter = f.setFloat64 if self.version == 3 else f.setReal
            self._call(setter, vrs, [float(x) for x in values])
        elif kind in ("Int32", "Integer"):
            setter = f.setInt32 if self.version == 3 else f.setInteger
            self._call(setter, vrs, [int(x) for x in values])
        elif kind == "Boolean":
            self._call(f.setBoolean, vrs, [bool(x) for x in values])
        elif kind == "String":
            self._call(f.setString, vrs, [str(x).encode() for x in values])
        else:
            raise TypeError(kind)

    def get(self, name):
        vrs, count, kind = self.elements(name)
        f = self.fmu
        if kind in ("Float64", "Real"):
            values = f.getFloat64(vrs, count) if self.version == 3 else f.getReal(vrs)
        elif kind == "Boolean":
            values = f.getBoolean(vrs, count) if self.version == 3 else f.getBoolean(vrs)
        else:
            values = f.getInt32(vrs, count) if self.version == 3 else f.getInteger(vrs)
        values = np.array(values, dtype=float)
        return values[0] if count == 1 else values

    def start(self, name):
        """The start value the description declares, as an array for vectors and matrices."""
        if self.version == 3:
            v = self.variables[name]
            values = [float(x) for x in str(v.start).split()]
        else:
            values = [float(v.start) for v in self.description.modelVariables
                      if v.name == name or v.name.startswith(name + "[")]
        return values[0] if len(values) == 1 else np.array(values)

    def initialise(self):
        self._call(self.fmu.enterInitializationMode)
        self._call(self.fmu.exitInitializationMode)

    def sample(self, inputs):
        """Sets every input at t = 0 and returns the outputs the controller computed from them
        (those of the geometric controller that the controller has)."""
        for name in INPUTS:
            self.set(name, inputs[name])
        names = ("f", "M", "Omegac", "dOmegac", "eR", "eOmega", "rotor_speed_cmd", "f_alloc", "M_alloc", "Rc")
        out = {name: self.get(name) for name in names if self.has(name)}
        if "Rc" in out:
            out["Rc"] = out["Rc"].reshape(3, 3)
        out["saturated"] = bool(self.get("saturated"))
        return out

    def has(self, name):
        try:
            self.elements(name)
            return True
        except KeyError:
            return False

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()
            _SINKS.pop(id(self.messages), None)
