"""ecos (ecospy 0.7.2) runs the closed loop of `tests/systems/closed_loop.toml`: the instances,
periods (as step-size hints), connections and start values of that file, built with ecospy's
`EcosSimulationStructure`, base step 1 ms.

How ecos exchanges values (its `fixed_step_algorithm` and `simulation::step`): each base step,
every due instance has its pending inputs set, steps by its period and has its outputs read; then
*every* connection copies its value and every instance has those inputs set and its outputs
read. Time accumulates in floating point (t += 0.001). So a slow unit's new output reaches the
fast ones right after the base step in which it was computed: the reference, stepped from t_k to
t_k + 20 ms, hands xd(t_k + 20 ms) to the controller at t_k + 1 ms, where the controller (at a
sample instant, direct feedthrough) recomputes its command with it. The vehicle therefore flies
the path one controller period minus one base step (19 ms) ahead of the quadfmi master's run.

Checks: ecos equals `fmpy_master.py`'s reproduction of that timeline at every base step; and,
shifted by 19 ms, it equals `quadfmi run` with the default algorithm to within the distance the
reference travels in one base step.

Both runs use FMUs with one scalar per element: FMI 2.0 (`-fmi2.fmu`) and the FMI 3.0 scalar
flavour (`-fmi3-scalar.fmu`, the same binary with element VRs). ecos 0.7.2 cannot use FMI 3.0
arrays: it reads every FMI 3.0 variable as one scalar (fmi3GetFloat64 with nValues = 1), which
the array FMUs rightly refuse with Error, and ecos ignores the status and steps on with zeros."""

import csv
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest

ecospy = pytest.importorskip("ecospy")
from ecospy import EcosSimulation, EcosSimulationStructure  # noqa: E402

from fmpy_master import Master  # noqa: E402

SYSTEMS = Path(__file__).resolve().parents[1] / "systems"
BASE = 0.001
STOP = 30.0
STEPS = 30000


# The FMU file suffixes ecos can run: FMI 2.0, and FMI 3.0 with one scalar per element.
FLAVOURS = ["fmi2", "fmi3-scalar"]


def system_file(dist: Path, flavour: str, tmp: Path) -> Path:
    """closed_loop.toml with the `<Model>-<flavour>.fmu` files of `dist`, recording every base step."""
    text = (SYSTEMS / "closed_loop.toml").read_text()
    text = text.replace('"../../dist/', f'"{dist.resolve()}/').replace("-fmi3.fmu", f"-{flavour}.fmu")
    text = text.replace("record_interval = 0.01\n", "")
    path = tmp / f"closed_loop_{flavour}.toml"
    path.write_text(text)
    return path


def ecos_simulation(master: Master) -> EcosSimulation:
    """The system of `master` (a parsed system file) as an ecos simulation: one model per
    instance with its period as step-size hint, one real connection per element (a scalar
    `x_meas[1]` in both flavours), the start values as the parameter set `start`."""
    structure = EcosSimulationStructure()
    for u in master.units:
        structure.add_model(u.name, str(u.path), u.factor * BASE)
    connected = set()
    for link in master.links:
        ends = (f"{link.source.name}::{link.source_element[0]}", f"{link.target.name}::{link.target_element[0]}")
        if ends not in connected:
            connected.add(ends)
            structure.make_real_connection(*ends)
    starts = {f"{u.name}::{name}": value for u in master.units for name, value in u.start.items()}
    structure.add_parameter_set("start", starts)
    simulation = EcosSimulation(structure=structure, step_size=BASE)
    simulation.init(parameter_set="start")
    return simulation


def ecos_rows(master: Master, header: list[str]) -> np.ndarray:
    """Time and the columns of `header` after initialisation and after every base step."""
    simulation = ecos_simulation(master)
    names = [c.replace(".", "::", 1) for c in header[1:]]
    rows = [[simulation.get_time()] + [simulation.get_real(n) for n in names]]
    for _ in range(STEPS):
        t = simulation.step()
        rows.append([t] + [simulation.get_real(n) for n in names])
    simulation.terminate()
    return np.array(rows)


def quadfmi_default(quadfmi_bin, system: Path, tmp: Path) -> np.ndarray:
    out = tmp / "quadfmi.csv"
    subprocess.run([str(quadfmi_bin), "run", str(system), "--output", str(out), "--quiet"], check=True,
                   capture_output=True)
    with out.open() as f:
        reader = csv.reader(f)
        next(reader)
        return np.array([[float(v) for v in r] for r in reader])


@pytest.mark.parametrize("flavour", FLAVOURS)
def test_ecos_equals_its_timeline_and_the_master_shifted(dist, quadfmi_bin, tmp_path, flavour):
    system = system_file(dist, flavour, tmp_path)
    header, expected = Master(system, algorithm="ecos", stop=STOP).run()
    ours = np.array(expected)
    theirs = ecos_rows(Master(system), header)
    assert theirs.shape == ours.shape == (STEPS + 1, len(header))
    # Time accumulates: 30000 additions of 0.001 land near, not on, 30 s; both masters agree.
    assert theirs[-1, 0] == pytest.approx(STOP, abs=1e-9)
    assert np.max(np.abs(theirs - ours)) <= 1e-12

    default = quadfmi_default(quadfmi_bin, system, tmp_path)
    x = header.index("plant.x[1]")
    xd = header.index("ref.xd[1]")
    ecos_x, default_x = theirs[:, x:x + 3], default[:, x:x + 3]
    lead = 19  # base steps: the controller gets the reference one period minus one base step early
    shifted = np.max(np.linalg.norm(ecos_x[:-lead] - default_x[lead:], axis=1))
    unshifted = np.max(np.linalg.norm(ecos_x - default_x, axis=1))
    # The reference's largest travel in one base step (from its 20 ms samples).
    path = default[::20, xd:xd + 3]
    per_base_step = np.max(np.linalg.norm(np.diff(path, axis=0), axis=1)) / 20
    assert shifted < per_base_step, (shifted, per_base_step)
    assert unshifted > 5 * shifted, "the shift is what explains the difference"
    assert abs(theirs[-1, x + 2] - -6.0) < 0.01, "ecos flies the path to its end"


def test_ecos_flies_the_same_path_with_fmi2_and_fmi3_scalar_fmus(dist, tmp_path):
    """Same binary, same element order: the two flavours give ecos the same numbers bit for bit."""
    systems = {flavour: system_file(dist, flavour, tmp_path) for flavour in FLAVOURS}
    header, _ = Master(systems["fmi2"], algorithm="ecos", stop=BASE).run()
    fmi2, fmi3 = (ecos_rows(Master(systems[flavour]), header) for flavour in FLAVOURS)
    assert np.max(np.abs(fmi2[:, header.index("plant.x[1]")])) > 1.0, "the vehicle must fly"
    np.testing.assert_array_equal(fmi2, fmi3)


def weight(dist: Path) -> float:
    md = fmpy.read_model_description(str(dist / "QuadrotorPlant-fmi2.fmu"))
    start = {v.name: v.start for v in md.modelVariables}
    return float(start["m"]) * float(start["g"])


@pytest.mark.parametrize("flavour", FLAVOURS)
def test_ecos_runs_to_the_end_and_modulates_the_thrust(dist, tmp_path, flavour):
    """The commanded thrust `ctrl.f` must rise above and fall below the weight m g as the vehicle
    accelerates along the path, and the rotors must carry the weight at the end, where the path
    comes to rest."""
    simulation = ecos_simulation(Master(system_file(dist, flavour, tmp_path)))
    thrust = []
    for k in range(STEPS):
        t = simulation.step()
        if k % 20 == 0:
            thrust.append(simulation.get_real("ctrl::f"))
    final = simulation.get_real("plant::thrust")
    simulation.terminate()
    assert t == pytest.approx(STOP, abs=1e-9), "ecos reaches the stop time"
    mg = weight(dist)
    assert max(thrust) > mg + 0.1 and min(thrust) < mg - 0.1
    assert final == pytest.approx(mg, abs=0.01)


@pytest.mark.parametrize("flavour", FLAVOURS)
def test_ecos_runs_the_exported_ssp_like_the_structure_built_here(dist, quadfmi_bin, tmp_path, flavour):
    """`quadfmi export` of the closed loop, loaded by ecos from the archive (`ssp_path`), steps to
    the same values as the structure `ecos_simulation` builds from the TOML, bit for bit over 1 s:
    the archive tells ecos the same models, step-size hints, connections and start values."""
    steps = 1000
    system = system_file(dist, flavour, tmp_path)
    ssp = tmp_path / f"closed_loop_{flavour}.ssp"
    subprocess.run([str(quadfmi_bin), "export", str(system), "-o", str(ssp), "--quiet"], check=True,
                   capture_output=True)
    header, _ = Master(system, algorithm="ecos", stop=BASE).run()
    names = [c.replace(".", "::", 1) for c in header[1:]]

    def rows(simulation):
        out = [[simulation.get_time()] + [simulation.get_real(n) for n in names]]
        for _ in range(steps):
            t = simulation.step()
            out.append([t] + [simulation.get_real(n) for n in names])
        simulation.terminate()
        return np.array(out)

    built = rows(ecos_simulation(Master(system)))
    from_ssp = EcosSimulation(step_size=BASE, ssp_path=str(ssp))
    from_ssp.init(parameter_set="start")
    exported = rows(from_ssp)
    assert np.max(np.abs(built[:, header.index("plant.x[1]")])) > 0.01, "the vehicle must move"
    np.testing.assert_array_equal(exported, built)
