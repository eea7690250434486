"""TrapezoidProfile: Python face, and agreement with WPILib's TrapezoidProfile."""

import math

import numpy as np
import pytest

from wpimath.trajectory import TrapezoidProfile as WpiTrapezoid  # peer, in requirements-dev.txt

import tread


def _wpilib(case, t):
    profile = WpiTrapezoid(WpiTrapezoid.Constraints(case["max_velocity"], case["max_acceleration"]))
    state = profile.calculate(
        t,
        WpiTrapezoid.State(case["start_pos"], case["start_vel"]),
        WpiTrapezoid.State(case["goal_pos"], case["goal_vel"]),
    )
    return profile.totalTime(), state


def _tread(case):
    return tread.TrapezoidProfile(
        case["max_velocity"],
        case["max_acceleration"],
        start=(case["start_pos"], case["start_vel"]),
        goal=(case["goal_pos"], case["goal_vel"]),
    )


def test_scenarios_match_wpilib_duration_and_states(scenarios):
    cases = scenarios["profiles_1d"]["trapezoid"]
    assert len(cases) == 200
    for case in cases:
        profile = _tread(case)
        total, _ = _wpilib(case, 0.0)
        assert profile.duration == pytest.approx(total, abs=1e-9), case["id"]
        # The reference time is printed to 6 decimals.
        assert profile.duration == pytest.approx(case["analytic_total_time"], abs=1e-6), case["id"]
        times = np.concatenate(
            [[case["t_query"]], np.linspace(0.0, 1.1 * total, 97), np.cumsum(profile.phase_durations)]
        )
        for t in times:
            _, expected = _wpilib(case, float(t))
            got = profile.sample(float(t))
            assert got.position == pytest.approx(expected.position, abs=1e-9), (case["id"], t)
            assert got.velocity == pytest.approx(expected.velocity, abs=1e-9), (case["id"], t)


def test_random_problems_that_wpilib_solves_continuously_match_it():
    # WPILib's profile is continuous (and then time-optimal) when the start can reach the goal
    # without braking past it: that is where the two must agree.
    rng = np.random.default_rng(7)
    compared = 0
    while compared < 500:
        v_max, a_max = rng.uniform(0.2, 4.0), rng.uniform(0.2, 8.0)
        p0, pf = rng.uniform(-5, 5, size=2)
        v0, vf = rng.uniform(-v_max, v_max, size=2)
        d = pf - p0
        if abs(vf * vf - v0 * v0) / (2 * a_max) > abs(d) or d * v0 < 0 or d * vf < 0:
            continue
        case = dict(max_velocity=v_max, max_acceleration=a_max, start_pos=p0, start_vel=v0,
                    goal_pos=pf, goal_vel=vf)
        profile = _tread(case)
        total, _ = _wpilib(case, 0.0)
        assert profile.duration == pytest.approx(total, abs=1e-9)
        for t in np.linspace(0.0, total, 17):
            _, expected = _wpilib(case, float(t))
            got = profile.sample(float(t))
            assert got.position == pytest.approx(expected.position, abs=1e-9)
            assert got.velocity == pytest.approx(expected.velocity, abs=1e-9)
        compared += 1


def test_start_too_fast_to_stop_stays_continuous_where_wpilib_jumps():
    # 2 m/s with 1 m/s^2 needs 2 m to stop; the goal is 0.1 m ahead. tread brakes through the
    # goal and comes back; WPILib's profile starts at a different velocity (a jump at t = 0).
    case = dict(max_velocity=3.0, max_acceleration=1.0, start_pos=0.0, start_vel=2.0,
                goal_pos=0.1, goal_vel=0.0)
    profile = _tread(case)
    assert profile.sample(0.0).velocity == 2.0
    assert profile.duration == pytest.approx(2.0 + 2.0 * math.sqrt(1.9), abs=1e-12)
    _, wpilib_start = _wpilib(case, 0.0)
    assert abs(wpilib_start.velocity - 2.0) > 0.5


def test_sample_fields_and_clamping():
    profile = tread.TrapezoidProfile(1.0, 2.0, start=(0.0, 0.0), goal=(3.0, 0.0))
    assert profile.duration == pytest.approx(3.5)
    s = profile.sample(1.0)
    assert isinstance(s, tread.ProfileState)
    assert (s.position, s.velocity, s.acceleration) == pytest.approx((0.75, 1.0, 0.0))
    assert tuple(profile.sample(-1.0)) == (0.0, 0.0, 2.0)
    assert tuple(profile.sample(99.0)) == (3.0, 0.0, 0.0)
    assert profile.phase_durations == pytest.approx([0.5, 2.5, 0.5])
    assert profile.start == (0.0, 0.0) and profile.goal == (3.0, 0.0)
    assert (profile.max_velocity, profile.max_acceleration) == (1.0, 2.0)


def test_sample_many_returns_float64_arrays_shaped_like_t():
    profile = tread.TrapezoidProfile(1.0, 2.0, start=(0.0, 0.2), goal=(-3.0, 0.0))
    t = np.linspace(-1.0, 6.0, 41)
    out = profile.sample_many(t)
    assert set(out) == {"position", "velocity", "acceleration"}
    for key, values in out.items():
        assert values.dtype == np.float64 and values.shape == t.shape, key
        expected = [getattr(profile.sample(float(x)), key) for x in t]
        np.testing.assert_array_equal(values, expected)
    grid = profile.sample_many([[0.0, 1.0], [2.0, 3.0]])
    assert grid["velocity"].shape == (2, 2)
    assert profile.sample_many([])["position"].shape == (0,)
    assert profile.sample_many(1.0)["position"].shape == ()


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(max_velocity=0.0), "max_velocity must be finite and in [1e-06, 1e+06], got 0"),
        (dict(max_velocity=float("nan")), "max_velocity must be finite and in [1e-06, 1e+06], got nan"),
        (dict(max_acceleration=-1.0), "max_acceleration must be finite and in [1e-06, 1e+06], got -1"),
        (dict(start=(0.0, float("nan"))), "start.velocity must be finite and in [-1e+06, 1e+06], got nan"),
        (dict(goal=(float("inf"), 0.0)), "goal.position must be finite and in [-1e+06, 1e+06], got inf"),
        (dict(goal=(1.0, float("-inf"))), "goal.velocity must be finite and in [-1e+06, 1e+06], got -inf"),
    ],
)
def test_bad_input_raises_value_error(kwargs, message):
    args = dict(max_velocity=1.0, max_acceleration=1.0, start=(0.0, 0.0), goal=(1.0, 0.0))
    args.update(kwargs)
    with pytest.raises(ValueError) as error:
        tread.TrapezoidProfile(**args)
    assert str(error.value).startswith(message)


def test_wrong_types_raise_type_error_naming_the_field():
    with pytest.raises(TypeError, match=r"^start must be a sequence of 2 numbers"):
        tread.TrapezoidProfile(1.0, 1.0, start=(0.0, 0.0, 0.0), goal=(1.0, 0.0))
    with pytest.raises(TypeError, match=r"^start must be a sequence of 2 numbers .*, got 'ab' \(str\)$"):
        tread.TrapezoidProfile(1.0, 1.0, start="ab", goal=(1.0, 0.0))
    with pytest.raises(TypeError, match=r"^goal\[1\] must be a number, got None"):
        tread.TrapezoidProfile(1.0, 1.0, start=(0.0, 0.0), goal=(1.0, None))


def test_direct_ramp_with_negative_velocities_is_the_mirror_of_the_positive_one():
    # Issue 9, part 9: (0, -3) -> (-1, -1) took 1.5 s while its mirror took 0.5 s.
    backward = tread.TrapezoidProfile(4.0, 4.0, start=(0.0, -3.0), goal=(-1.0, -1.0))
    forward = tread.TrapezoidProfile(4.0, 4.0, start=(0.0, 3.0), goal=(1.0, 1.0))
    assert backward.duration == pytest.approx(0.5, abs=1e-15)
    assert forward.duration == pytest.approx(0.5, abs=1e-15)
    t = np.linspace(0.0, 0.5, 51)
    np.testing.assert_allclose(backward.sample_many(t)["position"], -forward.sample_many(t)["position"],
                               rtol=0, atol=1e-15)


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_replanned_every_tick_along_a_direct_ramp_reaches_the_goal(sign):
    state = (0.0, 3.0 * sign)
    for _ in range(60):
        s = tread.TrapezoidProfile(4.0, 4.0, start=state, goal=(sign, sign)).sample(0.01)
        state = (s.position, s.velocity)
    assert state == pytest.approx((sign, sign), abs=1e-12)


def test_start_beyond_the_velocity_limit_brakes_at_the_acceleration_limit():
    profile = tread.TrapezoidProfile(1.0, 2.0, start=(0.0, 3.0), goal=(10.0, 0.0))
    assert profile.brake_duration == pytest.approx(1.0, abs=1e-15)
    assert profile.duration == pytest.approx(9.25, abs=1e-14)
    assert tuple(profile.sample(0.5)) == (1.25, 2.0, -2.0)
    assert profile.sample(1.0).velocity == 1.0
    assert not profile.goal_velocity_clamped


def test_goal_velocity_beyond_the_limit_is_clamped_and_reported():
    profile = tread.TrapezoidProfile(1.0, 2.0, start=(0.0, 0.0), goal=(5.0, -3.0))
    assert profile.goal_velocity_clamped
    assert profile.goal == (5.0, -1.0)
    assert tuple(profile.sample(profile.duration)) == (5.0, -1.0, 0.0)
