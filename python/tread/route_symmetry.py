"""Alliance symmetry for whole routes: ``Route.mirrored(field)`` and ``Route.flipped(field)``.

The geometry is the core's (``tread.Pose2.mirrored`` / ``flipped`` with a ``tread.FieldSize``,
include/tread/geometry/field.hpp, eq. S1 and S2 of docs/routines.md); this module only carries
the route file's units across and applies the map to every place a route holds one:

- waypoints (poses), control points and smoothed points (points);
- the routine's targets: move_to_point / turn_to_point points, move_to_pose poses, and the
  headings of turn_to_heading, swing_to_heading and drive_distance; ``start``;
- under ``mirrored`` (a reflection, which reverses the sense of rotation) a swing's held
  ``side`` and a turn's ``direction`` (clockwise, counter_clockwise) swap; ``flipped`` (a
  rotation) keeps them.

Arc lengths and times are kept by both maps (isometries), so velocity zones, markers, distances,
waits and constraints are unchanged. The result is a new Route read from the mapped document
(the original is not changed), so ``to_route_json``-style writing, planning and exporting work on
it as on any route.
"""

from __future__ import annotations

import copy
from typing import Any

from . import _core

_POINT_STEPS = ("move_to_point", "turn_to_point")
_HEADING_STEPS = ("turn_to_heading", "swing_to_heading", "drive_distance")
_SWAP = {"left": "right", "right": "left", "clockwise": "counter_clockwise", "counter_clockwise": "clockwise"}
KINDS = ("mirrored", "flipped")


class _Map:
    """One symmetry in the file's units: SI in, the core's map, file units out."""

    def __init__(self, kind: str, field: "_core.FieldSize", to_m: float, to_rad: float):
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        if not isinstance(field, _core.FieldSize):
            raise TypeError(f"field must be a tread.FieldSize, got {type(field).__name__}")
        self.kind, self.field, self.to_m, self.to_rad = kind, field, to_m, to_rad
        self.reflects = kind == "mirrored"

    def pose(self, x: float, y: float, heading: float) -> list[float]:
        p = getattr(_core.Pose2(x * self.to_m, y * self.to_m, heading * self.to_rad), self.kind)(self.field)
        return [p.x / self.to_m, p.y / self.to_m, p.heading / self.to_rad]

    def point(self, x: float, y: float) -> list[float]:
        return self.pose(x, y, 0.0)[:2]

    def heading(self, heading: float) -> float:
        return self.pose(0.0, 0.0, heading)[2]

    def steps(self, steps: list[dict[str, Any]]) -> None:
        for step in steps:
            kind = step["step"]
            if kind in _POINT_STEPS:
                step["x"], step["y"] = self.point(step["x"], step["y"])
            elif kind == "move_to_pose":
                step["x"], step["y"], step["heading"] = self.pose(step["x"], step["y"], step["heading"])
            elif kind in _HEADING_STEPS and "heading" in step:
                step["heading"] = self.heading(step["heading"])
            if self.reflects:
                for key in ("side", "direction"):
                    if key in step:
                        step[key] = _SWAP.get(step[key], step[key])
            for branch in step.get("branches", []) if kind == "parallel" else []:
                self.steps(branch)


def mapped_document(document: dict[str, Any], kind: str, field: "_core.FieldSize", to_m: float,
                    to_rad: float) -> dict[str, Any]:
    """A copy of a (validated) route document on the other alliance's side: kind "mirrored" or
    "flipped" (docs/formats.md, "Alliance symmetry"); values stay in the document's units."""
    symmetry = _Map(kind, field, to_m, to_rad)
    out = copy.deepcopy(document)
    for path in out["paths"]:
        if "waypoints" in path:
            path["waypoints"] = [symmetry.pose(*pose) for pose in path["waypoints"]]
        for key in ("control_points", "points"):
            if key in path:
                path[key] = [symmetry.point(*point) for point in path[key]]
    if "start" in out:
        out["start"] = symmetry.pose(*out["start"])
    symmetry.steps(out.get("routine", []))
    return out
