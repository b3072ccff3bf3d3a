"""The thesis flight through the packed FMUs under `quadfmi` equals the same models called
natively in one Rust loop (`quadfmi_quadrotor::simulation`): `quadfmi bench --check` compares the plant's
position and velocity at 50 Hz over the 30 s flight, for FMI 3.0 and FMI 2.0, and fails above
1e-9 (the two are in fact identical bit for bit). Also with the rotor aerodynamics (`--aero`),
at every RK4 stage and held over each internal step (`--aero-hold`)."""

import re
import subprocess

import pytest


@pytest.mark.parametrize("physics", [[], ["--aero"], ["--aero", "--aero-hold"]], ids=["thesis", "aero", "aero-hold"])
@pytest.mark.parametrize("fmi", ["3", "2"])
def test_native_loop_equals_the_fmu_run(dist, quadfmi_bin, fmi, physics):
    run = subprocess.run(
        [str(quadfmi_bin), "bench", "--fmus", str(dist), "--fmi", fmi, "--check", "1e-9", "--repeat", "1", "--warmup", "0",
         *physics],
        capture_output=True, text=True, timeout=120,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    match = re.search(r"check: (\d+) rows, largest difference FMU - native (\S+)", run.stdout)
    assert match, run.stdout
    assert int(match.group(1)) == 1501  # 30 s at 50 Hz, both ends included
    assert float(match.group(2)) <= 1e-9
    # The timing lines are printed for both ways of running.
    assert re.search(r"^FMU\s+min", run.stdout, re.M) and re.search(r"^native\s+min", run.stdout, re.M)
