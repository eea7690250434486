"""Telemetry as CSV: the arrays of ``Follower.telemetry()`` or ``run_closed_loop()`` as text.

Floats are written with ``repr`` (shortest round-trip), so reading the CSV back with numpy gives
the same float64 values; booleans as 0/1. Files are written atomically.
"""

from __future__ import annotations

import io
from typing import Mapping

import numpy as np

from .io import PathLike, atomic_write_text


def telemetry_csv_text(arrays: Mapping[str, np.ndarray]) -> str:
    """CSV text with one column per array (in the mapping's order) and one row per tick."""
    names = list(arrays)
    columns = [np.asarray(arrays[name]) for name in names]
    lengths = {len(c) for c in columns}
    if len(lengths) > 1:
        raise ValueError(f"telemetry arrays must have equal lengths, got {sorted(lengths)}")
    out = io.StringIO()
    out.write(",".join(names) + "\n")
    as_text = []
    for column in columns:
        if column.dtype == np.bool_:
            as_text.append(["1" if v else "0" for v in column.tolist()])
        else:
            as_text.append([repr(v) for v in column.tolist()])
    for row in zip(*as_text):
        out.write(",".join(row) + "\n")
    return out.getvalue()


def write_telemetry_csv(arrays: Mapping[str, np.ndarray], path: PathLike):
    """Write arrays as CSV to path atomically (temporary file, then rename); returns the path."""
    return atomic_write_text(path, telemetry_csv_text(arrays))
