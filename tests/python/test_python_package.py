"""The Python package `quadfmi` against the `quadfmi` command line and against itself:

- `run()` of every shipped system equals `quadfmi run`'s CSV bit for bit; start overrides equal
  the same edit made in the file; a `System` built in code equals the TOML file it saves;
- configuration errors raise `ConfigError` with the message the command line prints, an FMU
  failing mid-run raises `FmuError` with instance, call, time and the rows before it;
- `Simulation` advanced in 20 ms pieces, the controller's inputs set from Python, equals the
  system run whole; a hover reference written in Python equals the Reference FMU;
- Ctrl-C stops a run with the rows so far; 1,000 runs do not grow the process; a profiled run
  counts every step and changes no row.

Speed (the GIL released, the overhead against the Rust API, fmpy) is measured by
`python/bench.py`, not here."""

import csv
import os
import signal
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

import quadfmi

REPO = Path(__file__).resolve().parents[2]
CLOSED_LOOP = REPO / "tests" / "systems" / "closed_loop.toml"
# Every system file shipped: the scenarios (not the study files beside them), the test's
# closed loop and the master's examples (over the third-party FMUs).
SHIPPED = sorted(p for p in (REPO / "scenarios").glob("*.toml") if not p.stem.endswith("_study")) + [
    CLOSED_LOOP, *sorted((REPO / "system" / "examples").glob("*.toml"))]
MEASURED = ["x_meas", "v_meas", "R_meas", "Omega_meas"]
CONTROLLER_INPUTS = ["x", "v", "R", "Omega"]


def read_csv(path: Path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def quadfmi_run(quadfmi_bin, system: Path, tmp: Path, *extra):
    out = tmp / (system.stem + ".csv")
    done = subprocess.run([str(quadfmi_bin), "run", str(system), "-o", str(out), "--quiet", *extra],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return read_csv(out)


def assert_same(result: quadfmi.Result, header, values):
    assert header == ["time", *result.columns]
    assert result.values.shape == values.shape
    assert np.array_equal(result.values, values), "values differ"


@pytest.mark.parametrize("system", SHIPPED, ids=lambda p: p.stem)
def test_run_equals_the_command_line_bit_for_bit(quadfmi_bin, dist, tmp_path, system):
    header, values = quadfmi_run(quadfmi_bin, system, tmp_path, "--stop", "5")
    assert_same(quadfmi.run(system, stop=5.0), header, values)


def closed_loop_text(extra_plant_start: str = "") -> str:
    text = CLOSED_LOOP.read_text()
    return text.replace("[instances.plant]\n", f"[instances.plant]\n{extra_plant_start}", 1)


def test_start_overrides_equal_the_same_edit_in_the_file(quadfmi_bin, dist, tmp_path):
    edited = CLOSED_LOOP.parent / "closed_loop_edited_for_test.toml"
    edited.write_text(closed_loop_text('start = { m = 1.3, x0 = [0.5, 0.0, -1.0] }\n'))
    try:
        header, values = quadfmi_run(quadfmi_bin, edited, tmp_path, "--stop", "5")
    finally:
        edited.unlink()
    result = quadfmi.run(CLOSED_LOOP, stop=5.0, start={"plant.m": 1.3, "plant.x0": np.array([0.5, 0.0, -1.0])})
    assert_same(result, header, values)
    assert not np.array_equal(result.values, quadfmi.run(CLOSED_LOOP, stop=5.0).values), "the override acts"


def closed_loop_in_code(dist: Path, open_loop: bool = False) -> quadfmi.System:
    s = quadfmi.System(stop=30.0, base_step=0.001, algorithm="default", record_interval=0.01)
    s.add("plant", dist / "QuadrotorPlant-fmi3.fmu", period=0.001)
    s.add("ctrl", dist / "GeometricController-fmi3.fmu", period=0.02)
    s.add("ref", dist / "Reference-fmi3.fmu", period=0.02, start={"trajectory": "smooth"})
    if not open_loop:
        for m, i in zip(MEASURED, CONTROLLER_INPUTS):
            s.connect(f"plant.{m}", f"ctrl.{i}")
    for name in ["xd", "vd", "ad", "jd", "sd", "b1d", "db1d", "d2b1d", "yawd"]:
        s.connect(f"ref.{name}", f"ctrl.{name}")
    s.connect("ctrl.rotor_speed_cmd", "plant.rotor_speed_cmd")
    s.record("plant.x", "plant.v", "plant.rpy", "plant.rotor_speed", "ref.xd", "ctrl.rotor_speed_cmd")
    return s


def test_a_system_built_in_code_equals_the_file_it_saves(quadfmi_bin, dist, tmp_path):
    system = closed_loop_in_code(dist)
    saved = system.save(tmp_path / "built.toml")
    header, values = quadfmi_run(quadfmi_bin, saved, tmp_path)
    result = quadfmi.run(system)
    assert_same(result, header, values)
    # ... and equals the shipped file it was written after.
    assert np.array_equal(result.values, quadfmi.run(CLOSED_LOOP).values)
    assert result["plant.x"].shape == (3001, 3)
    assert result["plant.x"][-1, 2] == pytest.approx(-6.0, abs=0.05), "the path ends at 6 m height"
    # Read back, it is the same system.
    assert quadfmi.System.load(saved).to_toml() == system._moved_to(tmp_path).to_toml()


def test_a_loaded_system_changed_runs_without_reading_its_fmus_again(dist, tmp_path):
    system = quadfmi.System.load(CLOSED_LOOP)
    first = quadfmi.run(system, stop=2.0)
    system.set_start("plant.m", 1.4)
    second = quadfmi.run(system, stop=2.0)
    assert not np.array_equal(first.values, second.values)
    fresh = quadfmi.run(CLOSED_LOOP, stop=2.0, start={"plant.m": 1.4})
    assert np.array_equal(second.values, fresh.values)


BAD_SYSTEMS = {
    "unknown variable": ('["plant.x_meas", "ctrl.x"]', '["plant.nothing", "ctrl.x"]'),
    "unknown instance": ('["plant.x_meas", "ctrl.x"]', '["nobody.x_meas", "ctrl.x"]'),
    "output to output": ('["plant.x_meas", "ctrl.x"]', '["plant.x_meas", "ref.xd"]'),
    "input connected twice": ('["plant.v_meas", "ctrl.v"]', '["plant.v_meas", "ctrl.x"]'),
    "three names": ('["plant.x_meas", "ctrl.x"]', '["plant.x_meas", "ctrl.x", "ctrl.v"]'),
    "period not a multiple": ("period = 0.02\n", "period = 0.0205\n"),
    "start of the wrong type": ('start = { trajectory = "smooth" }', 'start = { trajectory = 1.5 }'),
    "unknown start variable": ('start = { trajectory = "smooth" }', 'start = { nothing = 1.0 }'),
    "unknown key": ("stop = 30.0", "stop = 30.0\nstep = 1"),
    "stop before start": ("stop = 30.0", "stop = -1.0"),
    "bad TOML": ("[master]", "[master"),
    "missing FMU": ("Reference-fmi3.fmu", "Missing-fmi3.fmu"),
}


@pytest.mark.parametrize("case", BAD_SYSTEMS, ids=str)
def test_configuration_errors_raise_config_error_with_the_command_lines_message(quadfmi_bin, dist, tmp_path,
                                                                                monkeypatch, case):
    old, new = BAD_SYSTEMS[case]
    text = CLOSED_LOOP.read_text().replace('"../../dist/', f'"{dist.resolve()}/')
    assert old in text
    (tmp_path / "bad.toml").write_text(text.replace(old, new, 1))
    monkeypatch.chdir(tmp_path)
    done = subprocess.run([str(quadfmi_bin), "run", "bad.toml", "--quiet"], capture_output=True, text=True)
    assert done.returncode != 0
    cli_message = done.stderr.strip().removeprefix("error: ")
    with pytest.raises(quadfmi.ConfigError) as raised:
        quadfmi.run("bad.toml")
    assert str(raised.value) == cli_message
    assert raised.value.file == "bad.toml"


def test_an_fmu_failing_mid_run_raises_fmu_error_with_the_rows_before_it(quadfmi_bin, dist):
    # A disturbance torque of 1000 N m about x, some 500 times what the rotors can oppose: the
    # roll rate grows at 1000 / Jxx = 1.2e4 rad/s^2 and passes the plant's 1e4 rad/s bound after
    # about 0.82 s, where the step fails (the plant FMU says so).
    with pytest.raises(quadfmi.FmuError) as raised:
        quadfmi.run(CLOSED_LOOP, start={"plant.torque_dist": [1000.0, 0.0, 0.0]})
    e = raised.value
    assert (e.instance, e.call) == ("plant", "fmi3DoStep")
    assert e.time == pytest.approx(1e4 * 0.082 / 1000.0, abs=0.01)
    assert "1e4" in str(e) or "10000" in str(e), str(e)
    assert isinstance(e.partial, quadfmi.Result)
    assert 0 < len(e.partial) < 3001
    assert e.partial.time[-1] <= e.time
    assert np.all(np.isfinite(e.partial.values))


def test_a_finite_divergence_runs_to_the_end_unless_a_limit_stops_it(quadfmi_bin, dist, tmp_path):
    # 10 g under the thesis' controller, which believes 1.5 kg: its thrust, 150 times the
    # weight, throws the vehicle kilometres from the path by 30 s while every state stays
    # inside the plant's physical bounds, so only a limit can stop it.
    free = quadfmi.run(CLOSED_LOOP, start={"plant.m": 0.01})
    assert free.time[-1] == 30.0 and np.abs(free["plant.x"][-1]).max() > 1e3
    with pytest.raises(quadfmi.LimitError) as raised:
        quadfmi.run(CLOSED_LOOP, start={"plant.m": 0.01}, limits={"plant.x": 100, "plant.v": (-1e9, 1e9)})
    e = raised.value
    first = int(np.argmax(np.abs(free["plant.x"]).max(axis=1) > 100))
    assert 0 < first < len(free) - 1
    assert (e.instance, e.time, e.call) == ("plant", free.time[first], None)
    k = int(np.argmax(np.abs(free["plant.x"][first]) > 100))  # the first element past the limit
    assert f"'plant.x[{k + 1}]' = {float(free['plant.x'][first, k])!r} left its limit [-100.0, 100.0]" in str(e), str(e)
    # Every row up to the one outside the limit, bit for bit.
    assert np.array_equal(e.partial.values, free.values[: first + 1])
    # The same limit in a system file, saved from code, read by the command line.
    system = quadfmi.System.load(CLOSED_LOOP)
    system.set_start("plant.m", 0.01)
    system.limit("plant.x", 100)
    saved = system.save(tmp_path / "light.toml")
    assert '[limits]\n"plant.x" = 100\n' in saved.read_text()
    done = subprocess.run([str(quadfmi_bin), "run", str(saved), "-o", str(tmp_path / "light.csv"), "--quiet"],
                          capture_output=True, text=True)
    assert done.returncode == 1
    assert done.stderr.splitlines()[0] == f"error: {e}"
    header, values = read_csv(tmp_path / "light.csv")
    assert np.array_equal(values, free.values[: first + 1])
    # Step-wise, the piece that passes the limit raises it, with the same rows.
    sim = quadfmi.Simulation(CLOSED_LOOP, start={"plant.m": 0.01}, limits={"plant.x": 100})
    with pytest.raises(quadfmi.LimitError) as stepwise:
        while not sim.ended:
            sim.advance(sim.time + 0.25)
    assert str(stepwise.value) == str(e) and sim.time == e.time, "the time reached is where it failed"
    assert np.array_equal(stepwise.value.partial.values, free.values[: first + 1])
    # A bad limit is a ConfigError with the command line's message.
    with pytest.raises(quadfmi.ConfigError, match=r"limit on 'plant.x': a limit given as one number is a bound on "
                                                r"the magnitude, > 0, got -1.0"):
        quadfmi.run(CLOSED_LOOP, limits={"plant.x": -1})


def test_step_wise_in_20_ms_pieces_with_the_controller_fed_from_python_equals_the_whole_run(dist):
    whole = quadfmi.run(closed_loop_in_code(dist))
    sim = quadfmi.Simulation(closed_loop_in_code(dist, open_loop=True))
    pieces = 0
    while not sim.ended:
        for m, i in zip(MEASURED, CONTROLLER_INPUTS):
            sim.set(f"ctrl.{i}", sim.get(f"plant.{m}"))
        sim.advance(sim.time + 0.02)
        pieces += 1
    result = sim.finish()
    assert pieces == 1501  # 1,500 pieces to the stop time, then its last tick
    assert result.columns == whole.columns
    assert np.array_equal(result.values, whole.values)


def test_step_wise_reads_shapes_and_refuses_connected_inputs(dist):
    with quadfmi.Simulation(CLOSED_LOOP, stop=1.0) as sim:
        assert sim.get("plant.R").shape == (3, 3)
        assert sim.get("plant.x").shape == (3,)
        assert isinstance(sim.get("plant.m"), float)
        assert sim.get("ref.trajectory") == "smooth"
        with pytest.raises(quadfmi.QuadfmiError, match="input 'x\\[1\\]' of instance 'ctrl' is fed by a connection"):
            sim.set("ctrl.x", [0.0, 0.0, 0.0])
        with pytest.raises(quadfmi.QuadfmiError, match="not a whole number of base steps"):
            sim.advance(0.0005)
        assert sim.advance(0.5) == 0.5


class Hover(quadfmi.Unit):
    """The Reference FMU's `hover` output, written in Python: hold `position`, yaw 0."""

    outputs = {"xd": 3, "vd": 3, "ad": 3, "jd": 3, "sd": 3, "b1d": 3, "db1d": 3, "d2b1d": 3, "yawd": ()}

    def __init__(self, position):
        self.values = {name: np.zeros(3) for name in self.outputs}
        self.values["xd"] = np.asarray(position, dtype=float)
        self.values["b1d"] = np.array([1.0, 0.0, 0.0])
        self.values["yawd"] = 0.0

    def start(self, t, inputs):
        return self.values

    def step(self, t, dt, inputs):
        return self.values


def hover_system(dist, reference):
    s = closed_loop_in_code(dist)
    del s.instances["ref"]
    position = [0.3, -0.2, -1.0]
    if reference == "fmu":
        s.add("ref", dist / "Reference-fmi3.fmu", period=0.02, start={"trajectory": "hover", "position": position})
    else:
        s.add("ref", Hover(position), period=0.02)
    s.set_start("plant.x0", [0.0, 0.0, -1.0])
    s.master["stop"] = 10.0
    return s


def test_a_python_unit_reimplementing_the_hover_reference_equals_the_reference_fmu(dist):
    fmu = quadfmi.run(hover_system(dist, "fmu"))
    python = quadfmi.run(hover_system(dist, "python"))
    assert python.columns == fmu.columns
    assert np.array_equal(python.values, fmu.values)
    assert python["plant.x"][-1] == pytest.approx([0.3, -0.2, -1.0], abs=0.01), "it flew to the hover point"


def test_a_python_unit_that_raises_names_itself_and_its_call(dist):
    class Broken(Hover):
        def step(self, t, dt, inputs):
            if t >= 0.5:
                raise ValueError("no reference past 0.5 s")
            return self.values

    s = hover_system(dist, "python")
    s.units["ref"] = (Broken([0.3, -0.2, -1.0]), 0.02)
    with pytest.raises(quadfmi.FmuError) as raised:
        quadfmi.run(s)
    e = raised.value
    assert (e.instance, e.call, e.time) == ("ref", "step", 0.5)
    assert "ValueError: no reference past 0.5 s" in str(e)
    assert e.partial.time[-1] == 0.5


def test_ctrl_c_stops_a_run_with_the_rows_so_far(dist):
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(quadfmi.Interrupted) as raised:
        quadfmi.run(CLOSED_LOOP, stop=100_000.0, record_interval=0.1)
    timer.cancel()
    partial = raised.value.partial
    assert isinstance(raised.value, KeyboardInterrupt)
    assert 10 < len(partial) < 1_000_001
    assert np.all(np.diff(partial.time) > 0)


def test_progress_reaches_one_and_results_convert(dist):
    seen = []
    result = quadfmi.run(CLOSED_LOOP, stop=2.0, progress=seen.append)
    assert seen == sorted(seen) and seen[-1] == 1.0 and len(seen) >= 50
    structured = result.to_structured()
    assert structured.dtype.names[0] == "time" and np.array_equal(structured["plant.x[3]"], result["plant.x[3]"])
    pandas = pytest.importorskip("pandas")
    frame = result.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and list(frame.columns) == ["time", *result.columns]
    assert "plant.x" in result.names() and "plant.x[1]" not in result.names()


def test_a_profiled_run_counts_every_step_and_changes_no_row(dist):
    plain = quadfmi.run(CLOSED_LOOP, stop=2.0)
    result = quadfmi.run(CLOSED_LOOP, stop=2.0, profile=True)
    assert np.array_equal(result.values, plain.values), "profiling changes no row"
    assert "profile" not in plain.summary
    lines = result.summary["profile"]
    steps = {line["unit"]: line["calls"] for line in lines if line["function"] == "DoStep"}
    assert steps == result.summary["steps"], (steps, result.summary["steps"])
    assert [(line["unit"], line["function"]) for line in lines[-2:]] == [
        ("master", "recording (observers)"), ("master", "scheduling and copying")]
    assert lines[-2]["calls"] == result.summary["rows"]
    assert abs(sum(line["share"] for line in lines) - 1.0) < 1e-6
    assert all(line["total"] >= 0 and (line["mean"] is None or line["mean"] * line["calls"] <= line["total"] * (1 + 1e-9))
               for line in lines)


def test_inspect_and_the_thesis_table(dist):
    variables = {v["name"]: v for v in quadfmi.inspect(dist / "QuadrotorPlant-fmi3.fmu")}
    assert variables["m"]["causality"] == "parameter" and variables["m"]["unit"] == "kg"
    assert variables["R"]["shape"] == [3, 3] and variables["rotor_speed"]["display_unit"] == "rpm"
    rows = quadfmi.thesis(duration=2.0)
    iaes = {r["run"]: r["ours"] for r in rows if r["index"] == "IAES"}
    assert set(iaes) >= {"geometric_ideal", "pid_ideal", "geometric_sr", "pid_sr"}
    assert all(value > 0 for value in iaes.values())


def rss_kib() -> int:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise AssertionError("no VmRSS")


def test_a_thousand_runs_do_not_grow_the_process(dist):
    system = quadfmi.System.load(CLOSED_LOOP)
    for _ in range(100):
        quadfmi.run(system, stop=0.1)
    before = rss_kib()
    for _ in range(1000):
        quadfmi.run(system, stop=0.1)
    grown = rss_kib() - before
    assert grown < 4096, f"the process grew by {grown} KiB over 1,000 runs"


def test_the_example_flies_the_thesis_path(dist):
    done = subprocess.run([sys.executable, str(REPO / "examples" / "fly_thesis_path.py")], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "thesis vehicle" in done.stdout and "30 % heavier" in done.stdout
