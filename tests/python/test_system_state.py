"""Saving the state of a whole system and starting from it (`quadfmi run --save-state-at T
--state-out FILE`, `--from-state FILE`; `Simulation.save_state()`, `restore()`), with the
project's plant, both controllers and the reference, wind and noise on (the thesis' SR runs):
a run restored at T and continued equals the uninterrupted run bit for bit from T on, in the
same process and in another one."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import quadfmi

REPO = Path(__file__).resolve().parents[2]
T_SAVE = 3.0
STOP = 6.0


def read_csv(path: Path):
    lines = path.read_text().splitlines()
    return lines[0], np.array([[float(x) for x in line.split(",")] for line in lines[1:]])


def system_file(dist: Path, tmp: Path, scenario: str, fmi: int) -> Path:
    """The scenario with its FMUs taken from `dist` in FMI version `fmi`."""
    text = (REPO / "scenarios" / f"{scenario}.toml").read_text().replace('"../dist/', f'"{dist}/')
    if fmi == 2:
        text = text.replace("-fmi3.fmu", "-fmi2.fmu")
    path = tmp / f"{scenario}-fmi{fmi}.toml"
    path.write_text(text)
    return path


def quadfmi_run(quadfmi_bin, system: Path, out: Path, *extra) -> subprocess.CompletedProcess:
    return subprocess.run([str(quadfmi_bin), "run", str(system), "--stop", str(STOP), "-q", "-o", str(out), *extra],
                          capture_output=True, text=True)


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("scenario", ["geometric_sr", "pid_sr"])
def test_a_run_from_a_saved_state_equals_the_whole_run_from_that_time_on(quadfmi_bin, dist, tmp_path, scenario, fmi):
    system = system_file(dist, tmp_path, scenario, fmi)
    state = tmp_path / "at3.state"
    for out, extra in [("whole.csv", ()), ("saving.csv", ("--save-state-at", str(T_SAVE), "--state-out", str(state))),
                       ("from.csv", ("--from-state", str(state)))]:
        done = quadfmi_run(quadfmi_bin, system, tmp_path / out, *extra)
        assert done.returncode == 0, done.stderr
    header, whole = read_csv(tmp_path / "whole.csv")
    # Saving the state changes nothing of the run that saves it.
    assert (tmp_path / "saving.csv").read_bytes() == (tmp_path / "whole.csv").read_bytes()
    from_header, resumed = read_csv(tmp_path / "from.csv")
    assert from_header == header
    assert resumed[0, 0] == T_SAVE
    assert np.array_equal(resumed, whole[whole[:, 0] >= T_SAVE]), "rows from the state differ"
    # The wind blows and the noise is on: the run is not at rest, so the state carries something.
    wind = header.split(",").index("plant.wind[1]")
    assert np.ptp(whole[whole[:, 0] >= T_SAVE, wind]) > 0.1


def test_a_state_of_another_system_is_refused_naming_what_differs(quadfmi_bin, dist, tmp_path):
    geometric = system_file(dist, tmp_path, "geometric_sr", 3)
    pid = system_file(dist, tmp_path, "pid_sr", 3)
    state = tmp_path / "geometric.state"
    done = quadfmi_run(quadfmi_bin, geometric, tmp_path / "a.csv", "--save-state-at", "1", "--state-out", str(state))
    assert done.returncode == 0, done.stderr
    done = quadfmi_run(quadfmi_bin, pid, tmp_path / "b.csv", "--from-state", str(state))
    assert done.returncode != 0
    assert "belongs to another system: instance 'ctrl' is of another FMU" in done.stderr
    # Written over the system file it is refused, and the system file is untouched.
    before = geometric.read_bytes()
    done = quadfmi_run(quadfmi_bin, geometric, tmp_path / "c.csv", "--save-state-at", "1", "--state-out", str(geometric))
    assert done.returncode != 0 and "refusing to write the state over an input" in done.stderr
    assert geometric.read_bytes() == before
    # A time outside the run, or NaN, is refused and writes no state.
    for t in ["nan", "inf", str(STOP + 1)]:
        out = tmp_path / f"never-{t}.state"
        done = quadfmi_run(quadfmi_bin, geometric, tmp_path / "d.csv", f"--save-state-at={t}", "--state-out", str(out))
        assert done.returncode != 0 and "cannot save the state at t = " in done.stderr, done.stderr
        assert not out.exists()


def test_simulation_goes_back_to_a_saved_state_and_its_bytes_resume_in_another_process(dist, tmp_path):
    system = system_file(dist, tmp_path, "geometric_sr", 3)
    whole = quadfmi.run(system, stop=STOP)
    sim = quadfmi.Simulation(system, stop=STOP)
    sim.advance(T_SAVE)
    state = sim.save_state()
    assert state.time == T_SAVE
    sim.advance(4.5)
    first = sim.result()
    # Back to 3 s: the rows after it are dropped, and the run repeats itself exactly.
    assert sim.restore(state) == T_SAVE and sim.time == T_SAVE
    assert sim.result().values.shape[0] == np.count_nonzero(whole.values[:, 0] < T_SAVE)
    sim.advance(4.5)
    assert np.array_equal(sim.result().values, first.values)
    state.save(tmp_path / "at3.state")
    state.release()
    with pytest.raises(RuntimeError, match="released"):
        sim.restore(state)
    sim.finish()

    # Another process restores the file into a fresh simulation of the same system.
    script = (f"import numpy as np, quadfmi\n"
              f"sim = quadfmi.Simulation({str(system)!r}, stop={STOP})\n"
              f"assert sim.restore({str(tmp_path / 'at3.state')!r}) == {T_SAVE}\n"
              f"sim.advance({STOP}); sim.advance({STOP})\n"
              f"np.save({str(tmp_path / 'resumed.npy')!r}, sim.finish().values)\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    resumed = np.load(tmp_path / "resumed.npy")
    assert np.array_equal(resumed, whole.values[whole.values[:, 0] >= T_SAVE])


def test_a_state_saved_from_another_simulation_must_go_through_its_bytes(dist, tmp_path):
    system = system_file(dist, tmp_path, "geometric_sr", 3)
    a = quadfmi.Simulation(system, stop=STOP)
    b = quadfmi.Simulation(system, stop=STOP)
    a.advance(1.0)
    state = a.save_state()
    with pytest.raises(ValueError, match="another Simulation"):
        b.restore(state)
    assert b.restore(state.to_bytes()) == 1.0
    a.advance(2.0)
    b.advance(2.0)
    assert np.array_equal(a.get("plant.x"), b.get("plant.x"))


def study_series(quadfmi_bin, study: Path, out: Path, failing: bool = False):
    done = subprocess.run([str(quadfmi_bin), "study", str(study), "--out", str(out), "--quiet"],
                          capture_output=True, text=True)
    # A study with failed cases ends with status 2.
    assert done.returncode == (2 if failing else 0), done.stderr
    table = (out / "results.csv").read_text().splitlines()
    # A failed case's series may hold no row.
    return table, {int(p.stem.split("-")[1]): read_csv(p)[1] for p in (out / "series").glob("case-*.csv")
                   if len(p.read_text().splitlines()) > 1}


WARM_STUDY = """system = "{system}"
stop = {stop}
{start}
keep_series = [0, 1, 2, 3]

[factors]
ctrl.m = [1.8, 2.0]     # a fixed parameter: set from the start, in the warm-up
plant.seed = [5, 6]     # tunable: set at the warm start

[metrics]
z_final = {{ final = "plant.x[3]" }}
wind_x_max = {{ max = "plant.wind[1]" }}
"""


def reference_rows(system: Path, m: float, seed: int, t: float, from_state: Path | None = None):
    """The flight a warm-started case stands for: ctrl.m from the start, the seed set at t."""
    sim = quadfmi.Simulation(system, stop=STOP, start={"ctrl.m": m})
    if from_state is None:
        sim.advance(t)
    else:
        sim.restore(from_state)
    sim.set("plant.seed", seed)
    sim.advance(STOP)
    sim.advance(STOP)
    return sim.finish().values


def test_a_warmed_up_study_case_equals_its_flight_with_the_tunable_factors_set_at_the_warm_up_time(
        quadfmi_bin, dist, tmp_path):
    system = system_file(dist, tmp_path, "geometric_sr", 3)
    study = tmp_path / "warm.toml"
    study.write_text(WARM_STUDY.format(system=system, stop=STOP, start=f"warm_up = {T_SAVE}"))
    table, series = study_series(quadfmi_bin, study, tmp_path / "warm")
    assert len(table) == 5 and all(",ok," in row for row in table[1:]), table
    cold = quadfmi.run(system, stop=STOP).values
    for case, (m, seed) in enumerate([(1.8, 5), (1.8, 6), (2.0, 5), (2.0, 6)]):
        rows = series[case]
        # The whole flight, the warm-up's rows included, bit for bit.
        assert np.array_equal(rows, reference_rows(system, m, seed, T_SAVE)), f"case {case}"
        if m == 1.8:
            # Before the warm start it is the system's own flight (seed 1).
            before = rows[:, 0] < T_SAVE
            assert np.array_equal(rows[before], cold[before])
            assert not np.array_equal(rows[~before], cold[~before])


def test_a_study_from_a_saved_state_starts_every_case_there(quadfmi_bin, dist, tmp_path):
    system = system_file(dist, tmp_path, "geometric_sr", 3)
    state = tmp_path / "at3.state"
    done = quadfmi_run(quadfmi_bin, system, tmp_path / "a.csv", "--save-state-at", str(T_SAVE), "--state-out", str(state))
    assert done.returncode == 0, done.stderr
    study = tmp_path / "from.toml"
    text = WARM_STUDY.format(system=system, stop=STOP, start=f'from_state = "{state}"')
    text = text.replace("keep_series = [0, 1, 2, 3]", "keep_series = [0, 1]")
    study.write_text(text.replace("ctrl.m = [1.8, 2.0]", "ctrl.m = [1.8]"))
    table, series = study_series(quadfmi_bin, study, tmp_path / "from", failing=True)
    assert len(table) == 3, table
    # ctrl.m is fixed: with one level it is the system's own value, but it still cannot be set at the state.
    assert all(",failed," in row and "cannot be set while the system runs" in row for row in table[1:]), table
    study.write_text(text.replace("ctrl.m = [1.8, 2.0]", ""))
    table, series = study_series(quadfmi_bin, study, tmp_path / "from2")
    assert len(table) == 3 and all(",ok," in row for row in table[1:]), table
    for case, seed in enumerate([5, 6]):
        assert np.array_equal(series[case], reference_rows(system, 1.8, seed, T_SAVE, from_state=state))
