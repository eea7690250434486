"""PathPlanner ``.path`` files (JSON; meters, degrees) to tread routes.

Four layouts are read: 2025 (``"version": "2025.0"``), 2024 (``"version": 1.0``), 2023 (no
version key; ``anchorPoint``, ``isStopPoint``, ``markers``) and 2022 (no version key, often
minified, only ``waypoints`` with ``anchorPoint``). See docs/importers.md for the field mapping.
"""

from __future__ import annotations

import json
import math
import pathlib
from typing import Any

import numpy as np

from ._common import Fields, ImportFileError, bezier_arc_length_at, file_name, finish

_LATEST = "2025.0"
_CUSP_REACH = 0.05  # m: a path that turns back by more than _CUSP_TURN within this arc length has a cusp
_CUSP_TURN = math.radians(135.0)
_ANCHOR_CUSP = math.radians(170.0)  # a turn at a waypoint beyond this is a reversal (the builder's limit)
# settings.json key -> (route constraint, what it is)
_DEFAULTS = (("defaultMaxVel", "max_velocity", "m/s"), ("defaultMaxAccel", "max_acceleration", "m/s^2"),
             ("defaultMaxAngVel", "max_angular_velocity", "deg/s"))


def looks_like(document: Any) -> bool:
    """True when a parsed JSON document has PathPlanner's shape (a waypoints list)."""
    return isinstance(document, dict) and "waypoints" in document and "trajectory" not in document


def layout(document: dict[str, Any]) -> str:
    """``"2025"``, ``"2024"``, ``"2023"`` or ``"2022"``: which PathPlanner layout the file uses."""
    version = document.get("version")
    if version is None:
        waypoints = document.get("waypoints")
        waypoints = waypoints if isinstance(waypoints, list) else []  # not a list: import_pathplanner names it
        old_keys = ("isStopPoint", "stopEvent")
        if "markers" in document or any(isinstance(w, dict) and any(k in w for k in old_keys) for w in waypoints):
            return "2023"
        return "2022"
    if isinstance(version, (int, float)) and not isinstance(version, bool) and float(version) == 1.0:
        return "2024"
    return "2025"


def find_settings(file: pathlib.Path | None) -> pathlib.Path | None:
    """The project's settings for a .path file: deploy/pathplanner/settings.json beside the paths
    folder (PathPlanner 2025 and later), else .pathplanner/settings.json in a folder above it (the
    project root, PathPlanner 2024)."""
    if file is None:
        return None
    folder = file.resolve().parent
    candidates = [folder.parent / "settings.json"]
    candidates += [ancestor / ".pathplanner" / "settings.json" for ancestor in list(folder.parents)[:6]]
    return next((c for c in candidates if c.is_file()), None)


def import_pathplanner(document: dict[str, Any], source: str, name: str, *, file: pathlib.Path | None = None):
    """Convert a parsed PathPlanner document; returns an ImportedRoute.

    file: where the .path was read from; with ``useDefaultConstraints: true`` the project's
    settings (deploy/pathplanner/settings.json, beside the paths folder) give the limits.
    """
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
    # A waypoint where the path turns straight back (a cusp drawn for a swerve robot, which drives
    # it without turning) is a reversal for a differential robot: the path is split there and the
    # part after it driven backwards. (The Bezier builder rejects a turn of more than 170 degrees.)
    flagged = {i for i, _ in breaks}
    cusp_count = 0
    for i in range(1, count - 1):
        turn = _anchor_turn(anchors, prevs, nexts, i)
        if i not in flagged and turn is not None and turn > _ANCHOR_CUSP:
            breaks.append((i, True))
            cusp_count += 1
            warnings.append(f"waypoint {i} at ({anchors[i][0]:.3f}, {anchors[i][1]:.3f}) m: the path turns back by "
                            f"{math.degrees(turn):.0f} deg there (a cusp drawn for a swerve robot): split there, "
                            "the part after it driven backwards, stopping at the cusp")
    breaks.sort()
    pieces = []  # (first waypoint, last waypoint, reversed)
    start, direction = 0, path_reversed
    for index, reversal in breaks:
        pieces.append((start, index, direction))
        start, direction = index, (not direction if reversal else direction)
    pieces.append((start, count - 1, direction))

    constraints, zones = _constraints(fields, document, kind, warnings, find_settings(file))
    start_velocity = end_velocity = 0.0
    if kind == "2025" and document.get("idealStartingState") is not None:
        start_velocity = fields.field_number(document["idealStartingState"], "velocity", "idealStartingState")
    if not old and document.get("goalEndState") is not None:
        end_velocity = fields.field_number(document["goalEndState"], "velocity", "goalEndState")
    start_velocity = _within_limit(start_velocity, "idealStartingState.velocity", "start (waypoint 0)",
                                   constraints, zones, 0.0, warnings)
    end_velocity = _within_limit(end_velocity, "goalEndState.velocity", f"end (waypoint {count - 1})",
                                 constraints, zones, float(count - 1), warnings)

    from .. import _core

    markers = event_markers(fields, document, kind, count, warnings)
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
        try:
            built = _core.Path.bezier(np.array(points))
        except ValueError as error:
            raise ImportFileError(f"{source}: path {piece_name!r}: {error}") from None
        _cusp_warnings(built, points, first, piece_name, warnings)
        if zones:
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
        piece_markers = [(name_, bezier_arc_length_at(np.array(points), built.knot_s, position - first))
                         for name_, position in markers if _in_piece(position, first, last, count)]
        if piece_markers:
            entry["markers"] = [{"name": name_, "s": min(max(s, 0.0), built.length)} for name_, s in piece_markers]
        paths.append(entry)

    if breaks:
        reversals = sum(1 for _, r in breaks if r)
        places = f"{len(breaks) - cusp_count} stop point(s)" + (f" and {cusp_count} cusp(s)" if cusp_count else "")
        warnings.append(f"split into {len(pieces)} paths at {places} ({reversals} reversal(s)): a Bezier chain "
                        "cannot turn back, and a stop ends a path at zero speed")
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


def named_commands(command: Any) -> tuple[list[str], bool]:
    """(the named commands of a PathPlanner command tree, in order; whether the tree also holds
    a wait, a path or a sequence of several commands, which firing them together loses)."""
    if not isinstance(command, dict):
        return [], False
    kind, data = command.get("type"), command.get("data")
    data = data if isinstance(data, dict) else {}
    if kind == "named":
        name = data.get("name")
        return ([name] if isinstance(name, str) and name else []), False
    children = data.get("commands") if isinstance(data.get("commands"), list) else []
    names: list[str] = []
    lost = kind in ("wait", "path") or (kind == "sequential" and len(children) > 1)
    for child in children:
        child_names, child_lost = named_commands(child)
        names += child_names
        lost = lost or child_lost
    return names, lost


def event_markers(fields: Fields, document: dict, kind: str, count: int, warnings: list[str]) -> list[tuple[str, float]]:
    """(name, waypoint-relative position) of each event marker: one per named command it runs
    (2024+ ``eventMarkers[].command``), its own name when it runs none (a 2025 event trigger), or
    one per name (2023 ``markers[].names``). Positions are clamped to [0, count - 1]."""
    key = "markers" if kind in ("2022", "2023") else "eventMarkers"
    raw = document.get(key) or []
    found: list[tuple[str, float]] = []
    for i, marker in enumerate(fields.array(raw, key)):
        at = [key, i]
        if not isinstance(marker, dict):
            fields.fail(at, f"must be an object, got {type(marker).__name__}")
        position = fields.field_number(marker, "position" if key == "markers" else "waypointRelativePos", at)
        if key == "markers":
            names = [n for n in fields.array(marker.get("names") or [], [*at, "names"]) if isinstance(n, str) and n]
        else:
            names, lost = named_commands(marker.get("command"))
            label = marker.get("name") if isinstance(marker.get("name"), str) else ""
            if lost:
                warnings.append(f"{key}[{i}] ({label!r}): its command group (with waits, paths or an order) is carried "
                                f"as its named commands {names} fired together at its start")
            if not names and label:
                names = [label]  # an event trigger: the marker's own name
            if marker.get("endWaypointRelativePos") is not None:
                warnings.append(f"{key}[{i}] ({label!r}): a zoned marker (positions {position:g} to "
                                f"{marker['endWaypointRelativePos']:g}): fired once at its start; the zone's end is not "
                                "carried")
        clamped = min(max(position, 0.0), float(count - 1))
        if clamped != position:
            warnings.append(f"{key}[{i}]: position {position:g} clamped to the path [0, {count - 1}]")
        found += [(name, clamped) for name in names]
        if not names:
            warnings.append(f"{key}[{i}]: a marker with no name and no named command: dropped")
    return found


def _in_piece(position: float, first: int, last: int, count: int) -> bool:
    """Whether a marker at a waypoint-relative position goes to the piece first..last (a marker at
    a split waypoint starts the next piece; one at the end stays on the last)."""
    return first <= position < last or (position == last == count - 1)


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


def _positive_limits(values: dict[str, float], where: str, warnings: list[str]) -> dict[str, float]:
    """The limits that are > 0; a zero or negative one would make the route unplannable: dropped, warned."""
    kept = {}
    for target, (key, value) in values.items():
        if value > 0:
            kept[target] = value
        else:
            warnings.append(f"{where}.{key} is {value:g}: a limit must be > 0 (PathPlanner stores 0 as a placeholder); "
                            f"{target} left unset, set it in the route")
    return kept


def _settings_limits(fields: Fields, settings: pathlib.Path, warnings: list[str]) -> dict[str, float]:
    """The default limits of a PathPlanner project's settings.json (m/s, m/s^2, deg/s)."""
    where = str(settings)
    try:
        document = json.loads(settings.read_text(encoding="utf-8-sig"))
    except (OSError, ValueError) as error:
        raise ImportFileError(f"{where}: cannot read PathPlanner project settings: {error}") from None
    if not isinstance(document, dict):
        raise ImportFileError(f"{where}: PathPlanner project settings must be a JSON object")
    found = {target: (key, Fields(where).number(document[key], key))
             for key, target, _ in _DEFAULTS if document.get(key) is not None}
    limits = _positive_limits(found, settings.name, warnings)
    extra = [f"{key} {document[key]}" for key in ("defaultMaxAngAccel", "defaultNominalVoltage") if key in document]
    if extra:
        warnings.append(f"{settings.name}: {', '.join(extra)} not carried (tread has no angular-acceleration or "
                        "voltage limit in a route; set wheel limits instead)")
    shown = ", ".join(f"{key} {document[key]:g} {unit}" for key, target, unit in _DEFAULTS if target in limits)
    warnings.append(f"useDefaultConstraints is true: limits from the project settings {settings.name} "
                    f"({shown or 'none set'}), as PathPlanner does; the placeholder copy in globalConstraints "
                    "was not used")
    return limits


def _constraints(fields: Fields, document: dict, kind: str, warnings: list[str], settings: pathlib.Path | None = None):
    """Route-level constraints (m/s, m/s^2, deg/s) and the constraint zones (low, high, max_velocity)."""
    constraints: dict[str, float] = {}
    zones: list[tuple[float, float, float]] = []
    if kind in ("2022", "2023"):
        found = {target: (key, fields.number(document[key], key))
                 for key, target in (("maxVelocity", "max_velocity"), ("maxAcceleration", "max_acceleration"))
                 if document.get(key) is not None}
        return _positive_limits(found, "(top level)", warnings), zones
    glob = document.get("globalConstraints")
    if glob is not None and not isinstance(glob, dict):
        fields.fail("globalConstraints", f"must be an object, got {type(glob).__name__}")
    if document.get("useDefaultConstraints") is True:
        if settings is not None:
            constraints = _settings_limits(fields, settings, warnings)
        else:
            warnings.append("useDefaultConstraints is true: PathPlanner takes this path's limits from the project "
                            "settings (deploy/pathplanner/settings.json), which is not beside this file's folder; "
                            "the stored globalConstraints are placeholders, so no limits were carried: set them in "
                            "the route, or import the file from its project")
    elif glob is not None and glob.get("unlimited") is True:
        warnings.append("globalConstraints.unlimited is true: no speed or acceleration limits carried")
    elif glob is not None:
        found = {target: (key, fields.field_number(glob, key, "globalConstraints"))
                 for key, target in (("maxVelocity", "max_velocity"), ("maxAcceleration", "max_acceleration"),
                                     ("maxAngularVelocity", "max_angular_velocity"))}
        constraints = _positive_limits(found, "globalConstraints", warnings)
        extra = [f"{key} {glob[key]}" for key in ("maxAngularAcceleration", "nominalVoltage") if key in glob]
        if extra:
            warnings.append(f"globalConstraints: {', '.join(extra)} not carried (tread has no "
                            "angular-acceleration or voltage limit in a route; set wheel limits instead)")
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
        if max_velocity <= 0:
            warnings.append(f"{label}: maxVelocity {max_velocity:g} is not > 0 (a placeholder that would make the "
                            "route unplannable): zone not carried")
            continue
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


def _anchor_turn(anchors, prevs, nexts, i: int) -> float | None:
    """The angle (rad) between the directions the path arrives at and leaves waypoint i, None if undefined."""
    def direction(a, candidates):
        for c in candidates:
            if c is not None and math.hypot(c[0] - a[0], c[1] - a[1]) > 1e-9:
                return (c[0] - a[0], c[1] - a[1])
        return None

    back = direction(anchors[i], [prevs[i], nexts[i - 1], anchors[i - 1]])  # points backwards along the path
    ahead = direction(anchors[i], [nexts[i], prevs[i + 1], anchors[i + 1]])
    if back is None or ahead is None:
        return None
    arriving = (-back[0], -back[1])
    cross = arriving[0] * ahead[1] - arriving[1] * ahead[0]
    dot = arriving[0] * ahead[0] + arriving[1] * ahead[1]
    return abs(math.atan2(cross, dot))


def _within_limit(velocity: float, key: str, place: str, constraints: dict, zones, position: float,
                  warnings: list[str]) -> float:
    """velocity, lowered to the path's speed limit at that end (a zone's there, else the global one), warned."""
    limits = [("the path's maxVelocity", constraints["max_velocity"])] if "max_velocity" in constraints else []
    limits += [(f"the constraint zone over positions [{low:g}, {high:g}]", v) for low, high, v in zones
               if low <= position <= high]
    if velocity < 0:
        warnings.append(f"{key} {velocity:g} m/s is negative at the {place}: used 0")
        return 0.0
    if not limits:
        return velocity
    what, limit = min(limits, key=lambda item: item[1])
    if velocity > limit:
        warnings.append(f"{key} {velocity:g} m/s at the {place} exceeds {what} ({limit:g} m/s): lowered to "
                        f"{limit:g} m/s, which the plan can reach")
        return limit
    return velocity


def _cusp_warnings(built, points, first_waypoint: int, piece_name: str, warnings: list[str]) -> None:
    """Warn where the path turns back on itself within a few centimetres (a cusp drawn for a swerve robot)."""
    s, x, y, heading = (np.asarray(a) for a in (built.s, built.x, built.y, built.heading))
    if len(s) < 3:
        return
    turned = np.unwrap(heading)
    ahead = np.searchsorted(s, s + _CUSP_REACH)
    ahead = np.minimum(ahead, len(s) - 1)
    turn = np.abs(turned[ahead] - turned)
    places = np.nonzero(turn > _CUSP_TURN)[0]
    if places.size == 0:
        return
    # One warning per cusp: the middle of each run of samples that see it.
    runs = np.split(places, np.nonzero(np.diff(places) > 1)[0] + 1)
    knot_s = np.asarray(built.knot_s)
    for run in runs:
        i = int(run[len(run) // 2])
        j = int(ahead[i])
        k = int(np.argmax(np.abs(np.diff(turned[i: j + 1]))) + i) if j > i else i
        segment = int(min(np.searchsorted(knot_s, s[k], side="right") - 1, len(knot_s) - 2))
        warnings.append(f"path {piece_name!r} turns back by {math.degrees(turn[i]):.0f} deg within "
                        f"{_CUSP_REACH * 100:.0f} cm at ({x[k]:.3f}, {y[k]:.3f}) m, s = {s[k]:.3f} m (between waypoints "
                        f"{first_waypoint + segment} and {first_waypoint + segment + 1}): a cusp a swerve robot can "
                        "drive but a differential robot cannot follow at speed; split the path there (reversed "
                        "after it) or smooth the corner")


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
