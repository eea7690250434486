"""Route-level mirrored() / flipped(): the mirrored route's plan is the mirrored plan (issue 12 part 3)."""

import math

import numpy as np
import pytest

import tread
from tread import cli
from tread.route import builtin_routes, load_route, parse_route

FRC = tread.FieldSize(16.54, 8.07)
INCH, DEG = 0.0254, math.pi / 180


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def routed(kind):
    return {"format": "tread-route", "version": 1, "units": {"length": "in", "angle": "deg"},
            "constraints": {"max_velocity": 80, "max_acceleration": 100, "max_centripetal_acceleration": 90,
                            "track_width": 24, "velocity_zones": [{"start": 20, "end": 40, "max_velocity": 30}]},
            "start": [40, 30, 10],
            "paths": [
                {"name": "q", "builder": "quintic", "waypoints": [[40, 30, 10], [120, 80, 60], [200, 60, -30]],
                 "markers": [{"name": "lift", "s": 30}, {"name": "drop", "before_end_t": 0.2}]},
                {"name": "b", "builder": "bezier", "reversed": True,
                 "control_points": [[200, 60], [170, 60], [150, 20], [100, 20]]},
                {"name": "s", "builder": "smoothed", "points": [[100, 20], [150, 20], [150, 100]], "spacing": 3}],
            "routine": [
                {"step": "follow", "path": "q"},
                {"step": "turn_to_heading", "heading": 100, "direction": "clockwise"},
                {"step": "swing_to_heading", "heading": 45, "side": "left", "direction": "counter_clockwise"},
                {"step": "parallel", "branches": [
                    [{"step": "move_to_pose", "x": 150, "y": 40, "heading": 200, "lead": 0.3}],
                    [{"step": "command", "name": "lift"}]]},
                {"step": "turn_to_point", "x": 10, "y": 20, "direction": "shortest"},
                {"step": "move_to_point", "x": 60, "y": 70},
                {"step": "drive_distance", "distance": -20, "heading": 30},
                {"step": "wait_until", "distance": 5}]}


@pytest.mark.parametrize("kind", ["mirrored", "flipped"])
def test_a_mapped_route_plans_the_mapped_plan(kind):
    route = parse_route(routed(kind), "r.json")
    mapped = getattr(route, kind)(FRC)
    for spec in route.paths:
        plan = spec.plan()
        oracle = getattr(plan, kind)(FRC)             # the core maps the planned trajectory
        replanned = mapped.path(spec.name).plan()      # the route maps the waypoints, then plans
        assert replanned.duration == pytest.approx(plan.duration, rel=1e-12)  # measured: 3e-15
        for t in np.linspace(0.0, plan.duration, 201):
            a, b = oracle.sample(float(t)), replanned.sample(float(t))
            assert math.hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y) < 1e-9  # measured: 2e-14 m
            assert abs(wrap(a.pose.heading - b.pose.heading)) < 1e-9
            assert b.velocity == pytest.approx(a.velocity, abs=1e-9)
        assert mapped.path(spec.name).markers == spec.markers and mapped.path(spec.name).constraints == spec.constraints


def test_mirrored_targets_follow_equation_s1_and_swap_sides_and_directions():
    route = parse_route(routed("mirrored"), "r.json")
    mirrored = route.mirrored(FRC)
    length = FRC.length / INCH  # the field in the file's unit (in)
    raw = mirrored.raw
    for (x, y, h), (mx, my, mh) in zip(route.raw["paths"][0]["waypoints"], raw["paths"][0]["waypoints"]):
        assert (mx, my) == pytest.approx((length - x, y)) and wrap((mh - (180 - h)) * DEG) == pytest.approx(0, abs=1e-12)
    assert raw["paths"][1]["control_points"][0] == pytest.approx([length - 200, 60])
    steps = mirrored.routine
    assert steps[1].fields["heading"] == pytest.approx(80 * DEG) and steps[1].fields["direction"] == "counter_clockwise"
    assert steps[2].fields["side"] == "right" and steps[2].fields["direction"] == "clockwise"
    pose = steps[3].branches[0][0].fields
    assert (pose["x"], pose["y"]) == pytest.approx(((length - 150) * INCH, 40 * INCH))
    assert wrap(pose["heading"] - (180 - 200) * DEG) == pytest.approx(0, abs=1e-12) and pose["lead"] == 0.3
    assert steps[4].fields["direction"] == "shortest" and steps[6].fields["distance"] == pytest.approx(-20 * INCH)
    assert steps[6].fields["heading"] == pytest.approx(150 * DEG)
    assert mirrored.start_pose()[:2] == pytest.approx(((length - 40) * INCH, 30 * INCH))
    assert route.raw["paths"][0]["waypoints"][0] == [40, 30, 10]  # the original is unchanged


def test_flipped_targets_follow_equation_s2_and_keep_sides():
    route = parse_route(routed("flipped"), "r.json")
    flipped = route.flipped(FRC)
    length, width = FRC.length / INCH, FRC.width / INCH
    target = flipped.routine[5].fields
    assert (target["x"], target["y"]) == pytest.approx(((length - 60) * INCH, (width - 70) * INCH))
    assert flipped.routine[2].fields["side"] == "left" and flipped.routine[1].fields["direction"] == "clockwise"
    assert wrap(flipped.routine[1].fields["heading"] - (100 + 180) * DEG) == pytest.approx(0, abs=1e-12)
    twice = flipped.flipped(FRC)
    for a, b in zip(route.raw["paths"][0]["waypoints"], twice.raw["paths"][0]["waypoints"]):
        assert a[:2] == pytest.approx(b[:2], abs=1e-9) and wrap((a[2] - b[2]) * DEG) == pytest.approx(0, abs=1e-12)


def test_a_bad_field_is_refused_by_the_core():
    with pytest.raises(ValueError, match="field.length must be finite and > 0, got 0"):
        tread.FieldSize(0.0, 8.0)
    with pytest.raises(TypeError, match="field must be a tread.FieldSize"):
        load_route(builtin_routes()["frc_two_piece"]).mirrored((16.54, 8.07))


def test_tread_export_mirror_writes_the_mirrored_route(tmp_path):
    file = builtin_routes()["frc_two_piece"]
    out, expected = tmp_path / "red.hpp", tmp_path / "expected.hpp"
    assert cli.main(["export", str(file), "--cpp", str(out), "--mirror", "16.54,8.07"]) == 0
    from tread.cpp_export import export_cpp, identifier

    assert out.read_text() == export_cpp(load_route(file).mirrored(FRC), identifier(file.stem))
    assert cli.main(["export", str(file), "--cpp", str(out), "--mirror", "16.54"]) == 1
