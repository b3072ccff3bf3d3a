"""libcosim (libcosimpy 0.0.6, FMI 2.0 only) runs the closed loop from the OSP system structure
file `tests/systems/OspSystemStructure.xml` (fixed-step algorithm, base step 1 ms, plant 1 ms,
controller and reference 20 ms), and every recorded value after every base step equals
`quadfmi run tests/systems/closed_loop.toml --algorithm jacobi` with the FMI 2.0 FMUs to 1e-12."""

import csv
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest

pytest.importorskip("libcosimpy")
import osp  # noqa: E402

SYSTEMS = Path(__file__).resolve().parents[1] / "systems"
STOP = 30.0
STEPS = 30000

FMUS = {"plant": "QuadrotorPlant-fmi2.fmu", "ctrl": "GeometricController-fmi2.fmu", "ref": "Reference-fmi2.fmu"}


def quadfmi_every_step(quadfmi_bin, dist, tmp):
    """closed_loop.toml, FMI 2.0, jacobi, recording every base step."""
    text = (SYSTEMS / "closed_loop.toml").read_text()
    text = text.replace('"../../dist/', f'"{dist.resolve()}/').replace("-fmi3.fmu", "-fmi2.fmu")
    text = text.replace("record_interval = 0.01\n", "")
    system = tmp / "closed_loop.toml"
    system.write_text(text)
    out = tmp / "quadfmi.csv"
    subprocess.run([str(quadfmi_bin), "run", str(system), "--algorithm", "jacobi", "--stop", str(STOP),
                    "--output", str(out), "--quiet"], check=True, capture_output=True)
    with out.open() as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, np.array([[float(v) for v in r] for r in reader])


def value_references(dist, columns):
    """(instance, value reference) of each `instance.variable[i]` column."""
    refs = {}
    for inst, fmu in FMUS.items():
        md = fmpy.read_model_description(str(dist / fmu))
        refs[inst] = {v.name: v.valueReference for v in md.modelVariables}
    return [(c.split(".", 1)[0], refs[c.split(".", 1)[0]][c.split(".", 1)[1]]) for c in columns]


def test_libcosim_fixed_step_equals_quadfmi_jacobi(dist, quadfmi_bin, tmp_path):
    header, ours = quadfmi_every_step(quadfmi_bin, dist, tmp_path)
    columns = header[1:]
    system = osp.rewrite(SYSTEMS / "OspSystemStructure.xml", tmp_path, fmu_dir=dist)
    theirs = np.array(osp.last_values(system, value_references(dist, columns), STEPS))
    assert ours.shape == (STEPS + 1, len(columns) + 1)
    # Row k+1 of the CSV holds the values after step k, as libcosim's last-value observer does.
    np.testing.assert_allclose(ours[1:, 0], np.arange(1, STEPS + 1) * 1e-3, rtol=0, atol=1e-12)
    difference = np.abs(ours[1:, 1:] - theirs)
    worst = np.unravel_index(np.argmax(difference), difference.shape)
    assert difference[worst] <= 1e-12 * max(1.0, abs(theirs[worst])), (
        f"{columns[worst[1]]} after step {worst[0] + 1}: {ours[worst[0] + 1, worst[1] + 1]} != {theirs[worst]}")
    assert np.max(np.abs(theirs[:, columns.index("plant.x[3]")])) > 5.0, "the vehicle must fly the path"
