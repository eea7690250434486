"""Event markers: the core's schedule from Python, route files' markers, tread sim's report and
named commands (issue 12 part 3)."""

import json
import math

import pytest

import tread
from tread.cli import main
from tread.route import RouteError, builtin_routes, load_route, parse_route


def straight(length=4.0):
    path = tread.Path.quintic([(0, 0, 0), (length, 0, 0)])
    return tread.Trajectory.generate(path, tread.Constraints(max_velocity=1.0, max_acceleration=1.0))


def route_doc(markers, **extra):
    doc = {"format": "tread-route", "version": 1, "constraints": {"max_velocity": 1, "max_acceleration": 1},
           "paths": [{"name": "p", "builder": "quintic", "waypoints": [[0, 0, 0], [4, 0, 0]], "markers": markers}]}
    doc.update(extra)
    return doc


def test_schedule_fires_each_marker_once_in_planned_order_on_one_jump():
    trajectory = straight()
    markers = tread.EventMarkerSchedule([tread.EventMarker("late", tread.MarkerAnchor.distance, 3.0),
                                         tread.EventMarker("early", tread.MarkerAnchor.time, 1.0),
                                         tread.EventMarker("end", tread.MarkerAnchor.distance_before_end, 0.0)],
                                        trajectory)
    assert markers.update(0.1, 0.1) == []
    assert markers.update(3.5, 4.0) == [1, 0]
    assert markers.update(2.0, 4.1) == []  # backwards: nothing again
    assert markers.finish() == [2]
    assert markers.fired_count == 3
    markers.reset()
    assert markers.update(trajectory.length, 5.0) == [1, 0, 2]


def test_schedule_rejects_a_marker_beyond_the_plan_naming_it():
    with pytest.raises(ValueError, match=r"markers\[0\]\.value must be finite and in \[0, 5(\.0{12,}\d)?\], got 6"):
        tread.EventMarkerSchedule([tread.EventMarker("x", tread.MarkerAnchor.time_before_end, 6.0)], straight())
    with pytest.raises(ValueError, match=r"markers\[0\]\.name must not be empty"):
        tread.EventMarkerSchedule([tread.EventMarker("", tread.MarkerAnchor.time, 1.0)], straight())


def test_named_commands_run_the_fired_markers_callbacks():
    markers = tread.EventMarkerSchedule([tread.EventMarker("intake", tread.MarkerAnchor.distance, 0.5),
                                         tread.EventMarker("score", tread.MarkerAnchor.time_before_end, 0.0)],
                                        straight())
    log = []
    commands = tread.NamedCommands()
    commands.register("intake", lambda: log.append("intake"))
    commands.register("score", lambda: log.append("score"))
    assert commands.names() == ["intake", "score"]
    assert commands.run(markers, markers.update(0.6, 1.0)) == ["intake"]
    assert commands.run(markers, markers.finish()) == ["score"]
    assert log == ["intake", "score"]
    with pytest.raises(TypeError, match="must be callable"):
        commands.register("x", 3)
    with pytest.raises(ValueError, match="must not be empty"):
        commands.register("", print)
    bare = tread.NamedCommands()
    markers.reset()
    with pytest.raises(KeyError, match="no command registered for marker"):
        bare.run(markers, markers.update(1.0, 1.0))


def test_route_markers_take_the_declared_length_unit():
    doc = route_doc([{"name": "a", "s": 100}, {"name": "b", "t": 1.5}, {"name": "c", "before_end_s": 10},
                     {"name": "d", "before_end_t": 0.5}])
    doc["units"] = {"length": "in", "angle": "deg"}
    doc["paths"][0]["waypoints"] = [[0, 0, 0], [157.48, 0, 0]]  # 4 m
    doc["constraints"] = {"max_velocity": 39.37, "max_acceleration": 39.37}
    spec = parse_route(doc).paths[0]
    assert spec.markers == [("a", "s", pytest.approx(2.54)), ("b", "t", 1.5), ("c", "before_end_s", pytest.approx(0.254)),
                            ("d", "before_end_t", 0.5)]
    schedule = spec.marker_schedule(spec.plan())
    assert schedule.resolved(0).distance == pytest.approx(2.54)
    assert schedule.resolved(2).distance == pytest.approx(spec.build().length - 0.254)


@pytest.mark.parametrize("marker, message", [
    ({"name": "a"}, "paths[0].markers[0]"),                       # no anchor
    ({"name": "a", "s": 1, "t": 1}, "paths[0].markers[0]"),       # two anchors
    ({"name": "a", "s": -1}, "paths[0].markers[0].s"),            # negative
    ({"name": "", "s": 1}, "paths[0].markers[0].name"),           # empty name
    ({"name": "a", "s": 1, "at": 2}, "paths[0].markers[0]"),      # unknown field
    ({"name": 3, "s": 1}, "paths[0].markers[0].name"),            # wrong type
])
def test_bad_route_markers_are_named(marker, message):
    with pytest.raises(RouteError) as error:
        parse_route(route_doc([marker]), "r.json")
    assert message in str(error.value)


def test_a_route_marker_beyond_the_path_is_refused_naming_path_and_marker():
    spec = parse_route(route_doc([{"name": "a", "s": 1}, {"name": "b", "s": 9}]), "r.json").paths[0]
    with pytest.raises(RouteError, match=r"r\.json: paths\[0\] \('p'\)\.markers\[1\]\.value must be finite and in \[0, 4"):
        spec.marker_schedule(spec.plan())


def test_tread_sim_reports_when_each_marker_fired(tmp_path, capsys):
    file = tmp_path / "r.json"
    file.write_text(json.dumps(route_doc([{"name": "halfway", "s": 2}, {"name": "at_end", "before_end_s": 0},
                                          {"name": "early", "t": 0.5}])))
    assert main(["sim", str(file), "--out", str(tmp_path / "out"), "--no-plot"]) == 0
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if "marker" in line]
    assert [line.split("'")[1] for line in lines] == ["early", "halfway", "at_end"]
    halfway = next(line for line in lines if "'halfway'" in line)
    fired_at = float(halfway.split("fired at ")[1].split(" s")[0])
    assert fired_at == pytest.approx(2.5, abs=0.25)  # planned at 2.5 s; a tracking lag is allowed


def test_tread_sim_refuses_a_marker_beyond_the_path_and_writes_nothing(tmp_path, capsys):
    file = tmp_path / "r.json"
    file.write_text(json.dumps(route_doc([{"name": "far", "before_end_t": 60}])))
    assert main(["sim", str(file), "--out", str(tmp_path / "out"), "--no-plot"]) == 1
    assert "markers[0].value" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_shipped_routes_markers_all_fire_once_in_tread_sim(tmp_path, capsys):
    file = builtin_routes()["frc_two_piece"]
    expected = sorted(name for spec in load_route(file).paths for name, _, _ in spec.markers)
    assert main(["sim", str(file), "--out", str(tmp_path), "--no-plot"]) == 0
    fired = sorted(line.split("'")[1] for line in capsys.readouterr().err.splitlines() if " marker '" in line)
    assert fired == expected and len(expected) == 3
