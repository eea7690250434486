"""The route file's routine section: the contract's step names, declared units to SI, errors naming the field."""

import copy
import math

import pytest

from tread import route_routine
from tread.route import RouteError, parse_route, schema

INCH = 0.0254
DEG = math.pi / 180


def document(routine, **top):
    return {"format": "tread-route", "version": 1, "units": {"length": "in", "angle": "deg"},
            "constraints": {"max_velocity": 60, "max_acceleration": 80},
            "paths": [{"name": "to_goal", "builder": "quintic", "waypoints": [[0, 0, 0], [48, 24, 45]],
                       "markers": [{"name": "intake_on", "s": 6}]},
                      {"name": "back", "builder": "bezier", "reversed": True,
                       "control_points": [[48, 24], [30, 24], [20, 10], [0, 0]]}],
            "routine": routine, **top}


SKILLS = [
    {"step": "follow", "path": "to_goal", "timeout": 5, "early_exit_range": 2},
    {"step": "wait_until", "distance": 12},
    {"step": "command", "name": "clamp"},
    {"step": "turn_to_heading", "heading": 90, "direction": "clockwise", "max_speed": 180, "early_exit_range": 3},
    {"step": "wait_until", "distance": 45},
    {"step": "wait_until", "fraction": 0.5},
    {"step": "parallel", "until": "first", "branches": [
        [{"step": "drive_distance", "distance": -12, "max_speed": 30}, {"step": "wait_until_done"}],
        [{"step": "wait", "time": 0.5}, {"step": "command", "name": "score"}]]},
    {"step": "move_to_pose", "x": 10, "y": 20, "heading": -90, "lead": 0.6, "forwards": False, "min_speed": 20},
    {"step": "move_to_point", "x": 5, "y": 5, "settle_error": 1, "settle_time": 0.1},
    {"step": "turn_to_point", "x": 0, "y": 0, "forwards": False},
    {"step": "swing_to_heading", "heading": 0, "side": "left", "direction": "counter_clockwise"},
    {"step": "wait_until", "distance": 10},
    {"step": "wait_until", "event": "intake_on"},
    {"step": "wait_until", "time": 0.2},
    {"step": "cancel_all"},
]


def test_every_step_of_the_contract_reads_in_si_units():
    route = parse_route(document(SKILLS), "r.json")
    steps = route.routine
    assert [s.step for s in steps] == [s["step"] for s in SKILLS]
    assert steps[0].fields == {"path": "to_goal", "timeout": 5.0, "early_exit_range": pytest.approx(2 * INCH)}
    assert steps[1].fields == {"distance": pytest.approx(12 * INCH)}  # about the follow: inches
    assert steps[3].fields == {"heading": pytest.approx(math.pi / 2), "direction": "clockwise",
                               "max_speed": pytest.approx(math.pi), "early_exit_range": pytest.approx(3 * DEG)}
    assert steps[4].fields == {"distance": pytest.approx(45 * DEG)}  # about the turn: degrees, radians in SI
    assert steps[5].fields == {"fraction": 0.5}
    drive, wait = steps[6].branches
    assert steps[6].fields == {"until": "first"}
    assert drive[0].fields == {"distance": pytest.approx(-12 * INCH), "max_speed": pytest.approx(30 * INCH)}
    assert [s.step for s in wait] == ["wait", "command"] and wait[0].fields == {"time": 0.5}
    assert steps[7].fields == {"x": pytest.approx(10 * INCH), "y": pytest.approx(20 * INCH),
                               "heading": pytest.approx(-math.pi / 2), "lead": 0.6, "forwards": False,
                               "min_speed": pytest.approx(20 * INCH)}
    assert steps[8].fields["settle_error"] == pytest.approx(INCH)
    assert steps[10].fields == {"heading": 0.0, "side": "left", "direction": "counter_clockwise"}
    assert steps[11].fields == {"distance": pytest.approx(10 * DEG)}  # after the swing
    assert steps[12].fields == {"event": "intake_on"} and steps[13].fields == {"time": 0.2}
    assert steps[14].fields == {}


def test_a_wait_after_a_parallel_group_is_about_the_motion_in_its_branch():
    route = parse_route(document([
        {"step": "parallel", "branches": [[{"step": "command", "name": "a"}],
                                          [{"step": "turn_to_heading", "heading": 10}]]},
        {"step": "wait_until", "distance": 5}]), "r.json")
    assert route.routine[1].fields["distance"] == pytest.approx(5 * DEG)


def test_the_route_lists_the_commands_its_routine_and_markers_name():
    route = parse_route(document(SKILLS), "r.json")
    assert route.commands == ["clamp", "score", "intake_on"]
    declared = parse_route(document(SKILLS, commands=["score", "clamp", "lift"]), "r.json")
    assert declared.commands == ["score", "clamp", "lift"]


def test_a_route_without_a_routine_has_none():
    raw = document([])
    del raw["routine"]
    route = parse_route(raw, "r.json")
    assert route.routine is None and route.commands == ["intake_on"]


def test_the_start_pose_is_the_file_s_or_the_first_followed_path_s_start():
    route = parse_route(document(SKILLS, start=[12, -6, 180]), "r.json")
    assert route.start_pose() == pytest.approx((12 * INCH, -6 * INCH, math.pi))
    back_first = parse_route(document([{"step": "follow", "path": "back"}]), "r.json")
    x, y, heading = back_first.start_pose()
    # the reversed bezier starts at (48, 24) travelling toward -x: the robot faces +x
    assert (x, y) == pytest.approx((48 * INCH, 24 * INCH)) and heading == pytest.approx(0.0, abs=1e-9)


def failure(routine=None, **top):
    with pytest.raises(RouteError) as error:
        parse_route(document(copy.deepcopy(SKILLS) if routine is None else routine, **top), "r.json")
    return str(error.value)


def modified(index, **fields):
    routine = copy.deepcopy(SKILLS)
    routine[index].update(fields)
    return routine


@pytest.mark.parametrize("routine, message", [
    (modified(3, heading="north"), "r.json: routine[3].heading: 'north' is not of type 'number'"),
    (modified(3, heading=float("nan")), "r.json: routine[3].heading: must be finite, got nan"),
    (modified(3, headng=1), "r.json: routine[3]: unknown field(s) ['headng']; allowed: ['description', 'direction', "),
    (modified(0, path="nowhere"), "r.json: routine[0].path: no path named 'nowhere'; paths: ['to_goal', 'back']"),
    (modified(12, event="nope"), "r.json: routine[12].event: no marker named 'nope' on any path; markers: ['intake_on']"),
    (modified(1, time=1), "r.json: routine[1]: wait_until needs exactly one of distance, time, fraction, event, got "
                          "['distance', 'time']"),
    ([{"step": "wait_until"}], "r.json: routine[0]: wait_until needs exactly one of distance, time, fraction, event, "
                               "got none"),
    (modified(10, side="up"), "r.json: routine[10].side: 'up' is not one of ['left', 'right']"),
    (modified(7, lead=1.5), "r.json: routine[7].lead: 1.5 is greater than the maximum of 1"),
    (modified(3, timeout=0), "r.json: routine[3].timeout: 0 is less than or equal to the minimum of 0"),
    ([{"step": "jump"}], "r.json: routine[0].step: 'jump' is not one of ['move_to_point', 'move_to_pose', "),
    ([{"step": "swing_to_heading", "heading": 0}], "r.json: routine[0]: 'side' is a required property"),
    ([{"step": "parallel", "branches": [[{"step": "wait", "time": -1}]]}],
     "r.json: routine[0].branches[0][0].time: -1 is less than the minimum of 0"),
    ([{"step": "parallel", "branches": [[{"step": "follow", "path": "to_goal"}],
                                        [{"step": "turn_to_heading", "heading": 0}]]}],
     "r.json: routine[0].branches: branches [0, 1] hold motion steps; at most one branch of a parallel group may"),
    ([{"step": "parallel", "until": "some", "branches": [[]]}], "r.json: routine[0].until: 'some' is not one of"),
])
def test_a_bad_step_is_named_with_its_field(routine, message):
    assert message in failure(routine)


def test_a_command_not_in_the_declared_commands_is_refused():
    assert "r.json: routine[2].name: 'clamp' is not in the route's commands ['score']" in failure(commands=["score"])


def test_the_shipped_schema_has_the_step_definitions_the_loader_converts():
    assert schema()["$defs"]["step"] == route_routine.step_schema()
    assert set(route_routine.STEP_FIELDS) == {
        "move_to_point", "move_to_pose", "turn_to_heading", "turn_to_point", "swing_to_heading", "drive_distance",
        "follow", "wait_until", "wait_until_done", "wait", "command", "parallel", "cancel_all"}
