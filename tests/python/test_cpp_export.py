"""tread export ROUTE --cpp: the route as a C++ header of constant data (issue 12 part 4).

tests/cpp/follow/exported_route_test.cpp compiles tests/data/exported/vex_skills.hpp, plans it
and drives it in the simulator; the first test here proves that header is what tread export
writes today from the shipped route, so the C++ test always runs the current exporter's output."""

import json
import re

import pytest

from data_dir import DATA
from tread.cli import main
from tread.cpp_export import export_cpp, identifier
from tread.route import RouteError, builtin_routes, load_route

CHECKED_IN = DATA / "exported" / "vex_skills.hpp"


@pytest.mark.parametrize("route, header", [(builtin_routes()["vex_skills"], CHECKED_IN),
                                           (DATA / "exported" / "features.json", DATA / "exported" / "features.hpp"),
                                           (DATA / "exported" / "routine.json", DATA / "exported" / "routine.hpp")])
def test_the_checked_in_headers_are_what_tread_export_writes_today(tmp_path, route, header):
    out = tmp_path / header.name
    assert main(["export", str(route), "--cpp", str(out)]) == 0
    assert out.read_text() == header.read_text(), f"regenerate: tread export {route} --cpp {header}"


def test_the_feature_route_uses_every_field_the_exporter_writes():
    text = (DATA / "exported" / "features.hpp").read_text()
    for field in (".tangent_scales =", ".tangent_lengths =", ".interior =", ".spacing =", ".tolerance =",
                  ".max_iterations =", ".max_deceleration =", ".max_angular_velocity =", ".max_jerk =",
                  ".end_velocity =", ".velocity_zones =", ".reversed = true", "Builder::kBezier",
                  "Builder::kSmoothed", "MarkerAnchor::distance,", "MarkerAnchor::time,",
                  "MarkerAnchor::distance_before_end,", "MarkerAnchor::time_before_end,"):
        assert field in text, field
    from tread import route_routine

    for kind in route_routine.STEP_FIELDS:  # every routine step, and every field a step can have
        name = "StepKind::k" + "".join(part.title() for part in kind.split("_"))
        assert f"{name}," in text or f"{name}}}" in text, kind
    for field in (".lead =", ".forwards = false", ".side = tread::route::StepSide::kRight", "WaitKind::kEvent",
                  "WaitKind::kFraction", "WaitKind::kDistance", "WaitKind::kTime", "StepUntil::kAny",
                  "StepUntil::kFirst", ".timeout =", ".max_speed =", ".min_speed =", ".early_exit_range =",
                  ".settle_error =", ".settle_heading_error =", ".settle_time =", ".stop_speed =", ".stop_time =",
                  "StepDirection::kClockwise", "StepDirection::kCounterClockwise", "StepDirection::kShortest",
                  ".branches = kBranches", ".commands = kCommands"):
        assert field in text, field


def test_the_header_carries_every_path_in_si_with_its_plan_duration():
    route = load_route(builtin_routes()["vex_skills"])
    text = export_cpp(route, "vex_skills")
    track_width = route.robot_track_width()
    for spec in route.paths:
        duration = spec.plan(spec.build(), track_width).duration
        assert f".planned_duration = {duration!r}" in text
        assert f".name = \"{spec.name}\"" in text
    sweep = route.path("sweep")
    x, y = sweep.data["points"][0]
    assert f"{{{x!r}, {y!r}}}" in text  # meters, exactly (shortest round-trip literal)
    assert f"{{\"intake_on\", tread::MarkerAnchor::distance, {6 * 0.0254!r}}}" in text  # 6 in
    assert "tread::MarkerAnchor::time_before_end, 0.25}" in text
    assert ".max_velocity = 1.524" in text  # 60 in/s


def test_a_reversed_quintic_gets_the_builders_heading_of_travel():
    route = load_route(builtin_routes()["frc_two_piece"])
    spec = route.path("back_to_goal")
    assert spec.reversed
    text = export_cpp(route, "frc")
    x, y, h = spec.data["poses"][0]
    import math
    assert f"{{{x!r}, {y!r}, {h + math.pi!r}}}" in text


def test_strings_are_escaped_for_cpp():
    doc = {"format": "tread-route", "version": 1, "constraints": {"max_velocity": 1, "max_acceleration": 1},
           "paths": [{"name": 'a"b\\c\né', "builder": "quintic", "waypoints": [[0, 0, 0], [2, 0, 0]],
                      "markers": [{"name": "??=", "s": 0}]}]}
    from tread.route import parse_route
    text = export_cpp(parse_route(doc), "x")
    assert '"a\\"b\\\\c\\012\\303\\251"' in text
    assert '"\\?\\?="' in text  # no trigraph


def test_identifiers_and_bad_namespaces():
    assert identifier("vex-skills 2") == "vex_skills_2"
    assert identifier("2025") == "route_2025"
    assert identifier("new") == "route_new" and identifier("tread") == "route_tread"
    with pytest.raises(RouteError, match="namespace must be a C\\+\\+ identifier"):
        export_cpp(load_route(builtin_routes()["vex_skills"]), "not valid")
    with pytest.raises(RouteError, match="not a keyword"):
        export_cpp(load_route(builtin_routes()["vex_skills"]), "class")


def test_an_invalid_route_writes_nothing_and_keeps_the_old_file(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"format": "tread-route", "version": 1, "paths": [
        {"name": "p", "builder": "quintic", "waypoints": [[0, 0, 0], [2, 0, 0]]}]}))  # no constraints
    out = tmp_path / "out.hpp"
    out.write_text("old")
    assert main(["export", str(bad), "--cpp", str(out)]) == 1
    assert "max_velocity and max_acceleration must be given" in capsys.readouterr().err
    assert out.read_text() == "old"
    beyond = tmp_path / "beyond.json"
    beyond.write_text(json.dumps({"format": "tread-route", "version": 1,
                                  "constraints": {"max_velocity": 1, "max_acceleration": 1},
                                  "paths": [{"name": "p", "builder": "quintic", "waypoints": [[0, 0, 0], [2, 0, 0]],
                                             "markers": [{"name": "m", "s": 3}]}]}))
    assert main(["export", str(beyond), "--cpp", str(tmp_path / "new.hpp")]) == 1
    assert "markers[0].value" in capsys.readouterr().err
    assert not (tmp_path / "new.hpp").exists()


def test_export_needs_a_format(tmp_path, capsys):
    assert main(["export", str(builtin_routes()["vex_skills"])]) == 1
    assert "--cpp" in capsys.readouterr().err


def test_every_shipped_route_exports(tmp_path):
    for name, file in builtin_routes().items():
        out = tmp_path / f"{name}.hpp"
        assert main(["export", str(file), "--cpp", str(out)]) == 0
        text = out.read_text()
        assert re.search(rf"namespace {name} \{{", text)
        assert text.count(".planned_duration =") == len(load_route(file).paths)


# --- tread export --jerryio: LemLib / path.jerryio text ------------------------------------------

def test_lemlib_text_round_trips_through_the_importer(tmp_path):
    from tread import importers

    route = load_route(builtin_routes()["vex_skills"])
    out = tmp_path / "sweep.txt"
    assert main(["export", str(builtin_routes()["vex_skills"]), "--jerryio", str(out), "--path", "sweep"]) == 0
    imported = importers.load(out)
    assert imported.raw["units"]["length"] == "in"
    back = imported.paths[0]
    assert back.builder == "bezier"
    original = route.path("sweep").data["points"]
    assert len(back.data["points"]) == len(original)
    for (x0, y0), (x1, y1) in zip(original, back.data["points"]):
        assert abs(x0 - x1) < 1e-12 and abs(y0 - y1) < 1e-12  # meters, as exact as the text's doubles
    reference = imported.reference["sweep"]
    speed = reference["speed"]
    assert 60 < speed.max() <= 127 + 1e-9  # 127 is the path's max_velocity
    assert abs(speed[0]) < 1e-3 and abs(speed[-1]) < 1e-3  # from rest to rest (0-127 scale)
    plan = route.path("sweep").plan(route.path("sweep").build(), route.robot_track_width())
    assert speed.max() == pytest.approx(127 * max(abs(v) for v in plan.sample_many(
        [plan.duration * k / 2000 for k in range(2001)])["velocity"]) / 1.524, rel=0.02)
    a = route.path("sweep").build()
    b = back.build()
    assert b.length == pytest.approx(a.length, abs=1e-9)


def test_lemlib_export_refuses_other_builders_and_unnamed_paths(tmp_path, capsys):
    file = str(builtin_routes()["vex_skills"])
    assert main(["export", file, "--jerryio", str(tmp_path / "a.txt"), "--path", "to_corner"]) == 1
    assert "only bezier paths export" in capsys.readouterr().err
    assert main(["export", file, "--jerryio", str(tmp_path / "a.txt")]) == 1
    assert "name one with --path" in capsys.readouterr().err
    assert main(["export", file, "--jerryio", str(tmp_path / "a.txt"), "--path", "nope"]) == 1
    assert "no path named 'nope'" in capsys.readouterr().err
    assert not (tmp_path / "a.txt").exists()
