"""PathPlanner layouts and options beyond the real files: old-format flags, stops, limits."""

import json

import pytest

from tread import importers


def waypoint(x, y, prev, nxt, **extra):
    point = lambda p: None if p is None else {"x": p[0], "y": p[1]}  # noqa: E731
    return {"anchorPoint": point((x, y)), "prevControl": point(prev), "nextControl": point(nxt), **extra}


def old_path(**top):
    """A 2023-layout path along x with a stop point (not a reversal) at x = 2."""
    return {"waypoints": [waypoint(0, 0, None, (1, 0), isReversal=False, isStopPoint=False),
                          waypoint(2, 0, (1.5, 0), (2.5, 0), isReversal=False, isStopPoint=True, velOverride=1.5),
                          waypoint(4, 0, (3, 0), None, isReversal=False, isStopPoint=False)],
            "markers": [], **top}


def load(tmp_path, document, name="p.path"):
    file = tmp_path / name
    file.write_text(json.dumps(document))
    return importers.load(file)


def test_a_2023_stop_point_splits_without_changing_direction(tmp_path):
    result = load(tmp_path, old_path(maxVelocity=2.0, maxAcceleration=1.0))
    assert result.format == "PathPlanner 2023"
    assert [p.name for p in result.paths] == ["p_1", "p_2"] and [p.reversed for p in result.paths] == [False, False]
    assert [p.constraints["end_velocity"] for p in result.paths] == [0.0, 0.0]
    assert result.paths[0].constraints["max_velocity"] == 2.0 and result.paths[1].constraints["max_acceleration"] == 1.0
    lengths = [p.length for p in result.build().values()]
    assert lengths == pytest.approx([2.0, 2.0], rel=1e-12)
    assert any(w.startswith("velOverride dropped at waypoint(s) 1 (1.5 m/s)") for w in result.warnings)
    assert result.raw["paths"][1]["description"] == "waypoints 1 to 2 of 3, after a stop point at waypoint 1"


def test_isreversed_of_the_old_layouts_reverses_the_first_piece(tmp_path):
    document = old_path(isReversed=True)
    document["waypoints"][1]["isReversal"] = True
    document["waypoints"][1]["nextControl"] = {"x": 1.5, "y": 0}  # both handles on one side: a reversal
    document["waypoints"][2] = waypoint(0.5, 0, (1, 0), None, isReversal=False, isStopPoint=False)
    result = load(tmp_path, document)
    assert [p.reversed for p in result.paths] == [True, False]
    first, second = result.build().values()
    assert (first.x[-1], second.x[0], second.x[-1]) == pytest.approx((2.0, 2.0, 0.5), abs=1e-12)


def test_a_2022_layout_has_only_waypoints(tmp_path):
    document = {"waypoints": [waypoint(0, 0, None, (1, 1), holonomicAngle=0, isReversal=False, velOverride=None),
                              waypoint(3, 1, (2, 1), None, holonomicAngle=90, isReversal=False, velOverride=None)]}
    result = load(tmp_path, document)
    assert result.format == "PathPlanner 2022" and len(result.paths) == 1
    assert "constraints" not in result.raw
    assert any(w.startswith("holonomicAngle of each waypoint dropped") for w in result.warnings)


def test_unknown_version_is_read_with_the_2025_layout_and_said(tmp_path):
    document = {"version": "2027.1", "reversed": False,
                "waypoints": [{"anchor": {"x": 0, "y": 0}, "prevControl": None, "nextControl": {"x": 1, "y": 0}},
                              {"anchor": {"x": 2, "y": 0}, "prevControl": {"x": 1, "y": 0}, "nextControl": None}],
                "globalConstraints": {"maxVelocity": 1, "maxAcceleration": 1, "maxAngularVelocity": 90,
                                      "unlimited": True},
                "constraintZones": [{"name": "z", "minWaypointRelativePos": 0.8, "maxWaypointRelativePos": 0.2,
                                     "constraints": {"maxVelocity": 0.5}},
                                    {"name": "free", "minWaypointRelativePos": 0, "maxWaypointRelativePos": 1,
                                     "constraints": {"maxVelocity": 9, "unlimited": True}}]}
    result = load(tmp_path, document)
    assert result.format == "PathPlanner 2027.1"
    assert "version '2027.1' is not one tread knows ('2025.0'); read with the 2025 layout" in result.warnings
    assert "globalConstraints.unlimited is true: no speed or acceleration limits carried" in result.warnings
    assert "constraintZones[0] ('z'): minWaypointRelativePos > maxWaypointRelativePos; swapped" in result.warnings
    assert any(w.startswith("constraintZones[1] ('free'): unlimited zone not carried") for w in result.warnings)
    (zone,) = result.paths[0].constraints["velocity_zones"]
    f = lambda u: 1.5 * u - 1.5 * u**2 + u**3  # noqa: E731  (straight, both controls at the midpoint)
    assert (zone["start"], zone["end"]) == pytest.approx((2 * f(0.2), 2 * f(0.8)), rel=1e-12)
    assert "constraints" not in result.raw
