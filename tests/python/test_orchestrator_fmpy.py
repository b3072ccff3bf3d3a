"""`quadfmi run` on the Reference FMUs equals fmpy 0.3.32's `simulate_fmu(path, stop_time=...)`
row by row: same times, same values (fmpy steps at its default output interval, the FMU's
fixedInternalStepSize or default step size, which is also our default period)."""

import csv
import subprocess

import pytest

fmpy = pytest.importorskip("fmpy")

CASES = [
    ("fmi3-reference/BouncingBall.fmu", 1.0),
    ("fmi3-reference/Dahlquist.fmu", 1.0),
    ("fmi2-reference/Dahlquist.fmu", 1.0),
    ("fmi3-reference/VanDerPol.fmu", 1.0),
    ("fmi3-reference/Stair.fmu", 10.0),
]


@pytest.mark.parametrize("relative,stop", CASES)
def test_rows_equal_fmpy(shared_fmus, quadfmi_bin, tmp_path, relative, stop):
    path = shared_fmus / relative
    expected = fmpy.simulate_fmu(str(path), stop_time=stop)
    system = tmp_path / "system.toml"
    system.write_text(f'[master]\nstop = {stop!r}\n\n[instances.m]\nfmu = "{path.resolve()}"\n')
    out = tmp_path / "out.csv"
    subprocess.run([str(quadfmi_bin), "run", str(system), "--output", str(out), "--quiet"],
                   check=True, capture_output=True)
    with out.open() as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(x) for x in r] for r in reader]
    names = [n for n in expected.dtype.names if n != "time"]
    assert header == ["time"] + [f"m.{n}" for n in names]
    assert len(rows) == len(expected)
    for row, want in zip(rows, expected):
        assert row[0] == pytest.approx(float(want["time"]), abs=1e-12)
        assert row[1:] == [float(want[n]) for n in names], f"at t = {row[0]}"
