"""Pieces every importer shares: the error type, the result type, field readers, arc length."""

from __future__ import annotations

import dataclasses
import json
import math
import pathlib
from typing import Any

import numpy as np

from ..route import Route, parse_route


class ImportFileError(ValueError):
    """A file that is not one of the supported formats, or a malformed one.

    The message names the file and the field: ``"x.path: waypoints[2].anchor: missing 'x'"``.
    """


@dataclasses.dataclass(frozen=True)
class Samples:
    """A reference trajectory or point list read from a file: named float64 columns.

    ``columns`` maps a column name to a 1-D float64 array (all the same length); ``units`` gives
    each column's unit. Index it like a mapping: ``samples["t"]``.
    """

    name: str
    kind: str
    """``"choreo-differential"``, ``"wpilib-trajectory"`` or ``"lemlib-points"``."""
    columns: dict[str, np.ndarray]
    units: dict[str, str]

    def __getitem__(self, column: str) -> np.ndarray:
        try:
            return self.columns[column]
        except KeyError:
            raise KeyError(f"no column {column!r} in {self.name!r}; columns: {list(self.columns)}") from None

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def keys(self):
        return self.columns.keys()


@dataclasses.dataclass(frozen=True)
class ImportedRoute(Route):
    """A route converted from another tool's file: a tread.route.Route plus what the import found.

    ``raw`` is the tread-route document (write it with ``to_route_json``). ``warnings`` lists,
    in words, everything in the file that the route does not carry (and why). ``reference``
    holds trajectories or point lists stored in the file, by path name, for comparison with
    tread's plan. ``metadata`` keeps informational values (editor settings, LemLib speeds).
    """

    format: str = ""
    warnings: tuple[str, ...] = ()
    reference: dict[str, Samples] = dataclasses.field(default_factory=dict)
    metadata: dict[str, Any] = dataclasses.field(default_factory=dict)


def finish(document: dict[str, Any], source: str, fmt: str, warnings: list[str],
           reference: dict[str, Samples] | None = None, metadata: dict[str, Any] | None = None) -> ImportedRoute:
    """Schema-check a converted document through tread.route.parse_route and wrap the result."""
    try:
        route = parse_route(document, source)
    except ValueError as error:  # a converter bug or a value the schema rejects: say which file
        raise ImportFileError(f"{error} (converted from {fmt})") from None
    fields = {f.name: getattr(route, f.name) for f in dataclasses.fields(Route)}
    return ImportedRoute(**fields, format=fmt, warnings=tuple(warnings), reference=dict(reference or {}),
                         metadata=dict(metadata or {}))


def file_name(source: str) -> str:
    """The last component of a file's path (for descriptions written into route files)."""
    return pathlib.PurePath(source).name or source


def where(parts) -> str:
    """A field location like ``waypoints[2].anchor`` from its parts."""
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(top level)"


class Fields:
    """Readers for JSON values that raise ImportFileError naming the file and the field."""

    def __init__(self, source: str):
        self.source = source

    def fail(self, location, message: str):
        loc = location if isinstance(location, str) else where(location)
        raise ImportFileError(f"{self.source}: {loc}: {message}")

    def get(self, obj: Any, key: str, location) -> Any:
        """obj[key]; a missing key (or obj not an object) names the field."""
        if not isinstance(obj, dict):
            self.fail(location, f"must be an object, got {_show(obj)}")
        if key not in obj:
            self.fail(location, f"missing '{key}'")
        return obj[key]

    def number(self, value: Any, location) -> float:
        """A finite JSON number (not a boolean)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(location, f"must be a number, got {_show(value)}")
        if not math.isfinite(value):
            self.fail(location, f"must be finite, got {value}")
        return float(value)

    def field_number(self, obj: Any, key: str, location) -> float:
        return self.number(self.get(obj, key, location), [*_parts(location), key])

    def boolean(self, value: Any, location) -> bool:
        if not isinstance(value, bool):
            self.fail(location, f"must be true or false, got {_show(value)}")
        return value

    def array(self, value: Any, location, min_items: int = 0) -> list:
        if not isinstance(value, list):
            self.fail(location, f"must be a list, got {_show(value)}")
        if len(value) < min_items:
            self.fail(location, f"needs at least {min_items} entries, got {len(value)}")
        return value

    def point(self, value: Any, location) -> tuple[float, float]:
        """A point written as ``{"x": ..., "y": ...}``."""
        if not isinstance(value, dict):
            self.fail(location, f"must be a point {{x, y}}, got {_show(value)}")
        return (self.field_number(value, "x", location), self.field_number(value, "y", location))


def _parts(location) -> list:
    return [location] if isinstance(location, str) else list(location)


def _show(value: Any) -> str:
    text = json.dumps(value) if isinstance(value, (dict, list, str, bool, type(None))) else repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def parse_json(text: str, source: str) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise ImportFileError(f"{source}:{error.lineno}:{error.colno}: invalid JSON: {error.msg}") from None


def wrap_angle(angle: float) -> float:
    """The angle in (-pi, pi] (rad)."""
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


def unique_names(names: list[str]) -> list[str]:
    """Names made unique by appending " (2)", " (3)", ... to repeats; empty names become "path"."""
    seen: dict[str, int] = {}
    result = []
    taken = set()
    for name in names:
        base = name if name.strip() else "path"
        candidate = base
        count = seen.get(base, 1)
        while candidate in taken:
            count += 1
            candidate = f"{base} ({count})"
        seen[base] = count
        taken.add(candidate)
        result.append(candidate)
    return result


# ----------------------------------------------------------------------------------------------
# Arc length along a cubic Bezier chain at a "waypoint-relative position" (segment index + u).
#
# Method: split segment i at u with De Casteljau's algorithm; the first half is itself a cubic
# Bezier, and tread.Path.bezier measures its length (Gauss-Legendre per sampling step, at rounding).
# s(i + u) = knot_s[i] + length(first half). A first half too short for the builder (< 1e-6 m
# between its anchors) or rejected by it is measured by the 16-point Gauss-Legendre rule on
# |B'(t)|, t in [0, u], instead (the error is far below a micrometre there).
# ----------------------------------------------------------------------------------------------

_MIN_BUILDER_CHORD = 1e-5  # m; the Bezier builder needs >= 1e-6 m between anchors


def split_cubic(p: np.ndarray, u: float) -> np.ndarray:
    """The control points (4, 2) of the part t in [0, u] of the cubic with control points p (4, 2)."""
    p01 = p[0] + u * (p[1] - p[0])
    p12 = p[1] + u * (p[2] - p[1])
    p23 = p[2] + u * (p[3] - p[2])
    p012 = p01 + u * (p12 - p01)
    p123 = p12 + u * (p23 - p12)
    return np.array([p[0], p01, p012, p012 + u * (p123 - p012)])


def _gauss_length(p: np.ndarray, u: float) -> float:
    nodes, weights = np.polynomial.legendre.leggauss(16)
    t = 0.5 * u * (nodes + 1.0)
    d = (3 * (1 - t) ** 2)[:, None] * (p[1] - p[0]) + (6 * (1 - t) * t)[:, None] * (p[2] - p[1]) \
        + (3 * t**2)[:, None] * (p[3] - p[2])
    return float(0.5 * u * np.sum(weights * np.hypot(d[:, 0], d[:, 1])))


def partial_segment_length(p: np.ndarray, u: float) -> float:
    """Arc length (m) of the cubic Bezier p (4, 2 control points, m) from t = 0 to t = u in [0, 1]."""
    from .. import _core

    if u <= 0.0:
        return 0.0
    half = split_cubic(np.asarray(p, dtype=float), min(u, 1.0))
    if np.hypot(*(half[3] - half[0])) >= _MIN_BUILDER_CHORD:
        try:
            return float(_core.Path.bezier(half).length)
        except ValueError:
            pass
    return _gauss_length(np.asarray(p, dtype=float), min(u, 1.0))


def bezier_arc_length_at(points: np.ndarray, knot_s, position: float) -> float:
    """Arc length (m) at a waypoint-relative position (segment index + Bezier parameter).

    points: the chain's 3n + 1 control points (m); knot_s: the built path's knot arc lengths.
    The position is clamped to [0, n].
    """
    segments = (len(points) - 1) // 3
    position = min(max(position, 0.0), float(segments))
    index = min(int(math.floor(position)), segments - 1)
    u = position - index
    if u >= 1.0:
        return float(knot_s[index + 1])
    return float(knot_s[index]) + partial_segment_length(points[3 * index: 3 * index + 4], u)
