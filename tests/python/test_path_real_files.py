"""The Bezier builder takes the control points of real PathPlanner and path.jerryio files as they
are stored (a minimal reader here; the full importers live elsewhere)."""

import json

import numpy as np
import pytest

import tread


@pytest.fixture(scope="module")
def real():
    from conftest import REAL

    folder = REAL
    if not folder.exists():
        pytest.fail(f"real path files not found at {folder}")
    return folder


def pathplanner_waypoints(document):
    waypoints = []
    for w in document["waypoints"]:
        anchor = w.get("anchor") or w["anchorPoint"]
        point = lambda p: None if p is None else (p["x"], p["y"])  # noqa: E731
        waypoints.append((point(anchor), point(w["prevControl"]), point(w["nextControl"]), w.get("isReversal", False)))
    return waypoints


def split_at_reversals(waypoints):
    """PathPlanner's reversal anchors end one path and start the next (the robot backs up)."""
    pieces, current = [], []
    for i, (anchor, prev, nxt, reversal) in enumerate(waypoints):
        current.append(tread.BezierWaypoint(anchor, prev, nxt))
        if reversal and 0 < i < len(waypoints) - 1:
            pieces.append(current)
            current = [tread.BezierWaypoint(anchor, None, nxt)]
    pieces.append(current)
    return pieces


def test_every_pathplanner_file_builds_and_passes_through_its_anchors(real):
    files = sorted((real / "pathplanner").glob("*.path"))
    assert len(files) == 8
    for file in files:
        for piece in split_at_reversals(pathplanner_waypoints(json.loads(file.read_text()))):
            path = tread.Path.bezier(piece)
            assert len(path.knot_s) == len(piece), file.name
            for waypoint, s in zip(piece, path.knot_s):
                at = path.sample(s)
                assert np.hypot(at.x - waypoint.anchor.x, at.y - waypoint.anchor.y) < 1e-4, file.name
            assert np.all(np.isfinite(path.curvature))


def test_an_unsplit_pathplanner_reversal_is_rejected(real):
    document = json.loads((real / "pathplanner" / "frc3015-2023-3Loading.path").read_text())
    waypoints = [tread.BezierWaypoint(a, p, n) for a, p, n, _ in pathplanner_waypoints(document)]
    with pytest.raises(ValueError, match=r"^heading change at an anchor must be <= 170 degrees \(split a reversal into two paths\), got 180 "):
        tread.Path.bezier(waypoints)


def jerryio_paths(text):
    document = json.loads(text.split("#PATH.JERRYIO-DATA", 1)[1])
    meters_per_unit = document["gc"]["uol"] / 100.0  # uol: centimeters per file unit (2.54: inches)
    for p in document["paths"]:
        flat = []
        for segment in p["segments"]:
            controls = [np.array([c["x"], c["y"]]) * meters_per_unit for c in segment["controls"]]
            if not flat:
                flat.append(controls[0])
            if len(controls) == 4:
                flat.extend(controls[1:])
            else:  # a linear segment: controls at the thirds
                a, b = controls
                flat.extend([a + (b - a) / 3, a + 2 * (b - a) / 3, b])
        yield p["name"], np.array(flat)


def drop_zero_length_segments(flat):
    keep = [flat[0]]
    for i in range(0, len(flat) - 1, 3):
        if np.ptp(flat[i : i + 4], axis=0).max() > 0.0:
            keep.extend(flat[i + 1 : i + 4])
    return np.array(keep)


def test_every_jerryio_path_builds(real):
    built = 0
    for file in sorted((real / "jerryio").glob("*.txt")):
        for name, raw in jerryio_paths(file.read_text()):
            flat = drop_zero_length_segments(raw)
            if len(flat) != len(raw):
                # One real path holds a segment of four identical points: a duplicate waypoint.
                with pytest.raises(ValueError, match=r"^distance to the previous waypoint must be >= 1e-06 m, got 0 \(waypoint 2\)$"):
                    tread.Path.bezier(raw)
            path = tread.Path.bezier(flat)
            assert len(path.knot_s) == (len(flat) - 1) // 3 + 1, (file.name, name)
            assert (path.x[0], path.y[0]) == pytest.approx(tuple(flat[0]))
            assert (path.x[-1], path.y[-1]) == pytest.approx(tuple(flat[-1]), abs=1e-9)
            built += 1
    assert built >= 40
