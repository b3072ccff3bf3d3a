"""`quadfmi export` writes a system as an SSP 1.0 archive that libcosim (libcosimpy 0.0.6, FMI 2.0
only) runs with `CosimExecution.from_ssp_file`: the thesis' closed loop
(`scenarios/geometric_ideal.toml` with the FMI 2.0 FMUs, 1 s) exported and run by libcosim
equals `quadfmi run --algorithm jacobi` of the TOML after every base step, to 1e-12; and
`quadfmi run` of the archive gives the TOML's CSV byte for byte. The SSD and the SSVs of the
archive, with the FMI 2.0 and the FMI 3.0 FMUs, follow the SSP 1.0 schemas (fmpy validates them)."""

import csv
import subprocess
import zipfile

import fmpy
import pytest

pytest.importorskip("libcosimpy")
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402

STOP = 1.0
STEPS = 1000  # at the scenario's base step of 1 ms
FMUS = {"plant": "QuadrotorPlant-fmi2.fmu", "ctrl": "GeometricController-fmi2.fmu", "ref": "Reference-fmi2.fmu"}
COLUMNS = [
    "plant.x[1]", "plant.x[2]", "plant.x[3]", "plant.v[1]", "plant.v[3]",
    "plant.rotor_thrust[1]", "plant.rotor_thrust[4]", "ref.xd[1]", "ctrl.Psi",
]


def export(repo_root, dist, quadfmi_bin, tmp_path, fmi):
    """`scenarios/geometric_ideal.toml` with the FMI `fmi` FMUs, stopping at STOP, and its export."""
    text = (repo_root / "scenarios" / "geometric_ideal.toml").read_text()
    text = text.replace('"../dist/', f'"{dist.resolve()}/').replace("-fmi3.fmu", f"-fmi{fmi}.fmu")
    text = text.replace("stop = 30.0", f"stop = {STOP!r}")
    system = tmp_path / f"closed_loop_fmi{fmi}.toml"
    system.write_text(text)
    ssp = tmp_path / f"closed_loop_fmi{fmi}.ssp"
    subprocess.run([str(quadfmi_bin), "export", str(system), "-o", str(ssp), "--quiet"], check=True,
                   capture_output=True)
    return system, ssp


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_exported_ssd_and_ssvs_follow_the_ssp_1_0_schemas(repo_root, dist, quadfmi_bin, tmp_path, fmi):
    from fmpy.ssp.ssd import read_ssd, read_ssv

    _, ssp = export(repo_root, dist, quadfmi_bin, tmp_path, fmi)
    ssd = read_ssd(str(ssp), validate=True)
    assert sorted(e.name for e in ssd.system.elements) == ["ctrl", "plant", "ref"]
    assert len(ssd.system.connections) == 47  # element by element
    parameters = read_ssv(str(ssp), resource="resources/ctrl.ssv", validate=True).parameters
    assert [(p.name, p.type, p.value) for p in parameters] == [
        ("desired_rates", "String", "analytic"), ("sample_period", "Real", "0.02")]
    for resource in ["resources/plant.ssv", "resources/ref.ssv"]:
        read_ssv(str(ssp), resource=resource, validate=True)


def quadfmi_csv(quadfmi_bin, system, out, *extra):
    subprocess.run([str(quadfmi_bin), "run", str(system), "--output", str(out), "--quiet", *extra],
                   check=True, capture_output=True)
    return out.read_bytes()


def test_an_exported_closed_loop_runs_in_libcosim_like_quadfmi_jacobi(repo_root, dist, quadfmi_bin, tmp_path):
    system, ssp = export(repo_root, dist, quadfmi_bin, tmp_path, 2)
    with zipfile.ZipFile(ssp) as z:
        assert {"SystemStructure.ssd", "resources/QuadrotorPlant-fmi2.fmu", "resources/ctrl.ssv"} <= set(z.namelist())
        ssd = z.read("SystemStructure.ssd").decode()
    tight = "".join(line.strip() for line in ssd.splitlines())
    assert '<ssd:Connector name="v_meas[1]" kind="output"><ssc:Real unit="m/s"/>' in tight

    # Our own settings (the default algorithm, the record list) come back: the same CSV.
    assert quadfmi_csv(quadfmi_bin, ssp, tmp_path / "ssp.csv") == quadfmi_csv(quadfmi_bin, system, tmp_path / "toml.csv")

    jacobi = quadfmi_csv(quadfmi_bin, system, tmp_path / "jacobi.csv", "--algorithm", "jacobi").decode().splitlines()
    rows = list(csv.reader(jacobi))
    header, rows = rows[0], [[float(x) for x in r] for r in rows[1:]]
    assert len(rows) == STEPS + 1

    refs = {}
    for inst, fmu in FMUS.items():
        md = fmpy.read_model_description(str(dist / fmu))
        refs[inst] = {v.name: v.valueReference for v in md.modelVariables}
    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=1_000_000)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    signals = [(c.split(".", 1)[0], refs[c.split(".", 1)[0]][c.split(".", 1)[1]]) for c in COLUMNS]
    columns = [header.index(c) for c in COLUMNS]
    moved = 0
    for k in range(STEPS):
        assert execution.step(), f"libcosim failed to step after {k} steps"
        want = [observer.last_real_values(index[inst], [vr])[0] for inst, vr in signals]
        # Row k+1 holds the values after step k, as libcosim's last-value observer does.
        row = rows[k + 1]
        assert row[0] == pytest.approx((k + 1) * 1e-3, abs=1e-12)
        for name, c, w in zip(COLUMNS, columns, want):
            assert abs(row[c] - w) <= 1e-12 * max(1.0, abs(w)), f"{name} after step {k + 1}: {row[c]} != {w}"
        moved += want[0] != 0.0
    assert moved > STEPS // 2, "the quadrotor should move: the comparison would be vacuous"
