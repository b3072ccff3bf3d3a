"""`quadfmi run` in jacobi mode equals libcosim's fixed-step algorithm (libcosimpy 0.0.6) on the
Open Simulation Platform's quarter truck, value by value at every base step, to 1e-12."""

import csv
import subprocess

import pytest

libcosimpy = pytest.importorskip("libcosimpy")
import osp  # noqa: E402

STEPS = 2000  # 0.2 s at the OSP file's base step of 1e-4 s

# (instance, variable, value reference) from the FMUs' modelDescription.xml
SIGNALS = [
    ("chassis", "position", 11),
    ("chassis", "velocity", 23),
    ("chassis", "acceleration", 1),
    ("wheel", "position", 18),
    ("wheel", "out_spring_damper_f", 15),
    ("wheel", "out_tire_f", 16),
]


def test_jacobi_equals_libcosim_fixed_step_on_the_quarter_truck(shared_fmus, quadfmi_bin, tmp_path):
    truck = shared_fmus / "fmi2-quarter-truck"
    system = osp.rewrite(truck / "OspSystemStructure.xml", tmp_path, algorithm="fixedStep")
    expected = osp.last_values(system, [(inst, vr) for inst, _, vr in SIGNALS], STEPS)

    system = tmp_path / "truck.toml"
    record = ", ".join(f'"{i}.{v}"' for i, v, _ in SIGNALS)
    system.write_text(f"""
connections = [
  ["chassis.velocity", "wheel.in_vel"],
  ["wheel.out_spring_damper_f", "chassis.force"],
]
record = [{record}]

[master]
stop = {STEPS * 1e-4!r}
base_step = 1e-4
algorithm = "jacobi"

[instances.chassis]
fmu = "{(truck / 'Chassis.fmu').resolve()}"
period = 1e-4
start = {{ mass = 400.0, solverType = "Euler", timeStep = 1e-5 }}

[instances.wheel]
fmu = "{(truck / 'Wheel.fmu').resolve()}"
period = 1e-4
start = {{ mass = 40.0, solverType = "Euler", timeStep = 1e-5 }}
""")
    out = tmp_path / "truck.csv"
    subprocess.run([str(quadfmi_bin), "run", str(system), "--output", str(out), "--quiet"],
                   check=True, capture_output=True)
    with out.open() as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(x) for x in r] for r in reader]
    assert header == ["time"] + [f"{i}.{v}" for i, v, _ in SIGNALS]
    assert len(rows) == STEPS + 1
    # Row k+1 holds the values after step k, as libcosim's last-value observer does.
    moved = 0
    for k, want in enumerate(expected):
        got = rows[k + 1][1:]
        assert rows[k + 1][0] == pytest.approx((k + 1) * 1e-4, abs=1e-15)
        for (inst, var, _), g, w in zip(SIGNALS, got, want):
            assert abs(g - w) <= 1e-12 * max(1.0, abs(w)), f"{inst}.{var} at step {k + 1}: {g} != {w}"
        moved += any(w != 0.0 for w in want)
    assert moved > STEPS // 2, "the truck should move: the comparison would be vacuous"
