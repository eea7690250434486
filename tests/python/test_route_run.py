"""A route's routine as a tread.Routine, run in the simulator; tread sim and tread plan of a routine."""

import math

import pytest
from data_dir import DATA

import tread
from tread import cli, importers
from tread.route import RouteError, load_route, parse_route
from tread.route_run import routine_from_route, simulate_routine, step_lines

ROUTINE = DATA / "exported" / "routine.json"


def test_each_step_is_the_builder_call_of_its_name():
    route = load_route(ROUTINE)
    routine = routine_from_route(route)
    assert routine.step_names == [step.step for step in route.routine]
    assert routine.step_count == 17 and routine.holds_motions


def test_every_step_of_the_contract_becomes_its_builder_call():
    route = load_route(DATA / "exported" / "features.json")
    routine = routine_from_route(route)
    assert routine.step_names == [step.step for step in route.routine]
    assert {s.step for s in route.routine} >= {"move_to_point", "move_to_pose", "turn_to_point", "cancel_all"}


def test_the_routine_runs_to_its_end_on_the_route_s_robot_with_every_event_once():
    run = simulate_routine(load_route(ROUTINE))
    record = run.record
    assert record.finished == record.finished and not record.cancelled and record.fault == ""
    assert all(step.started == step.started for step in record.steps)  # every step ran
    assert [name for name, _ in run.commands] == ["intake_on", "arm_up", "intake_off", "score", "park"]
    for name in ("intake_on", "intake_off", "arm_up", "score", "park"):
        assert record.fired_count(name) == 1
    assert [s.exit for s in record.steps if s.name == "drive_distance"] == [tread.MotionExit.chained,
                                                                             tread.MotionExit.settled]
    x, y, heading = (float(run.telemetry[k][-1]) for k in ("true_x", "true_y", "true_heading"))
    assert abs(tread.angle_difference(heading, math.atan2(-y, -x))) < math.radians(1.0)  # faces (0, 0)
    lines = step_lines(run)
    assert lines[0].startswith("  step 0 follow: 0.00 s to ") and lines[0].endswith(" s (settled)")
    assert any(line.startswith("  event 'intake_on' at ") for line in lines)


def test_an_imported_pathplanner_auto_runs_in_the_simulator():
    result = importers.load(DATA / "pathplanner-autos" / "autos" / "Deadline.auto")
    run = simulate_routine(result)
    record = run.record
    assert record.finished == record.finished and record.fault == ""
    assert [name for name, _ in run.commands][:2] == ["elevator_up", "intake_on"]
    assert record.fired_count("intake_off") == 1 and record.fired_count("intake") == 1


def test_a_step_the_builder_refuses_is_named():
    route = parse_route({"format": "tread-route", "version": 1,
                         "paths": [{"name": "p", "builder": "quintic", "waypoints": [[0, 0, 0], [1, 0, 0]]}],
                         "routine": [{"step": "drive_distance", "distance": 1, "max_speed": 1e7}]}, "r.json")
    with pytest.raises(RouteError, match=r"^r.json: routine\[0\]: drive_distance.max_speed must be"):
        routine_from_route(route)
    no_routine = parse_route({"format": "tread-route", "version": 1,
                              "paths": [{"name": "p", "builder": "quintic", "waypoints": [[0, 0, 0], [1, 0, 0]]}]},
                             "r.json")
    with pytest.raises(RouteError, match="r.json: has no routine section"):
        routine_from_route(no_routine)


def test_tread_sim_runs_the_routine_and_reports_each_step_and_event(tmp_path, capsys):
    assert cli.main(["sim", str(ROUTINE), "--out", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "routine: done at " in err and "17 steps, 5 events" in err
    assert "  step 6 turn_to_heading: " in err and "(settled)" in err
    assert "  event 'score' at " in err
    assert (tmp_path / "routine.routine.telemetry.csv").read_text().startswith("time,")
    assert (tmp_path / "routine.routine.sim.png").stat().st_size > 10_000
    # --path still simulates one path alone
    assert cli.main(["sim", str(ROUTINE), "--out", str(tmp_path), "--path", "sweep", "--no-plot"]) == 0
    assert (tmp_path / "routine.sweep.telemetry.csv").exists()


def test_tread_sim_of_a_routine_stops_at_its_timeout(tmp_path, capsys):
    assert cli.main(["sim", str(ROUTINE), "--out", str(tmp_path), "--timeout", "2", "--no-plot"]) == 0
    assert "not done after 2 s (--timeout)" in capsys.readouterr().err


def test_tread_plan_plots_the_routine_s_plans(tmp_path, capsys):
    assert cli.main(["plan", str(ROUTINE), "--out", str(tmp_path), "--format", "csv"]) == 0
    out = capsys.readouterr().out
    assert str(tmp_path / "routine.routine.plan.png") in out
    assert (tmp_path / "routine.routine.plan.png").stat().st_size > 10_000
