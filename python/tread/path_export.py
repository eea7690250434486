"""Path samples as CSV or JSON text (SI units: meters, radians)."""

from __future__ import annotations

import io
import json

import numpy as np

COLUMNS = ("s", "x", "y", "heading", "curvature", "dcurvature")


def path_to_csv(path) -> str:
    """One row per stored sample: s, x, y (m), heading (rad), curvature (1/m), dcurvature (1/m^2)."""
    table = np.column_stack([getattr(path, name) for name in COLUMNS])
    buffer = io.StringIO()
    buffer.write(",".join(COLUMNS) + "\n")
    np.savetxt(buffer, table, delimiter=",", fmt="%.10g")
    return buffer.getvalue()


def path_to_json(path, name: str = "") -> str:
    """The samples as a JSON object of arrays, with the format name, version and units."""
    document = {
        "format": "tread-path-samples",
        "version": 1,
        "name": name,
        "units": {"length": "m", "angle": "rad"},
        "reversed": bool(path.reversed),
        "length": float(path.length),
        "knot_s": [float(v) for v in path.knot_s],
    }
    document.update({column: [float(v) for v in getattr(path, column)] for column in COLUMNS})
    return json.dumps(document, separators=(",", ":"))
