import json
import math

import pytest

from tread.route import RouteError, builtin_routes, load_route, parse_route, schema


def route(**path_fields):
    base = {"name": "p", "builder": "quintic", "waypoints": [[0, 0, 0], [2, 1, 0]]}
    base.update(path_fields)
    return {"format": "tread-route", "version": 1, "paths": [base]}


def test_units_are_converted_to_si():
    doc = route(waypoints=[[0, 0, 0], [100, 50, 90]])
    doc["units"] = {"length": "in", "angle": "deg"}
    spec = parse_route(doc).paths[0]
    assert spec.data["poses"][1] == pytest.approx((2.54, 1.27, math.pi / 2))


def test_spacing_and_tolerance_take_the_length_unit():
    doc = {"format": "tread-route", "version": 1, "units": {"length": "in"},
           "paths": [{"name": "s", "builder": "smoothed", "points": [[0, 0], [10, 0]], "spacing": 2,
                      "tolerance": 0.001, "weight_smooth": 0.3}]}
    data = parse_route(doc).paths[0].data
    assert data["spacing"] == pytest.approx(0.0508)
    assert data["tolerance"] == pytest.approx(0.0000254)
    assert data["weight_smooth"] == 0.3


def test_quintic_sampling_tolerance_takes_the_length_unit_and_reaches_the_builder():
    doc = route(waypoints=[[0, 0, 0], [80, 40, 0]], tolerance=0.001, spacing=2)
    doc["units"] = {"length": "in"}
    spec = parse_route(doc).paths[0]
    assert spec.data["tolerance"] == pytest.approx(0.0000254)
    assert spec.data["spacing"] == pytest.approx(0.0508)
    fine, coarse = spec.build(), parse_route(route(waypoints=[[0, 0, 0], [2.032, 1.016, 0]])).paths[0].build()
    assert fine.size > 3 * coarse.size  # 25 µm instead of the default 0.5 mm
    assert max(abs(d) for d in (fine.s[1:] - fine.s[:-1])) <= 0.0508 + 1e-12


def test_unknown_field_names_the_path_and_field():
    with pytest.raises(RouteError, match=r"r.json: paths\[0\]: unknown field\(s\) \['wayponts'\]"):
        parse_route(route(wayponts=[]), "r.json")


def test_missing_waypoints_is_reported():
    doc = route()
    del doc["paths"][0]["waypoints"]
    with pytest.raises(RouteError, match=r"paths\[0\]: 'waypoints' is a required property"):
        parse_route(doc, "r.json")


def test_bad_pose_points_at_the_waypoint():
    with pytest.raises(RouteError, match=r"paths\[0\]\.waypoints\[1\]"):
        parse_route(route(waypoints=[[0, 0, 0], [1, 2]]), "r.json")


def test_wrong_version_is_rejected():
    doc = route()
    doc["version"] = 2
    with pytest.raises(RouteError, match="version: 1 was expected"):
        parse_route(doc, "r.json")


def test_non_finite_numbers_are_rejected_with_their_place():
    with pytest.raises(RouteError, match=r"paths\[0\] \('p'\)\.waypoints\[1\]\[0\]: must be finite, got nan"):
        parse_route(route(waypoints=[[0, 0, 0], [float("nan"), 1, 0]]), "r.json")


def test_duplicate_names_are_rejected():
    doc = route()
    doc["paths"].append(dict(doc["paths"][0]))
    with pytest.raises(RouteError, match="duplicate path name 'p'"):
        parse_route(doc, "r.json")


def test_tangent_scales_need_one_per_waypoint():
    with pytest.raises(RouteError, match=r"tangent_scales: needs one entry per waypoint \(2\), got 1"):
        parse_route(route(tangent_scales=[1.0]), "r.json")


def test_invalid_json_reports_line_and_column(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{\n  "format": "tread-route",\n  "version": 1,,\n}')
    with pytest.raises(RouteError, match=r"bad.json:3:\d+: invalid JSON"):
        load_route(bad)


def test_missing_file_is_a_route_error(tmp_path):
    with pytest.raises(RouteError, match="cannot read"):
        load_route(tmp_path / "nope.json")


def test_builtin_routes_are_valid():
    routes = builtin_routes()
    assert routes, "tread ships built-in routes"
    for file in routes.values():
        parsed = load_route(file)
        assert parsed.paths


def test_schema_is_valid_json_schema():
    import jsonschema

    jsonschema.Draft202012Validator.check_schema(schema())


def test_unknown_path_name_lists_the_names():
    parsed = parse_route(route())
    with pytest.raises(KeyError, match=r"no path named 'q'.*\['p'\]"):
        parsed.path("q")


def test_constraints_merge_defaults_with_path_overrides_in_si():
    doc = route(constraints={"max_velocity": 20, "velocity_zones": [{"start": 10, "end": 20, "max_velocity": 5}]})
    doc["units"] = {"length": "in", "angle": "deg"}
    doc["constraints"] = {"max_velocity": 40, "max_acceleration": 80, "max_angular_velocity": 180}
    c = parse_route(doc).paths[0].constraints
    assert c["max_velocity"] == pytest.approx(20 * 0.0254)
    assert c["max_acceleration"] == pytest.approx(80 * 0.0254)
    assert c["max_angular_velocity"] == pytest.approx(math.pi)
    assert c["velocity_zones"][0] == pytest.approx({"start": 0.254, "end": 0.508, "max_velocity": 0.127})


def test_unknown_constraint_is_rejected():
    doc = route()
    doc["constraints"] = {"max_speed": 1.0}
    with pytest.raises(RouteError, match=r"constraints: unknown field\(s\) \['max_speed'\]"):
        parse_route(doc, "r.json")


def test_robot_section_builds_a_robot_in_si():
    doc = route()
    doc["units"] = {"length": "in", "angle": "deg"}
    doc["robot"] = {"preset": "vex_v5", "cartridge": "green",
                    "drivetrain": {"track_width": 12, "mass": 7.0, "wheel_radius": 1.625},
                    "sensors": {"imu_heading_noise": 0.1, "seed": 3}, "wheel_pid": {"kp": 1.5}}
    robot = parse_route(doc).robot()
    assert robot.drivetrain.track_width == pytest.approx(0.3048)
    assert robot.drivetrain.wheel_radius == pytest.approx(0.041275)
    assert robot.drivetrain.mass == 7.0
    assert robot.sensors.imu_heading_noise == pytest.approx(math.radians(0.1))
    assert robot.wheel_kp == 1.5


def test_robot_file_is_read_relative_to_the_route(tmp_path):
    (tmp_path / "bot.json").write_text(json.dumps({
        "format": "tread-robot", "version": 1, "units": {"length": "m"},
        "robot": {"preset": "frc_kitbot", "drivetrain": {"track_width": 0.6, "motor": "neo"}}}))
    doc = route()
    doc["robot"] = "bot.json"
    (tmp_path / "r.json").write_text(json.dumps(doc))
    robot = load_route(tmp_path / "r.json").robot()
    assert robot.drivetrain.track_width == 0.6


def test_bad_robot_field_names_the_field():
    doc = route()
    doc["robot"] = {"drivetrain": {"mass": 0.0}}
    with pytest.raises(RouteError, match=r"robot: mass must be finite and in \[0.01, 10000\], got 0"):
        parse_route(doc, "r.json").robot()
    doc["robot"] = {"drivetrain": {"masss": 1.0}}
    with pytest.raises(RouteError, match=r"robot\.drivetrain: unknown field\(s\) \['masss'\]"):
        parse_route(doc, "r.json")


def test_route_without_robot_uses_the_kitbot():
    robot = parse_route(route()).robot()
    assert robot.drivetrain.motors_per_side == 2
