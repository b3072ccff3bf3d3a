"""A small co-simulation master over fmpy's FMU2Slave / FMU3Slave, written independently of the
`quadfmi` master to check it. It runs the same TOML system files (the subset the closed-loop
tests use: `connections`, `record`, `[master]`, `[instances.*]` with `fmu`, `period` and `start`)
with the timelines the master documents (`system/docs/system-file.md`):

- time is an integer number of base steps; the time of tick k is (start + k * base) in whole
  nanoseconds divided by 1e9, computed afresh;
- a unit of period f base steps is due at ticks k with k % f == 0 and steps from t_k to t_(k+f);
- `default`: at each tick the outputs of units whose step ended are read; then, in topological
  order of the direct-feedthrough graph, each due unit has its inputs set from the current
  source outputs and its feedthrough outputs read; a row is recorded; the due units step;
- `jacobi` (libcosim's fixed-step algorithm): outputs read as above, a connection copies its
  value only at ticks that are multiples of the lcm of both periods, then each due unit has all
  its inputs set and steps;
- `ecos` (ecos 0.7's fixed-step algorithm, for the ecospy comparison): time accumulates in
  floating point; each base step, every due unit has its pending inputs set, steps by its
  period and has its outputs read; then every connection copies its value, and every unit has
  the copied inputs set and its outputs read again. A slow unit's new output thus reaches fast
  units right after the base step in which it was computed.

Vectors and matrices are connected whole: an FMI 2.0 variable `x[1]`, `x[2]`, ... or an FMI 3.0
array `x`, element by element in row-major order.
"""

from __future__ import annotations

import math
import shutil
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

NS = 1_000_000_000


def to_ns(seconds: float) -> int:
    """Seconds as whole nanoseconds (the system file's times are whole nanoseconds)."""
    ns = round(seconds * NS)
    if abs(seconds * NS - ns) > 1e-6 * max(1.0, abs(ns)):
        raise ValueError(f"{seconds} s is not a whole number of nanoseconds")
    return ns


@dataclass
class Port:
    """One model variable with its elements: an FMI 2.0 scalar, or an FMI 3.0 array."""

    name: str
    vr: int
    count: int
    type: str
    variable: object


@dataclass
class Unit:
    """One FMU instance and the values the master holds for it."""

    name: str
    path: Path
    factor: int
    start: dict
    description: object = None
    slave: object = None
    unzipped: str = ""
    ports: dict = field(default_factory=dict)
    inputs: list = field(default_factory=list)  # ports whose values the master sets
    outputs: list = field(default_factory=list)  # ports whose values the master reads
    values: dict = field(default_factory=dict)  # port name -> list of element values

    @property
    def version(self) -> int:
        return 3 if self.description.fmiVersion.startswith("3") else 2


def _ports(description) -> dict:
    """Every variable as a Port; FMI 3.0 arrays carry their element count."""
    ports = {}
    for v in description.modelVariables:
        count = 1
        for d in getattr(v, "dimensions", None) or []:
            count *= int(d.start) if d.start is not None else int(d.variable.start)
        ports[v.name] = Port(v.name, v.valueReference, count, v.type, v)
    return ports


def _elements(unit: Unit, name: str) -> list[tuple[str, int]]:
    """The (port, element index) pairs of `name`: a whole vector, or `name[i]` / `name[i,j]`."""
    if name in unit.ports:
        return [(name, i) for i in range(unit.ports[name].count)]
    scalars = [p for p in unit.ports if p.startswith(name + "[")]
    if not scalars:
        raise KeyError(f"{unit.name} has no variable {name}")
    return [(p, 0) for p in scalars]  # modelDescription order, which is row-major


@dataclass
class Link:
    source: Unit
    source_element: tuple[str, int]
    target: Unit
    target_element: tuple[str, int]
    lcm: int


class Master:
    """Runs one system file with one algorithm; `run()` returns the header and the rows.

    `fmus` replaces instances' FMU paths, `starts` adds or overrides start values per instance,
    `algorithm` and `stop` override the file's."""

    def __init__(self, system: Path, fmus: dict[str, Path] | None = None, algorithm: str | None = None,
                 stop: float | None = None, starts: dict[str, dict] | None = None, workdir: Path | None = None):
        text = tomllib.loads(Path(system).read_text())
        master = text.get("master", {})
        self.algorithm = algorithm or master.get("algorithm", "default")
        self.start_ns = to_ns(master.get("start", 0.0))
        self.stop = stop if stop is not None else master["stop"]
        self.base_ns = to_ns(master["base_step"])
        self.stop_tick = (to_ns(self.stop) - self.start_ns) // self.base_ns
        record_interval = master.get("record_interval")
        self.record_factor = 1 if record_interval is None else to_ns(record_interval) // self.base_ns
        self.workdir = workdir
        self.units: list[Unit] = []
        for name in sorted(text["instances"]):  # the master orders instances by name
            inst = text["instances"][name]
            path = (fmus or {}).get(name) or (Path(system).parent / inst["fmu"])
            factor = to_ns(inst["period"]) // self.base_ns
            start = {**inst.get("start", {}), **(starts or {}).get(name, {})}
            self.units.append(Unit(name, Path(path), factor, start))
        self.by_name = {u.name: u for u in self.units}
        for u in self.units:
            u.description = read_model_description(str(u.path))
            u.ports = _ports(u.description)
        self.links: list[Link] = []
        for src, dst in text.get("connections", []):
            su, sv = src.split(".", 1)
            tu, tv = dst.split(".", 1)
            s, t = self.by_name[su], self.by_name[tu]
            pairs = list(zip(_elements(s, sv), _elements(t, tv), strict=True))
            for a, b in pairs:
                self.links.append(Link(s, a, t, b, math.lcm(s.factor, t.factor)))
        self.records = []
        for r in text.get("record", []):
            un, vn = r.split(".", 1)
            u = self.by_name[un]
            for port, i in _elements(u, vn):
                self.records.append((u, port, i))
        for u in self.units:
            targets = {l.target_element[0] for l in self.links if l.target is u}
            sources = {l.source_element[0] for l in self.links if l.source is u}
            sources |= {p for (ru, p, _) in self.records if ru is u and u.ports[p].variable.causality == "output"}
            u.inputs = [u.ports[p] for p in u.ports if p in targets]
            u.outputs = [u.ports[p] for p in u.ports if p in sources]
            for p in u.inputs + u.outputs:
                u.values[p.name] = _start_values(p)
        self.order = self._feedthrough_order() if self.algorithm == "default" else list(range(len(self.units)))

    # -- structure ------------------------------------------------------------------------------

    def _depends(self, unit: Unit, output: Port, inp: Port) -> bool:
        """FMI ModelStructure: an output with no declared dependencies depends on every input."""
        for o in unit.description.outputs:
            if o.variable is output.variable:
                return o.dependencies is None or any(d is inp.variable for d in o.dependencies)
        return False

    def _feedthrough(self, unit: Unit, output: Port) -> bool:
        connected = {l.target_element[0] for l in self.links if l.target is unit}
        return any(self._depends(unit, output, unit.ports[p]) for p in connected)

    def _feedthrough_order(self) -> list[int]:
        """Topological order of units along feedthrough outputs; ready units by lowest index."""
        index = {id(u): i for i, u in enumerate(self.units)}
        edges = {i: set() for i in range(len(self.units))}
        for l in self.links:
            if l.source is not l.target and self._feedthrough(l.source, l.source.ports[l.source_element[0]]):
                edges[index[id(l.source)]].add(index[id(l.target)])
        indegree = {i: 0 for i in edges}
        for targets in edges.values():
            for t in targets:
                indegree[t] += 1
        ready = sorted(i for i in edges if indegree[i] == 0)
        order = []
        while ready:
            n = ready.pop(0)
            order.append(n)
            for t in sorted(edges[n]):
                indegree[t] -= 1
                if indegree[t] == 0:
                    ready.append(t)
                    ready.sort()
        if len(order) != len(self.units):
            raise ValueError("units feed each other through direct-feedthrough outputs")
        return order

    # -- FMU calls ---------------------------------------------------------------------------------

    def _instantiate(self, u: Unit):
        u.unzipped = extract(str(u.path), unzipdir=None if self.workdir is None else str(self.workdir / u.name))
        md = u.description
        cls = FMU3Slave if u.version == 3 else FMU2Slave
        u.slave = cls(guid=md.guid if u.version == 2 else md.instantiationToken, unzipDirectory=u.unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=u.name)
        u.slave.instantiate()

    def _set(self, u: Unit, ports: list[Port], values: dict):
        by_type = {}
        for p in ports:
            by_type.setdefault(p.type, []).append(p)
        for ty, group in by_type.items():
            vrs = [p.vr for p in group]
            flat = [x for p in group for x in values[p.name]]
            if ty in ("Real", "Float64"):
                (u.slave.setFloat64 if u.version == 3 else u.slave.setReal)(vrs, flat)
            elif ty in ("Integer", "Int32"):
                (u.slave.setInt32 if u.version == 3 else u.slave.setInteger)(vrs, [int(x) for x in flat])
            elif ty == "Boolean":
                u.slave.setBoolean(vrs, [bool(x) for x in flat])
            elif ty == "String":
                u.slave.setString(vrs, [str(x) for x in flat])
            else:
                raise TypeError(f"{u.name}.{group[0].name}: type {ty} is not exchanged")

    def _get(self, u: Unit, ports: list[Port]):
        floats = [p for p in ports if p.type in ("Real", "Float64")]
        if not floats:
            return
        vrs = [p.vr for p in floats]
        flat = (u.slave.getFloat64(vrs, sum(p.count for p in floats)) if u.version == 3 else u.slave.getReal(vrs))
        at = 0
        for p in floats:
            u.values[p.name] = list(flat[at:at + p.count])
            at += p.count

    def _set_inputs(self, u: Unit):
        if u.inputs:
            self._set(u, u.inputs, u.values)

    def _transfer(self, target: Unit, tick: int | None):
        for l in self.links:
            if l.target is target and (tick is None or tick % l.lcm == 0):
                sp, si = l.source_element
                tp, ti = l.target_element
                target.values[tp][ti] = l.source.values[sp][si]

    def _feedthrough_outputs(self, u: Unit) -> list[Port]:
        return [p for p in u.outputs if self._feedthrough(u, p)]

    def _starts(self, u: Unit):
        """The user's start values, set as whole variables before initialisation."""
        ports, values = [], {}
        for name, value in u.start.items():
            elements = _elements(u, name)
            flat = _flatten(value)
            if name in u.ports:
                ports.append(u.ports[name])
                values[name] = flat
            else:
                for (p, _), x in zip(elements, flat, strict=True):
                    ports.append(u.ports[p])
                    values[p] = [x]
            for (p, i), x in zip(elements, flat, strict=True):
                if p in u.values:
                    u.values[p][i] = x
        if ports:
            self._set(u, ports, values)

    # -- the run -----------------------------------------------------------------------------------

    def time(self, tick: int) -> float:
        return (self.start_ns + tick * self.base_ns) / NS

    def run(self) -> tuple[list[str], list[list[float]]]:
        # Scalars keep their name (FMI 2.0, and FMI 3.0 scalars such as `x[1]`); arrays get indices.
        header = ["time"] + [f"{u.name}.{p}" if not u.ports[p].variable.dimensions
                             else f"{u.name}.{p}[{_index(u.ports[p], i)}]" for (u, p, i) in self.records]
        rows = []
        try:
            for u in self.units:
                self._instantiate(u)
            if self.algorithm == "ecos":
                self._run_ecos(rows)
            else:
                self._run_ticks(rows)
        finally:
            for u in self.units:
                if u.slave is not None:
                    u.slave.terminate()
                    u.slave.freeInstance()
                if u.unzipped and self.workdir is None:
                    shutil.rmtree(u.unzipped, ignore_errors=True)
        return header, rows

    def _record(self, t: float, rows: list):
        rows.append([t] + [u.values[p][i] for (u, p, i) in self.records])

    def _enter_initialization(self, t0: float, stop: float | None):
        for u in self.units:
            self._starts(u)
            if u.version == 3:
                u.slave.enterInitializationMode(startTime=t0, stopTime=stop)
            else:
                u.slave.setupExperiment(startTime=t0, stopTime=stop)
                u.slave.enterInitializationMode()

    def _run_ticks(self, rows: list):
        t0 = self.time(0)
        n_units = len(self.units)
        self._enter_initialization(t0, self.time(self.stop_tick))
        if self.algorithm == "default":
            for sweep in range(max(n_units, 1)):
                before = [{k: list(v) for k, v in u.values.items()} for u in self.units]
                for i in self.order:
                    u = self.units[i]
                    self._transfer(u, None)
                    self._set_inputs(u)
                    self._get(u, u.outputs)
                settled = all({k: v for k, v in u.values.items() if u.ports[k] in u.outputs}
                              == {k: v for k, v in b.items() if u.ports[k] in u.outputs}
                              for u, b in zip(self.units, before))
                if sweep > 0 and settled:
                    break
        elif self.algorithm == "jacobi":
            for _ in range(n_units):
                for u in self.units:
                    self._set_inputs(u)
                    self._get(u, u.outputs)
                for u in self.units:
                    self._transfer(u, None)
        else:
            raise ValueError(f"unknown algorithm {self.algorithm}")
        for u in self.units:
            u.slave.exitInitializationMode()
        for u in self.units:
            self._get(u, u.outputs)
        if self.algorithm == "jacobi":
            for u in self.units:
                self._transfer(u, None)
        feedthrough = {u.name: self._feedthrough_outputs(u) for u in self.units}
        n = self.stop_tick
        for k in range(n + 1):
            t = self.time(k)
            due = [k % u.factor == 0 or k == n for u in self.units]
            if k > 0:
                for u, d in zip(self.units, due):
                    if d:
                        self._get(u, u.outputs)
            if self.algorithm == "default":
                for i in self.order:
                    u = self.units[i]
                    if due[i]:
                        self._transfer(u, None)
                        self._set_inputs(u)
                        if feedthrough[u.name]:
                            self._get(u, feedthrough[u.name])
            else:
                for u in self.units:
                    self._transfer(u, k)
            if k % self.record_factor == 0 or k == n:
                self._record(t, rows)
            if k == n:
                break
            for u in self.units:
                if k % u.factor != 0:
                    continue
                if self.algorithm == "jacobi":
                    self._set_inputs(u)
                end = min(k + u.factor, n)
                u.slave.doStep(currentCommunicationPoint=t, communicationStepSize=self.time(end) - t)

    def _run_ecos(self, rows: list):
        """ecos 0.7's simulation::init and step with its fixed-step algorithm (see the module doc)."""
        base = self.base_ns / NS
        t = self.start_ns / NS
        self._enter_initialization(t, None)  # ecos sets no stop time
        pending = {u.name: False for u in self.units}

        def transfer_all():
            for u in self.units:
                self._transfer(u, None)
                pending[u.name] = bool(u.inputs)

        def apply_sets(u):
            if pending[u.name]:
                self._set_inputs(u)
                pending[u.name] = False

        for _ in range(len(self.units)):
            for u in self.units:
                apply_sets(u)
                self._get(u, u.outputs)
            transfer_all()
        for u in self.units:
            u.slave.exitInitializationMode()
            self._get(u, u.outputs)
        transfer_all()
        for u in self.units:
            apply_sets(u)
            self._get(u, u.outputs)
        self._record(t, rows)
        for k in range(self.stop_tick):
            for u in self.units:
                if k % u.factor == 0:
                    apply_sets(u)
                    u.slave.doStep(currentCommunicationPoint=t, communicationStepSize=base * u.factor)
                    self._get(u, u.outputs)
            transfer_all()
            for u in self.units:
                apply_sets(u)
                self._get(u, u.outputs)
            t = t + base
            if (k + 1) % self.record_factor == 0:
                self._record(t, rows)


def _start_values(p: Port) -> list:
    start = p.variable.start
    if p.type in ("Real", "Float64"):
        parts = str(start).split() if start is not None else []
        values = [float(x) for x in parts] or [0.0]
        return (values * p.count)[:p.count] if len(values) < p.count else values[:p.count]
    return [start] * p.count


def _flatten(value) -> list:
    if isinstance(value, list):
        return [x for v in value for x in _flatten(v)]
    return [value]


def _index(p: Port, i: int) -> str:
    """The 1-based element name of element i of an FMI 3.0 array: `3` or `2,1` (row-major)."""
    dims = [int(d.start) if d.start is not None else int(d.variable.start) for d in p.variable.dimensions or []]
    if len(dims) <= 1:
        return str(i + 1)
    idx = []
    for d in reversed(dims):
        idx.append(i % d + 1)
        i //= d
    return ",".join(str(x) for x in reversed(idx))


def run_system(system: Path, fmus: dict[str, Path] | None = None, **kwargs):
    """Convenience: header and rows of one run."""
    return Master(system, fmus, **kwargs).run()
