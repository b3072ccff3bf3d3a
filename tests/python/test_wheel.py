"""The wheel as a user installs it: `pip install` into a clean virtual environment outside the
checkout gives the Python package, the `quadfmi` command and the twelve FMUs with the thesis'
scenarios, every binary linked for glibc 2.17, and flies exactly as the checkout does.

`tests/run.sh` builds the wheel (`python/wheel.sh`, what `make wheel` runs) into dist/python
before pytest. The sdist's own wheel is checked only with QUADFMI_TEST_SDIST=1 (a full release
build of its own, about ten minutes here)."""

import os
import re
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest

from test_python_package import CLOSED_LOOP, REPO, quadfmi_run, read_csv

WHEELHOUSE = Path(os.environ.get("QUADFMI_WHEELHOUSE", REPO / "dist" / "python"))
VERSION = tomllib.loads((REPO / "Cargo.toml").read_text())["workspace"]["package"]["version"]
MODELS = ["GeometricController", "PidController", "QuadrotorPlant", "Reference"]
FMU_FILES = sorted(f"{m}-{flavour}.fmu" for m in MODELS for flavour in ("fmi2", "fmi3", "fmi3-scalar"))
THESIS_SCENARIOS = ["geometric_ideal.toml", "geometric_sr.toml", "pid_ideal.toml", "pid_sr.toml", "sr_study.toml"]
NUMPY = f"numpy=={np.__version__}"


def the_wheel() -> Path:
    wheels = sorted(WHEELHOUSE.glob("quadfmi-*.whl"))
    assert len(wheels) == 1, f"one wheel expected in {WHEELHOUSE} (make wheel), found {wheels}"
    return wheels[0]


class Installed:
    """A clean virtual environment with the wheel, and a home folder outside the checkout."""

    def __init__(self, root: Path, wheel: Path):
        self.root = root
        self.venv = root / "venv"
        subprocess.run([sys.executable, "-m", "venv", str(self.venv)], check=True)
        subprocess.run([str(self.python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                        str(wheel), NUMPY], check=True)
        self.share = self.venv / "share" / "quadfmi"

    @property
    def python(self) -> Path:
        return self.venv / "bin" / "python"

    @property
    def env(self) -> dict[str, str]:
        # Nothing of the checkout, of cargo or of the test environment.
        return {"PATH": f"{self.venv / 'bin'}:/usr/bin:/bin", "HOME": str(self.root), "LANG": "C.UTF-8"}

    def run(self, *args, **kwargs) -> subprocess.CompletedProcess:
        done = subprocess.run([str(a) for a in args], cwd=kwargs.pop("cwd", self.root), env=self.env,
                              capture_output=True, text=True, **kwargs)
        assert done.returncode == 0, f"{args}: {done.stderr}"
        return done


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Installed:
    return Installed(tmp_path_factory.mktemp("user"), the_wheel())


def glibc_versions(binary: Path) -> set[tuple[int, ...]]:
    dump = subprocess.run(["objdump", "-T", str(binary)], capture_output=True, text=True, check=True).stdout
    return {tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)\)?\s", dump)}


def test_the_wheel_carries_the_package_the_command_the_fmus_and_the_scenarios():
    wheel = the_wheel()
    name, version, python_tag, abi_tag, platform_tag = wheel.stem.split("-")
    assert (name, version, python_tag, abi_tag) == ("quadfmi", VERSION, "cp311", "abi3")
    # manylinux2014: glibc 2.17 on x86-64.
    assert "manylinux_2_17_x86_64" in platform_tag.split("."), platform_tag
    data = f"quadfmi-{VERSION}.data"
    with zipfile.ZipFile(wheel) as z:
        files = set(z.namelist())
        metadata = z.read(f"quadfmi-{VERSION}.dist-info/METADATA").decode()
    assert {"quadfmi/_native.abi3.so", "quadfmi/__init__.py", "quadfmi/fmus.py", "quadfmi/py.typed",
            f"{data}/scripts/quadfmi"} <= files
    assert {f"{data}/data/share/quadfmi/dist/{f}" for f in FMU_FILES} <= files
    assert {f"{data}/data/share/quadfmi/scenarios/{f}" for f in THESIS_SCENARIOS} <= files
    assert {f"quadfmi-{VERSION}.dist-info/licenses/LICENSE-MIT",
            f"quadfmi-{VERSION}.dist-info/licenses/LICENSE-APACHE"} <= files
    # Metadata as a package index shows it: the README as the description, links, classifiers.
    head, _, description = metadata.partition("\n\n")
    assert "Description-Content-Type: text/markdown" in head
    assert description.startswith("# quadfmi: geometric control of quadrotors")
    assert "Requires-Dist: numpy>=2" in head and "License-Expression: MIT OR Apache-2.0" in head
    assert "Project-URL: Changelog, CHANGELOG.md" in head
    assert "Classifier: Programming Language :: Rust" in head and "Keywords: FMI" in head


def test_no_shipped_binary_needs_a_glibc_above_2_17(installed, tmp_path):
    binaries = [installed.venv / "bin" / "quadfmi",
                *installed.venv.glob("lib/python3*/site-packages/quadfmi/_native.abi3.so")]
    for fmu in sorted((installed.share / "dist").glob("*.fmu")):
        with zipfile.ZipFile(fmu) as z:
            for member in z.namelist():
                if member.endswith(".so"):
                    binaries.append(Path(z.extract(member, tmp_path / fmu.stem)))
    assert len(binaries) == 2 + len(FMU_FILES)
    for binary in binaries:
        versions = glibc_versions(binary)
        assert versions, f"{binary}: no glibc symbols read"
        assert max(versions) <= (2, 17), f"{binary} needs GLIBC_{'.'.join(map(str, max(versions)))}"


def test_one_version_for_the_command_the_package_and_the_crates(installed):
    assert installed.run("quadfmi", "--version").stdout.strip() == f"quadfmi {VERSION}"
    shown = installed.run(installed.python, "-c", "import quadfmi; print(quadfmi.__version__)").stdout.strip()
    assert shown == VERSION


def test_a_shipped_scenario_runs_as_the_checkout_runs_it(installed, quadfmi_bin, tmp_path):
    scenario = installed.share / "scenarios" / "geometric_sr.toml"
    assert scenario.read_bytes() == (REPO / "scenarios" / "geometric_sr.toml").read_bytes()
    out = installed.root / "sr.csv"
    installed.run("quadfmi", "run", scenario, "-o", out, "--stop", "5", "--quiet")
    header, values = read_csv(out)
    # The checkout's build, against the checkout's dist/: the same numbers bit for bit.
    expected_header, expected = quadfmi_run(quadfmi_bin, REPO / "scenarios" / "geometric_sr.toml",
                                            tmp_path, "--stop", "5")
    assert header == expected_header
    assert np.array_equal(values, expected)


def test_the_thesis_from_the_installed_command_and_from_python_equals_the_checkouts(
        installed, quadfmi_bin, tmp_path):
    installed.run("quadfmi", "thesis", "--out", installed.root / "report", "--quiet")
    installed.run(installed.python, "-c",
                  "import quadfmi, sys; quadfmi.thesis(report=sys.argv[1])", installed.root / "report-py")
    subprocess.run([str(quadfmi_bin), "thesis", "--out", str(tmp_path / "report"), "--quiet"],
                   cwd=REPO, check=True, capture_output=True)
    expected = (tmp_path / "report" / "table52.csv").read_bytes()
    assert expected.count(b"\n") > 10
    assert (installed.root / "report" / "table52.csv").read_bytes() == expected
    assert (installed.root / "report-py" / "table52.csv").read_bytes() == expected
    assert (installed.root / "report-py" / "README.md").is_file()


def shipped_closed_loop(folder: Path) -> Path:
    """tests/systems/closed_loop.toml with its FMUs named as shipped FMUs, somewhere else."""
    text = re.sub(r'fmu = "[^"]*/([A-Za-z]+-fmi[23]\.fmu)"', r'fmu = "quadfmi:\1"', CLOSED_LOOP.read_text())
    assert text.count('"quadfmi:') == 3, text
    system = folder / "shipped_loop.toml"
    system.write_text(text)
    return system


RUN = """
import sys, numpy as np, quadfmi
result = quadfmi.run(sys.argv[1], stop=2.0)
np.save(sys.argv[2], result.values)
print(",".join(["time", *result.columns]))
"""


def test_a_system_naming_shipped_fmus_runs_from_python_and_the_command(installed, quadfmi_bin, tmp_path):
    system = shipped_closed_loop(installed.root)
    saved = installed.root / "values.npy"
    header = installed.run(installed.python, "-c", RUN, system, saved).stdout.strip()
    installed.run("quadfmi", "run", system, "-o", installed.root / "loop.csv", "--stop", "2", "--quiet")
    expected_header, expected = quadfmi_run(quadfmi_bin, CLOSED_LOOP, tmp_path, "--stop", "2")
    assert header.split(",") == expected_header
    assert np.array_equal(np.load(saved), expected)
    command_header, command_values = read_csv(installed.root / "loop.csv")
    assert command_header == expected_header and np.array_equal(command_values, expected)


def test_a_missing_shipped_fmu_is_named_with_the_folders_searched(installed):
    system = installed.root / "missing.toml"
    system.write_text('[master]\nstop = 1.0\n[instances.p]\nfmu = "quadfmi:NoSuch-fmi3.fmu"\n')
    done = subprocess.run(["quadfmi", "run", str(system)], cwd=installed.root, env=installed.env,
                          capture_output=True, text=True)
    assert done.returncode != 0
    assert "NoSuch-fmi3.fmu" in done.stderr and str(installed.share / "dist") in done.stderr, done.stderr
    assert "missing.toml:4: instance 'p'" in done.stderr, done.stderr


def _plant_flight(fmu: Path):
    return fmpy.simulate_fmu(str(fmu), stop_time=2.0, output_interval=1e-3, output=["x", "v", "Omega"],
                             start_values={"rotor_speed_cmd": [520.0, 530.0, 515.0, 525.0],
                                           "wind_enable": True, "W20": 7.7, "wind_gain": 10.0, "seed": 7})


def test_fmpy_simulates_a_shipped_fmu_by_the_path_the_package_gives(installed):
    shown = installed.run(installed.python, "-c",
                          "import quadfmi; print(quadfmi.fmus.path('QuadrotorPlant', fmi=3)); "
                          "print(quadfmi.fmus.names())").stdout.split("\n")
    path = Path(shown[0])
    assert path == installed.share / "dist" / "QuadrotorPlant-fmi3.fmu"
    assert shown[1] == str(MODELS)
    # Against the checkout's own build of the plant (dist/, this machine's glibc).
    ours, checkout = _plant_flight(path), _plant_flight(REPO / "dist" / "QuadrotorPlant-fmi3.fmu")
    assert np.max(np.abs(ours["x"])) > 0.01, "the flight should move"
    for name in ("time", "x", "v", "Omega"):
        assert np.array_equal(ours[name], checkout[name]), name


def test_the_fmus_command_copies_the_shipped_fmus(installed):
    listing = installed.run("quadfmi", "fmus").stdout.split()
    assert Path(listing[0]) == installed.share / "dist" and listing[1:] == FMU_FILES
    out = installed.root / "my-fmus"
    installed.run("quadfmi", "fmus", "--out", out)
    assert sorted(p.name for p in out.iterdir()) == FMU_FILES
    for f in FMU_FILES:
        assert (out / f).read_bytes() == (installed.share / "dist" / f).read_bytes(), f


def test_cargo_install_puts_the_same_command_on_path(installed, tmp_path):
    root = tmp_path / "cargo-root"
    subprocess.run(["cargo", "install", "--quiet", "--locked", "--offline", "--path", str(REPO / "cli"),
                    "--root", str(root), "--target-dir", os.environ.get("CARGO_TARGET_DIR", str(REPO / "target"))],
                   check=True)
    binary = root / "bin" / "quadfmi"
    assert subprocess.run([str(binary), "--version"], capture_output=True, text=True,
                          check=True).stdout.strip() == f"quadfmi {VERSION}"
    scenario = installed.share / "scenarios" / "geometric_sr.toml"
    subprocess.run([str(binary), "run", str(scenario), "-o", str(tmp_path / "cargo.csv"), "--stop", "5",
                    "--quiet"], check=True)
    installed.run("quadfmi", "run", scenario, "-o", installed.root / "wheel.csv", "--stop", "5", "--quiet")
    assert (tmp_path / "cargo.csv").read_bytes() == (installed.root / "wheel.csv").read_bytes()


@pytest.mark.skipif(os.environ.get("QUADFMI_TEST_SDIST") != "1",
                    reason="a release build of its own; run with QUADFMI_TEST_SDIST=1 (see README)")
def test_the_sdist_builds_a_wheel_that_runs_like_the_shipped_one(tmp_path, quadfmi_bin):
    subprocess.run([sys.executable, "-m", "build", "--sdist", "--no-isolation", "--outdir", str(tmp_path),
                    str(REPO)], check=True, capture_output=True)
    (sdist,) = tmp_path.glob("quadfmi-*.tar.gz")
    wheels = tmp_path / "wheels"
    # Its own target folder: nothing of the checkout's build is reused.
    env = {**os.environ, "CARGO_TARGET_DIR": str(tmp_path / "target")}
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
                    "--wheel-dir", str(wheels), str(sdist)], check=True, env=env)
    (wheel,) = wheels.glob("quadfmi-*.whl")
    user = Installed(tmp_path / "user", wheel)
    assert user.run("quadfmi", "--version").stdout.strip() == f"quadfmi {VERSION}"
    with zipfile.ZipFile(wheel) as built, zipfile.ZipFile(the_wheel()) as shipped:
        assert sorted(built.namelist()) == sorted(shipped.namelist())
    scenario = user.share / "scenarios" / "geometric_sr.toml"
    user.run("quadfmi", "run", scenario, "-o", user.root / "sr.csv", "--stop", "5", "--quiet")
    _, expected = quadfmi_run(quadfmi_bin, REPO / "scenarios" / "geometric_sr.toml", tmp_path, "--stop", "5")
    assert np.array_equal(read_csv(user.root / "sr.csv")[1], expected)
