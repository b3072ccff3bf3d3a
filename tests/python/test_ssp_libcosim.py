"""`quadfmi run` on an SSP archive equals libcosim (libcosimpy 0.0.6) running the same archive with
`CosimExecution.from_ssp_file`: libcosim's own SSP test archive (two 20-sim FMUs at the archive
root, a parameter set, the OSP fixed-step annotation with a base step of 1e-4 s), value by value
after every base step; and the quarter truck with an `ssc:LinearTransformation` on a connection,
which both masters apply."""

import csv
import shutil
import subprocess

import pytest

libcosimpy = pytest.importorskip("libcosimpy")
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402

STEPS = 1000  # 0.1 s at the SSD's base step
BASE_STEP_NS = 100_000

# (instance, variable, value reference) from the FMUs' modelDescription.xml
SIGNALS = [
    ("CraneController", "p_Crane.e[1]", 465),
    ("CraneController", "p_Crane.e[2]", 466),
    ("CraneController", "p_Crane.e[3]", 467),
    ("KnuckleBoomCrane", "Act_Limits[1]", 137),
    ("KnuckleBoomCrane", "Act_Limits[2]", 138),
    ("KnuckleBoomCrane", "Act_Limits[3]", 139),
    ("KnuckleBoomCrane", "p_Crane.f[1]", 143),
    ("KnuckleBoomCrane", "p_Crane.f[2]", 144),
    ("KnuckleBoomCrane", "p_Crane.f[3]", 145),
]


def libcosim_values(ssp):
    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=BASE_STEP_NS)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    rows = []
    for _ in range(STEPS):
        assert execution.step(), f"libcosim failed to step after {len(rows)} steps"
        rows.append([observer.last_real_values(index[inst], [vr])[0] for inst, _, vr in SIGNALS])
    return rows


def test_quadfmi_runs_the_osp_demo_ssp_like_libcosim(shared_fmus, quadfmi_bin, tmp_path):
    ssp = shared_fmus / "ssp-osp-demo" / "demo.ssp"
    expected = libcosim_values(ssp)

    out = tmp_path / "demo.csv"
    subprocess.run([str(quadfmi_bin), "run", str(ssp), "--algorithm", "jacobi", "--stop", repr(STEPS * 1e-4),
                    "--output", str(out), "--quiet"], check=True, capture_output=True)
    with out.open() as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(x) for x in r] for r in reader]
    columns = [header.index(f"{i}.{v}") for i, v, _ in SIGNALS]
    assert len(rows) == STEPS + 1
    # Row k+1 holds the values after step k, as libcosim's last-value observer does.
    for k, want in enumerate(expected):
        row = rows[k + 1]
        assert row[0] == pytest.approx((k + 1) * 1e-4, abs=1e-15)
        for (inst, var, _), c, w in zip(SIGNALS, columns, want):
            assert row[c] == w, f"{inst}.{var} at step {k + 1}: {row[c]} != {w}"
    # The parameter set applies (mt0_init = 69 drives Act_Limits[1]) and the crane moves.
    assert expected[0][3] == pytest.approx(69.0)
    assert sum(abs(a - b) for a, b in zip(expected[0], expected[-1])) > 1.0


def test_the_second_ssd_is_chosen_with_ssd(shared_fmus, quadfmi_bin, tmp_path):
    ssp = shared_fmus / "ssp-osp-demo" / "demo.ssp"
    # SystemStructure2.ssd declares no stop time: without --stop the master names the element,
    # with one it runs.
    out = tmp_path / "two.csv"
    command = [str(quadfmi_bin), "run", str(ssp), "--ssd", "SystemStructure2", "--quiet", "--output", str(out)]
    run = subprocess.run(command, capture_output=True, text=True)
    assert run.returncode != 0
    assert "SystemStructure2.ssd" in run.stderr and "<ssd:DefaultExperiment>" in run.stderr, run.stderr
    assert "--stop" in run.stderr, run.stderr
    subprocess.run(command + ["--stop", "0.1"], check=True, capture_output=True)
    with out.open() as f:
        rows = list(csv.reader(f))
    assert float(rows[-1][0]) == pytest.approx(0.1)


TRUCK_STEPS = 1000  # 0.1 s at 1e-4 s

# The quarter truck, every FMU at the base step and with its default parameters; the chassis'
# velocity reaches the wheel as 2 * velocity + 0.5.
TRUCK_SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription name="truck" version="1.0"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:osp="https://opensimulationplatform.com/SSP/1.0">
  <ssd:System name="truck">
    <ssd:Elements>
      <ssd:Component name="chassis" source="Chassis.fmu">
        <ssd:Connectors>
          <ssd:Connector name="velocity" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="force" kind="input"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="wheel" source="Wheel.fmu">
        <ssd:Connectors>
          <ssd:Connector name="in_vel" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="out_spring_damper_f" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="chassis" startConnector="velocity" endElement="wheel" endConnector="in_vel">
        <ssc:LinearTransformation factor="2" offset="0.5"/>
      </ssd:Connection>
      <ssd:Connection startElement="wheel" startConnector="out_spring_damper_f" endElement="chassis" endConnector="force"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.1">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="1e-4"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""

# (instance, variable, value reference) from the FMUs' modelDescription.xml
TRUCK_SIGNALS = [
    ("chassis", "position", 11),
    ("chassis", "velocity", 23),
    ("wheel", "position", 18),
    ("wheel", "out_spring_damper_f", 15),
]


def test_a_linear_transformation_is_applied_like_libcosim(shared_fmus, quadfmi_bin, tmp_path):
    truck = tmp_path / "truck"
    truck.mkdir()
    for name in ["Chassis.fmu", "Wheel.fmu"]:
        shutil.copy(shared_fmus / "fmi2-quarter-truck" / name, truck / name)
    (truck / "SystemStructure.ssd").write_text(TRUCK_SSD)

    execution = CosimExecution.from_ssp_file(ssp_path=str(truck), step_size=BASE_STEP_NS)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    expected = []
    for _ in range(TRUCK_STEPS):
        assert execution.step(), f"libcosim failed to step after {len(expected)} steps"
        expected.append([observer.last_real_values(index[inst], [vr])[0] for inst, _, vr in TRUCK_SIGNALS])

    out = tmp_path / "truck.csv"
    subprocess.run([str(quadfmi_bin), "run", str(truck), "--algorithm", "jacobi", "--output", str(out), "--quiet"],
                   check=True, capture_output=True)
    with out.open() as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(x) for x in r] for r in reader]
    columns = [header.index(f"{i}.{v}") for i, v, _ in TRUCK_SIGNALS]
    assert len(rows) == TRUCK_STEPS + 1
    # Row k+1 holds the values after step k, as libcosim's last-value observer does.
    for k, want in enumerate(expected):
        row = rows[k + 1]
        for (inst, var, _), c, w in zip(TRUCK_SIGNALS, columns, want):
            assert row[c] == w, f"{inst}.{var} at step {k + 1}: {row[c]} != {w}"
    # The transformation matters: the wheel is pushed by 0.5 m/s even while the chassis rests.
    plain = tmp_path / "plain"
    shutil.copytree(truck, plain)
    ssd = plain / "SystemStructure.ssd"
    ssd.write_text(TRUCK_SSD.replace('<ssc:LinearTransformation factor="2" offset="0.5"/>', ""))
    out_plain = tmp_path / "plain.csv"
    subprocess.run([str(quadfmi_bin), "run", str(plain), "--algorithm", "jacobi", "--output", str(out_plain),
                    "--quiet"], check=True, capture_output=True)
    with out_plain.open() as f:
        plain_rows = [[float(x) for x in r] for r in list(csv.reader(f))[1:]]
    wheel = header.index("wheel.position")
    assert abs(plain_rows[-1][wheel] - rows[-1][wheel]) > 1e-6
