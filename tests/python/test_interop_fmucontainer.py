"""fmu-manipulation-toolbox 2.0: `fmucontainer` packs the FMI 2.0 plant, geometric controller
and reference into one FMU from `tests/systems/container.json` (the links of closed_loop.toml,
element by element; container step 1 ms), and that container passes fmpy's validator and flies
the smooth Table 5.1 path when fmpy simulates it."""

import shutil
import subprocess
import sys
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

SYSTEMS = Path(__file__).resolve().parents[1] / "systems"
EMBEDDED = ["QuadrotorPlant-fmi2.fmu", "GeometricController-fmi2.fmu", "Reference-fmi2.fmu"]


@pytest.fixture(scope="module")
def container(dist, tmp_path_factory):
    """The container FMU, built in a scratch folder holding copies of our FMI 2.0 FMUs."""
    work = tmp_path_factory.mktemp("container")
    for name in EMBEDDED:
        shutil.copy(dist / name, work / name)
    shutil.copy(SYSTEMS / "container.json", work / "container.json")
    fmucontainer = Path(sys.executable).with_name("fmucontainer")
    run = subprocess.run([str(fmucontainer), "-container", "container.json", "-fmu-directory", str(work)],
                         cwd=work, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    path = work / "QuadrotorLoop.fmu"
    assert path.is_file(), run.stdout + run.stderr
    return path


def test_container_is_valid(container):
    assert validate_fmu(str(container)) == []


def test_container_flies_the_path_in_fmpy(container, dist):
    result = fmpy.simulate_fmu(str(container), stop_time=30.0, step_size=1e-3, output_interval=0.02)
    assert result["time"][-1] == pytest.approx(30.0, abs=1e-9)
    x = np.stack([result[f"x[{i}]"] for i in (1, 2, 3)], axis=1)
    xd = np.stack([result[f"xd[{i}]"] for i in (1, 2, 3)], axis=1)
    # Tracking in ideal conditions, as with the quadfmi master (max error below 0.1 m) ...
    assert np.max(np.linalg.norm(x - xd, axis=1)) < 0.1
    # ... along the whole path: it reaches x = 1 m and ends 6 m up at the last waypoint.
    assert np.max(x[:, 0]) > 0.9
    np.testing.assert_allclose(x[-1], [0.0, 0.0, -6.0], atol=0.01)
    # The rotors carry the weight once the path has come to rest: sum cT w^2 = m g.
    plant = fmpy.read_model_description(str(dist / EMBEDDED[0]))
    start = {v.name: float(v.start) for v in plant.modelVariables if v.name in ("m", "g", "cT")}
    thrust = sum(start["cT"] * result[f"rotor_speed[{i}]"][-1] ** 2 for i in (1, 2, 3, 4))
    assert thrust == pytest.approx(start["m"] * start["g"], rel=1e-3)
