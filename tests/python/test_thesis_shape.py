"""The thesis experiment, shortened to 5 s per run: `quadfmi thesis --duration 5` through the
packed FMUs must show the shape of Table 5.2 (the geometric controller beats PID in IAES and
ISES in both conditions; the simulated-reality condition degrades both), give the same
numbers with the FMI 2.0 and the FMI 3.0 FMUs, and write a report whose links resolve.
The full 30 s runs are `make thesis`."""

import csv
import re
import subprocess

import pytest

DURATION = "5"


def run_thesis(quadfmi_bin, repo_root, dist, out, fmi):
    subprocess.run(
        [str(quadfmi_bin), "thesis", "--duration", DURATION, "--fmi", fmi, "--out", str(out),
         "--scenarios", str(repo_root / "scenarios"), "--dist", str(dist), "--quiet"],
        check=True, capture_output=True, text=True,
    )
    with (out / "table52.csv").open() as f:
        return {(r["run"], r["index"]): float(r["ours"]) for r in csv.DictReader(f)}


@pytest.fixture(scope="module")
def reports(quadfmi_bin, repo_root, dist, tmp_path_factory):
    out3 = tmp_path_factory.mktemp("thesis-fmi3")
    out2 = tmp_path_factory.mktemp("thesis-fmi2")
    return {
        "3": (out3, run_thesis(quadfmi_bin, repo_root, dist, out3, "3")),
        "2": (out2, run_thesis(quadfmi_bin, repo_root, dist, out2, "2")),
    }


@pytest.mark.parametrize("condition", ["ideal", "sr"])
@pytest.mark.parametrize("index", ["IAES", "ISES"])
def test_geometric_beats_pid(reports, condition, index):
    table = reports["3"][1]
    geometric = table[(f"geometric_{condition}", index)]
    pid = table[(f"pid_{condition}", index)]
    assert 0 < geometric < pid, f"{condition}: geometric {index} {geometric} vs PID {pid}"


@pytest.mark.parametrize("controller", ["geometric", "pid"])
@pytest.mark.parametrize("index", ["IAES", "ISES"])
def test_simulated_reality_degrades_both(reports, controller, index):
    table = reports["3"][1]
    assert table[(f"{controller}_sr", index)] > table[(f"{controller}_ideal", index)]


def test_fmi2_and_fmi3_give_the_same_numbers(reports):
    fmi3, fmi2 = reports["3"][1], reports["2"][1]
    assert fmi3.keys() == fmi2.keys()
    assert len(fmi3) == 8 * 19  # the four thesis runs and four geometric runs with an augmentation
    for key, value in fmi3.items():
        assert fmi2[key] == pytest.approx(value, rel=1e-12, abs=1e-15), key


def test_report_links_resolve(reports):
    out = reports["3"][0]
    readme = (out / "README.md").read_text()
    links = re.findall(r"\]\(([^)]+)\)", readme)
    svgs = [l for l in links if l.endswith(".svg")]
    # Seven figures for each of the eight runs (the four thesis runs, four with an augmentation),
    # the flip recovery, and the path and tracking error of each of the two minimum-snap flights
    # (without and with the rotor aerodynamics).
    assert len(set(svgs)) == 8 * 7 + 1 + 2 * 2
    assert {"minsnap_path.svg", "minsnap_error.svg", "minsnap_aero_path.svg", "minsnap_aero_error.svg"} <= set(svgs)
    for link in set(links):
        assert (out / link).is_file(), link
    for svg in set(svgs):
        assert (out / svg).read_text().startswith("<svg"), svg
    assert "{{" not in readme
