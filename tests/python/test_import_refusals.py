"""Files that are not paths: each refusal names the format (and version) detected and what to do."""

import json

import pytest

from tread import importers

AUTO_2025 = {
    "version": "2025.0",
    "command": {"type": "sequential", "data": {"commands": [
        {"type": "path", "data": {"pathName": "Start to Reef"}},
        {"type": "named", "data": {"name": "score"}},
        {"type": "parallel", "data": {"commands": [{"type": "path", "data": {"pathName": "Reef to Station"}},
                                                   {"type": "named", "data": {"name": "intake"}}]}},
    ]}},
    "resetOdom": True, "folder": None, "choreoAuto": False,
}
CHOR_2025 = {"name": "robot", "version": "v2025.0.0", "type": "Differential",
             "variables": {"expressions": {}, "poses": {}},
             "config": {"mass": {"exp": "60 kg", "val": 60.0}, "gearing": {"exp": "8.45", "val": 8.45}},
             "generationFeatures": []}
SETTINGS_2025 = {"robotWidth": 0.9, "robotLength": 0.9, "holonomicMode": False, "pathFolders": [],
                 "autoFolders": [], "defaultMaxVel": 3.0, "defaultMaxAccel": 3.0, "defaultMaxAngVel": 540.0}
PATHWEAVER_PROJECT = {"lengthUnit": "Foot", "exportUnit": "Always Meters", "maxVelocity": 10.0,
                      "maxAcceleration": 6.0, "trackWidth": 2.0, "gameName": "Rapid React", "outputDir": ".."}
TREAD_ROUTE = {"format": "tread-route", "version": 1, "paths": []}


def refuse(tmp_path, name, content, binary=False):
    file = tmp_path / name
    if binary:
        file.write_bytes(content)
    else:
        file.write_text(content if isinstance(content, str) else json.dumps(content, indent=2))
    with pytest.raises(importers.ImportFileError) as caught:
        importers.load(file)
    message = str(caught.value)
    assert message.startswith(str(file) + ": "), message
    return message


def test_a_pathplanner_auto_without_its_paths_folder_names_the_missing_path(tmp_path):
    message = refuse(tmp_path, "Two Piece.auto", AUTO_2025)
    assert "command.data.commands[0].data.pathName: cannot read the path 'Start to Reef'" in message
    assert "an auto's paths are in deploy/pathplanner/paths beside its autos folder" in message


def test_a_choreo_auto_is_refused_naming_its_trajectories(tmp_path):
    message = refuse(tmp_path, "Choreo Two.auto", {**AUTO_2025, "choreoAuto": True})
    assert "a Choreo auto (PathPlanner .auto with choreoAuto true, version '2025.0')" in message
    assert "'Reef to Station', 'Start to Reef'" in message
    assert "import each trajectory (deploy/choreo/<name>.traj)" in message


def test_a_choreo_project_says_to_import_its_traj_files(tmp_path):
    message = refuse(tmp_path, "robot.chor", CHOR_2025)
    assert "a Choreo project (.chor, version 'v2025.0.0', 'Differential' drive)" in message
    assert "Import the project's .traj files" in message


def test_a_choreo_2024_project_says_how_to_upgrade(tmp_path):
    chor = {"version": "v0.3", "robotConfiguration": {"mass": 45.0, "rotationalInertia": 6.0, "wheelbase": 0.6},
            "paths": {"Amp Side": {"waypoints": [], "trajectory": [], "constraints": []},
                      "Center": {"waypoints": [], "trajectory": [], "constraints": []}},
            "splitTrajectoriesAtStopPoints": False, "usesObstacles": False}
    message = refuse(tmp_path, "2024.chor", chor)
    assert "a Choreo 2024 project (.chor, version 'v0.3') with 2 path(s) ('Amp Side', 'Center')" in message
    assert "Open it in Choreo 2025 or later, which writes one .traj per path" in message


def test_a_choreo_2024_trajectory_says_how_to_upgrade(tmp_path):
    message = refuse(tmp_path, "old.traj", {"samples": [{"x": 0, "y": 0, "heading": 0, "timestamp": 0}]})
    assert "a Choreo 2024 trajectory" in message and "open the project in Choreo 2025 or later" in message


def test_pathplanner_project_settings_are_not_a_path(tmp_path):
    message = refuse(tmp_path, "settings.json", SETTINGS_2025)
    assert "PathPlanner project settings (settings.json)" in message and "Import the .path files" in message


def test_a_pathweaver_project_file_is_not_a_path(tmp_path):
    message = refuse(tmp_path, "pathweaver.json", PATHWEAVER_PROJECT)
    assert "a PathWeaver project file (pathweaver.json, game 'Rapid React')" in message
    assert "Import the path files in its Paths folder" in message


def test_a_tread_route_is_already_a_route(tmp_path):
    message = refuse(tmp_path, "route.json", TREAD_ROUTE)
    assert "already a tread route (tread-route version 1)" in message


def test_a_pre_2020_pathweaver_path_says_to_resave_it(tmp_path):
    text = ("X,Y,Tangent X,Tangent Y,Fixed Theta,Name\n"
            "22.75,116.75,32.16,0.73,true,\n109.01,115.28,105.26,-1.46,true,\n")
    message = refuse(tmp_path, "CargoLeft1.path", text)
    assert "a PathWeaver 2019 path" in message and "no 'Reversed' column" in message
    assert "Open the project in PathWeaver 2020 or later, save the path" in message


def test_a_pathfinder_trajectory_says_to_import_its_path(tmp_path):
    text = ("dt,x,y,position,velocity,acceleration,jerk,heading\n"
            "0.020000,22.756960,116.751481,0.023826,2.382609,119.130435,5956.521739,0.022843\n")
    message = refuse(tmp_path, "CargoLeft1.pf1.csv", text)
    assert "a Pathfinder trajectory (PathWeaver 2019 output, .pf1.csv" in message
    assert "Import the path file it was generated from" in message


@pytest.mark.parametrize("name, text, language", [
    ("ChoreoTraj.java", "package frc.robot.generated;\n\nimport choreo.trajectory.Trajectory;\n\n"
                        "public final class ChoreoTraj {\n  public static final double kT = 3.41;\n}\n", "Java"),
    ("paths.hpp", "#pragma once\n#include <array>\n\nconstexpr std::array<double, 3> kStart{0.0, 1.0, 0.5};\n", "C++"),
    ("paths.py", "from wpimath.geometry import Pose2d\n\nSTART = Pose2d(1.0, 2.0, 0.0)\n", "Python"),
])
def test_generated_code_says_to_import_its_source_file(tmp_path, name, text, language):
    message = refuse(tmp_path, name, text)
    assert f"{language} source code, not a path file" in message
    assert "Import the file the code was generated from" in message


def test_a_wpilog_drive_log_is_named(tmp_path):
    message = refuse(tmp_path, "FRC_20260314.wpilog", b"WPILOG\x00\x01\x04\x00\x00\x00" + b"\x00" * 32, binary=True)
    assert "a WPILib data log (WPILOG version 1.0): a recorded drive, not a path" in message
    assert "Import the path file the robot followed" in message


def test_a_recorded_csv_log_is_named(tmp_path):
    text = "t,x,y,heading,left_velocity,right_velocity\n0.0,0.0,0.0,0.0,0.0,0.0\n0.01,0.001,0.0,0.0,0.1,0.1\n"
    message = refuse(tmp_path, "drive.telemetry.csv", text)
    assert "a recorded or timed log (CSV with a time column" in message
    assert "Import the path file the robot followed" in message


@pytest.mark.parametrize("content, what", [("", "empty file (0 bytes)"),
                                           ("\n  \n", "empty file (4 whitespace characters, no content)")])
def test_an_empty_file_says_so(tmp_path, content, what):
    message = refuse(tmp_path, "blank.path", content)
    assert what in message and "Export the path again from its tool" in message


def test_a_real_pathweaver_2020_file_is_not_refused():
    from conftest import REAL

    result = importers.load(REAL / "pathweaver" / "frc6391-Bounce2.path")
    assert result.format == "PathWeaver"
