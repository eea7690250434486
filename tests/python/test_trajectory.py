"""tread.Constraints, tread.VelocityZone and tread.Trajectory from Python."""

import math

import numpy as np
import pytest

import tread


def line(length, spacing=0.005):
    n = int(round(length / spacing)) + 1
    s = np.linspace(0.0, length, n)
    zero = np.zeros(n)
    return tread.Path.from_samples(s, s.copy(), zero, zero, zero)


def arc(radius, angle, spacing=0.005):
    """A left-turning arc from the origin, heading +x; exact curvature 1/radius."""
    n = int(math.ceil(radius * angle / spacing)) + 1
    phi = np.linspace(0.0, angle, n)
    return tread.Path.from_samples(radius * phi, radius * np.sin(phi), radius * (1 - np.cos(phi)), phi,
                                   np.full(n, 1.0 / radius))


LIMITS = dict(max_velocity=3.0, max_acceleration=2.5)


def test_constraints_keywords_fields_and_repr():
    c = tread.Constraints(max_velocity=3.0, max_acceleration=2.5, max_centripetal_acceleration=2.0,
                          track_width=0.6, max_wheel_speed=3.0, velocity_zones=[(1.0, 2.0, 0.5)])
    assert c.max_velocity == 3.0 and c.track_width == 0.6
    assert c.max_deceleration is None
    assert math.isinf(c.max_jerk) and math.isinf(c.max_angular_velocity)
    assert c.velocity_zones == [tread.VelocityZone(1.0, 2.0, 0.5)]
    assert tuple(c.velocity_zones[0]) == (1.0, 2.0, 0.5)
    assert repr(c) == ("Constraints(max_velocity=3, max_acceleration=2.5, max_centripetal_acceleration=2, "
                       "track_width=0.6, max_wheel_speed=3, velocity_zones=[VelocityZone(start_distance=1, "
                       "end_distance=2, max_velocity=0.5)])")
    c.max_deceleration = 4.0
    assert c.max_deceleration == 4.0
    with pytest.raises(TypeError):
        tread.Constraints(3.0, 2.5)  # keywords only


@pytest.mark.parametrize("kwargs, message", [
    (dict(max_velocity=0.0, max_acceleration=1.0), "max_velocity must be in [1e-06, 1e+06] or inf (no limit), got 0"),
    (dict(max_velocity=1.0, max_acceleration=math.nan), "max_acceleration must be finite and in [1e-06, 1e+06], got nan"),
    (dict(LIMITS, max_wheel_speed=2.0), "track_width must be > 0 when max_wheel_speed is set, got 0"),
    (dict(LIMITS, start_velocity=-1.0), "start_velocity must be finite and in [0, 1e+06], got -1"),
    (dict(LIMITS, velocity_zones=[(2.0, 1.0, 1.0)]),
     "velocity_zones[0].end_distance must be finite and > start_distance 2, got 1"),
])
def test_constraints_reject_bad_fields(kwargs, message):
    with pytest.raises(ValueError) as error:
        tread.Constraints(**kwargs)
    assert str(error.value) == message


def test_constraints_reject_wrong_types_naming_the_field():
    with pytest.raises(TypeError) as error:
        tread.Constraints(**LIMITS, velocity_zones=[(0.0, 1.0)])
    assert str(error.value) == ("velocity_zones[0] must be a VelocityZone or a (start_distance, end_distance, "
                                "max_velocity) tuple, got (0.0, 1.0) (tuple)")


def test_straight_line_takes_the_trapezoid_time():
    trajectory = tread.Trajectory.generate(line(5.0), tread.Constraints(**LIMITS))
    assert trajectory.duration == pytest.approx(2.4 + 1.4 / 3.0, abs=1e-9)
    assert trajectory.jerk_free_duration == trajectory.duration
    state = trajectory.sample(0.6)
    assert (state.t, state.velocity, state.acceleration) == pytest.approx((0.6, 1.5, 2.5), abs=1e-9)
    assert state.s == pytest.approx(0.45, abs=1e-9)
    assert (state.x, state.y, state.heading) == (state.pose.x, state.pose.y, state.pose.heading)
    assert trajectory.sample(-1.0) == trajectory.sample(0.0)
    assert trajectory.sample(99.0) == trajectory.end_state


def test_circle_at_the_centripetal_limit_runs_at_sqrt_a_r():
    radius = 2.0
    speed = math.sqrt(2.0 * radius)
    c = tread.Constraints(**LIMITS, max_centripetal_acceleration=2.0, start_velocity=speed, end_velocity=speed)
    trajectory = tread.Trajectory.generate(arc(radius, math.pi), c)
    states = trajectory.sample_many(np.linspace(0.0, trajectory.duration, 101))
    np.testing.assert_allclose(states["velocity"], speed, atol=1e-9)
    np.testing.assert_allclose(states["angular_velocity"], speed / radius, atol=1e-9)
    assert trajectory.duration == pytest.approx(radius * math.pi / speed, abs=1e-9)


def test_sample_many_returns_float64_arrays_shaped_like_t():
    c = tread.Constraints(**LIMITS, max_centripetal_acceleration=1.5, track_width=0.5, max_wheel_speed=2.5)
    trajectory = tread.Trajectory.generate(arc(1.0, 2.0), c)
    t = np.linspace(0.0, trajectory.duration, 12).reshape(3, 4)
    states = trajectory.sample_many(t)
    expected = {"t", "s", "x", "y", "heading", "velocity", "angular_velocity", "acceleration", "jerk",
                "curvature", "left_velocity", "right_velocity", "left_acceleration", "right_acceleration"}
    assert set(states) == expected
    for name, values in states.items():
        assert values.dtype == np.float64 and values.shape == (3, 4), name
    one = trajectory.sample(float(t[1, 2]))
    assert states["x"][1, 2] == one.x
    assert states["left_velocity"][1, 2] == one.left_velocity
    assert trajectory.sample_many([0.1, 0.2])["t"].tolist() == pytest.approx([0.1, 0.2])
    assert trajectory.sample_many(np.array([], dtype=float))["s"].shape == (0,)


def test_time_at_distance_inverts_sampling():
    c = tread.Constraints(**LIMITS, max_centripetal_acceleration=1.5)
    trajectory = tread.Trajectory.generate(arc(1.0, 2.0), c)
    t = np.linspace(0.05, trajectory.duration - 0.05, 50)
    s = trajectory.sample_many(t)["s"]
    np.testing.assert_allclose(trajectory.times_at_distances(s), t, atol=1e-9)
    assert trajectory.time_at_distance(float(s[10])) == pytest.approx(t[10], abs=1e-9)
    assert trajectory.time_at_distance(-1.0) == 0.0


def test_reversed_uses_wpilib_signs():
    c = tread.Constraints(**LIMITS, track_width=0.5, reversed=True)
    trajectory = tread.Trajectory.generate(arc(2.0, 1.0), c)
    state = trajectory.sample(1.0)
    assert state.velocity < 0 and state.curvature == pytest.approx(-0.5)
    assert state.angular_velocity == pytest.approx(state.velocity * state.curvature)
    assert state.angular_velocity > 0
    assert abs(state.left_velocity) > abs(state.right_velocity)
    path = arc(2.0, 1.0).with_reversed(True)
    assert tread.Trajectory.generate(path, tread.Constraints(**LIMITS)).sample(1.0).velocity < 0


def test_velocity_zone_caps_the_speed():
    zone = tread.VelocityZone(start_distance=4.0, end_distance=6.0, max_velocity=1.0)
    trajectory = tread.Trajectory.generate(line(10.0), tread.Constraints(**LIMITS, velocity_zones=[zone]))
    states = trajectory.sample_many(np.arange(0.0, trajectory.duration, 1e-3))
    inside = (states["s"] >= 4.0) & (states["s"] <= 6.0)
    assert inside.any()
    assert states["velocity"][inside].max() <= 1.0 + 1e-12
    assert states["velocity"].max() == pytest.approx(3.0)


def test_join_chains_motion_and_checks_the_joint():
    first = tread.Trajectory.generate(line(2.0), tread.Constraints(**LIMITS, end_velocity=1.5))
    shifted = tread.Path.from_samples(np.linspace(0, 2, 401), np.linspace(2, 4, 401), np.zeros(401),
                                      np.zeros(401), np.zeros(401))
    second = tread.Trajectory.generate(shifted, tread.Constraints(**LIMITS, start_velocity=1.5))
    both = first.then(second)
    assert both.duration == pytest.approx(first.duration + second.duration)
    assert both.length == pytest.approx(4.0)
    assert both.sample(first.duration).velocity == pytest.approx(1.5)
    assert tread.Trajectory.join([first, second]).duration == both.duration
    with pytest.raises(ValueError, match=r"^parts\[1\] start velocity must be equal to the end velocity "
                                         r"of parts\[0\] \(1\.5 m/s\)"):
        first.then(tread.Trajectory.generate(shifted, tread.Constraints(**LIMITS)))


def test_infeasible_end_velocity_names_the_constraint_and_place():
    with pytest.raises(ValueError) as error:
        tread.Trajectory.generate(line(1.0), tread.Constraints(**LIMITS, end_velocity=2.5))
    assert str(error.value) == ("end_velocity must be <= 2.236 m/s, the fastest reachable at the end of the "
                                "path (1 m) accelerating at max_acceleration 2.5 m/s² from start_velocity "
                                "0 m/s, got 2.5")


def test_jerk_limit_holds_and_reports_the_jerk_free_time():
    c = tread.Constraints(max_velocity=2.0, max_acceleration=2.0, max_jerk=10.0)
    trajectory = tread.Trajectory.generate(line(6.0), c)
    assert trajectory.duration == pytest.approx(3.0 + 1.0 + 0.2, abs=1e-9)
    assert trajectory.jerk_free_duration == pytest.approx(4.0, abs=1e-9)
    t = np.arange(0.0, trajectory.duration, 1e-3)
    a = trajectory.sample_many(t)["acceleration"]
    assert np.max(np.abs(np.diff(a)) / 1e-3) <= 10.0 * (1 + 1e-9)
