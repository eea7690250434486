"""PathPlanner ``.path`` files (JSON; meters, degrees) to tread routes.

Four layouts are read: 2025 (``"version": "2025.0"``), 2024 (``"version": 1.0``), 2023 (no
version key; ``anchorPoint``, ``isStopPoint``, ``markers``) and 2022 (no version key, often
minified, only ``waypoints`` with ``anchorPoint``). See docs/importers.md for the field mapping.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._common import Fields, ImportFileError, bezier_arc_length_at, file_name, finish

_LATEST = "2025.0"


def looks_like(document: Any) -> bool:
    """True when a parsed JSON document has PathPlanner's shape (a waypoints list)."""
    return isinstance(document, dict) and "waypoints" in document and "trajectory" not in document


def layout(document: dict[str, Any]) -> str:
    """``"2025"``, ``"2024"``, ``"2023"`` or ``"2022"``: which PathPlanner layout the file uses."""
    version = document.get("version")
    if version is None:
        waypoints = document.get("waypoints") or [{}]
        old_keys = ("isStopPoint", "stopEvent")
        if "markers" in document or any(isinstance(w, dict) and any(k in w for k in old_keys) for w in waypoints):
            return "2023"
        return "2022"
    if isinstance(version, (int, float)) and not isinstance(version, bool) and float(version) == 1.0:
        return "2024"
    return "2025"


def import_pathplanner(document: dict[str, Any], source: str, name: str):
    """Convert a parsed PathPlanner document; returns an ImportedRoute."""
    fields = Fields(source)
    kind = layout(document)
    warnings: list[str] = []
    version = document.get("version")
    if kind == "2025" and str(version) != _LATEST:
        warnings.append(f"version {version!r} is not one tread knows ({_LATEST!r}); read with the 2025 layout")
    label = {"2025": f"PathPlanner {version}", "2024": "PathPlanner 2024 (version 1.0)",
             "2023": "PathPlanner 2023", "2022": "PathPlanner 2022"}[kind]
    old = kind in ("2022", "2023")
    anchor_key = "anchorPoint" if old else "anchor"

    raw_waypoints = fields.array(fields.get(document, "waypoints", "(top level)"), "waypoints", min_items=2)
    count = len(raw_waypoints)
    anchors, prevs, nexts = [], [], []
    for i, w in enumerate(raw_waypoints):
        at = ["waypoints", i]
        if not isinstance(w, dict):
            fields.fail(at, f"must be an object, got {type(w).__name__}")
        anchors.append(fields.point(fields.get(w, anchor_key, at), [*at, anchor_key]))
        prevs.append(_control(fields, w, "prevControl", at, required=i > 0))
        nexts.append(_control(fields, w, "nextControl", at, required=i < count - 1))

    # Stops and reversals (2022/2023 only) end one tread path and start the next: a Bezier chain
    # cannot turn back on itself, and a stop needs zero speed at that anchor.
    path_reversed = _flag(fields, document, "reversed" if not old else "isReversed", [])
    breaks = []  # (waypoint index, is a reversal)
    if old:
        for i, w in enumerate(raw_waypoints[1:-1], start=1):
            reversal = _flag(fields, w, "isReversal", ["waypoints", i])
            stop = _flag(fields, w, "isStopPoint", ["waypoints", i])
            if reversal or stop:
                breaks.append((i, reversal))
    pieces = []  # (first waypoint, last waypoint, reversed)
    start, direction = 0, path_reversed
    for index, reversal in breaks:
        pieces.append((start, index, direction))
        start, direction = index, (not direction if reversal else direction)
    pieces.append((start, count - 1, direction))

    constraints, zones = _constraints(fields, document, kind, warnings)
    start_velocity = end_velocity = 0.0
    if kind == "2025" and document.get("idealStartingState") is not None:
        start_velocity = fields.field_number(document["idealStartingState"], "velocity", "idealStartingState")
    if not old and document.get("goalEndState") is not None:
        end_velocity = fields.field_number(document["goalEndState"], "velocity", "goalEndState")

    from .. import _core

    paths = []
    for number, (first, last, piece_reversed) in enumerate(pieces):
        points = [anchors[first]]
        for i in range(first, last):
            points += [nexts[i], prevs[i + 1], anchors[i + 1]]
        piece_name = name if len(pieces) == 1 else f"{name}_{number + 1}"
        entry: dict[str, Any] = {"name": piece_name, "builder": "bezier",
                                 "control_points": [list(p) for p in points]}
        if piece_reversed:
            entry["reversed"] = True
        if len(pieces) > 1:
            why = "a reversal" if number and breaks[number - 1][1] else "a stop point"
            entry["description"] = (f"waypoints {first} to {last} of {count}"
                                    + (f", after {why} at waypoint {first}" if number else ""))
        path_constraints: dict[str, Any] = {
            "start_velocity": start_velocity if number == 0 else 0.0,
            "end_velocity": end_velocity if number == len(pieces) - 1 else 0.0,
        }
        if zones:
            try:
                built = _core.Path.bezier(np.array(points))
            except ValueError as error:
                raise ImportFileError(f"{source}: path {piece_name!r}: {error}") from None
            piece_zones = []
            for zone_index, (low, high, max_velocity) in enumerate(zones):
                low_c, high_c = max(low, first), min(high, last)
                if high_c <= low_c:
                    continue
                piece_zones.append({
                    "start": bezier_arc_length_at(np.array(points), built.knot_s, low_c - first),
                    "end": bezier_arc_length_at(np.array(points), built.knot_s, high_c - first),
                    "max_velocity": max_velocity,
                })
            if piece_zones:
                path_constraints["velocity_zones"] = piece_zones
        entry["constraints"] = path_constraints
        paths.append(entry)

    if breaks:
        reversals = sum(1 for _, r in breaks if r)
        warnings.append(f"split into {len(pieces)} paths at {len(breaks)} stop point(s) ({reversals} reversal(s)): "
                        "a Bezier chain cannot turn back, and a stop ends a path at zero speed")
    _dropped(document, kind, warnings)

    document_out: dict[str, Any] = {
        "format": "tread-route", "version": 1,
        "description": f"Imported from {file_name(source)} ({label}) by tread.importers.",
        "units": {"length": "m", "angle": "deg"},
        "paths": paths,
    }
    if constraints:
        document_out["constraints"] = constraints
    metadata = {key: document[key] for key in ("folder", "useDefaultConstraints") if key in document}
    linked = {i: w.get("linkedName") for i, w in enumerate(raw_waypoints) if isinstance(w, dict) and w.get("linkedName")}
    if linked:
        metadata["linked_names"] = linked
    return finish(document_out, source, label, warnings, metadata=metadata)


def _control(fields: Fields, waypoint: dict, key: str, at, required: bool):
    value = waypoint.get(key)
    if value is None:
        if required:
            which = "first" if key == "prevControl" else "last"
            fields.fail([*at, key], f"must be a point {{x, y}} (only the {which} waypoint's may be null), got null")
        return None
    return fields.point(value, [*at, key])


def _flag(fields: Fields, obj: dict, key: str, at: list) -> bool:
    value = obj.get(key)
    if value is None:
        return False
    return fields.boolean(value, [*at, key])


def _constraints(fields: Fields, document: dict, kind: str, warnings: list[str]):
    """Route-level constraints (m/s, m/s^2, deg/s) and the constraint zones (low, high, max_velocity)."""
    constraints: dict[str, float] = {}
    zones: list[tuple[float, float, float]] = []
    if kind in ("2022", "2023"):
        for key, target in (("maxVelocity", "max_velocity"), ("maxAcceleration", "max_acceleration")):
            if document.get(key) is not None:
                constraints[target] = fields.number(document[key], key)
        return constraints, zones
    glob = document.get("globalConstraints")
    if glob is None:
        return constraints, zones
    if not isinstance(glob, dict):
        fields.fail("globalConstraints", f"must be an object, got {type(glob).__name__}")
    if glob.get("unlimited") is True:
        warnings.append("globalConstraints.unlimited is true: no speed or acceleration limits carried")
    else:
        for key, target in (("maxVelocity", "max_velocity"), ("maxAcceleration", "max_acceleration"),
                            ("maxAngularVelocity", "max_angular_velocity")):
            constraints[target] = fields.field_number(glob, key, "globalConstraints")
        extra = [f"{key} {glob[key]}" for key in ("maxAngularAcceleration", "nominalVoltage") if key in glob]
        if extra:
            warnings.append(f"globalConstraints: {', '.join(extra)} not carried (tread has no "
                            "angular-acceleration or voltage limit in a route; set wheel limits instead)")
    if document.get("useDefaultConstraints") is True:
        warnings.append("useDefaultConstraints is true: PathPlanner takes this path's limits from the project "
                        "settings; the copy stored in globalConstraints was used")
    raw_zones = document.get("constraintZones") or []
    for i, zone in enumerate(fields.array(raw_zones, "constraintZones")):
        at = ["constraintZones", i]
        low = fields.field_number(zone, "minWaypointRelativePos", at)
        high = fields.field_number(zone, "maxWaypointRelativePos", at)
        inner = fields.get(zone, "constraints", at)
        if not isinstance(inner, dict):
            fields.fail([*at, "constraints"], f"must be an object, got {type(inner).__name__}")
        label = f"constraintZones[{i}] ({zone.get('name', '')!r})"
        if inner.get("unlimited") is True:
            warnings.append(f"{label}: unlimited zone not carried (tread zones only lower the speed limit)")
            continue
        max_velocity = fields.field_number(inner, "maxVelocity", [*at, "constraints"])
        if high < low:
            low, high = high, low
            warnings.append(f"{label}: minWaypointRelativePos > maxWaypointRelativePos; swapped")
        last = len(document["waypoints"]) - 1
        if low < 0 or high > last:
            warnings.append(f"{label}: positions [{low}, {high}] clamped to the path [0, {last}]")
        differing = [f"{key} {inner[key]}" for key in ("maxAcceleration", "maxAngularVelocity", "maxAngularAcceleration")
                     if key in inner and isinstance(glob, dict) and inner[key] != glob.get(key)]
        if differing:
            warnings.append(f"{label}: only maxVelocity is carried as a velocity zone; {', '.join(differing)} dropped")
        zones.append((low, high, max_velocity))
    return constraints, zones


def _dropped(document: dict, kind: str, warnings: list[str]) -> None:
    """Warnings for what a differential-drive route does not carry."""
    def count(key):
        value = document.get(key)
        return len(value) if isinstance(value, list) else 0

    if count("rotationTargets"):
        warnings.append(f"{count('rotationTargets')} rotationTargets dropped: holonomic rotation, not applicable "
                        "to a differential drive (its heading follows the path)")
    if count("pointTowardsZones"):
        warnings.append(f"{count('pointTowardsZones')} pointTowardsZones dropped: holonomic rotation, not applicable "
                        "to a differential drive")
    for key in ("eventMarkers", "markers"):
        if count(key):
            names = [m.get("name") or ",".join(m.get("names") or []) for m in document[key] if isinstance(m, dict)]
            warnings.append(f"{count(key)} {key} dropped ({', '.join(repr(n) for n in names)}): tread routes hold "
                            "geometry and limits, not commands")
    rotations = [key for key in ("goalEndState", "idealStartingState")
                 if isinstance(document.get(key), dict) and document[key].get("rotation") is not None]
    if rotations:
        warnings.append(f"{' and '.join(rotations)} rotation dropped: holonomic rotation, not applicable "
                        "to a differential drive")
    waypoints = document["waypoints"]
    if kind in ("2022", "2023") and any(isinstance(w, dict) and w.get("holonomicAngle") is not None for w in waypoints):
        warnings.append("holonomicAngle of each waypoint dropped: holonomic rotation, not applicable to a "
                        "differential drive")
    overrides = [(i, w["velOverride"]) for i, w in enumerate(waypoints) if isinstance(w, dict) and w.get("velOverride") is not None]
    if overrides:
        warnings.append("velOverride dropped at waypoint(s) " + ", ".join(f"{i} ({v} m/s)" for i, v in overrides)
                        + ": a speed at a single point is not a tread constraint; add a velocity zone by hand")
    events = [i for i, w in enumerate(waypoints) if isinstance(w, dict) and isinstance(w.get("stopEvent"), dict)
              and w["stopEvent"].get("names")]
    if events:
        warnings.append(f"stopEvent commands at waypoint(s) {events} dropped: tread routes hold no commands")
