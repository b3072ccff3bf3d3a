"""The recorded rows of a run: the time, and one numpy array per recorded variable."""

from __future__ import annotations

import html as html_module
import os
import re
import tempfile
import warnings
import webbrowser
from pathlib import Path
from typing import Any

import numpy as np

_ELEMENT = re.compile(r"^(?P<base>.+)\[(?P<index>[0-9, ]+)\]$")


class Result:
    """The rows of a run, as arrays.

    ``result["plant.x[2]"]`` is one column (shape ``(n,)``); ``result["plant.x"]`` gathers the
    elements of a vector or matrix (shape ``(n, 3)``, ``(n, 3, 3)`` for ``plant.R``).
    ``columns`` lists the recorded columns in order, ``summary`` says how the run went.
    """

    def __init__(self, columns: list[str], rows: np.ndarray, summary: dict[str, Any] | None = None):
        self.columns = list(columns)
        self._rows = rows
        self.summary = summary
        self._index = {name: i + 1 for i, name in enumerate(self.columns)}
        self._groups: dict[str, tuple[list[int], tuple[int, ...]]] | None = None

    @property
    def time(self) -> np.ndarray:
        """The times of the rows."""
        return self._rows[:, 0]

    @property
    def values(self) -> np.ndarray:
        """Every row as one array of shape ``(n, 1 + len(columns))``, time first."""
        return self._rows

    def __len__(self) -> int:
        return self._rows.shape[0]

    def __contains__(self, name: str) -> bool:
        return name in self._index or name in self._vector_groups()

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        i = self._index.get(name)
        if i is not None:
            return self._rows[:, i]
        group = self._vector_groups().get(name)
        if group is None:
            raise KeyError(f"'{name}' is not recorded (columns: {', '.join(self.columns[:8])}"
                           f"{', ...' if len(self.columns) > 8 else ''})")
        positions, shape = group
        return self._rows[:, positions].reshape((len(self), *shape))

    def names(self) -> list[str]:
        """The recorded variables: each vector or matrix once, by its name."""
        seen: dict[str, None] = {}
        groups = self._vector_groups()
        for column in self.columns:
            m = _ELEMENT.match(column)
            seen[m["base"] if m and m["base"] in groups else column] = None
        return list(seen)

    def _vector_groups(self) -> dict[str, tuple[list[int], tuple[int, ...]]]:
        if self._groups is None:
            found: dict[str, list[tuple[tuple[int, ...], int]]] = {}
            for column, i in self._index.items():
                m = _ELEMENT.match(column)
                if m:
                    index = tuple(int(k) for k in m["index"].split(","))
                    found.setdefault(m["base"], []).append((index, i))
            self._groups = {}
            for base, elements in found.items():
                shape = tuple(max(ix[d] for ix, _ in elements) for d in range(len(elements[0][0])))
                if int(np.prod(shape)) != len(elements) or any(len(ix) != len(shape) for ix, _ in elements):
                    continue  # not a whole vector or matrix: its columns stay apart
                ordered = sorted(elements)
                self._groups[base] = ([i for _, i in ordered], shape)
        return self._groups

    def to_structured(self) -> np.ndarray:
        """A structured array with a field per column and ``time`` first, as fmpy returns."""
        names = ["time", *self.columns]
        dtype = np.dtype({"names": names, "formats": [np.float64] * len(names)})
        return np.ascontiguousarray(self._rows).view(dtype).reshape(len(self))

    def to_pandas(self):
        """A ``pandas.DataFrame`` with a ``time`` column and a column per recorded element."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Result.to_pandas() needs pandas (pip install pandas)") from e
        return pd.DataFrame(self._rows, columns=["time", *self.columns])

    def to_html(self, title: str = "quadfmi result") -> str:
        """The rows as one self-contained HTML page: a 3D replay of every vehicle (an instance
        with ``x[1..3]``) beside linked plots; it opens offline (``quadfmi view``)."""
        from . import _native

        html, messages = _native.view_html(title, self.columns, np.ascontiguousarray(self._rows, dtype=np.float64))
        for message in messages:
            warnings.warn(f"{title}: {message}", stacklevel=3)
        return html

    def view(self, path: str | os.PathLike[str] | None = None, *, open_browser: bool = True,
             title: str = "quadfmi result") -> Path:
        """Writes the page of :meth:`to_html` to ``path`` (default: a new file in the temporary
        folder) and opens it in the default browser; returns its path."""
        html = self.to_html(title)
        if path is None:
            fd, name = tempfile.mkstemp(prefix="quadfmi-view-", suffix=".html")
            os.close(fd)
            path = name
        out = Path(path)
        out.write_text(html, encoding="utf-8")
        if open_browser:
            webbrowser.open(out.resolve().as_uri())
        return out

    def _repr_html_(self) -> str:
        # In a notebook the page lives in its own frame, its scripts apart from the notebook's.
        page = self.to_html()
        return (f'<iframe srcdoc="{html_module.escape(page, quote=True)}" sandbox="allow-scripts" '
                'style="width: 100%; height: 900px; border: 0"></iframe>')

    def __repr__(self) -> str:
        end = f", t = {self.time[0]:g}..{self.time[-1]:g}" if len(self) else ""
        return f"<quadfmi.Result: {len(self)} rows, {len(self.columns)} columns{end}>"
