"""Parameter studies (see ``study/README.md`` for the study file): all cases on this machine,
or chunks of cases as tasks of a Dask cluster, gathered into the same table bit for bit."""

from __future__ import annotations

import csv
import functools
import io
import os
import sys
from pathlib import Path
from typing import Any

from . import _native


# A worker process of a study: Python without site packages loads the native module from its
# file and serves the cases a pool sends it. Importing the package instead (numpy with it) took
# 0.25 s against 0.04 s per worker, a tenth of a chunk of 50 cases.
_WORKER = """
import importlib.util, sys
spec = importlib.util.spec_from_file_location("quadfmi._native", sys.argv[1])
native = importlib.util.module_from_spec(spec)
spec.loader.exec_module(native)
native.NativeStudy.load(sys.argv[2]).serve(float(sys.argv[3]) if sys.argv[3] else None)
"""


def _worker_command(path: str, timeout: float | None) -> list[str]:
    """The command line of a worker process serving the study at ``path``."""
    return [sys.executable, "-S", "-c", _WORKER, _native.__file__, path, "" if timeout is None else repr(timeout)]


@functools.lru_cache(maxsize=8)
def _loaded(path: str):
    """The study at ``path``, loaded once per process (a Dask worker runs many chunks of it)."""
    return _native.NativeStudy.load(path)


def run_chunk(cases: list[int], path: str, timeout: float | None = None, processes: bool = True) -> list[str]:
    """Runs ``cases`` of the study at ``path`` here: the body of one Dask task. In a worker
    process by default, so that a crashing FMU costs its case, not the task. Returns the rows
    as lines of the results table."""
    worker = _worker_command(path, timeout) if processes else None
    return _loaded(path).run_cases(list(cases), 1, worker, timeout)


class StudyResult:
    """The results table of a study: a row per case (``case``, the factors, the metrics,
    ``status``, ``message``, ``wall_time``)."""

    def __init__(self, csv_text: str, csv_without_wall_time: str, out: Path | None):
        self.csv = csv_text
        self.csv_without_wall_time = csv_without_wall_time
        self.out = out

    @property
    def rows(self) -> list[dict[str, str]]:
        """The rows as dicts of the CSV's texts."""
        return list(csv.DictReader(io.StringIO(self.csv)))

    def failed(self) -> list[dict[str, str]]:
        """The rows of cases that did not finish well (failed, timed out or left a limit)."""
        return [r for r in self.rows if r["status"] != "ok"]

    def to_pandas(self):
        """The table as a ``pandas.DataFrame``."""
        import pandas as pd

        return pd.read_csv(io.StringIO(self.csv))

    def __len__(self) -> int:
        return self.csv.count("\n") - 1

    def __repr__(self) -> str:
        return f"<quadfmi.StudyResult: {len(self)} cases, {len(self.failed())} not ok>"


class Study:
    """A parameter study read from its file::

        study = quadfmi.Study("scenarios/sr_study.toml")
        table = study.run()                                   # this machine
        table = study.run(client=dask_client, chunk_size=50)  # a Dask cluster
        table.to_pandas()

    Case ``i`` always gets the same parameters and the same row, whatever runs it.
    """

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path).resolve()
        self._native = _native.NativeStudy.load(os.fspath(self.path))

    @property
    def case_count(self) -> int:
        return self._native.case_count

    def run(self, *, client: Any = None, cases: "range | list[int] | None" = None, chunk_size: int = 50,
            workers: int | None = None, processes: bool = True, timeout: float | None = None,
            out: str | os.PathLike | None = None, retries: int = 2) -> StudyResult:
        """Runs the study's cases (all, or ``cases``) and returns the table; with ``out``
        also writes ``results.csv``, ``results.parquet``, ``summary.md`` and the figures there.

        Without ``client``: on ``workers`` worker processes of this machine (default: one per
        core), or threads with ``processes=False``. With a ``dask.distributed`` client: chunks
        of ``chunk_size`` cases, each one task run in a worker process on a Dask worker,
        retried ``retries`` times if its worker is lost. A case that fails, crashes or exceeds
        ``timeout`` seconds is a row with its status and message either way.
        """
        path = os.fspath(self.path)
        chosen = list(range(self.case_count) if cases is None else cases)
        if client is None:
            n = workers or os.cpu_count() or 1
            worker = _worker_command(path, timeout) if processes else None
            lines = self._native.run_cases(chosen, n, worker, timeout)
        else:
            if chunk_size < 1:
                raise ValueError(f"chunk_size {chunk_size} must be at least 1")
            chunks = [chosen[i:i + chunk_size] for i in range(0, len(chosen), chunk_size)]
            futures = client.map(run_chunk, chunks, path=path, timeout=timeout, processes=processes, pure=False,
                                 retries=retries)
            lines = [line for chunk in client.gather(futures) for line in chunk]
        table, without_wall_time = self._native.table(lines, None if out is None else os.fspath(out))
        return StudyResult(table, without_wall_time, None if out is None else Path(out))

    def __repr__(self) -> str:
        return f"<quadfmi.Study {self.path}: {self.case_count} cases>"
