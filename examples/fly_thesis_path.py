"""Flies the thesis' path (Table 5.1, geometric controller, simulated reality) from Python,
once with the thesis' vehicle and once 30 % heavier, prints the largest position errors and
plots both paths when matplotlib is installed.

    make fmus && make python
    .venv/bin/python examples/fly_thesis_path.py
"""

from pathlib import Path

import numpy as np

import quadfmi

SYSTEM = Path(__file__).resolve().parents[1] / "scenarios" / "geometric_sr.toml"

system = quadfmi.System.load(SYSTEM)
nominal = quadfmi.run(system)
plant_fmu = system.base_dir / system.instances["plant"]["fmu"]
mass = float(next(v["start"] for v in quadfmi.inspect(plant_fmu) if v["name"] == "m"))
heavy = quadfmi.run(system, start={"plant.m": 1.3 * mass}, progress=True)

for label, result in (("thesis vehicle", nominal), ("30 % heavier", heavy)):
    error = result["plant.x"] - result["ref.xd"]
    print(f"{label:15}: largest |x - xd| per axis {np.abs(error).max(axis=0).round(3)} m, "
          f"{result.summary['wall_time'] * 1e3:.0f} ms for {result.summary['end_time']:.0f} s of flight")

try:
    import matplotlib.pyplot as plt
except ImportError:
    print("(install matplotlib to see the paths)")
else:
    axes = plt.figure().add_subplot(projection="3d")
    axes.plot(*(nominal["ref.xd"] * [1, 1, -1]).T, "k--", label="reference")
    for label, result in (("thesis vehicle", nominal), ("30 % heavier", heavy)):
        axes.plot(*(result["plant.x"] * [1, 1, -1]).T, label=label)
    axes.set_xlabel("x (m)"), axes.set_ylabel("y (m)"), axes.set_zlabel("height (m)")
    axes.legend()
    plt.show()
