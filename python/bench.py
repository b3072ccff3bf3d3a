"""Speed of the Python package, measured side by side in one run:

1. the 30 s closed loop (tests/systems/closed_loop.toml) through `quadfmi.run()` against the same
   run through the Rust API (`quadfmi-system`'s `time_run` example, rows into memory), and
   against the independent fmpy master of the tests (tests/python/fmpy_master.py);
2. two runs in two Python threads at once against the same two runs one after the other
   (the GIL is released for the whole run);
3. the cost of one call into a unit written in Python (the closed loop with the Reference FMU
   replaced by a Python hover reference at 50 Hz and at 1 kHz);
4. with `--study`: cases per second of the thesis' SR study (30 s flights, 100 seeds of each
   controller) on 1 and 2 local worker processes and on a Dask LocalCluster of 2 worker
   processes in chunks of 50 cases, and Dask's cost per case against the local workers.

    .venv/bin/python python/bench.py [--repeat 20] [--study]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np

import quadfmi

REPO = Path(__file__).resolve().parents[1]
CLOSED_LOOP = REPO / "tests" / "systems" / "closed_loop.toml"


def timed(f, repeat: int) -> list[float]:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return times


def rust_api(repeat: int) -> list[float]:
    done = subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "quadfmi-system", "--example", "time_run", "--",
                           str(CLOSED_LOOP), str(repeat)], cwd=REPO, capture_output=True, text=True, check=True)
    return [float(line) for line in done.stdout.split()]


class Hover(quadfmi.Unit):
    outputs = {"xd": 3, "vd": 3, "ad": 3, "jd": 3, "sd": 3, "b1d": 3, "db1d": 3, "d2b1d": 3, "yawd": ()}

    def __init__(self):
        self.values = {name: np.zeros(3) for name in self.outputs}
        self.values["b1d"] = np.array([1.0, 0.0, 0.0])
        self.values["yawd"] = 0.0

    def start(self, t, inputs):
        return self.values

    def step(self, t, dt, inputs):
        return self.values


def with_python_reference(period: float) -> quadfmi.System:
    system = quadfmi.System.load(CLOSED_LOOP)
    del system.instances["ref"]
    system.add("ref", Hover(), period=period)
    return system


def with_fmu_reference(period: float) -> quadfmi.System:
    system = quadfmi.System.load(CLOSED_LOOP)
    system.instances["ref"] = {"fmu": system.instances["ref"]["fmu"], "period": period,
                               "start": {"trajectory": "hover"}}
    return system


def study_bench(tmp: Path) -> None:
    text = (REPO / "scenarios" / "sr_study.toml").read_text()
    text = text.replace("to = 20 }", "to = 100 }").replace("keep_series = [0, 20]", "")
    text = text.replace('system = ["geometric_sr.toml", "pid_sr.toml"]',
                        f'system = ["{REPO}/scenarios/geometric_sr.toml", "{REPO}/scenarios/pid_sr.toml"]')
    path = tmp / "sr_study_200.toml"
    path.write_text(text)
    study = quadfmi.Study(path)
    n = study.case_count
    study.run(cases=range(4), workers=2)
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        # Every Dask worker imports the package and loads the study before the timed runs.
        study.run(client=client, cases=range(8), chunk_size=1)
        # Taking turns, so that each meets the same state of the machine; the best of three.
        times: dict[str, list[float]] = {"1 local worker": [], "2 local workers": [], "Dask, 2 workers": []}
        for _ in range(3):
            times["1 local worker"] += timed(lambda: study.run(workers=1), 1)
            times["2 local workers"] += timed(lambda: study.run(workers=2), 1)
            times["Dask, 2 workers"] += timed(lambda: study.run(client=client, chunk_size=50), 1)
    best = {k: min(v) for k, v in times.items()}
    for k, t in best.items():
        print(f"SR study, {n} cases of 30 s, {k}: {n / t:.1f} cases/s (best of 3)")
    print(f"2 local workers against 1: {best['1 local worker'] / best['2 local workers']:.2f}x")
    extra = best["Dask, 2 workers"] - best["2 local workers"]
    print(f"Dask in chunks of 50 against 2 local workers: {extra / n * 1e3:+.2f} ms per case "
          f"({extra / best['2 local workers'] * 100:+.1f} %)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=20)
    parser.add_argument("--study", action="store_true", help="also time the SR study locally and on Dask")
    args = parser.parse_args()
    if args.study:
        import tempfile

        with tempfile.TemporaryDirectory() as tmp:
            study_bench(Path(tmp))
    n = args.repeat
    system = quadfmi.System.load(CLOSED_LOOP)
    for _ in range(3):
        quadfmi.run(system)

    # 1. run() against the Rust API and fmpy, taking turns so that both meet the same machine.
    python, rust = [], []
    for _ in range(5):
        rust += rust_api(max(1, n // 5))
        python += timed(lambda: quadfmi.run(system), max(1, n // 5))
    sys.path.insert(0, str(REPO / "tests" / "python"))
    from fmpy_master import run_system

    fmpy_time = timed(lambda: run_system(CLOSED_LOOP), 1)[0]
    py_med, rust_med = statistics.median(python), statistics.median(rust)
    print(f"30 s closed loop: quadfmi.run() median {py_med * 1e3:.2f} ms (min {min(python) * 1e3:.2f}), "
          f"Rust API median {rust_med * 1e3:.2f} ms (min {min(rust) * 1e3:.2f}): ratio {py_med / rust_med:.3f} "
          f"(min {min(python) / min(rust):.3f})")
    print(f"fmpy master: {fmpy_time:.2f} s, {fmpy_time / py_med:.0f}x the time of quadfmi.run()")

    # 2. Two threads at once against one after the other.
    def two_in_sequence():
        quadfmi.run(system)
        quadfmi.run(system)

    def two_in_threads():
        threads = [threading.Thread(target=quadfmi.run, args=(system,)) for _ in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    sequence, parallel = [], []
    for _ in range(n):
        sequence += timed(two_in_sequence, 1)
        parallel += timed(two_in_threads, 1)
    ratio = statistics.median(parallel) / statistics.median(sequence)
    print(f"two runs: in two threads median {statistics.median(parallel) * 1e3:.2f} ms, one after the other "
          f"{statistics.median(sequence) * 1e3:.2f} ms: ratio {ratio:.2f} (of the fastest: "
          f"{min(parallel) / min(sequence):.2f})")

    # 3. A unit written in Python: the extra time per call, against the Reference FMU.
    for period in (0.02, 0.001):
        calls = round(30.0 / period)
        fmu_sys, py_sys = with_fmu_reference(period), with_python_reference(period)
        assert np.array_equal(quadfmi.run(fmu_sys).values, quadfmi.run(py_sys).values)
        fmu_t = statistics.median(timed(lambda: quadfmi.run(fmu_sys), max(3, n // 4)))
        py_t = statistics.median(timed(lambda: quadfmi.run(py_sys), max(3, n // 4)))
        print(f"Python reference at {1 / period:.0f} Hz: {py_t * 1e3:.1f} ms against {fmu_t * 1e3:.1f} ms with the FMU:"
              f" {(py_t - fmu_t) / calls * 1e6:.1f} us more per step call ({calls} calls)")


if __name__ == "__main__":
    main()
