"""The Parquet table of `quadfmi study` read by pyarrow and pandas: the same columns, types and
values, bit for bit, as its CSV read by Python's own float parser; metrics of failed cases
are nulls, undefined metrics NaN."""

import csv
import math
import subprocess

import pandas
import pyarrow.parquet as pq


def write_study(tmp_path, shared_fmus):
    fmu = shared_fmus / "fmi3-reference" / "Dahlquist.fmu"
    instances = "".join(f'[instances.{n}]\nfmu = "{fmu}"\nperiod = 0.1\n' for n in "ab")
    (tmp_path / "recorded.toml").write_text(f'record = ["a.x"]\n[master]\nstop = 1.0\n{instances}')
    # The same system recording b.x only: the metrics on a.x fail there.
    (tmp_path / "other.toml").write_text(f'record = ["b.x"]\n[master]\nstop = 1.0\n{instances}')
    study = tmp_path / "study.toml"
    study.write_text(
        'system = ["recorded.toml", "other.toml"]\nseed = 5\nsamples = 3\n'
        '[factors]\na.k = { linspace = [0.5, 2.0, 2] }\nb.k = { integers = [1, 3] }\n'
        '[metrics]\nx_end = { final = "a.x" }\nnever = { first_time = "a.x > 2" }\n'
    )
    return study


def test_parquet_equals_csv(tmp_path, shared_fmus, quadfmi_bin):
    study = write_study(tmp_path, shared_fmus)
    out = tmp_path / "out"
    run = subprocess.run([str(quadfmi_bin), "study", str(study), "--threads", "--quiet", "--out", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 2, run.stderr  # some cases failed
    with open(out / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 12
    table = pq.read_table(out / "results.parquet")
    assert table.column_names == ["case", "system", "a.k", "b.k", "x_end", "never", "status", "message", "wall_time"]
    types = {f.name: str(f.type) for f in table.schema}
    assert types == {"case": "int64", "system": "string", "a.k": "double", "b.k": "int64", "x_end": "double",
                     "never": "double", "status": "string", "message": "string", "wall_time": "double"}
    frame = pandas.read_parquet(out / "results.parquet")
    for i, row in enumerate(rows):
        got = frame.iloc[i]
        assert int(got["case"]) == int(row["case"]) == i
        assert got["system"] == row["system"]
        assert got["a.k"] == float(row["a.k"]) and int(got["b.k"]) == int(row["b.k"])
        assert got["status"] == row["status"] and got["message"] == row["message"]
        assert got["wall_time"] == float(row["wall_time"])
        if row["status"] == "ok":
            assert row["system"] == "recorded.toml"
            # Explicit Euler, h = 0.1: x(1) = (1 - 0.1 k)^10, to the last bit through both files.
            assert got["x_end"] == float(row["x_end"])
            assert math.isclose(got["x_end"], (1 - 0.1 * got["a.k"]) ** 10, rel_tol=1e-12)
            assert math.isnan(got["never"]) and row["never"] == "NaN"
        else:
            assert row["system"] == "other.toml" and "'a.x' is not recorded" in row["message"]
            assert row["x_end"] == "" and table.column("x_end")[i].as_py() is None
    assert list(frame["status"]).count("ok") == 6
