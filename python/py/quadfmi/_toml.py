"""Writing the system file's TOML (Python reads TOML with ``tomllib`` but cannot write it)."""

from __future__ import annotations

import json
import math
import re
from typing import Any

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def key(k: str) -> str:
    """A TOML key: bare when it can be, else quoted."""
    return k if _BARE_KEY.match(k) else json.dumps(k)


def value(v: Any) -> str:
    """A TOML value: bool, int, float (shortest repr that reads back the same), str, list."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value(x) for x in v) + "]"
    if hasattr(v, "tolist"):  # numpy arrays and scalars
        return value(v.tolist())
    raise TypeError(f"{v!r} cannot be written to a system file")
