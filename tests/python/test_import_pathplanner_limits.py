"""PathPlanner limits that point elsewhere (useDefaultConstraints, placeholder zeros) and the
warnings for cusps and starting speeds above the path's limit."""

import copy
import json
import math
import re

import pytest

import tread
from tread import importers


def waypoint(x, y, prev=None, nxt=None):
    point = lambda p: None if p is None else {"x": p[0], "y": p[1]}  # noqa: E731
    return {"anchor": {"x": x, "y": y}, "prevControl": point(prev), "nextControl": point(nxt),
            "isLocked": False, "linkedName": None}


PATH_2025 = {
    "version": "2025.0",
    "waypoints": [waypoint(1.0, 1.0, None, (2.0, 1.0)), waypoint(3.0, 2.0, (2.5, 1.5), (3.5, 2.5)),
                  waypoint(5.0, 2.5, (4.0, 2.5), None)],
    "rotationTargets": [], "constraintZones": [], "pointTowardsZones": [], "eventMarkers": [],
    "globalConstraints": {"maxVelocity": 3.0, "maxAcceleration": 3.0, "maxAngularVelocity": 0.0,
                          "maxAngularAcceleration": 0.0, "nominalVoltage": 12.0, "unlimited": False},
    "goalEndState": {"velocity": 0.0, "rotation": 0.0},
    "reversed": False, "folder": None,
    "idealStartingState": {"velocity": 0.0, "rotation": 0.0},
    "useDefaultConstraints": True,
}
SETTINGS = {"robotWidth": 0.9, "robotLength": 0.9, "holonomicMode": False, "pathFolders": [], "autoFolders": [],
            "defaultMaxVel": 2.5, "defaultMaxAccel": 2.0, "defaultMaxAngVel": 270.0, "defaultMaxAngAccel": 360.0,
            "defaultNominalVoltage": 12.0, "robotMass": 60.0, "robotMOI": 6.0, "robotTrackwidth": 0.55}


def project(tmp_path, document, settings=SETTINGS):
    """A robot project layout: src/main/deploy/pathplanner/{settings.json, paths/<name>.path}."""
    folder = tmp_path / "src" / "main" / "deploy" / "pathplanner"
    (folder / "paths").mkdir(parents=True)
    if settings is not None:
        (folder / "settings.json").write_text(json.dumps(settings, indent=2))
    file = folder / "paths" / "Side.path"
    file.write_text(json.dumps(document, indent=2))
    return file


def plans(result):
    """Every path plans with the limits it carries (2 m/s, 2 m/s^2 where it carries none)."""
    for spec in result.paths:
        values = {"max_velocity": 2.0, "max_acceleration": 2.0, **spec.constraints}
        values["velocity_zones"] = [tread.VelocityZone(z["start"], z["end"], z["max_velocity"])
                                    for z in values.pop("velocity_zones", [])]
        trajectory = tread.Trajectory.generate(spec.build(), tread.Constraints(**values))
        assert trajectory.duration > 0


def test_default_constraints_come_from_the_projects_settings(tmp_path):
    result = importers.load(project(tmp_path, PATH_2025))
    assert result.raw["constraints"] == {"max_velocity": 2.5, "max_acceleration": 2.0, "max_angular_velocity": 270.0}
    assert any("limits from the project settings settings.json" in w for w in result.warnings)
    plans(result)


def test_a_2024_project_keeps_its_settings_at_the_root(tmp_path):
    document = copy.deepcopy(PATH_2025)
    file = project(tmp_path, document, settings=None)
    (tmp_path / ".pathplanner").mkdir()
    (tmp_path / ".pathplanner" / "settings.json").write_text(json.dumps(
        {"robotWidth": 1.0, "robotLength": 0.85, "holonomicMode": False, "pathFolders": [], "autoFolders": [],
         "defaultMaxVel": 5.0, "defaultMaxAccel": 3.0, "defaultMaxAngVel": 540.0, "defaultMaxAngAccel": 720.0,
         "maxModuleSpeed": 4.5}, indent=2))
    result = importers.load(file)
    assert result.raw["constraints"] == {"max_velocity": 5.0, "max_acceleration": 3.0, "max_angular_velocity": 540.0}


def test_default_constraints_without_the_settings_leave_the_limits_unset(tmp_path):
    result = importers.load(project(tmp_path, PATH_2025, settings=None))
    assert "constraints" not in result.raw
    assert any("useDefaultConstraints is true" in w and "no limits were carried" in w for w in result.warnings)
    plans(result)


def test_a_zero_limit_is_never_written(tmp_path):
    document = copy.deepcopy(PATH_2025)
    document["useDefaultConstraints"] = False
    result = importers.load(project(tmp_path, document))
    assert result.raw["constraints"] == {"max_velocity": 3.0, "max_acceleration": 3.0}
    assert any("globalConstraints.maxAngularVelocity is 0" in w and "left unset" in w for w in result.warnings)
    plans(result)


def test_a_zero_limit_in_the_settings_is_never_written(tmp_path):
    settings = dict(SETTINGS, defaultMaxAngVel=0.0, defaultMaxAccel=-1.0)
    result = importers.load(project(tmp_path, PATH_2025, settings))
    assert result.raw["constraints"] == {"max_velocity": 2.5}
    assert any("settings.json.defaultMaxAccel is -1" in w for w in result.warnings)
    plans(result)


def test_a_zero_speed_zone_is_not_carried(tmp_path):
    document = copy.deepcopy(PATH_2025)
    document["useDefaultConstraints"] = False
    document["constraintZones"] = [{"name": "slow", "minWaypointRelativePos": 0.5, "maxWaypointRelativePos": 1.2,
                                    "constraints": dict(document["globalConstraints"], maxVelocity=0.0)}]
    result = importers.load(project(tmp_path, document))
    assert "velocity_zones" not in result.raw["paths"][0]["constraints"]
    assert any("constraintZones[0] ('slow'): maxVelocity 0 is not > 0" in w for w in result.warnings)
    plans(result)


def test_a_starting_speed_above_the_limit_is_lowered_with_a_warning(tmp_path):
    document = copy.deepcopy(PATH_2025)
    document["useDefaultConstraints"] = False
    document["idealStartingState"]["velocity"] = 4.2
    result = importers.load(project(tmp_path, document))
    assert result.raw["paths"][0]["constraints"]["start_velocity"] == 3.0
    assert any(w.startswith("idealStartingState.velocity 4.2 m/s at the start (waypoint 0) exceeds the path's "
                            "maxVelocity (3 m/s)") for w in result.warnings)
    plans(result)


def test_a_cusp_drawn_for_a_swerve_robot_is_warned_with_its_place(tmp_path):
    document = copy.deepcopy(PATH_2025)
    # The path comes in along +x to (3, 2) and leaves back along -x: a turn of about 180 degrees
    # squeezed into a couple of centimetres by short handles.
    document["waypoints"] = [waypoint(1.0, 2.0, None, (2.0, 2.0)), waypoint(3.0, 2.0, (2.99, 2.0), (2.99, 2.03)),
                             waypoint(1.0, 2.6, (2.0, 2.6), None)]
    result = importers.load(project(tmp_path, document))
    cusps = [w for w in result.warnings if "turns back by" in w]
    assert len(cusps) == 1, result.warnings
    match = re.search(r"at \(([-\d.]+), ([-\d.]+)\) m, s = ([\d.]+) m \(between waypoints (\d) and (\d)\)", cusps[0])
    assert match, cusps[0]
    x, y = float(match.group(1)), float(match.group(2))
    assert abs(x - 3.0) < 0.05 and abs(y - 2.0) < 0.05
    assert {int(match.group(4)), int(match.group(5))} <= {0, 1, 2}


def test_an_ordinary_path_has_no_cusp_warning(tmp_path):
    result = importers.load(project(tmp_path, PATH_2025))
    assert not any("turns back" in w for w in result.warnings)


def test_a_cusp_at_a_waypoint_becomes_a_reversal(tmp_path):
    document = copy.deepcopy(PATH_2025)
    # Both handles of the middle waypoint on the same side: the path arrives along +x and leaves
    # along -x, as a swerve robot drives it without turning.
    document["waypoints"] = [waypoint(1.0, 2.0, None, (2.0, 2.0)), waypoint(3.0, 2.0, (2.5, 2.0), (2.5, 2.01)),
                             waypoint(1.0, 2.6, (2.0, 2.6), None)]
    result = importers.load(project(tmp_path, document))
    first, second = result.raw["paths"]
    assert not first.get("reversed") and second["reversed"] is True
    assert first["constraints"]["end_velocity"] == 0.0 and second["constraints"]["start_velocity"] == 0.0
    assert any(w.startswith("waypoint 1 at (3.000, 2.000) m: the path turns back by 179 deg") for w in result.warnings)
    built = result.build()
    plans(result)
