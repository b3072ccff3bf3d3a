"""The SSD and the SSVs that `quadfmi export` writes pass pyssp-standard 0.9.1's schema check
(`__check_compliance__()`, which validates a file against the SSP schema of its `version`, here
the bundled SSP 1.0 schemas) for the thesis' closed loop with the FMI 2.0 and the FMI 3.0 FMUs
and for the quarter truck; a file broken on purpose fails the same check, so the check is not
vacuous. pyssp-standard is an SSP library written by others (its readers and schemas are its own)."""

import shutil
import subprocess
import zipfile

import pytest

pytest.importorskip("pyssp_standard")
import xmlschema  # noqa: E402
from pyssp_standard import SSD, SSV  # noqa: E402


def closed_loop(repo_root, dist, tmp_path, fmi):
    """`scenarios/geometric_ideal.toml` with the FMI `fmi` FMUs, for one second."""
    text = (repo_root / "scenarios" / "geometric_ideal.toml").read_text()
    text = text.replace('"../dist/', f'"{dist.resolve()}/').replace("-fmi3.fmu", f"-fmi{fmi}.fmu")
    text = text.replace("stop = 30.0", "stop = 1.0")
    system = tmp_path / f"closed_loop_fmi{fmi}.toml"
    system.write_text(text)
    return system


def quarter_truck(shared_fmus, tmp_path):
    truck = shared_fmus / "fmi2-quarter-truck"
    system = tmp_path / "quarter_truck.toml"
    system.write_text(f"""connections = [["chassis.velocity", "wheel.in_vel"], ["wheel.out_spring_damper_f", "chassis.force"]]
record = ["chassis.position", "wheel.position"]

[master]
stop = 0.1
base_step = 1e-4
algorithm = "jacobi"

[instances.chassis]
fmu = "{truck / 'Chassis.fmu'}"
start = {{ mass = 400.0, solverType = "Euler", timeStep = 1e-5 }}

[instances.wheel]
fmu = "{truck / 'Wheel.fmu'}"
period = 2e-4
start = {{ mass = 40.0, solverType = "Euler", timeStep = 1e-5 }}
""")
    return system


def export_and_unpack(quadfmi_bin, system, tmp_path):
    ssp = tmp_path / (system.stem + ".ssp")
    subprocess.run([str(quadfmi_bin), "export", str(system), "-o", str(ssp), "--quiet"], check=True,
                   capture_output=True)
    unpacked = tmp_path / system.stem
    with zipfile.ZipFile(ssp) as z:
        z.extractall(unpacked)
    return unpacked


def check(unpacked):
    """Validates the SSD and every SSV with pyssp-standard; returns the SSV names."""
    ssd = SSD(unpacked / "SystemStructure.ssd")
    assert ssd.version == "1.0"
    ssd.__check_compliance__()
    ssvs = sorted((unpacked / "resources").glob("*.ssv"))
    for path in ssvs:
        ssv = SSV(path)
        assert ssv.version == "1.0"
        ssv.__check_compliance__()
    return [p.name for p in ssvs]


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_exported_closed_loop_passes_pyssp_standards_schema_check(repo_root, dist, quadfmi_bin, tmp_path, fmi):
    unpacked = export_and_unpack(quadfmi_bin, closed_loop(repo_root, dist, tmp_path, fmi), tmp_path)
    assert check(unpacked) == ["ctrl.ssv", "plant.ssv", "ref.ssv"]
    ssd = SSD(unpacked / "SystemStructure.ssd")
    assert len(ssd.connections()) == 47  # element by element


def test_the_exported_quarter_truck_passes_pyssp_standards_schema_check(shared_fmus, quadfmi_bin, tmp_path):
    unpacked = export_and_unpack(quadfmi_bin, quarter_truck(shared_fmus, tmp_path), tmp_path)
    assert check(unpacked) == ["chassis.ssv", "wheel.ssv"]


def test_pyssp_standards_check_refuses_a_broken_ssd_and_ssv(shared_fmus, quadfmi_bin, tmp_path):
    unpacked = export_and_unpack(quadfmi_bin, quarter_truck(shared_fmus, tmp_path), tmp_path)
    broken = tmp_path / "broken"
    shutil.copytree(unpacked, broken)
    ssd = broken / "SystemStructure.ssd"
    text = ssd.read_text()
    assert text.count('kind="output"') >= 2
    ssd.write_text(text.replace('kind="output"', 'kind="outlet"', 1))  # not an SSP 1.0 kind
    with pytest.raises(xmlschema.XMLSchemaValidationError):
        SSD(ssd).__check_compliance__()
    ssv = broken / "resources" / "wheel.ssv"
    text = ssv.read_text()
    assert "<ssv:Real " in text
    ssv.write_text(text.replace("<ssv:Real ", "<ssv:Float64 ", 1).replace("</ssv:Real>", "</ssv:Float64>", 1))
    with pytest.raises(xmlschema.XMLSchemaValidationError):
        SSV(ssv).__check_compliance__()
