import json

import numpy as np
import pytest

from tread.cli import main
from tread.route import builtin_routes


def write_route(tmp_path, paths, **extra):
    doc = {"format": "tread-route", "version": 1, "paths": paths, **extra}
    file = tmp_path / "r.json"
    file.write_text(json.dumps(doc))
    return file


QUINTIC = {"name": "a", "builder": "quintic", "waypoints": [[0, 0, 0], [2, 1, 0]]}
LIMITS = {"max_velocity": 2.0, "max_acceleration": 2.0, "track_width": 0.5, "max_wheel_speed": 2.5}


def test_no_command_is_a_usage_error():
    assert main([]) == 2


def test_unknown_option_is_a_usage_error(capsys):
    assert main(["path", "--nope"]) == 2


def test_path_writes_samples_and_plot(tmp_path, capsys):
    route = write_route(tmp_path, [QUINTIC])
    assert main(["path", str(route), "--out", str(tmp_path / "out")]) == 0
    printed = capsys.readouterr().out.split()
    csv = tmp_path / "out" / "r.a.csv"
    assert str(csv) in printed and (tmp_path / "out" / "r.paths.png").exists()
    table = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert table.shape[1] == 6
    assert table[0, 1:3] == pytest.approx([0, 0]) and table[-1, 1:3] == pytest.approx([2, 1])


def test_path_json_format(tmp_path):
    route = write_route(tmp_path, [QUINTIC])
    assert main(["path", str(route), "--out", str(tmp_path), "--format", "json", "--no-plot"]) == 0
    doc = json.loads((tmp_path / "r.a.json").read_text())
    assert doc["format"] == "tread-path-samples" and len(doc["s"]) == len(doc["curvature"])


def test_bad_route_is_error_exit_1_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "r.a.csv").write_text("old")
    bad = dict(QUINTIC, name="b", waypoints=[[0, 0, 0], [0, 0, 0]])
    route = write_route(tmp_path, [QUINTIC, bad])
    assert main(["path", str(route), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "paths[1] ('b')" in err and "waypoint 1" in err
    assert "Traceback" not in err
    assert (out / "r.a.csv").read_text() == "old"  # the good path was not written either
    assert sorted(p.name for p in out.iterdir()) == ["r.a.csv"]


def test_debug_shows_the_traceback(tmp_path):
    route = write_route(tmp_path, [dict(QUINTIC, waypoints=[[0, 0, 0], [0, 0, 0]])])
    with pytest.raises(ValueError):
        main(["--debug", "path", str(route)])


def test_plan_writes_trajectories_in_three_formats(tmp_path, capsys):
    route = write_route(tmp_path, [QUINTIC], constraints=LIMITS)
    assert main(["plan", str(route), "--out", str(tmp_path)]) == 0
    names = sorted(p.name for p in tmp_path.iterdir() if p.name.startswith("r.a."))
    assert names == ["r.a.trajectory.csv", "r.a.trajectory.json", "r.a.trajectory.png",
                     "r.a.trajectory.wpilib.json"]
    states = json.loads((tmp_path / "r.a.trajectory.wpilib.json").read_text())
    assert states[0]["time"] == 0 and max(abs(s["velocity"]) for s in states) <= 2.0 + 1e-9
    assert "a: " in capsys.readouterr().err


def test_plan_without_limits_names_what_is_missing(tmp_path, capsys):
    route = write_route(tmp_path, [QUINTIC])
    assert main(["plan", str(route), "--out", str(tmp_path)]) == 1
    assert "max_velocity and max_acceleration must be given" in capsys.readouterr().err


def test_plan_infeasible_end_velocity_is_reported(tmp_path, capsys):
    route = write_route(tmp_path, [QUINTIC], constraints=dict(LIMITS, end_velocity=5.0))
    assert main(["plan", str(route), "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "end_velocity" in err


def test_demo_runs_the_whole_chain_on_the_builtin_routes(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    for name in builtin_routes():
        assert (tmp_path / f"{name}.paths.png").exists()
        assert f"| {name} |" in out
    assert len(list(tmp_path.glob("*.sim.png"))) == len(list(tmp_path.glob("*.trajectory.png"))) >= 2
    rms = [float(line.split("|")[5]) for line in out.splitlines() if line.startswith("| ") and "route" not in line]
    assert rms and max(rms) < 3.0  # centimeters: every built-in path is tracked within a few cm


def test_schema_prints_json(capsys):
    assert main(["schema"]) == 0
    assert json.loads(capsys.readouterr().out)["$id"] == "tread-route-1"


def test_import_then_plan_a_pathplanner_file(tmp_path, capsys):
    from conftest import REAL

    source = REAL / "pathplanner" / "huskie3061-2025-OvalTestFast1.path"
    route = tmp_path / "oval.json"
    assert main(["import", str(source), "--out", str(route)]) == 0
    assert json.loads(route.read_text())["format"] == "tread-route"
    assert main(["plan", str(route), "--out", str(tmp_path), "--format", "csv", "--no-plot"]) == 0
    assert list(tmp_path.glob("oval.*.trajectory.csv"))


def test_import_of_a_non_path_file_is_error_exit_1(tmp_path, capsys):
    junk = tmp_path / "junk.txt"
    junk.write_text("hello")
    assert main(["import", str(junk)]) == 1
    assert capsys.readouterr().err.startswith("error: ")


def test_sim_writes_telemetry_and_plot_and_reports_figures(tmp_path, capsys):
    robot = {"preset": "frc_kitbot", "drivetrain": {"track_width": 0.6}, "wheel_pid": {"kp": 2.0}}
    route = write_route(tmp_path, [QUINTIC], constraints={"max_velocity": 2.0, "max_acceleration": 2.0,
                                                          "max_wheel_speed": 2.5}, robot=robot)
    assert main(["sim", str(route), "--out", str(tmp_path)]) == 0
    csv = tmp_path / "r.a.telemetry.csv"
    assert (tmp_path / "r.a.sim.png").exists()
    header = csv.read_text().splitlines()[0].split(",")
    table = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert {"time", "true_x", "true_y", "lookahead_x", "left_voltage"} <= set(header)
    assert np.all(np.isfinite(table))
    assert np.all(np.abs(table[:, header.index("left_voltage")]) <= 12.0 + 1e-9)
    x, y = table[-1, header.index("true_x")], table[-1, header.index("true_y")]
    assert abs(x - 2.0) < 0.02 and abs(y - 1.0) < 0.02
    err = capsys.readouterr().err
    assert "RMS cross-track" in err and "vs plan" in err


def test_sim_with_a_bad_robot_names_the_field(tmp_path, capsys):
    route = write_route(tmp_path, [QUINTIC], constraints=LIMITS, robot={"drivetrain": {"gear_ratio": -1}})
    assert main(["sim", str(route), "--out", str(tmp_path)]) == 1
    assert "gear_ratio must be" in capsys.readouterr().err
    assert not list(tmp_path.glob("*.telemetry.csv"))
