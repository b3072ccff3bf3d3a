"""`cosim run` on an SSP archive equals libcosim (libcosimpy 0.0.6) running the same archive with
`CosimExecution.from_ssp_file`: libcosim's own SSP test archive (two 20-sim FMUs at the archive
root, a parameter set, the OSP fixed-step annotation with a base step of 1e-4 s), value by value
after every base step."""

import csv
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


def test_cosim_runs_the_osp_demo_ssp_like_libcosim(shared_fmus, cosim_bin, tmp_path):
    ssp = shared_fmus / "ssp-osp-demo" / "demo.ssp"
    expected = libcosim_values(ssp)

    out = tmp_path / "demo.csv"
    subprocess.run([str(cosim_bin), "run", str(ssp), "--algorithm", "jacobi", "--stop", repr(STEPS * 1e-4),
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


def test_the_second_ssd_is_chosen_with_ssd(shared_fmus, cosim_bin, tmp_path):
    ssp = shared_fmus / "ssp-osp-demo" / "demo.ssp"
    # SystemStructure2.ssd declares no stop time: the master refuses it and names the element.
    run = subprocess.run([str(cosim_bin), "run", str(ssp), "--ssd", "SystemStructure2", "--quiet",
                          "--output", str(tmp_path / "two.csv")], capture_output=True, text=True)
    assert run.returncode != 0
    assert "SystemStructure2.ssd" in run.stderr and "<DefaultExperiment>" in run.stderr, run.stderr
