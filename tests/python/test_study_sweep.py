"""`scenarios/sr_study.toml` flies the cases of `quadfmi sweep`: the study's per-controller means
of the Table 5.2 indices equal the sweep's, computed by a separate code path (experiment's
sweep, one run per seed), to the last bit."""

import csv
import subprocess


def test_the_sr_study_equals_the_sweep(tmp_path, repo_root, quadfmi_bin, dist):
    text = (repo_root / "scenarios" / "sr_study.toml").read_text()
    scenarios = repo_root / "scenarios"
    text = text.replace('system = ["geometric_sr.toml", "pid_sr.toml"]',
                        f'system = ["{scenarios / "geometric_sr.toml"}", "{scenarios / "pid_sr.toml"}"]')
    text = text.replace("stop = 30.0", "stop = 3.0").replace("plant.seed = { from = 1, to = 20 }",
                                                             "plant.seed = { from = 1, to = 2 }")
    text = text.replace("keep_series = [0, 20]", "keep_series = [0]")
    study = tmp_path / "sr.toml"
    study.write_text(text)
    run = subprocess.run([str(quadfmi_bin), "study", str(study), "--quiet", "--workers", "2", "--out", str(tmp_path / "study")],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    sweep = subprocess.run([str(quadfmi_bin), "sweep", "--seeds", "2", "--duration", "3", "--model-scale", "1.2:1.2:1",
                            "--quiet", "--threads", "2", "--out", str(tmp_path / "sweep")], capture_output=True, text=True)
    assert sweep.returncode == 0, sweep.stderr
    with open(tmp_path / "study" / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4 and all(r["status"] == "ok" for r in rows)
    with open(tmp_path / "sweep" / "sweep.csv", newline="") as f:
        means = {(r["run"], r["index"]): float(r["mean"]) for r in csv.DictReader(f)}
    column = {"IAES": "iaes", "ISES": "ises", "IAE x": "iae_x", "MAE z": "mae_z", "TPG 1": "tpg_1", "TV 4": "tv_4"}
    for run_name, system in [("geometric_sr", str(scenarios / "geometric_sr.toml")), ("pid_sr", str(scenarios / "pid_sr.toml"))]:
        group = [r for r in rows if r["system"] == system]
        assert [int(r["plant.seed"]) for r in group] == [1, 2]
        for index, name in column.items():
            values = [float(r[name]) for r in group]
            assert sum(values) / len(values) == means[(run_name, index)], (run_name, index)
    assert (tmp_path / "study" / "series" / "case-0.csv").is_file()
