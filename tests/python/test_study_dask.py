"""Parameter studies through the Python package, on this machine and on a Dask `LocalCluster`
(2 worker processes on 127.0.0.1, no dashboard): the same table bit for bit as `quadfmi study`
(all but the wall-time column), and a case whose FMU segfaults is one failed row while the
others finish, in both."""

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import quadfmi

REPO = Path(__file__).resolve().parents[2]
SR_STUDY = REPO / "scenarios" / "sr_study.toml"


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("dask.distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None)
    with cluster, distributed.Client(cluster) as c:
        yield c


def short_sr_study(tmp: Path) -> Path:
    """The SR study's first 3 seeds of each controller, flown for 5 s."""
    text = SR_STUDY.read_text().replace("stop = 30.0", "stop = 5.0").replace("to = 20 }", "to = 3 }")
    text = text.replace('system = ["geometric_sr.toml", "pid_sr.toml"]',
                        f'system = ["{REPO}/scenarios/geometric_sr.toml", "{REPO}/scenarios/pid_sr.toml"]')
    text = text.replace("keep_series = [0, 20]", "")
    path = tmp / "sr_study_short.toml"
    path.write_text(text)
    return path


def cli_table(quadfmi_bin, study: Path, out: Path) -> str:
    done = subprocess.run([str(quadfmi_bin), "study", str(study), "--out", str(out), "--quiet"], capture_output=True,
                          text=True)
    assert done.returncode in (0, 2), done.stderr
    header, *rows = (out / "results.csv").read_text().splitlines()
    # The last column, the wall time, left empty.
    return "\n".join([header] + [row.rsplit(",", 1)[0] + "," for row in rows]) + "\n"


def test_the_same_study_gives_the_same_table_locally_and_on_dask(quadfmi_bin, dist, tmp_path, client):
    path = short_sr_study(tmp_path)
    study = quadfmi.Study(path)
    assert study.case_count == 6
    expected = cli_table(quadfmi_bin, path, tmp_path / "cli")
    local_threads = study.run(workers=1, processes=False)
    local_processes = study.run(workers=2)
    on_dask = study.run(client=client, chunk_size=4, out=tmp_path / "dask")
    assert [r["status"] for r in on_dask.rows] == ["ok"] * 6
    for table in (local_threads, local_processes, on_dask):
        assert table.csv_without_wall_time == expected
    assert (tmp_path / "dask" / "results.parquet").is_file() and (tmp_path / "dask" / "summary.md").is_file()
    iaes = [float(r["iaes"]) for r in on_dask.rows]
    assert all(0 < x < 100 for x in iaes) and len(set(iaes)) == 6, "six different flights"


def misbehaving_study(tmp: Path) -> Path:
    """A study of the misbehaving FMU whose second case (mode 1) dereferences a bad pointer at
    t = 1 s."""
    source = REPO / "tests" / "fmus" / "misbehaving"
    library = tmp / "misbehaving.so"
    subprocess.run(["cc", "-shared", "-fPIC", "-O1", "-o", str(library), str(source / "misbehaving.c")], check=True)
    fmu = tmp / "misbehaving.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(source / "modelDescription.xml", "modelDescription.xml")
        z.write(library, "binaries/linux64/misbehaving.so")
    (tmp / "system.toml").write_text(
        f'record = ["bad.y"]\n[master]\nstop = 2.0\n[instances.bad]\nfmu = "{fmu}"\nperiod = 0.1\n')
    study = tmp / "study.toml"
    study.write_text('system = "system.toml"\n[factors]\nbad.mode = [0, 1, 0, 0, 0]\n'
                     '[metrics]\ny_end = { final = "bad.y" }\n')
    return study


@pytest.mark.parametrize("where", ["local", "dask"])
def test_a_segfaulting_case_is_one_failed_row(tmp_path, where, request):
    study = quadfmi.Study(misbehaving_study(tmp_path))
    client = request.getfixturevalue("client") if where == "dask" else None
    table = study.run(client=client, chunk_size=2, workers=2)
    rows = table.rows
    assert [r["status"] for r in rows] == ["ok", "failed", "ok", "ok", "ok"]
    assert "signal 11, SIGSEGV" in rows[1]["message"] and "fmi2DoStep" in rows[1]["message"]
    # The misbehaving FMU's output is the time: 2 s at the end of the cases that ran through.
    assert [float(r["y_end"]) for r in rows if r["status"] == "ok"] == [2.0] * 4
