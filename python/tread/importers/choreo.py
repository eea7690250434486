"""Choreo ``.traj`` files (v2025, JSON; meters, radians, seconds) of a differential drive.

The waypoints become ``quintic`` paths; the optimized samples (t, x, y, heading, vl, vr, ...)
come back as a reference trajectory. Choreo lets a differential robot change direction mid-run
(the wheel speeds change sign together); a path cannot turn back on itself, so the import splits
at every such reversal (a cusp) and marks the backward pieces ``reversed``.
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
_SNAP_FRACTION = 0.1  # a reversal nearer a waypoint than this x its distance to a neighbour is at it
_KNOWN_VERSIONS = (1, 2, 3)


def looks_like(document: Any) -> bool:
    return isinstance(document, dict) and ("trajectory" in document or "sampleType" in document
                                           or ("samples" in document and "waypoints" not in document))


def read_samples(document: dict[str, Any], source: str, name: str) -> Samples:
    """The trajectory samples of a Choreo v2025 differential .traj as float64 columns."""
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
        fields.fail("(top level)", "a Choreo 2024 trajectory (samples at the top level); open and save it "
                                   "with Choreo 2025 first")
    trajectory = fields.get(document, "trajectory", "(top level)")
    if not isinstance(trajectory, dict):
        fields.fail("trajectory", f"must be an object, got {type(trajectory).__name__}")
    sample_type = trajectory.get("sampleType")
    if sample_type != "Differential":
        fields.fail("trajectory.sampleType", f"must be \"Differential\" (tread drives differential robots; "
                                             f"regenerate it for a differential drivetrain), got {sample_type!r}")
    return trajectory


def import_choreo(document: dict[str, Any], source: str, stem: str, *, knot_spacing: float | None = None):
    """Convert a parsed Choreo v2025 differential trajectory; returns an ImportedRoute.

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
    if version not in _KNOWN_VERSIONS:
        warnings.append(f"version {version!r} is not one tread knows ({list(_KNOWN_VERSIONS)}); read as v2025")
    name = document.get("name") if isinstance(document.get("name"), str) and document.get("name") else stem
    trajectory = _trajectory(fields, document)
    samples = read_samples(document, source, name)
    t, x, y, v = samples["t"], samples["x"], samples["y"], samples["v"]
    heading = samples["heading_unwrapped"]

    waypoints, where_wp = _waypoints(fields, document, warnings)
    times = [fields.number(value, ["trajectory", "waypoints", i])
             for i, value in enumerate(fields.array(fields.get(trajectory, "waypoints", "trajectory"),
                                                    "trajectory.waypoints"))]
    if len(times) != len(waypoints):
        fields.fail("trajectory.waypoints", f"needs one time per waypoint of {where_wp} ({len(waypoints)}), "
                                            f"got {len(times)}")
    if len(waypoints) < 2:
        fields.fail(where_wp, f"needs at least 2 waypoints, got {len(waypoints)}")
    waypoint_index = [int(np.argmin(np.abs(t - time))) for time in times]

    direction = np.array(_interval_directions(v) or [])
    if direction.size == 0:
        fields.fail("trajectory.samples", "the robot never moves (vl + vr is 0 throughout): a turn in place is not "
                                          "a path")
    cusps = [i for i in range(1, len(direction)) if direction[i] != direction[i - 1]]
    splits = [int(s) for s in (trajectory.get("splits") or []) if isinstance(s, (int, float))]
    stops = [waypoint_index[k] for k in _interior_stop_waypoints(document, len(waypoints))]
    # Boundaries: sample indices where one path ends and the next begins.
    boundaries = sorted({0, len(t) - 1, *cusps, *[s for s in splits if 0 < s < len(t) - 1], *stops})
    # A reversal close to a waypoint (compared with the waypoint's distance to its neighbours)
    # happens at the waypoint: a quintic knot a few millimetres from another would make the
    # spline swing wide (its second derivatives scale with the chord lengths).
    boundaries = sorted({_snap_to_waypoint(b, waypoint_index, x, y) if b not in (0, len(t) - 1) else b
                         for b in boundaries})
    paths, reference = [], {name: samples}
    pieces = list(zip(boundaries[:-1], boundaries[1:]))
    piece_names = [name] if len(pieces) == 1 else [f"{name}_{k + 1}" for k in range(len(pieces))]
    added = set()
    for (first, last), piece_name in zip(pieces, piece_names):
        backwards = float(np.sum(direction[first:last])) < 0
        knots = [first, *[w for w in waypoint_index if first < w < last], last]
        if knot_spacing is not None:
            knots = _with_sample_knots(knots, x, y, knot_spacing)
        poses = []
        for index in knots:
            if index in waypoint_index:
                k = waypoint_index.index(index)
                px, py, robot_heading = _waypoint_pose(waypoints[k], x[index], y[index], heading[index])
            else:
                px, py, robot_heading = x[index], y[index], heading[index]
                added.add(index)
            # A route's quintic headings are the robot's, also on a reversed path (docs/formats.md).
            poses.append([float(px), float(py), wrap_angle(robot_heading)])
        entry: dict[str, Any] = {"name": piece_name, "builder": "quintic", "waypoints": poses}
        if backwards:
            entry["reversed"] = True
        if len(pieces) > 1:
            entry["description"] = f"samples {first} to {last} (t = {t[first]:.5g} s to {t[last]:.5g} s)"
        entry["constraints"] = {"start_velocity": abs(float(v[first])), "end_velocity": abs(float(v[last]))}
        paths.append(entry)
    if len(pieces) > 1:
        warnings.append(f"split into {len(pieces)} paths where the robot reverses direction or stops "
                        f"({len(cusps)} reversal(s) in the samples); backward pieces are reversed")
    cusp_ends = {i for i in added if i in boundaries}
    if cusp_ends:
        warnings.append(f"{len(cusp_ends)} path end(s) added at reversals between waypoints, at the sample where "
                        "the wheel speeds change sign")
    if knot_spacing is not None:
        warnings.append(f"{len(added - cusp_ends)} knots added at trajectory samples about {knot_spacing:g} m apart "
                        "(knot_spacing), besides the waypoints")
    _constraint_warnings(document, warnings)
    events = document.get("events") or []
    if events:
        names = [e.get("name") or (e.get("event") or {}).get("name") for e in events if isinstance(e, dict)]
        warnings.append(f"{len(events)} event marker(s) dropped ({', '.join(repr(n) for n in names)}): tread "
                        "routes hold no commands")
    warnings.append("Choreo's robot limits live in the project (.chor), not in the .traj: no speed limits "
                    f"carried; the samples reach |v| = {np.max(np.abs(v)):.3g} m/s (see the reference trajectory)")
    document_out = {
        "format": "tread-route", "version": 1,
        "description": f"Imported from {file_name(source)} (Choreo v2025 differential) by tread.importers.",
        "units": {"length": "m", "angle": "rad"},
        "paths": paths,
    }
    return finish(document_out, source, "Choreo v2025 differential", warnings, reference,
                  {"sample_count": len(t), "duration": float(t[-1] - t[0]),
                   "pieces": [{"name": n, "first_sample": a, "last_sample": b}
                              for (a, b), n in zip(pieces, piece_names)]})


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


def _snap_to_waypoint(boundary: int, waypoint_index: list[int], x: np.ndarray, y: np.ndarray) -> int:
    """The waypoint's sample index if the boundary sample lies near that waypoint, else the boundary."""
    if boundary in waypoint_index:
        return boundary
    k = min(range(len(waypoint_index)), key=lambda j: abs(waypoint_index[j] - boundary))
    w = waypoint_index[k]
    neighbours = [waypoint_index[j] for j in (k - 1, k + 1) if 0 <= j < len(waypoint_index)]
    reach = min(math.hypot(x[n] - x[w], y[n] - y[w]) for n in neighbours)
    return w if math.hypot(x[boundary] - x[w], y[boundary] - y[w]) < _SNAP_FRACTION * reach else boundary


def _interval_directions(v: np.ndarray):
    """+1 / -1 per sample interval: the sign of the mean speed, zeros taking a neighbour's sign."""
    signs = np.sign(v[:-1] + v[1:])
    if not np.any(signs):
        return None
    last = signs[np.nonzero(signs)[0][0]]
    result = []
    for s in signs:
        last = s if s != 0 else last
        result.append(int(last))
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
