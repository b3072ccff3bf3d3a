"""The wheel of the Python package, as a cluster's workers or a container image install it:
built by `python/wheel.sh` (what `make wheel` runs), installed by pip into a folder outside the
checkout, it declares what pip needs, imports from that folder and runs a system exactly as
`quadfmi run` does."""

import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np

from test_python_package import CLOSED_LOOP, REPO, quadfmi_run

RUN = """
import sys, numpy as np, quadfmi
result = quadfmi.run(sys.argv[1], stop=2.0)
np.save(sys.argv[2], result.values)
print(quadfmi.__file__)
print(",".join(["time", *result.columns]))
"""


def build_wheel(out: Path) -> Path:
    # Reuses the release build of `make python` (tests/run.sh builds it before pytest).
    subprocess.run(["bash", str(REPO / "python" / "wheel.sh"), str(out), sys.executable], check=True)
    wheels = list(out.glob("quadfmi-*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]


def test_the_wheel_installed_outside_the_checkout_runs_like_the_command_line(quadfmi_bin, dist, tmp_path):
    wheel = build_wheel(tmp_path / "wheels")
    # One wheel for every CPython from 3.11 on, for glibc Linux on x86-64.
    name, version, python_tag, abi_tag, platform_tag = wheel.stem.split("-")
    assert (name, python_tag, abi_tag) == ("quadfmi", "cp311", "abi3")
    assert platform_tag.startswith("manylinux_") and platform_tag.endswith("_x86_64"), platform_tag
    with zipfile.ZipFile(wheel) as z:
        files = set(z.namelist())
        metadata = z.read(f"quadfmi-{version}.dist-info/METADATA").decode()
    assert {"quadfmi/_native.abi3.so", "quadfmi/__init__.py", "quadfmi/__init__.pyi", "quadfmi/py.typed"} <= files
    assert "Requires-Dist: numpy>=2" in metadata
    assert "MIT OR Apache-2.0" in metadata

    site = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-index",
                    "--target", str(site), str(wheel)], check=True)
    saved = tmp_path / "values.npy"
    # From a folder outside the checkout, with the installed copy first on the path (ahead of
    # the checkout's editable install in this environment).
    done = subprocess.run([sys.executable, "-c", RUN, str(CLOSED_LOOP), str(saved)], cwd=tmp_path,
                          env={"PYTHONPATH": str(site), "PATH": "/usr/bin:/bin"},
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    imported_from, header = done.stdout.split()
    assert Path(imported_from).is_relative_to(site), imported_from

    expected_header, expected = quadfmi_run(quadfmi_bin, CLOSED_LOOP, tmp_path, "--stop", "2")
    assert header.split(",") == expected_header
    assert np.array_equal(np.load(saved), expected)
