"""Imported routes plan: PathPlanner limits and zones reach tread's time-optimal trajectory."""

import numpy as np
import pytest

from tread import importers
from tread.route import RouteError

from test_import_real_files import REAL

PATHPLANNER_FILES = sorted((REAL / "pathplanner").glob("*.path"))
# The project settings of the paths that use them (useDefaultConstraints: true), see SOURCES.md.
SETTINGS = {"frc4272-2025-Finding.path": "frc4272-2025", "frc4329-2025-Side-C-DoorDash.path": "frc4329-2025",
            "huskie3061-2026-L-Support-Collect-Trench-Depot.path": "huskie3061-2026",
            "jmchs-2025-kitbot-H-W-reversed.path": "jmchs-2025-kitbot"}


def load(file, tmp_path):
    """Import a real .path as it sits in its robot project: deploy/pathplanner/{paths/, settings.json}."""
    if file.name not in SETTINGS:
        return importers.load(file)
    folder = tmp_path / "src" / "main" / "deploy" / "pathplanner"
    (folder / "paths").mkdir(parents=True, exist_ok=True)
    settings = REAL / "pathplanner-settings" / f"{SETTINGS[file.name]}.settings.json"
    (folder / "settings.json").write_bytes(settings.read_bytes())
    copy = folder / "paths" / file.name
    copy.write_bytes(file.read_bytes())
    return importers.load(copy)


WITH_LIMITS = [f for f in PATHPLANNER_FILES if not f.name.startswith("frc3015-")]  # 2022/2023: limits not in the file


def test_old_pathplanner_files_without_limits_cannot_plan_until_limits_are_added():
    for file in sorted(set(PATHPLANNER_FILES) - set(WITH_LIMITS)):
        result = importers.load(file)
        assert "constraints" not in result.raw
        with pytest.raises(RouteError, match=r"constraints: max_velocity and max_acceleration must be given"):
            result.paths[0].plan()


@pytest.mark.parametrize("file", WITH_LIMITS, ids=lambda p: p.name)
def test_imported_pathplanner_paths_plan_within_their_limits_and_zones(file, tmp_path):
    result = load(file, tmp_path)
    for spec in result.paths:
        path = spec.build()
        trajectory = spec.plan(path)
        assert trajectory.length == pytest.approx(path.length, rel=1e-9)
        states = [trajectory.sample(t) for t in np.linspace(0.0, trajectory.duration, 400)]
        speed = np.abs([state.velocity for state in states])
        s = np.array([state.s for state in states])
        assert np.all(speed <= spec.constraints["max_velocity"] * (1 + 1e-9))
        for zone in spec.constraints.get("velocity_zones", []):
            inside = (s >= zone["start"]) & (s <= zone["end"])
            assert np.all(speed[inside] <= zone["max_velocity"] * (1 + 1e-9)), (spec.name, zone)
        assert speed[0] == pytest.approx(spec.constraints["start_velocity"], abs=1e-9)
        assert speed[-1] == pytest.approx(spec.constraints["end_velocity"], abs=1e-9)


def test_a_zone_slows_the_imported_path_where_pathplanner_put_it(tmp_path):
    file = REAL / "pathplanner" / "frc4329-2025-Side-C-DoorDash.path"  # 1 m/s from position 0.799 to the end
    spec = load(file, tmp_path).paths[0]
    (zone,) = spec.constraints["velocity_zones"]
    trajectory = spec.plan()
    before = max(abs(trajectory.sample(t).velocity) for t in np.linspace(0, trajectory.duration, 400)
                 if trajectory.sample(t).s < zone["start"])
    assert before > 1.5 * zone["max_velocity"]  # the zone, not the project's 3 m/s, holds the end back


@pytest.mark.parametrize("name", sorted(SETTINGS))
def test_default_constraints_come_from_the_real_project_settings(name, tmp_path):
    import json

    settings = json.loads((REAL / "pathplanner-settings" / f"{SETTINGS[name]}.settings.json").read_text())
    result = load(REAL / "pathplanner" / name, tmp_path)
    assert result.raw["constraints"] == {"max_velocity": settings["defaultMaxVel"],
                                         "max_acceleration": settings["defaultMaxAccel"],
                                         "max_angular_velocity": settings["defaultMaxAngVel"]}
    assert any("limits from the project settings settings.json" in w for w in result.warnings)
    # Outside its project the same file carries no limits, and says why.
    alone = importers.load(REAL / "pathplanner" / name)
    assert "constraints" not in alone.raw
    assert any("no limits were carried" in w for w in alone.warnings)


def test_imports_without_speed_limits_say_what_to_add_before_planning():
    result = importers.load(REAL / "jerryio" / "75409A-MoveLittle.txt")
    with pytest.raises(RouteError, match=r"constraints: max_velocity and max_acceleration must be given"):
        result.paths[0].plan()
