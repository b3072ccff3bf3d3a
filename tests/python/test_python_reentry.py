"""The Python package when its callers are careless or hostile:

- a `Unit` calling back into the `Simulation` that is stepping it gets a clear error at once
  (reading `time`, `stop_time` and `columns` works); a unit running another system works;
- another thread reading `sim.time` while one advances gets an answer at once, and its other
  calls wait for the advance to pause instead of deadlocking;
- Ctrl-C heard inside a unit's `step` raises `Interrupted` with the rows so far;
- `SystemExit`, `GeneratorExit` and other exceptions that are not an `Exception` raised in a
  unit come out as themselves, and a unit's `Exception` is the cause of the `FmuError`;
- `start=` and written values are checked for their shape, naming the key.

Whatever could hang runs in a child process with a time limit, so that a regression fails
instead of hanging the tests (a deadlock with the GIL held stops every thread)."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
import types
from pathlib import Path

import numpy as np
import pytest

import quadfmi

REPO = Path(__file__).resolve().parents[2]
CLOSED_LOOP = REPO / "tests" / "systems" / "closed_loop.toml"
REENTERED = "Simulation is already advancing (re-entered from a Unit's step"

# The start of every child process: the closed loop with its reference replaced by a unit
# written in Python that holds a hover point and can be told to do something in `step`.
PRELUDE = f"""
import json, os, signal, sys, threading, time
import numpy as np
import quadfmi

CLOSED_LOOP = {str(CLOSED_LOOP)!r}

class Hover(quadfmi.Unit):
    outputs = {{"xd": 3, "vd": 3, "ad": 3, "jd": 3, "sd": 3, "b1d": 3, "db1d": 3, "d2b1d": 3, "yawd": ()}}

    def __init__(self, action=None, delay=0.0):
        self.values = {{name: np.zeros(3) for name in self.outputs}}
        self.values["xd"] = np.array([0.3, -0.2, -1.0])
        self.values["b1d"] = np.array([1.0, 0.0, 0.0])
        self.values["yawd"] = 0.0
        self.action, self.delay, self.seen = action, delay, []

    def start(self, t, inputs):
        return self.values

    def step(self, t, dt, inputs):
        if self.delay:
            time.sleep(self.delay)
        if self.action is not None:
            self.seen.append(self.action(t))
        return self.values

def system(unit):
    s = quadfmi.System.load(CLOSED_LOOP)
    del s.instances["ref"]
    s.add("ref", unit, period=0.02)
    return s

def report(value):
    print(json.dumps(value), flush=True)
"""


def child(body: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
    """Runs PRELUDE + body in a fresh Python; fails (does not hang) past `timeout` seconds."""
    code = PRELUDE + textwrap.dedent(body)
    try:
        return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout,
                              cwd=REPO)
    except subprocess.TimeoutExpired as e:
        pytest.fail(f"the child did not finish within {timeout} s (deadlock?); stderr: {e.stderr!r}")


def reported(done: subprocess.CompletedProcess):
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


# Re-entry: a unit's step calling back into the simulation that is stepping it.

@pytest.mark.parametrize("call", [
    "sim.advance(t + 0.02)",
    "sim.advance(sim.stop_time)",
    "sim.get('plant.x')",
    "sim.get('ref.xd')",
    "sim.set('plant.wind_gain', 2.0)",
    "sim.result()",
    "sim.finish()",
    "sim.set('plant.torque_dist', np.zeros(3))",
])
def test_a_unit_calling_back_into_its_simulation_gets_a_clear_error_at_once(dist, call):
    done = child(f"""
        holder = {{}}
        def action(t):
            sim = holder.get("sim")
            if sim is None:
                return None
            began = time.monotonic()
            try:
                {call}
            except RuntimeError as e:
                return [type(e).__name__, str(e), time.monotonic() - began]
            return ["no error"]
        unit = Hover(action)
        sim = quadfmi.Simulation(system(unit), stop=1.0)
        holder["sim"] = sim
        sim.advance(0.2)
        after = sim.advance(0.4)
        result = sim.finish()
        report({{"seen": [s for s in unit.seen if s is not None], "after": after, "rows": len(result)}})
    """)
    out = reported(done)
    assert len(out["seen"]) == 20, "every step between 0 and 0.4 s tried, once each"
    for kind, message, took in out["seen"]:
        assert kind == "RuntimeError"
        assert message.startswith(REENTERED), message
        assert "time`, `stop_time` and `columns`" in message
        assert took < 1.0, "raised at once"
    assert out["after"] == 0.4, "the run went on after the refused calls"
    assert out["rows"] == 40, "0 to 0.39 s: the run paused before the row at 0.4 s"


def test_a_unit_reads_time_stop_time_and_columns_of_the_simulation_stepping_it(dist):
    done = child("""
        holder = {}
        def action(t):
            sim = holder.get("sim")
            return None if sim is None else [t, sim.time, sim.stop_time, sim.columns]
        unit = Hover(action)
        sim = quadfmi.Simulation(system(unit), stop=1.0, record_interval=0.1)
        holder["sim"] = sim
        sim.advance(0.5)
        report({"seen": [s for s in unit.seen if s is not None], "columns": sim.columns, "time": sim.time})
    """)
    out = reported(done)
    assert out["time"] == 0.5
    assert len(out["seen"]) == 25
    for t, now, stop, columns in out["seen"]:
        # The time of the last recorded row: at most the step's own time, at most 0.1 s behind.
        assert t - 0.1 - 1e-9 <= now <= t + 1e-9
        assert stop == 1.0 and columns == out["columns"]


def test_an_uncaught_reentry_fails_the_advance_with_its_cause(dist):
    done = child("""
        holder = {}
        def action(t):
            if "sim" in holder and t >= 0.1:
                holder["sim"].get("plant.x")
        sim = quadfmi.Simulation(system(Hover(action)), stop=1.0)
        holder["sim"] = sim
        try:
            sim.advance(1.0)
        except quadfmi.FmuError as e:
            report([e.instance, e.call, e.time, str(e), type(e.__cause__).__name__, str(e.__cause__),
                    float(e.partial.time[-1])])
    """)
    instance, call, at, message, cause, cause_message, last = reported(done)
    assert (instance, call) == ("ref", "step") and at == pytest.approx(0.1)
    assert "RuntimeError: Simulation is already advancing" in message
    assert cause == "RuntimeError" and cause_message.startswith(REENTERED)
    assert last == pytest.approx(0.1)


def test_reentry_from_a_units_output_and_terminate_is_refused_too(dist):
    done = child("""
        holder, seen = {}, []
        class Feedthrough(Hover):
            inputs = {"x": 3}
            def output(self, t, inputs):
                if "sim" in holder:
                    try:
                        holder["sim"].get("plant.x")
                    except RuntimeError as e:
                        seen.append(["output", str(e)])
                return self.values
            def terminate(self):
                try:
                    holder["sim"].advance(1.0)
                except RuntimeError as e:
                    seen.append(["terminate", str(e)])
        s = system(Feedthrough())
        s.connect("plant.x", "ref.x")
        sim = quadfmi.Simulation(s, stop=1.0)
        holder["sim"] = sim
        sim.advance(0.1)
        sim.get("ref.xd")
        sim.finish()
        report(seen)
    """)
    seen = reported(done)
    assert {where for where, _ in seen} == {"output", "terminate"}
    assert any("Simulation is already reading a variable" in m for where, m in seen if where == "output")
    assert any("Simulation is already advancing" in m for where, m in seen if where == "output")
    assert [m for where, m in seen if where == "terminate"][0].startswith("Simulation is already finishing")


def test_a_unit_running_another_system_in_its_step_works(dist):
    done = child("""
        def action(t):
            if abs(t - 0.2) < 1e-9:
                return len(quadfmi.run(CLOSED_LOOP, stop=0.1))
            if abs(t - 0.4) < 1e-9:
                try:
                    quadfmi.run(CLOSED_LOOP, stop=0.1, start={"plant.m": -1.0})
                except quadfmi.QuadfmiError as e:
                    return type(e).__name__
        unit = Hover(action)
        result = quadfmi.run(system(unit), stop=0.6)
        report({"seen": [s for s in unit.seen if s is not None], "rows": len(result)})
    """)
    out = reported(done)
    assert out["seen"][0] == 11 and out["seen"][1] in ("ConfigError", "FmuError")
    assert out["rows"] == 61


# Threads: one advances, another reads.

def test_time_from_another_thread_answers_at_once_while_one_advances(dist):
    done = child("""
        unit = Hover(delay=0.004)
        sim = quadfmi.Simulation(system(unit), stop=20.0, record_interval=0.02)
        worker = threading.Thread(target=sim.advance, args=(8.0,))
        began = time.monotonic()
        worker.start()
        reads = []
        while worker.is_alive():
            t0 = time.monotonic()
            now = sim.time
            reads.append([now, time.monotonic() - t0])
            time.sleep(0.01)
        worker.join()
        report({"reads": reads, "took": time.monotonic() - began, "time": sim.time})
    """)
    out = reported(done)
    times = [t for t, _ in out["reads"]]
    assert out["time"] == 8.0
    assert max(took for _, took in out["reads"]) < 0.5, "no read waited for the advance"
    assert times == sorted(times) and 0.0 <= times[0] and times[-1] <= 8.0
    assert len({t for t in times if 0.0 < t < 8.0}) >= 5, "the time moved on while it advanced"


def test_time_from_another_thread_does_not_wait_on_a_run_of_fmus_only(dist):
    done = child("""
        sim = quadfmi.Simulation(CLOSED_LOOP, stop=1e6, record_interval=0.1)
        n = len(sim.columns)
        worker = threading.Thread(target=sim.advance, args=(300.0,))
        worker.start()
        reads = []
        while worker.is_alive() and len(reads) < 200:
            t0 = time.monotonic()
            reads.append([sim.time, sim.stop_time, len(sim.columns), time.monotonic() - t0])
            time.sleep(0.005)
        worker.join()
        report({"reads": reads, "time": sim.time, "columns": n})
    """)
    out = reported(done)
    assert out["time"] == 300.0 and out["columns"] == 20
    assert all(stop == 1e6 and columns == 20 for _, stop, columns, _ in out["reads"])
    assert max(took for *_, took in out["reads"]) < 0.5


@pytest.mark.parametrize("call", ["sim.get('plant.x').tolist()", "sim.advance(3.0)",
                                  "len(sim.result())", "len(sim.finish())",
                                  "sim.set('plant.wind_gain', 3.0)"])
def test_other_calls_from_another_thread_wait_for_the_advance_to_pause(dist, call):
    done = child(f"""
        sim = quadfmi.Simulation(system(Hover(delay=0.004)), stop=20.0)
        worker = threading.Thread(target=sim.advance, args=(2.0,))
        worker.start()
        time.sleep(0.2)
        before = sim.time
        value = {call}
        when = sim.time
        worker.join()
        report({{"before": before, "when": when, "value": value}})
    """)
    out = reported(done)
    assert 0.0 < out["before"] < 2.0, "the call was made while the other thread advanced"
    assert out["when"] >= 2.0, "it returned only after the advance had paused at 2 s"


def test_threads_reading_while_one_advances_in_pieces_take_turns(dist):
    done = child("""
        sim = quadfmi.Simulation(system(Hover(delay=0.001)), stop=20.0)
        running, errors, lengths, positions = True, [], [], []
        def read(what):
            try:
                while running:
                    what()
            except BaseException as e:
                errors.append(repr(e))
        readers = [threading.Thread(target=read, args=(lambda: lengths.append(len(sim.result())),)),
                   threading.Thread(target=read, args=(lambda: positions.append(sim.get("plant.x").tolist()),))]
        for th in readers:
            th.start()
        reached = [sim.advance(0.02 * (k + 1)) for k in range(50)]
        running = False
        for th in readers:
            th.join()
        report({"reached": reached, "errors": errors, "lengths": lengths, "positions": len(positions),
                "rows": len(sim.finish())})
    """)
    out = reported(done)
    assert out["errors"] == []
    assert out["reached"] == pytest.approx([0.02 * (k + 1) for k in range(50)])
    assert len(out["lengths"]) >= 1 and out["positions"] >= 1
    assert out["lengths"] == sorted(out["lengths"]) and out["lengths"][-1] <= out["rows"]


def test_ctrl_c_reaches_a_thread_waiting_for_another_ones_advance(dist):
    done = child("""
        sim = quadfmi.Simulation(system(Hover(delay=0.004)), stop=100.0)
        worker = threading.Thread(target=lambda: sim.advance(60.0), daemon=True)
        worker.start()
        time.sleep(0.2)
        threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        began = time.monotonic()
        try:
            sim.get("plant.x")
            report("returned")
        except KeyboardInterrupt:
            report(["interrupted", time.monotonic() - began, worker.is_alive()])
        os._exit(0)
    """)
    what, took, alive = reported(done)
    assert what == "interrupted" and took < 5.0 and alive


# Ctrl-C inside a unit.

class HoverUnit(quadfmi.Unit):
    outputs = {"xd": 3, "vd": 3, "ad": 3, "jd": 3, "sd": 3, "b1d": 3, "db1d": 3, "d2b1d": 3, "yawd": ()}

    def __init__(self, at=None, then=None):
        self.values = {name: np.zeros(3) for name in self.outputs}
        self.values["xd"] = np.array([0.3, -0.2, -1.0])
        self.values["b1d"] = np.array([1.0, 0.0, 0.0])
        self.values["yawd"] = 0.0
        self.at, self.then = at, then

    def start(self, t, inputs):
        return self.values

    def step(self, t, dt, inputs):
        if self.at is not None and t >= self.at - 1e-9:
            self.then()
        return self.values


def with_unit(unit):
    s = quadfmi.System.load(CLOSED_LOOP)
    del s.instances["ref"]
    s.add("ref", unit, period=0.02)
    return s


def sigint_then_sleep():
    os.kill(os.getpid(), signal.SIGINT)
    time.sleep(5)


def raise_keyboard_interrupt():
    raise KeyboardInterrupt


@pytest.mark.parametrize("then", [sigint_then_sleep, raise_keyboard_interrupt], ids=["sigint", "raise"])
@pytest.mark.parametrize("at", [0.0, 0.5, 1.26])
def test_ctrl_c_in_a_units_step_raises_interrupted_with_the_rows_so_far(dist, then, at):
    with pytest.raises(quadfmi.Interrupted) as raised:
        quadfmi.run(with_unit(HoverUnit(at, then)), stop=5.0)
    e = raised.value
    assert isinstance(e, KeyboardInterrupt) and not isinstance(e, quadfmi.FmuError)
    assert isinstance(e.partial, quadfmi.Result)
    assert e.partial.time[0] == 0.0 and e.partial.time[-1] == pytest.approx(at)
    assert np.all(np.diff(e.partial.time) > 0)
    assert isinstance(e.__cause__, KeyboardInterrupt), "where the unit was when Ctrl-C came"


@pytest.mark.parametrize("then", [sigint_then_sleep, raise_keyboard_interrupt], ids=["sigint", "raise"])
def test_ctrl_c_in_a_units_step_interrupts_an_advance(dist, then):
    sim = quadfmi.Simulation(with_unit(HoverUnit(0.3, then)), stop=5.0)
    assert sim.advance(0.2) == 0.2
    with pytest.raises(quadfmi.Interrupted) as raised:
        sim.advance(1.0)
    assert raised.value.partial.time[-1] == pytest.approx(0.3)
    assert len(raised.value.partial) == 31
    with pytest.raises(quadfmi.QuadfmiError, match="cannot go on"):
        sim.advance(2.0)


def test_ctrl_c_in_a_units_start_interrupts_the_simulation_being_made(dist):
    class Starting(HoverUnit):
        def start(self, t, inputs):
            raise KeyboardInterrupt

    with pytest.raises(quadfmi.Interrupted) as raised:
        quadfmi.Simulation(with_unit(Starting()), stop=1.0)
    assert len(raised.value.partial) == 0


# Exceptions that are not an Exception.

class Leaving(HoverUnit):
    def __init__(self, at, exception, where="step"):
        super().__init__(at, self.leave)
        self.exception, self.where = exception, where

    def leave(self):
        raise self.exception

    def start(self, t, inputs):
        if self.where == "start":
            raise self.exception
        return self.values

    def terminate(self):
        if self.where == "terminate":
            raise self.exception


class Cancelled(BaseException):
    """What a framework raises to unwind a task (as trio's Cancelled does)."""


@pytest.mark.parametrize("make", [lambda: SystemExit(3), lambda: SystemExit("bye"), GeneratorExit, Cancelled],
                         ids=["exit-3", "exit-message", "generator-exit", "base-exception"])
@pytest.mark.parametrize("where", ["step", "start", "terminate"])
def test_a_base_exception_in_a_unit_comes_out_as_itself(dist, make, where):
    exception = make()
    unit = Leaving(0.5 if where == "step" else None, exception, where)
    with pytest.raises(type(exception)) as raised:
        quadfmi.run(with_unit(unit), stop=1.0)
    assert raised.value is exception
    partial = raised.value.partial
    assert isinstance(partial, quadfmi.Result)
    assert len(partial) == {"step": 51, "start": 0, "terminate": 101}[where]
    # The run was stopped cleanly: the same system runs again.
    unit.where, unit.at = None, None
    assert len(quadfmi.run(with_unit(unit), stop=1.0)) == 101


@pytest.mark.parametrize("make", [lambda: SystemExit(4), GeneratorExit, Cancelled])
def test_a_base_exception_in_a_unit_comes_out_of_an_advance_and_a_get(dist, make):
    exception = make()
    sim = quadfmi.Simulation(with_unit(Leaving(0.3, exception)), stop=1.0)
    with pytest.raises(type(exception)) as raised:
        sim.advance(1.0)
    assert raised.value is exception and raised.value.partial.time[-1] == pytest.approx(0.3)
    with pytest.raises(quadfmi.QuadfmiError, match="cannot go on"):
        sim.advance(1.0)

    class Reading(HoverUnit):
        inputs = {"x": 3}
        armed = False

        def output(self, t, inputs):
            if self.armed:
                raise exception
            return self.values

    reading = Reading()
    s = with_unit(reading)
    s.connect("plant.x", "ref.x")
    sim = quadfmi.Simulation(s, stop=1.0)
    assert sim.advance(0.1) == 0.1
    reading.armed = True
    with pytest.raises(type(exception)) as raised:
        sim.get("ref.xd")
    assert raised.value is exception


def test_system_exit_in_a_unit_exits_the_process_with_its_code(dist):
    done = child("""
        def action(t):
            if t >= 0.5:
                sys.exit(7)
        quadfmi.run(system(Hover(action)), stop=1.0)
        report("not reached")
    """)
    assert done.returncode == 7, done.stderr
    assert "not reached" not in done.stdout and "FmuError" not in done.stderr


def test_a_units_exception_is_the_cause_of_the_fmu_error(dist):
    error = ValueError("no reference past 0.5 s")

    def fail():
        raise error

    with pytest.raises(quadfmi.FmuError) as raised:
        quadfmi.run(with_unit(HoverUnit(0.5, fail)), stop=1.0)
    e = raised.value
    assert e.__cause__ is error and (e.instance, e.call, e.time) == ("ref", "step", 0.5)
    assert "ValueError: no reference past 0.5 s" in str(e)


# start= and written values.

DEEP = [1.0]
for _ in range(100_000):
    DEEP = [DEEP]
ITSELF: list = [0.0]
ITSELF.append(ITSELF)

BAD_STARTS = [
    ([("plant.m", 1.2)], TypeError, "start must be a mapping of variable name to value.*dict\\(pairs\\)"),
    ((("plant.m", 1.2), ("plant.x0", [0, 0, -1])), TypeError, "start must be a mapping.*got tuple"),
    ("plant.m=1.2", TypeError, "start must be a mapping.*got str"),
    ({"plant.x0": [[0.0, 0.0], [1.0]]}, ValueError,
     "start\\['plant.x0'\\]: a ragged nested list \\(its items are lists of 2 and lists of 1\\)"),
    ({"plant.x0": [0.0, [0.0, -1.0]]}, ValueError, "start\\['plant.x0'\\]: a ragged nested list"),
    ({"plant.J": [[1, 0, 0], [0, 1], [0, 0, 1]]}, ValueError, "start\\['plant.J'\\]: a ragged nested list"),
    ({"plant.J": [[[1, 0]], [[0, 1], [1, 1]]]}, ValueError, "start\\['plant.J'\\]: a ragged nested list"),
    ({"plant.m": {"value": 1.2}}, TypeError, "start\\['plant.m'\\]: dict .* is not a value; expected a number"),
    ({"plant.x0": [{"x": 0}, 0, 0]}, TypeError, "start\\['plant.x0'\\]: dict"),
    ({"plant.m": None}, TypeError, "start\\['plant.m'\\]: NoneType None is not a value"),
    ({"plant.m": []}, ValueError, "start\\['plant.m'\\]: an empty list has no value"),
    ({"plant.x0": [[], []]}, ValueError, "start\\['plant.x0'\\]: an empty list"),
    ({"plant.x0": ["a", 1, 2]}, TypeError, "start\\['plant.x0'\\]: .* mixes strings with numbers"),
    ({"plant.m": 1 + 2j}, TypeError, "start\\['plant.m'\\]: complex"),
    ({"plant.x0": {0.0, -1.0}}, TypeError, "start\\['plant.x0'\\]: set"),
    ({"plant.m": b"1.2"}, TypeError, "start\\['plant.m'\\]: bytes"),
    ({"plant.x0": np.array([1 + 1j, 0, 0])}, TypeError, "start\\['plant.x0'\\]: an array of complex128"),
    ({"plant.m": DEEP}, ValueError, "start\\['plant.m'\\]: lists nested more than 32 deep"),
    ({"plant.x0": ITSELF}, ValueError, "start\\['plant.x0'\\]: lists nested more than 32 deep"),
    ({1: 1.2}, TypeError, "start: the key 1 is not a variable name"),
    ({"": 1.2}, TypeError, "start: the key '' is not a variable name"),
]


@pytest.mark.parametrize("start, error, message", BAD_STARTS, ids=lambda x: None)
def test_a_start_of_the_wrong_shape_is_refused_naming_its_key(dist, start, error, message):
    with pytest.raises(error, match=message):
        quadfmi.run(CLOSED_LOOP, stop=0.1, start=start)
    with pytest.raises(error, match=message):
        quadfmi.Simulation(CLOSED_LOOP, stop=0.1, start=start)
    # Refused before the system is read: a missing file is not what the caller hears about.
    with pytest.raises(error, match=message):
        quadfmi.run(CLOSED_LOOP.parent / "no_such_system.toml", start=start)


@pytest.mark.parametrize("value, error, message", [
    ([[0.0, 0.0], [1.0]], ValueError, "a ragged nested list"),
    ({"x": 1.0}, TypeError, "dict"),
    (None, TypeError, "NoneType"),
    ([], ValueError, "an empty list"),
])
def test_values_written_or_given_to_an_instance_are_checked_the_same_way(dist, value, error, message):
    with quadfmi.Simulation(CLOSED_LOOP, stop=1.0) as sim:
        with pytest.raises(error, match=f"set\\('plant.torque_dist'\\): {message}"):
            sim.set("plant.torque_dist", value)
    system = quadfmi.System.load(CLOSED_LOOP)
    with pytest.raises(error, match=f"set_start\\('plant.x0'\\): {message}"):
        system.set_start("plant.x0", value)
    with pytest.raises(error, match=f"start of instance 'plant2'\\['x0'\\]: {message}"):
        system.add("plant2", "../../dist/QuadrotorPlant-fmi3.fmu", period=0.001, start={"x0": value})
    with pytest.raises(TypeError, match="start of instance 'plant2' must be a mapping"):
        system.add("plant2", "../../dist/QuadrotorPlant-fmi3.fmu", period=0.001, start=[("x0", [0, 0, -1])])
    assert "plant2" not in system.instances


def test_starts_of_every_accepted_shape_run_the_same(dist):
    J = [[0.09, 0.0, 0.0], [0.0, 0.09, 0.0], [0.0, 0.0, 0.16]]
    reference = quadfmi.run(CLOSED_LOOP, stop=1.0, start={"plant.m": 1.3, "plant.x0": [0.5, 0.0, -1.0],
                                                          "plant.J": sum(J, [])})
    for start in [
        {"plant.m": np.float64(1.3), "plant.x0": (0.5, 0, -1), "plant.J": J},
        {"plant.m": 1.3, "plant.x0": np.array([0.5, 0.0, -1.0]), "plant.J": np.array(J)},
        types.MappingProxyType({"plant.m": 1.3, "plant.x0": [np.float32(0.5), 0, -1], "plant.J": tuple(map(tuple, J))}),
    ]:
        result = quadfmi.run(CLOSED_LOOP, stop=1.0, start=start)
        assert np.array_equal(result.values, reference.values)
    assert not np.array_equal(reference.values, quadfmi.run(CLOSED_LOOP, stop=1.0).values)
    with quadfmi.Simulation(CLOSED_LOOP, stop=1.0, start={"plant.J": J, "ref.trajectory": "hover"}) as sim:
        assert sim.get("plant.J").tolist() == J and sim.get("ref.trajectory") == "hover"
        sim.set("plant.torque_dist", [[0.0], [0.0], [0.1]])
        assert sim.get("plant.torque_dist").tolist() == [0.0, 0.0, 0.1]
