"""fmpy 0.3.32's SSP simulation (`fmpy.ssp.simulate_ssp`, written by others) runs the archive that
`quadfmi export` writes from the quarter truck (the Open Simulation Platform's FMI 2.0 Chassis and
Wheel, coupled both ways, every period 1 ms) and gives the values of `quadfmi run --algorithm jacobi`
of the TOML, value for value.

What `simulate_ssp` does (fmpy/ssp/simulation.py, 0.3.32), and how the comparison follows it:
- it applies neither the SSD's parameter bindings nor the default experiment: the exported `.ssv`
  start values are handed over through its `parameter_set=` argument (names prefixed with the
  component name, which is how it matches them), and the stop time and step size are passed in.
  It sets parameters after `setupExperiment(startTime)` (no stop time) and before
  `enterInitializationMode`, and only Real, Integer, Enumeration and Boolean ones: a String
  parameter raises, so the system leaves the truck's `solverType` at the FMU's default;
- it sets no input during initialisation and starts every connector at 0.0, not at the FMU's
  start value nor at the source's initial output;
- each step, for every component in turn, it sets all the component's input connectors, calls
  `doStep(time, step_size)` and reads its output connectors; only then do all connections copy
  their values (Jacobi: every FMU sees the others' outputs of the previous step);
- it records one row per step after those copies, labelled with the step's start time; time
  accumulates in floating point (`time += step_size`) while `time < stop_time`.

`quadfmi run --algorithm jacobi` (libcosim's fixed-step algorithm) also copies every connection
once per step and steps every FMU from the values of the previous step; it records the values at
the end of each step in the row of the step's end time, so fmpy's row k is our row k + 1. Our
initialisation hands the sources' initial outputs to the inputs; for the truck those are 0.0,
which the test checks, so the first step sees fmpy's zeros. Time stays a whole number of
nanoseconds with us and accumulates with fmpy, and we step by `t(k+1) - t(k)` where fmpy steps by
`step_size`: from step 8 on (0.009 - 0.008 = 0.0009999999999999992) the FMUs see step sizes one
ulp apart, which their internal integrators turn into relative differences of about 1e-11 by 1 s.
So the labels agree to 1e-12; the values agree exactly up to step 8, and to 1e-10 (relative,
above 1) after it; and with fmpy's `doStep` arguments replaced by ours (one function of its
module patched, its exchange order untouched), every value agrees exactly at every step.
"""

import csv
import subprocess

import pytest

from fmpy.ssp import simulation
from fmpy.ssp.ssd import ParameterSet, read_ssv

STOP = 1.0
STEP = 1e-3
STEPS = 1000
SAME_STEP_SIZES = 8  # steps 0..7: 0.001 * (k + 1) - 0.001 * k == 0.001


def truck_system(shared_fmus, tmp_path):
    truck = shared_fmus / "fmi2-quarter-truck"
    system = tmp_path / "quarter_truck.toml"
    system.write_text(f"""connections = [["chassis.velocity", "wheel.in_vel"], ["wheel.out_spring_damper_f", "chassis.force"]]
record = ["chassis.velocity", "chassis.force", "wheel.in_vel", "wheel.out_spring_damper_f"]

[master]
stop = {STOP!r}
base_step = {STEP!r}
algorithm = "jacobi"

[instances.chassis]
fmu = "{truck / 'Chassis.fmu'}"
start = {{ mass = 400.0, timeStep = 1e-4 }}

[instances.wheel]
fmu = "{truck / 'Wheel.fmu'}"
start = {{ mass = 40.0, timeStep = 1e-4 }}
""")
    return system


def parameter_set(ssp, components):
    """The archive's SSV start values, named `component.variable` as `simulate_ssp` wants them."""
    merged = ParameterSet()
    for name in components:
        for p in read_ssv(str(ssp), resource=f"resources/{name}.ssv", validate=True).parameters:
            p.name = f"{name}.{p.name}"
            merged.parameters.append(p)
    return merged


def ours_and_fmpys(shared_fmus, quadfmi_bin, tmp_path):
    """`quadfmi run` of the truck, and `simulate_ssp` of its export: (header, rows, fmpy's array)."""
    system = truck_system(shared_fmus, tmp_path)
    ssp = tmp_path / "quarter_truck.ssp"
    subprocess.run([str(quadfmi_bin), "export", str(system), "-o", str(ssp), "--quiet"], check=True,
                   capture_output=True)
    out = tmp_path / "jacobi.csv"
    subprocess.run([str(quadfmi_bin), "run", str(system), "--output", str(out), "--quiet"], check=True,
                   capture_output=True)
    rows = list(csv.reader(out.read_text().splitlines()))
    header, ours = rows[0], [[float(x) for x in r] for r in rows[1:]]
    assert len(ours) == STEPS + 1

    parameters = parameter_set(ssp, ["chassis", "wheel"])
    assert sorted((p.name, p.value) for p in parameters.parameters) == [
        ("chassis.mass", "400.0"), ("chassis.timeStep", "0.0001"),
        ("wheel.mass", "40.0"), ("wheel.timeStep", "0.0001")]
    theirs = simulation.simulate_ssp(str(ssp), stop_time=STOP, step_size=STEP, parameter_set=parameters)
    assert len(theirs) == STEPS

    return header, ours, theirs


def compare(header, ours, theirs, exact_steps, tolerance):
    """fmpy's row k against our row k + 1: exactly for the first `exact_steps`, then to `tolerance`."""
    # The connected outputs start at 0.0 with us too: fmpy's zero-initialised connections.
    for name in ["chassis.velocity", "wheel.out_spring_damper_f"]:
        assert ours[0][header.index(name)] == 0.0, name

    # fmpy records the SSD's connectors: the exported SSD declares the connected ones.
    compared = [c for c in theirs.dtype.names if c != "time"]
    assert sorted(compared) == ["chassis.force", "chassis.velocity", "wheel.in_vel", "wheel.out_spring_damper_f"]
    moved = 0
    for k in range(STEPS):
        assert theirs["time"][k] == pytest.approx(ours[k][0], abs=1e-12), f"label of step {k}"
        for name in compared:
            want, got = float(theirs[name][k]), ours[k + 1][header.index(name)]
            ok = got == want if k < exact_steps else abs(got - want) <= tolerance * max(1.0, abs(want))
            assert ok, f"{name} after step {k} (t = {ours[k + 1][0]}): quadfmi {got!r} != fmpy {want!r}"
        moved += ours[k + 1][header.index("wheel.out_spring_damper_f")] != 0.0
    assert moved > STEPS // 2, "the suspension should carry a force: the comparison would be vacuous"


def test_fmpy_runs_the_exported_quarter_truck_like_quadfmi_jacobi(shared_fmus, quadfmi_bin, tmp_path):
    header, ours, theirs = ours_and_fmpys(shared_fmus, quadfmi_bin, tmp_path)
    compare(header, ours, theirs, SAME_STEP_SIZES, 1e-10)
    # The step sizes do matter: from step 8 on, values are not all equal bit for bit.
    assert any(float(theirs[c][k]) != ours[k + 1][header.index(c)]
               for k in range(SAME_STEP_SIZES, STEPS) for c in ["chassis.velocity", "wheel.out_spring_damper_f"])


def test_with_our_step_times_fmpy_gives_the_same_values_bit_for_bit(shared_fmus, quadfmi_bin, tmp_path, monkeypatch):
    """fmpy's own loop, exchange order and recording, with only the time arguments of `doStep`
    taken from our timeline: t(k) = k * 1 ms in whole nanoseconds, stepping by t(k+1) - t(k)."""
    do_step = simulation.do_step
    steps = []

    def at_our_times(component, time, step_size):
        k = round(time / STEP)
        steps.append(k)
        t, t_end = k * 1_000_000 / 1e9, (k + 1) * 1_000_000 / 1e9  # whole nanoseconds, as ours
        do_step(component, t, t_end - t)

    monkeypatch.setattr(simulation, "do_step", at_our_times)
    header, ours, theirs = ours_and_fmpys(shared_fmus, quadfmi_bin, tmp_path)
    assert steps == [k for k in range(STEPS) for _ in range(2)]  # both components, once per step
    compare(header, ours, theirs, STEPS, 0.0)
