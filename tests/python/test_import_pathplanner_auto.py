"""PathPlanner .auto files import as a route with paths and a routine (issue 12 part 3)."""

import json
import shutil

import pytest
from data_dir import DATA, REAL

from tread import cli, importers
from tread.route import load_route

HANDMADE = DATA / "pathplanner-autos"
HUSKIE = REAL / "pathplanner-autos" / "huskie3061-2024"
FOLLOW_REEF = [{"step": "follow", "path": "Start to Reef"}, {"step": "wait_until_done"}]
FOLLOW_STATION = [{"step": "follow", "path": "Reef to Station"}, {"step": "wait_until_done"}]


def routine(name):
    return importers.load(HANDMADE / "autos" / name).raw["routine"]


def test_a_sequential_group_is_its_steps_in_order_with_each_path_followed_to_its_end():
    assert routine("Sequential.auto") == [{"step": "command", "name": "score_preload"}, *FOLLOW_REEF,
                                          {"step": "wait", "time": 0.25}, {"step": "command", "name": "score"}]


def test_a_parallel_group_ends_when_all_its_branches_have():
    assert routine("Parallel.auto") == [*FOLLOW_REEF, {"step": "parallel", "until": "all", "branches": [
        FOLLOW_STATION, [{"step": "command", "name": "intake_on"}]]}]


def test_a_race_group_ends_when_any_branch_has():
    assert routine("Race.auto") == [{"step": "parallel", "until": "any", "branches": [
        [*FOLLOW_REEF, {"step": "command", "name": "score"}], [{"step": "wait", "time": 3.0}]]}]


def test_a_deadline_group_ends_with_its_first_command_which_is_the_first_branch():
    assert routine("Deadline.auto") == [
        *FOLLOW_REEF,
        {"step": "parallel", "until": "first", "branches": [
            FOLLOW_STATION, [{"step": "command", "name": "intake_on"}], [{"step": "wait", "time": 0.5}]]},
        {"step": "command", "name": "intake_off"},
        {"step": "follow", "path": "Station to Reef"}, {"step": "wait_until_done"}]


def test_groups_nest():
    assert routine("Nested.auto") == [
        {"step": "parallel", "until": "first", "branches": [
            [{"step": "wait", "time": 1.0}],
            [{"step": "parallel", "until": "all", "branches": [
                [{"step": "command", "name": "spin_up"}],
                [{"step": "wait", "time": 0.2}, {"step": "command", "name": "feed"}]]}]]},
        *FOLLOW_REEF]


def test_each_path_is_the_path_importer_s_own_import_of_its_file_with_its_markers():
    result = importers.load(HANDMADE / "autos" / "Deadline.auto")
    assert [p.name for p in result.paths] == ["Start to Reef", "Reef to Station", "Station to Reef"]
    for spec in result.paths:
        alone = importers.load(HANDMADE / "paths" / f"{spec.name}.path")
        assert spec.data == alone.paths[0].data and spec.reversed == alone.paths[0].reversed
        assert spec.constraints == alone.paths[0].constraints and spec.markers == alone.paths[0].markers
    assert result.path("Reef to Station").reversed
    # the markers: a named command's name, or the event trigger's own name when it runs none
    assert [m[0] for m in result.path("Start to Reef").markers] == ["elevator_up"]
    assert [m[0] for m in result.path("Reef to Station").markers] == ["intake"]
    # the robot code registers the routine's commands and the markers' names
    assert result.commands == ["intake_on", "intake_off", "elevator_up", "intake"]
    assert result.format == "PathPlanner auto 2025.0"


def test_a_path_used_twice_is_imported_once():
    result = importers.load(HANDMADE / "autos" / "Race.auto")
    assert [p.name for p in result.paths] == ["Start to Reef"]


def test_real_autos_import_with_their_paths(tmp_path):
    result = importers.load(HUSKIE / "autos" / "2 Note Amp Side.auto")
    assert result.format == "PathPlanner auto 2024 (version 1.0)"
    assert result.raw["routine"] == [{"step": "follow", "path": "2 Note Amp 1 to Shoot"}, {"step": "wait_until_done"}]
    assert any(w.startswith("startingPose (0.73263, 6.67938) m, -121.866 deg not carried") for w in result.warnings)
    newer = importers.load(HUSKIE / "autos" / "Amp Collect 2nd.auto")
    assert newer.format == "PathPlanner auto 2025.0" and newer.metadata["folder"] == "Amp Side Notes"
    assert [m[0] for m in newer.path("Amp Collect 2nd").markers] == [
        "Shoot At 4 Meters", "EnableRotationOverride", "DisableRotationOverride"]
    for spec in [*result.paths, *newer.paths]:
        spec.plan()  # each one plans with the limits of its own .path file


def test_tread_import_of_an_auto_writes_a_route_with_paths_and_routine(tmp_path, capsys):
    out = tmp_path / "deadline.json"
    assert cli.main(["import", str(HANDMADE / "autos" / "Deadline.auto"), "--out", str(out)]) == 0
    route = load_route(out)
    assert [s.step for s in route.routine] == ["follow", "wait_until_done", "parallel", "command", "follow",
                                               "wait_until_done"]
    assert route.routine[2].fields == {"until": "first"} and len(route.routine[2].branches) == 3


def project(tmp_path, command, paths=("Start to Reef", "Reef to Station")):
    (tmp_path / "autos").mkdir()
    (tmp_path / "paths").mkdir()
    for name in paths:
        shutil.copy(HANDMADE / "paths" / f"{name}.path", tmp_path / "paths")
    file = tmp_path / "autos" / "A.auto"
    file.write_text(json.dumps({"version": "2025.0", "command": command, "resetOdom": True, "choreoAuto": False}))
    return file


def test_paths_in_two_branches_of_a_group_are_refused_naming_the_group(tmp_path):
    file = project(tmp_path, {"type": "parallel", "data": {"commands": [
        {"type": "path", "data": {"pathName": "Start to Reef"}}, {"type": "path", "data": {"pathName": "Reef to Station"}}]}})
    with pytest.raises(importers.ImportFileError, match=r"A.auto: command.data.commands: a parallel group with paths in "
                       r"commands \[0, 1\]: a differential robot follows one path at a time"):
        importers.load(file)


def test_an_unknown_command_type_and_a_missing_path_file_name_the_field(tmp_path):
    file = project(tmp_path, {"type": "sequential", "data": {"commands": [{"type": "conditional", "data": {}}]}})
    with pytest.raises(importers.ImportFileError, match=r"command.data.commands\[0\].type: 'conditional' is not a "
                       r"PathPlanner command type \(sequential, parallel, race, deadline, wait, named, path\)"):
        importers.load(file)
    file.write_text(json.dumps({"version": "2025.0", "command": {"type": "path", "data": {"pathName": "Nowhere"}}}))
    with pytest.raises(importers.ImportFileError, match=r"command.data.pathName: cannot read the path 'Nowhere'"):
        importers.load(file)


def test_a_negative_wait_and_an_auto_with_no_path_are_refused(tmp_path):
    file = project(tmp_path, {"type": "wait", "data": {"waitTime": -1}})
    with pytest.raises(importers.ImportFileError, match=r"command.data.waitTime: must be >= 0 s, got -1"):
        importers.load(file)
    file.write_text(json.dumps({"version": "2025.0", "command": {"type": "named", "data": {"name": "shoot"}}}))
    with pytest.raises(importers.ImportFileError, match="the auto follows no path"):
        importers.load(file)
