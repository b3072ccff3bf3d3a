"""Recovery from a nearly upside-down start through the packed FMUs: `quadfmi run` on
scenarios/flip_recovery.toml (roll 178 deg) and on its pitch twin, with the thesis' vehicle,
gains and real rotor limits (0 to 8000 rpm). Upside down the geometric law asks for a negative
thrust; the allocation must keep the moment with a positive collective, so the vehicle turns
over and levels (Psi below 0.01) within a few seconds, every rotor inside its limits. The
hundred random attitudes run in the native loop (experiment's recovery tests)."""

import csv
import math
import re
import subprocess

import pytest

W_MAX = 8000 * 2 * math.pi / 60


def fly(quadfmi_bin, repo_root, dist, tmp_path, rpy0):
    text = (repo_root / "scenarios" / "flip_recovery.toml").read_text()
    text = re.sub(r'"\.\./dist/([^"]+)"', lambda m: f'"{dist / m.group(1)}"', text)
    text = re.sub(r"^rpy0 = .*$", f"rpy0 = [{rpy0[0]!r}, {rpy0[1]!r}, {rpy0[2]!r}]", text, flags=re.M)
    system = tmp_path / "flip_recovery.toml"
    system.write_text(text)
    subprocess.run([str(quadfmi_bin), "run", str(system)], check=True, capture_output=True, text=True, cwd=tmp_path)
    with (tmp_path / "flip_recovery.csv").open() as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("axis", [0, 1], ids=["roll", "pitch"])
def test_a_178_degree_flip_levels_within_the_rotor_limits(quadfmi_bin, repo_root, dist, tmp_path, axis):
    rpy0 = [0.0, 0.0, 0.0]
    rpy0[axis] = math.radians(178.0)
    rows = fly(quadfmi_bin, repo_root, dist, tmp_path, rpy0)
    assert float(rows[-1]["time"]) == 30.0
    first = rows[0]
    # Psi = 1 - cos 178 deg; the law asks for a negative thrust, the allocation gives a positive one.
    assert float(first["ctrl.Psi"]) == pytest.approx(1 - math.cos(math.radians(178.0)), rel=1e-9)
    assert float(first["ctrl.f"]) < 0 < float(first["ctrl.f_alloc"])
    assert first["ctrl.saturated"] in ("1", "true")
    level = next(float(r["time"]) for r in rows if float(r["ctrl.Psi"]) < 0.01)
    assert level < 6.0, f"levelled after {level} s"
    speeds = [float(r[f"plant.rotor_speed[{i}]"]) for r in rows for i in range(1, 5)]
    assert min(speeds) >= 0.0 and max(speeds) <= W_MAX * (1 + 1e-12)
    # Once level it stays upright: no second flip for the rest of the run.
    after = [float(r["ctrl.Psi"]) for r in rows if float(r["time"]) >= level + 1.0]
    assert max(after) < 1.0
