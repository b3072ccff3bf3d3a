"""The closed loop of plant, geometric controller and reference, driven from Python through fmpy
(`fmpy_master.py`) with the system file `tests/systems/closed_loop.toml`: plant at 1 kHz,
controller and reference at 50 Hz.

- the loop holds a hover, settles after a 1 m step and tracks the smooth Table 5.1 path;
- `quadfmi run` on the same file gives the same trajectory as the fmpy master, with the default
  and the jacobi algorithm, for FMI 2.0 and FMI 3.0 FMUs."""

import csv
import functools
import math
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest

from fmpy_master import run_system

SYSTEMS = Path(__file__).resolve().parents[1] / "systems"
CLOSED_LOOP = SYSTEMS / "closed_loop.toml"


def system_for(dist: Path, version: int, tmp: Path) -> Path:
    """closed_loop.toml with the FMUs of `dist` in the given FMI version."""
    text = CLOSED_LOOP.read_text().replace('"../../dist/', f'"{dist.resolve()}/')
    text = text.replace("-fmi3.fmu", f"-fmi{version}.fmu")
    path = tmp / f"closed_loop_fmi{version}.toml"
    path.write_text(text)
    return path


@functools.cache
def _fmpy_run(dist: Path, version: int, algorithm: str, tmp: Path):
    return run_system(system_for(dist, version, tmp), algorithm=algorithm)


@pytest.fixture(scope="module")
def fmpy_run(dist, tmp_path_factory):
    """The fmpy master's run of the closed loop, per FMI version and algorithm (run once each)."""
    tmp = tmp_path_factory.mktemp("fmpy")
    return lambda version, algorithm: _fmpy_run(dist, version, algorithm, tmp)


def columns(header, rows, name, n):
    a = np.asarray(rows)
    i = header.index(f"{name}[1]")
    return a[:, 0], a[:, i:i + n]


def plant_parameter(dist, name):
    md = fmpy.read_model_description(str(dist / "QuadrotorPlant-fmi2.fmu"))
    return float(next(v.start for v in md.modelVariables if v.name == name))


@pytest.mark.parametrize("version", [2, 3])
def test_hover_holds(dist, tmp_path, version):
    """Started at the hover point of a hover reference, the vehicle stays there and every rotor
    turns at sqrt(m g / (4 cT)), the speed whose thrust carries the weight."""
    here = [0.5, -0.5, -2.0]
    header, rows = run_system(system_for(dist, version, tmp_path), stop=5.0,
                              starts={"ref": {"trajectory": "hover", "position": here},
                                      "plant": {"x0": here}})
    _, x = columns(header, rows, "plant.x", 3)
    _, w = columns(header, rows, "plant.rotor_speed", 4)
    assert np.max(np.abs(x - here)) < 1e-9
    m, g, ct = (plant_parameter(dist, n) for n in ("m", "g", "cT"))
    hover = math.sqrt(m * g / (4 * ct))
    assert np.max(np.abs(w - hover)) < 1e-9 * hover


def test_one_metre_step_settles(dist, tmp_path):
    """A 1 m step in x: the translational error dynamics with the normalised gains are
    e'' + kv e' + kx e = 0 (kx = 12.6, kv = 5.6: zeta = 0.79, 2 % settling time 4/(zeta wn) =
    1.4 s). The attitude loop adds lag, so allow twice that; the overshoot of the second-order
    model is 1.8 %, allow 5 %. The other axes stay near hover."""
    header, rows = run_system(system_for(dist, 3, tmp_path), stop=6.0,
                              starts={"ref": {"trajectory": "hover", "position": [1.0, 0.0, 0.0]}})
    t, x = columns(header, rows, "plant.x", 3)
    kx, kv = 12.6, 5.6
    wn = math.sqrt(kx)
    zeta = kv / (2 * wn)
    settling = 2 * 4 / (zeta * wn)
    outside = np.nonzero(np.abs(x[:, 0] - 1.0) > 0.02)[0]
    assert t[outside[-1] + 1] < settling, "x must enter the 2 % band and stay there"
    assert np.max(x[:, 0]) - 1.0 < 0.05
    assert abs(x[-1, 0] - 1.0) < 1e-3
    assert np.max(np.abs(x[:, 1])) < 1e-9, "no motion across the step"
    assert np.max(np.abs(x[:, 2])) < 0.1, "altitude dips while tilting, but little"


def test_geometric_controller_tracks_the_smooth_path(fmpy_run):
    """Ideal conditions, 30 s of the smooth path through Table 5.1: max position error < 0.1 m.
    The error is taken at the reference's sample instants (every 20 ms), where its recorded
    output is the value at that very time."""
    header, rows = fmpy_run(3, "default")
    t, x = columns(header, rows, "plant.x", 3)
    _, xd = columns(header, rows, "ref.xd", 3)
    assert t[-1] == pytest.approx(30.0, abs=1e-12)
    at_samples = np.round(t / 0.01).astype(int) % 2 == 0
    error = np.linalg.norm(x[at_samples] - xd[at_samples], axis=1)
    assert np.max(error) < 0.1
    # The path is flown: the vehicle climbs the 6 m of the table and returns to x = y = 0.
    assert x[-1, 2] == pytest.approx(-6.0, abs=0.01)
    assert np.max(np.abs(x[:, 0])) > 0.9


def quadfmi_rows(quadfmi_bin, system, algorithm, tmp):
    out = tmp / f"quadfmi_{system.stem}_{algorithm}.csv"
    subprocess.run([str(quadfmi_bin), "run", str(system), "--algorithm", algorithm, "--output", str(out),
                    "--quiet"], check=True, capture_output=True)
    with out.open() as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, [[float(v) for v in r] for r in reader]


@pytest.mark.parametrize("algorithm", ["default", "jacobi"])
@pytest.mark.parametrize("version", [2, 3])
def test_quadfmi_equals_the_fmpy_master(dist, quadfmi_bin, fmpy_run, tmp_path, version, algorithm):
    """Same system file, same semantics, two independent masters: every recorded value of every
    row agrees to 1e-9 (30 s, 3001 rows, 21 columns)."""
    header, rows = fmpy_run(version, algorithm)
    theirs_header, theirs = quadfmi_rows(quadfmi_bin, system_for(dist, version, tmp_path), algorithm, tmp_path)
    assert theirs_header == header
    assert len(theirs) == len(rows) == 3001
    ours, theirs = np.asarray(rows), np.asarray(theirs)
    difference = np.max(np.abs(ours - theirs))
    assert difference <= 1e-9, f"max difference {difference}"
    assert np.max(np.abs(ours[:, header.index("plant.x[3]")])) > 5.0, "the vehicle must fly the path"


def test_the_algorithms_differ_by_the_controller_delay(fmpy_run):
    """jacobi hands the controller's output to the plant one controller period later than the
    default algorithm: the runs must differ (else the comparison above could not tell them
    apart), but little, since the loop is stable with a 20 ms delay."""
    header, default = fmpy_run(3, "default")
    _, jacobi = fmpy_run(3, "jacobi")
    i = header.index("plant.x[1]")
    d = np.max(np.abs(np.asarray(default)[:, i:i + 3] - np.asarray(jacobi)[:, i:i + 3]))
    assert 1e-6 < d < 0.05
