"""SCurveProfile: Python face, and time-optimality against Ruckig (1 DOF, default settings)."""

import math

import numpy as np
import pytest
import ruckig  # peer, in requirements-dev.txt

import tread
from data_dir import scurve_ruckig_divergences


class RuckigOneDof:
    """Ruckig with default settings and symmetric limits; duration or None when it fails."""

    def __init__(self):
        self.otg = ruckig.Ruckig(1)
        self.inp = ruckig.InputParameter(1)
        self.trajectory = ruckig.Trajectory(1)

    def duration(self, p):
        inp = self.inp
        inp.current_position, inp.current_velocity, inp.current_acceleration = [p["p0"]], [p["v0"]], [p["a0"]]
        inp.target_position, inp.target_velocity, inp.target_acceleration = [p["pf"]], [p["vf"]], [p["af"]]
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = (
            [p["max_velocity"]], [p["max_acceleration"]], [p["max_jerk"]])
        try:
            result = self.otg.calculate(inp, self.trajectory)
        except RuntimeError:
            return None
        if result not in (ruckig.Result.Working, ruckig.Result.Finished):
            return None
        return self.trajectory.duration


def build(p):
    return tread.SCurveProfile(
        p["max_velocity"], p["max_acceleration"], p["max_jerk"],
        start=(p["p0"], p["v0"], p["a0"]), goal=(p["pf"], p["vf"], p["af"]))


def starts_inside(p):
    v0, a0, j = p["v0"], p["a0"], p["max_jerk"]
    return (abs(v0) <= p["max_velocity"] and abs(a0) <= p["max_acceleration"]
            and abs(v0 + a0 * abs(a0) / (2 * j)) <= p["max_velocity"])


def check_feasible(profile, p):
    """Independent check: re-integrate the pieces from the start state, test the end state and
    the limits at every piece end and velocity extremum, and that sampling gives no NaN."""
    V, A, J = p["max_velocity"], p["max_acceleration"], p["max_jerk"]
    pos, vel, acc = p["p0"], p["v0"], p["a0"]
    inside = starts_inside(p)
    t_brake = profile.brake_duration
    total = 0.0
    for start_time, duration, jerk in profile.segments:
        assert duration > 0 and jerk in (-J, 0.0, J)
        if jerk == 0.0:
            # A zero-jerk piece is a cruise (a = 0) or holds an acceleration limit; hold it
            # exactly, or rounding left in a would grow over a long cruise.
            held = min((0.0, A, -A), key=lambda level: abs(acc - level))
            assert abs(acc - held) <= 1e-9 * A
            acc = held
        assert start_time == pytest.approx(total, abs=1e-12 * (1 + total))
        if jerk != 0.0 and 0.0 < -acc / jerk < duration:  # velocity extremum inside the piece
            tz = -acc / jerk
            v_extreme = vel + acc * tz + 0.5 * jerk * tz * tz
            if inside:
                assert abs(v_extreme) <= V * (1 + 1e-9)
        pos += duration * (vel + duration * (acc / 2 + duration * jerk / 6))
        vel += duration * (acc + duration * jerk / 2)
        acc += duration * jerk
        total += duration
        if total >= t_brake - 1e-12:
            assert abs(acc) <= A * (1 + 1e-9)
            inside = inside or abs(vel) <= V * (1 + 1e-9)
        if inside:
            assert abs(vel) <= V * (1 + 1e-9)
    assert total == pytest.approx(profile.duration, abs=1e-12 * (1 + total))
    assert (pos, vel, acc) == pytest.approx((p["pf"], p["vf"], p["af"]), abs=1e-8)
    t = np.linspace(0.0, profile.duration, 65)
    samples = profile.sample_many(t)
    for key in ("position", "velocity", "acceleration", "jerk"):
        assert np.all(np.isfinite(samples[key])), key
    end = profile.sample(profile.duration)
    assert (end.position, end.velocity, end.acceleration) == pytest.approx(
        (p["pf"], p["vf"], p["af"]), abs=1e-8)


def random_problems(count, seed):
    """Seeded problems: limits over decades, boundary values often exactly 0 or at a limit,
    starts up to 40 % beyond the limits (braking), goals inside and reachable."""
    rng = np.random.default_rng(seed)
    problems = []
    while len(problems) < count:
        V = 10 ** rng.uniform(-1.0, 1.0)
        A = 10 ** rng.uniform(-1.0, 1.3)
        J = 10 ** rng.uniform(-0.5, 2.7)

        def pick(limit, spread):
            u = rng.uniform()
            if u < 0.15:
                return 0.0
            if u < 0.22:
                return limit
            if u < 0.29:
                return -limit
            return float(rng.uniform(-spread * limit, spread * limit))

        spread = 1.4 if rng.uniform() < 0.3 else 1.0
        v0, a0, vf, af = pick(V, spread), pick(A, spread), pick(V, 1.0), pick(A, 1.0)
        if abs(vf - af * abs(af) / (2 * J)) > V:
            continue
        p0 = float(rng.uniform(-5, 5))
        pf = p0 if rng.uniform() < 0.03 else float(rng.uniform(-5, 5))
        problems.append(dict(p0=p0, v0=v0, a0=a0, pf=pf, vf=vf, af=af,
                             max_velocity=V, max_acceleration=A, max_jerk=J))
    return problems


def test_scenarios_match_ruckig_durations(scenarios):
    cases = scenarios["profiles_1d"]["jerk_limited"]
    assert len(cases) == 200
    peer = RuckigOneDof()
    for case in cases:
        profile = build(case)
        expected = peer.duration(case)
        assert expected is not None, case["id"]
        assert profile.duration == pytest.approx(expected, abs=1e-6), case["id"]
        check_feasible(profile, case)


def test_rest_to_rest_scenarios_are_the_symmetric_hand_solutions(scenarios):
    for case in scenarios["profiles_1d"]["jerk_limited"]:
        if not case["rest_to_rest"]:
            continue
        profile = build(case)
        half = profile.duration / 2
        mid = profile.sample(half)
        # Rest to rest, the velocity curve is symmetric: the midpoint is halfway there.
        assert mid.position == pytest.approx((case["p0"] + case["pf"]) / 2, abs=1e-9), case["id"]
        assert mid.acceleration == pytest.approx(0.0, abs=1e-9), case["id"]


class SweepResult:
    def __init__(self, problems):
        self.equal, self.tread_shorter, self.tread_longer, self.ruckig_failed = [], [], [], []
        peer = RuckigOneDof()
        for p in problems:
            profile = build(p)
            check_feasible(profile, p)
            expected = peer.duration(p)
            if expected is None:
                self.ruckig_failed.append(p)
            elif abs(profile.duration - expected) <= 1e-6:
                self.equal.append(p)
            elif profile.duration < expected:
                self.tread_shorter.append((p, profile.duration, expected))
            else:
                self.tread_longer.append((p, profile.duration, expected))


@pytest.fixture(scope="module")
def sweep():
    return SweepResult(random_problems(10_000, seed=20240611))


def test_random_sweep_is_never_slower_than_ruckig(sweep):
    assert sweep.tread_longer == []
    assert len(sweep.equal) >= 9_950


def test_random_sweep_where_ruckig_differs_tread_is_shorter_and_feasible(sweep):
    # check_feasible already passed for every profile of the sweep; here the divergent cases
    # are the ones Ruckig solves with a longer profile (bench/bench_profile.py reports them).
    for p, ours, theirs in sweep.tread_shorter:
        assert ours < theirs
    assert len(sweep.tread_shorter) <= 10


def test_random_sweep_ruckig_failures_are_still_planned(sweep):
    # Problems Ruckig rejects in step 1 (very long brakes at tiny jerk): tread still returns a
    # profile that check_feasible accepted.
    assert len(sweep.ruckig_failed) <= 100


# Problems where tread and Ruckig differ by more than 1e-6 s (tests/data/scurve_ruckig_divergences.json).
# Only tread's side is asserted here, so that a fix in Ruckig breaks nothing; the peer's side of
# them is reported by bench/bench_profile.py.
DIVERGENCES = scurve_ruckig_divergences()


@pytest.mark.parametrize("problem", DIVERGENCES["not_shortest"])
def test_known_divergences_tread_is_feasible_and_never_longer_than_ruckig(problem):
    profile = build(problem)
    check_feasible(profile, problem)
    assert profile.duration <= RuckigOneDof().duration(problem) + 1e-9


@pytest.mark.parametrize("problem", DIVERGENCES["misses_position"])
def test_tiny_problem_ends_exactly_at_the_goal(problem):
    # Durations ~1e-4 s: tread solves the position equation exactly, so it ends at the goal.
    profile = build(problem)
    check_feasible(profile, problem)
    assert abs(profile.sample(profile.duration).position - problem["pf"]) < 1e-12


def test_sample_fields_and_clamping():
    profile = tread.SCurveProfile(1.5, 1.0, 2.0, start=(0.0, 0.0, 0.0), goal=(6.0, 0.0, 0.0))
    assert profile.duration == pytest.approx(6.0)
    s = profile.sample(3.0)
    assert isinstance(s, tread.SCurveState)
    assert (s.position, s.velocity, s.acceleration, s.jerk) == pytest.approx((3.0, 1.5, 0.0, 0.0))
    assert tuple(profile.sample(-1.0)) == (0.0, 0.0, 0.0, 2.0)
    end = profile.sample(1e9)
    assert end.position == pytest.approx(6.0, abs=1e-12) and end.jerk == 0.0
    assert [d for _, d, _ in profile.segments] == pytest.approx([0.5, 1.0, 0.5, 2.0, 0.5, 1.0, 0.5])
    assert profile.brake_duration == 0.0
    assert (profile.max_velocity, profile.max_acceleration, profile.max_jerk) == (1.5, 1.0, 2.0)
    assert profile.start == (0.0, 0.0, 0.0) and profile.goal == (6.0, 0.0, 0.0)


def test_start_and_goal_may_omit_acceleration():
    short = tread.SCurveProfile(1.0, 1.0, 1.0, start=(0.0, 0.5), goal=(2.0, 0.0))
    full = tread.SCurveProfile(1.0, 1.0, 1.0, start=(0.0, 0.5, 0.0), goal=(2.0, 0.0, 0.0))
    assert short.duration == full.duration


def test_brake_when_start_is_beyond_the_velocity_limit():
    profile = tread.SCurveProfile(1.0, 10.0, 1.0, start=(0.0, 1.5, 0.0), goal=(20.0, 0.0, 0.0))
    assert profile.brake_duration == pytest.approx(1.0)
    assert profile.sample(1.0).velocity == pytest.approx(1.0)


def test_sample_many_returns_float64_arrays_shaped_like_t():
    profile = tread.SCurveProfile(1.0, 2.0, 5.0, start=(0.0, -0.3, 0.5), goal=(2.0, 0.7, -0.4))
    t = np.linspace(-0.5, profile.duration + 0.5, 57)
    out = profile.sample_many(t)
    assert set(out) == {"position", "velocity", "acceleration", "jerk"}
    for key, values in out.items():
        assert values.dtype == np.float64 and values.shape == t.shape, key
        np.testing.assert_array_equal(values, [getattr(profile.sample(float(x)), key) for x in t])
    assert profile.sample_many(np.zeros((3, 2)))["jerk"].shape == (3, 2)
    assert profile.sample_many([])["position"].shape == (0,)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(max_velocity=0.0), "max_velocity must be finite and in [1e-06, 1e+06], got 0"),
        (dict(max_acceleration=float("inf")), "max_acceleration must be finite and in [1e-06, 1e+06], got inf"),
        (dict(max_jerk=-1.0), "max_jerk must be finite and in [1e-06, 1e+06], got -1"),
        (dict(max_jerk=float("nan")), "max_jerk must be finite and in [1e-06, 1e+06], got nan"),
        (dict(start=(float("nan"), 0.0, 0.0)), "start.position must be finite and in [-1e+06, 1e+06], got nan"),
        (dict(start=(0.0, 0.0, float("inf"))), "start.acceleration must be finite and in [-1e+06, 1e+06], got inf"),
        (dict(goal=(1.0, 2.0, 0.0)), "goal.velocity must be finite and in [-1, 1], got 2"),
        (dict(goal=(1.0, 0.0, -3.0)), "goal.acceleration must be finite and in [-2, 2], got -3"),
        (dict(goal=(1.0, 1.0, -1.0)),
         "goal.velocity - goal.acceleration * |goal.acceleration| / (2 max_jerk) must be in "
         "[-max_velocity, max_velocity] = [-1, 1], got 1.5"),
    ],
)
def test_bad_input_raises_value_error(kwargs, message):
    args = dict(max_velocity=1.0, max_acceleration=2.0, max_jerk=1.0, start=(0.0, 0.0, 0.0),
                goal=(1.0, 0.0, 0.0))
    args.update(kwargs)
    with pytest.raises(ValueError) as error:
        tread.SCurveProfile(**args)
    assert str(error.value).startswith(message)


def test_start_beyond_limits_is_allowed_but_goal_is_not():
    tread.SCurveProfile(1.0, 1.0, 1.0, start=(0.0, 3.0, 5.0), goal=(1.0, 0.0, 0.0))
    with pytest.raises(ValueError):
        tread.SCurveProfile(1.0, 1.0, 1.0, start=(0.0, 0.0, 0.0), goal=(1.0, 3.0, 0.0))
    assert math.isfinite(
        tread.SCurveProfile(1.0, 1.0, 1.0, start=(0.0, -3.0, -5.0), goal=(1.0, 0.0, 0.0)).duration)


def test_wrong_types_raise_type_error_naming_the_field():
    args = dict(max_velocity=1.0, max_acceleration=2.0, max_jerk=1.0, goal=(1.0, 0.0, 0.0))
    with pytest.raises(TypeError, match=r"^start must be a sequence of 2 or 3 numbers"):
        tread.SCurveProfile(**args, start=(0.0,))
    with pytest.raises(TypeError, match=r"^start\[1\] must be a number, got 'x' \(str\)$"):
        tread.SCurveProfile(**args, start=(0.0, "x"))
