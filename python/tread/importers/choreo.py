"""Choreo ``.traj`` files (versions 1 to 3: Choreo 2025 and 2026; JSON; meters, radians,
seconds) of a differential drive.

The waypoints become ``quintic`` paths; the optimized samples (t, x, y, heading, vl, vr, ...)
come back as a reference trajectory. Choreo lets a differential robot change direction mid-run
(the wheel speeds change sign together); a path cannot turn back on itself, so the import splits
at every sign change of v = (vl + vr) / 2, at its zero interpolated between samples, with zero
speed on both sides, and marks the backward pieces ``reversed``. Version 3 files store the robot
config the samples were generated with (``trajectory.config``): its limits become the route's.
``tread.importers.load_trajectory`` follows the samples themselves (Trajectory.from_samples).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ._common import Fields, ImportFileError, Samples, file_name, finish, wrap_angle

_REQUIRED = ("t", "x", "y", "heading", "vl", "vr")
_OPTIONAL = ("omega", "al", "ar", "fl", "fr")
_UNITS = {"t": "s", "x": "m", "y": "m", "heading": "rad", "heading_unwrapped": "rad", "vl": "m/s", "vr": "m/s",
          "v": "m/s", "omega": "rad/s", "al": "m/s^2", "ar": "m/s^2", "fl": "N", "fr": "N"}
_SNAP_FRACTION = 0.1  # a waypoint nearer a piece end than this x its other gap is left out
_MIN_KNOT_GAP = 1e-3  # m: knots nearer than this are merged
_STILL_DISTANCE = 1e-9  # m: consecutive samples nearer than this do not move
_MIN_PIECE = 1e-3  # m: a run of one direction shorter than this is speed noise at a stop
_TURN_IN_PLACE = math.radians(1.0)  # rad: a still run turning more than this ends a path
_KNOWN_VERSIONS = (1, 2, 3)


def looks_like(document: Any) -> bool:
    return isinstance(document, dict) and ("trajectory" in document or "sampleType" in document
                                           or ("samples" in document and "waypoints" not in document))


def read_samples(document: dict[str, Any], source: str, name: str) -> Samples:
    """The trajectory samples of a Choreo differential .traj (versions 1 to 3) as float64 columns."""
    fields = Fields(source)
    trajectory = _trajectory(fields, document)
    samples = fields.array(fields.get(trajectory, "samples", "trajectory"), "trajectory.samples", min_items=2)
    present = [k for k in _OPTIONAL if isinstance(samples[0], dict) and k in samples[0]]
    columns = {k: np.empty(len(samples)) for k in (*_REQUIRED, *present)}
    for i, sample in enumerate(samples):
        for key in columns:
            columns[key][i] = fields.field_number(sample, key, ["trajectory", "samples", i])
    if np.any(np.diff(columns["t"]) < 0):
        bad = int(np.argmax(np.diff(columns["t"]) < 0)) + 1
        fields.fail(["trajectory", "samples", bad, "t"], f"times must not decrease, got {columns['t'][bad]} "
                                                         f"after {columns['t'][bad - 1]}")
    raw_heading = columns["heading"]
    ordered = {"t": columns["t"], "x": columns["x"], "y": columns["y"],
               "heading": np.array([wrap_angle(h) for h in raw_heading]),
               "heading_unwrapped": np.unwrap(raw_heading),
               "vl": columns["vl"], "vr": columns["vr"], "v": 0.5 * (columns["vl"] + columns["vr"])}
    ordered.update({k: columns[k] for k in present})
    return Samples(name, "choreo-differential", ordered, {k: _UNITS[k] for k in ordered})


def _trajectory(fields: Fields, document: dict) -> dict:
    if "trajectory" not in document and "samples" in document:
        fields.fail("(top level)", "a Choreo 2024 trajectory (.traj with its samples at the top level, no "
                                   "'version'); tread reads versions 1 to 3: open the project in Choreo 2025 or "
                                   "later, which upgrades it, save, and import the saved .traj")
    trajectory = fields.get(document, "trajectory", "(top level)")
    if not isinstance(trajectory, dict):
        fields.fail("trajectory", f"must be an object, got {type(trajectory).__name__}")
    if trajectory.get("samples") == [] or "samples" not in trajectory:
        fields.fail("trajectory.samples", f"{'empty' if 'samples' in trajectory else 'missing'}: an ungenerated "
                                          f"{version_label(document.get('version'))} trajectory (Choreo has not "
                                          "generated it yet); open it in Choreo, press Generate, save, and import "
                                          "again")
    sample_type = trajectory.get("sampleType")
    if sample_type != "Differential":
        fields.fail("trajectory.sampleType", f"must be \"Differential\" (tread drives differential robots; "
                                             f"regenerate it for a differential drivetrain), got {sample_type!r}")
    return trajectory


def import_choreo(document: dict[str, Any], source: str, stem: str, *, knot_spacing: float | None = None):
    """Convert a parsed Choreo differential trajectory (.traj versions 1 to 3); returns an ImportedRoute.

    knot_spacing: None (default) puts quintic knots at the waypoints only (and where the robot
    reverses). A distance (m, > 0) also adds the trajectory's own sample poses as knots, about
    that far apart along the samples, so the path follows Choreo's optimized curve closely.
    """
    fields = Fields(source)
    if knot_spacing is not None:
        fields.number(knot_spacing, "knot_spacing")
        if knot_spacing <= 0:
            fields.fail("knot_spacing", f"must be > 0 m, got {knot_spacing}")
    warnings: list[str] = []
    version = document.get("version")
    label = version_label(version)
    if version not in _KNOWN_VERSIONS:
        warnings.append(f"version {version!r} is not one tread knows ({list(_KNOWN_VERSIONS)}); read as version 3")
    name = document.get("name") if isinstance(document.get("name"), str) and document.get("name") else stem
    trajectory = _trajectory(fields, document)
    samples = read_samples(document, source, name)
    t, v = samples["t"], samples["v"]

    waypoints, where_wp = _waypoints(fields, document, warnings)
    times = [fields.number(value, ["trajectory", "waypoints", i])
             for i, value in enumerate(fields.array(fields.get(trajectory, "waypoints", "trajectory"),
                                                    "trajectory.waypoints"))]
    if len(times) != len(waypoints):
        fields.fail("trajectory.waypoints", f"needs one time per waypoint of {where_wp} ({len(waypoints)}), "
                                            f"got {len(times)}")
    if len(waypoints) < 2:
        fields.fail(where_wp, f"needs at least 2 waypoints, got {len(waypoints)}")
    if not np.any(v[:-1] + v[1:]):
        fields.fail("trajectory.samples", "the robot never moves (vl + vr is 0 throughout): a turn in place is not "
                                          "a path")
    states = _states_with_crossings(samples)
    # Breaks (end of one piece, start of the next; indices into states): every direction change and
    # turn in place, Choreo's splits, interior stops.
    flips, turns = _direction_breaks(states)
    original = states["sample"]
    splits = [int(s) for s in (trajectory.get("splits") or []) if isinstance(s, (int, float))]
    stop_times = [times[k] for k in _interior_stop_waypoints(document, len(waypoints))]
    extra = [int(np.nonzero(original == s)[0][0]) for s in splits if 0 < s < len(t) - 1]
    extra += [int(np.argmin(np.abs(states["t"] - time))) for time in stop_times]
    last_state = len(states["t"]) - 1
    breaks = sorted({*flips, *turns} | {(b, b) for b in extra if 0 < b < last_state
                                        and not any(e <= b <= s for e, s in [*flips, *turns])})
    pieces, start = [], 0
    for end, next_start in breaks:
        pieces.append((start, end))
        start = next_start
    pieces.append((start, last_state))
    piece_names = [name] if len(pieces) == 1 else [f"{name}_{k + 1}" for k in range(len(pieces))]
    flip_set = {i for pair in [*flips, *turns] for i in pair}
    paths, added_knots = [], 0
    for (first, last), piece_name in zip(pieces, piece_names):
        direction = _piece_direction(states, first, last)
        poses, count = _piece_knots(states, first, last, times, waypoints, knot_spacing)
        added_knots += count
        entry: dict[str, Any] = {"name": piece_name, "builder": "quintic", "waypoints": poses}
        if direction < 0:
            entry["reversed"] = True
        if len(pieces) > 1:
            entry["description"] = (f"t = {states['t'][first]:.5g} s to {states['t'][last]:.5g} s of the samples"
                                    + (", backward" if direction < 0 else ""))
        # A direction change is a stop: zero speed at both sides of it (the samples cross zero there).
        entry["constraints"] = {
            "start_velocity": 0.0 if first in flip_set else abs(float(states["v"][first])),
            "end_velocity": 0.0 if last in flip_set else abs(float(states["v"][last])),
        }
        paths.append(entry)
    inserted = int(np.sum(original < 0))
    if len(pieces) > 1:
        warnings.append(f"split into {len(pieces)} paths where the robot changes direction or stops "
                        f"({len(flips)} direction change(s), {inserted} of them between samples, at the "
                        "interpolated zero of the velocity); each path ends and starts at zero speed at a "
                        "direction change, and backward paths are reversed")
    for end, next_start in turns:
        turn = math.degrees(states["heading"][next_start] - states["heading"][end])
        warnings.append(f"the robot turns in place by {turn:.0f} deg at ({states['x'][end]:.3f}, "
                        f"{states['y'][end]:.3f}) m, t = {states['t'][end]:.4g} s to {states['t'][next_start]:.4g} s: "
                        "a path cannot hold a turn in place, so one path ends there and the next starts after it "
                        "(turn between them, e.g. turn_to_heading)")
    if knot_spacing is not None:
        warnings.append(f"{added_knots} knots added at trajectory samples about {knot_spacing:g} m apart "
                        "(knot_spacing), besides the waypoints")
    _constraint_warnings(document, warnings)
    events = document.get("events") or []
    if events:
        names = [e.get("name") or (e.get("event") or {}).get("name") for e in events if isinstance(e, dict)]
        warnings.append(f"{len(events)} event marker(s) dropped ({', '.join(repr(n) for n in names)}): tread "
                        "routes hold no commands")
    limits = _robot_limits(fields, trajectory, warnings)
    if limits is None:
        warnings.append(f"{label} keeps the robot's limits in the project (.chor), not in the .traj: no speed "
                        f"limits carried; the samples reach |v| = {np.max(np.abs(v)):.3g} m/s (follow the samples "
                        "with tread.importers.load_trajectory, or set limits in the route)")
    document_out: dict[str, Any] = {
        "format": "tread-route", "version": 1,
        "description": f"Imported from {file_name(source)} ({label} differential) by tread.importers.",
        "units": {"length": "m", "angle": "rad"},
        "paths": paths,
    }
    if limits:
        document_out["constraints"] = limits
    return finish(document_out, source, f"{label} differential", warnings, {name: samples},
                  {"sample_count": len(t), "duration": float(t[-1] - t[0]),
                   "pieces": [{"name": n, "t_start": float(states["t"][a]), "t_end": float(states["t"][b]),
                               "first_sample": int(_nearest_original(original, a, +1)),
                               "last_sample": int(_nearest_original(original, b, -1)),
                               "reversed": _piece_direction(states, a, b) < 0}
                              for (a, b), n in zip(pieces, piece_names)]})


def version_label(version: Any) -> str:
    """How a .traj version is named in warnings and descriptions."""
    if version == 1:
        return "Choreo v2025 (version 1)"
    if version == 3:
        return "Choreo 2026 (version 3)"
    return f"Choreo (version {version!r})"


def _states_with_crossings(samples: Samples) -> dict[str, np.ndarray]:
    """The samples (t, x, y, heading, v) with a state of zero speed inserted wherever v changes
    sign between two samples, at the linear zero crossing of v (position and heading interpolated
    alike). ``sample`` holds each state's sample index, -1 for an inserted one."""
    t, x, y, v = samples["t"], samples["x"], samples["y"], samples["v"]
    heading = samples["heading_unwrapped"]
    rows = [(t[0], x[0], y[0], heading[0], v[0], 0)]
    for i in range(1, len(t)):
        if v[i - 1] * v[i] < 0:
            f = v[i - 1] / (v[i - 1] - v[i])
            rows.append((t[i - 1] + f * (t[i] - t[i - 1]), x[i - 1] + f * (x[i] - x[i - 1]),
                         y[i - 1] + f * (y[i] - y[i - 1]), heading[i - 1] + f * (heading[i] - heading[i - 1]),
                         0.0, -1))
        rows.append((t[i], x[i], y[i], heading[i], v[i], i))
    columns = np.array(rows, dtype=float).T
    return {"t": columns[0], "x": columns[1], "y": columns[2], "heading": columns[3], "v": columns[4],
            "sample": columns[5].astype(int)}


def _interval_signs(states: dict[str, np.ndarray]) -> np.ndarray:
    """+1 / -1 per interval between states, 0 where the robot does not move. A run of one sign
    that travels less than _MIN_PIECE (speed noise at a stop) counts as not moving."""
    v = states["v"]
    chords = np.hypot(np.diff(states["x"]), np.diff(states["y"]))
    signs = np.sign(v[:-1] + v[1:]).astype(int)
    signs[chords <= _STILL_DISTANCE] = 0
    start = 0
    while start < len(signs):
        end = start
        while end + 1 < len(signs) and signs[end + 1] == signs[start]:
            end += 1
        if signs[start] != 0 and np.sum(chords[start: end + 1]) < _MIN_PIECE:
            signs[start: end + 1] = 0
        start = end + 1
    return signs


def _direction_breaks(states: dict[str, np.ndarray]):
    """(direction changes, turns in place), each a list of (end of one piece, start of the next).

    A direction change with no still interval between is one state (its speed is 0). Where the
    robot stands still in between (intervals that do not move), the first piece ends where it
    stops and the next starts where it moves again; so does a still run in which the heading turns
    by more than _TURN_IN_PLACE, whatever the directions.
    """
    signs = _interval_signs(states)
    heading = states["heading"]
    flips, turns = [], []
    current, stopped_at = 0, None
    for i, sign in enumerate(signs):
        if sign == 0:
            if stopped_at is None:
                stopped_at = i
            continue
        if current:
            end = i if stopped_at is None else stopped_at
            if sign != current:
                flips.append((end, i))
            elif stopped_at is not None and abs(heading[i] - heading[end]) > _TURN_IN_PLACE:
                turns.append((end, i))
        current, stopped_at = sign, None
    return flips, turns


def _piece_direction(states: dict[str, np.ndarray], first: int, last: int) -> int:
    signs = _interval_signs(states)[first:last]
    moving = signs[signs != 0]
    return int(moving[0]) if moving.size else 1


def _nearest_original(original: np.ndarray, index: int, step: int) -> int:
    while original[index] < 0:
        index += step
    return original[index]


def _piece_knots(states, first: int, last: int, times, waypoints, knot_spacing):
    """(quintic poses, knots added at samples) of one piece: its end states, the waypoints inside it and
    (knot_spacing) sample poses."""
    t, x, y, heading = states["t"], states["x"], states["y"], states["heading"]
    # The sample nearest each waypoint's time (an inserted zero-crossing state is never one).
    at_waypoint = {}
    samples = np.nonzero(states["sample"] >= 0)[0]
    for k, time in enumerate(times):
        at_waypoint[int(samples[np.argmin(np.abs(t[samples] - time))])] = k

    def pose(index):
        k = at_waypoint.get(index)
        own = (x[index], y[index], heading[index])
        return own if k is None else _waypoint_pose(waypoints[k], *own)

    chosen = [(first, pose(first))]
    chosen += [(index, pose(index)) for index in sorted(at_waypoint) if first < index < last]
    chosen.append((last, pose(last)))
    # A waypoint very near a piece end (a reversal just beside it) is left out: a quintic knot a few
    # millimetres from another makes the spline swing wide (its second derivatives scale with the chords).
    kept = [chosen[0]]
    for j in range(1, len(chosen) - 1):
        here = np.array(chosen[j][1][:2])
        gaps = [np.hypot(*(here - np.array(chosen[j - 1][1][:2]))), np.hypot(*(here - np.array(chosen[j + 1][1][:2])))]
        ends = [chosen[j - 1][0] == first, chosen[j + 1][0] == last]
        if any(end and gap < _SNAP_FRACTION * max(gaps) for end, gap in zip(ends, gaps)) or min(gaps) < _MIN_KNOT_GAP:
            continue
        kept.append(chosen[j])
    kept.append(chosen[-1])
    added = 0
    if knot_spacing is not None:
        indices = _with_sample_knots([k for k, _ in kept], x, y, knot_spacing)
        by_index = dict(kept)
        added = sum(1 for i in indices if i not in by_index)
        kept = [(i, by_index.get(i, (x[i], y[i], heading[i]))) for i in indices]
    # A route's quintic headings are the robot's, also on a reversed path (docs/formats.md).
    poses = [[float(px), float(py), wrap_angle(float(h))] for _, (px, py, h) in kept]
    return poses, added


def _robot_limits(fields: Fields, trajectory: dict, warnings: list[str]) -> dict[str, float] | None:
    """Route limits from the robot config a version 3 file stores with its samples (trajectory.config).

    Wheel speed limit = vmax (motor rad/s) / gearing x wheel radius; acceleration limit = the
    lower of 2 tmax gearing / (radius mass) (the torque limit on both sides' wheels) and cof x g.
    """
    config = trajectory.get("config")
    if not isinstance(config, dict):
        return None
    at = ["trajectory", "config"]
    values = {}
    for key in ("gearing", "radius", "vmax", "tmax", "mass", "differentialTrackWidth"):
        raw = fields.get(config, key, at)
        # Numbers in the samples' config; a project-style {"exp", "val"} expression is read by its value.
        value = fields.number(raw.get("val") if isinstance(raw, dict) else raw, [*at, key])
        if value <= 0:
            fields.fail([*at, key], f"must be > 0, got {value}")
        values[key] = value
    wheel_speed = values["vmax"] / values["gearing"] * values["radius"]
    acceleration = 2.0 * values["tmax"] * values["gearing"] / (values["radius"] * values["mass"])
    cof = config.get("cof")
    cof = cof.get("val") if isinstance(cof, dict) else cof
    if isinstance(cof, (int, float)) and not isinstance(cof, bool) and cof > 0:
        acceleration = min(acceleration, float(cof) * 9.80665)
    warnings.append(f"robot limits from trajectory.config: wheel speed {wheel_speed:.4g} m/s (vmax / gearing x "
                    f"radius), acceleration {acceleration:.4g} m/s^2 (torque on both sides, friction), track width "
                    f"{values['differentialTrackWidth']:.4g} m")
    return {"max_velocity": wheel_speed, "max_wheel_speed": wheel_speed, "max_acceleration": acceleration,
            "track_width": values["differentialTrackWidth"]}


def _with_sample_knots(knots: list[int], x: np.ndarray, y: np.ndarray, spacing: float) -> list[int]:
    """knots plus samples between them about spacing apart along the samples (none nearer a knot than spacing / 2)."""
    result = [knots[0]]
    for a, b in zip(knots[:-1], knots[1:]):
        along = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x[a: b + 1]), np.diff(y[a: b + 1])))])
        count = int(round(along[-1] / spacing))
        for j in range(1, count):
            index = a + int(np.argmin(np.abs(along - j * along[-1] / count)))
            if along[index - a] >= spacing / 2 and along[-1] - along[index - a] >= spacing / 2 and index > result[-1]:
                result.append(index)
        result.append(b)
    return result


def _waypoints(fields: Fields, document: dict, warnings: list[str]):
    """The waypoints the samples were generated from: the snapshot's, else the params' values."""
    snapshot = document.get("snapshot")
    params = document.get("params")
    if isinstance(snapshot, dict) and isinstance(snapshot.get("waypoints"), list):
        result = snapshot["waypoints"]
        if isinstance(params, dict) and isinstance(params.get("waypoints"), list):
            values = [[(w.get(k) or {}).get("val") if isinstance(w.get(k), dict) else w.get(k)
                       for k in ("x", "y", "heading")] for w in params["waypoints"] if isinstance(w, dict)]
            if values != [[w.get(k) for k in ("x", "y", "heading")] for w in result if isinstance(w, dict)]:
                warnings.append("params differ from snapshot (edited since the trajectory was generated): used the "
                                "snapshot, which the samples follow")
        where_wp = "snapshot.waypoints"
    elif isinstance(params, dict) and isinstance(params.get("waypoints"), list):
        result = [{k: (w[k]["val"] if isinstance(w.get(k), dict) and "val" in w[k] else w.get(k)) for k in w}
                  for w in params["waypoints"] if isinstance(w, dict)]
        where_wp = "params.waypoints"
    else:
        fields.fail("(top level)", "missing 'snapshot' (or 'params') with a 'waypoints' list")
    for i, w in enumerate(result):
        for key in ("x", "y", "heading"):
            fields.field_number(w, key, [*where_wp.split("."), i])
    return result, where_wp


def _waypoint_pose(waypoint: dict, sample_x: float, sample_y: float, sample_heading: float):
    """(x, y, robot heading): the waypoint's where it is fixed, else the trajectory's."""
    fixed_translation = waypoint.get("fixTranslation", True) is not False
    fixed_heading = waypoint.get("fixHeading", True) is not False
    px, py = (float(waypoint["x"]), float(waypoint["y"])) if fixed_translation else (sample_x, sample_y)
    return px, py, float(waypoint["heading"]) if fixed_heading else sample_heading


def _constraints(document: dict) -> list[dict]:
    snapshot = document.get("snapshot") if isinstance(document.get("snapshot"), dict) else {}
    return [c for c in snapshot.get("constraints") or [] if isinstance(c, dict) and c.get("enabled", True)]


def _interior_stop_waypoints(document: dict, count: int) -> list[int]:
    stops = []
    for c in _constraints(document):
        data = c.get("data") or {}
        where_from = c.get("from")
        if data.get("type") == "StopPoint" and isinstance(where_from, int) and 0 < where_from < count - 1:
            stops.append(where_from)
    return stops


def _constraint_warnings(document: dict, warnings: list[str]) -> None:
    dropped = sorted({(c.get("data") or {}).get("type", "?") for c in _constraints(document)} - {"StopPoint"})
    if dropped:
        warnings.append(f"Choreo constraint(s) {dropped} not carried: the samples obey them; tread re-plans from the "
                        "waypoints and the route's limits")
