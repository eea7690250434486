"""Trajectory guarantees checked by an oracle that is not tread.

The C++ sweeps measure the limits with the trajectory's own interpolated curvature, and their
optimum runs on tread's own path interpolation. Here the true curve comes from the builder's
polynomial coefficients alone (QuinticHermiteSpline.coefficients, CubicBezierChain.control_points),
evaluated in numpy (tests/python/oracle_geometry.py): over seeded random quintic and Bezier paths
of 2-8 waypoints with tight and loose limits of every kind, every limit holds at 1 ms samples
within 1e-9 relative on the true geometry, and every case's jerk-free duration (the trajectory's
own, or Trajectory.jerk_free_duration with a jerk limit) is within 0.1 % of an independent
forward-backward optimum on a 1 mm arc-length grid of the true curve.

TREAD_ORACLE_SWEEP=<count> runs another number of cases (default 2000)."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

import tread
from oracle_geometry import TrueCurve, bezier_coefficients, limits_excess, optimal_durations
from random_paths import random_constraints, random_curve, random_poses

COUNT = int(os.environ.get("TREAD_ORACLE_SWEEP", "2000"))
EXCESS = 1e-9
OPTIMALITY = 1e-3


def generate(path: tread.Path, c: tread.Constraints) -> tuple[tread.Trajectory, tread.Constraints]:
    """The trajectory, from rest when the requested start or end speed is infeasible."""
    try:
        return tread.Trajectory.generate(path, c), c
    except ValueError as error:
        assert str(error).startswith(("start_velocity", "end_velocity")), str(error)
        c.start_velocity = 0.0
        c.end_velocity = 0.0
        return tread.Trajectory.generate(path, c), c


def sample_times(duration: float) -> np.ndarray:
    return np.append(np.arange(0.0, duration, 1e-3), duration)


def test_true_curve_matches_the_builders_evaluation():
    # The oracle's coefficients describe the same curve as the builder (checked once, so that the
    # sweep below measures tread's trajectory against the builder's curve, not a different one).
    rng = np.random.default_rng(5)
    for _ in range(20):
        curve_object, curve, _ = random_curve(rng)
        for k in range(curve_object.segment_count):
            for u in (0.0, 0.3, 1.0):
                d = curve_object.evaluate(k, u)
                p = TrueCurve._poly(curve.c, np.array([k]), np.array([u]))[0]
                assert math.dist((d.position.x, d.position.y), p) < 1e-12
        path = curve_object.to_path()
        assert abs(path.length - curve.length) < 1e-9 * curve.length
        g = curve.geometry(np.asarray(path.s))
        assert np.max(np.hypot(g["x"] - path.x, g["y"] - path.y)) < 1e-9


def test_coefficient_arrays_are_read_only_float64():
    spline = tread.QuinticHermiteSpline.through([(0, 0, 0), (2, 1, 0.5), (4, 0, 0)])
    c = spline.coefficients
    assert c.shape == (2, 6, 2) and c.dtype == np.float64
    with pytest.raises(ValueError):
        c[0, 0, 0] = 1.0
    np.testing.assert_allclose(c[0, 0], [0, 0], atol=1e-15)
    np.testing.assert_allclose(c[-1].sum(axis=0), [4, 0], atol=1e-12)  # r(1) of the last segment
    chain = tread.CubicBezierChain.from_points([(0, 0), (1, 0), (2, 1), (3, 1)])
    p = chain.control_points
    assert p.shape == (1, 4, 2) and p.dtype == np.float64
    np.testing.assert_array_equal(p[0], [[0, 0], [1, 0], [2, 1], [3, 1]])
    with pytest.raises(ValueError):
        p[0, 0, 0] = 1.0


def test_the_oracle_is_exact_on_a_parabola():
    # Analytic case for the oracle itself: y = x², x in [0, 1], as a cubic Bezier, has length
    # sqrt(5)/2 + asinh(2)/4, curvature 2 / (1 + 4x²)^1.5 and dκ/ds = -24x / (1 + 4x²)^3.
    curve = TrueCurve(bezier_coefficients([[[0, 0], [1 / 3, 0], [2 / 3, 1 / 3], [1, 1]]]))
    assert abs(curve.length - (math.sqrt(5) / 2 + math.asinh(2) / 4)) < 1e-13
    s = np.linspace(0, curve.length, 1001)
    g = curve.geometry(s)
    x = g["x"]
    np.testing.assert_allclose(g["y"], x * x, atol=1e-14)
    # The arc length from 0 to x, in closed form, is s.
    exact_s = (x * np.sqrt(1 + 4 * x * x)) / 2 + np.arcsinh(2 * x) / 4
    np.testing.assert_allclose(exact_s, s, atol=1e-12)
    np.testing.assert_allclose(g["curvature"], 2 / (1 + 4 * x * x) ** 1.5, rtol=1e-12)
    np.testing.assert_allclose(g["dcurvature"], -24 * x / (1 + 4 * x * x) ** 3, atol=1e-11)


@pytest.fixture(scope="module")
def sweep():
    """Every case of the sweep: its curve, constraints, trajectory and the excess of each limit."""
    rng = np.random.default_rng(20261217)
    cases = []
    for index in range(COUNT):
        curve_object, curve, kind = random_curve(rng)
        path = curve_object.to_path()
        c = random_constraints(rng, path.length, jerk=rng.uniform() < 0.25)
        trajectory, c = generate(path, c)
        samples = trajectory.sample_many(sample_times(trajectory.duration))
        geometry = curve.geometry(samples["s"])
        sign = -1.0 if c.reversed else 1.0
        excess = limits_excess(samples, geometry, c, sign)
        position = float(np.max(np.hypot(samples["x"] - geometry["x"], samples["y"] - geometry["y"])))
        cases.append({"index": index, "kind": kind, "curve": curve, "c": c, "trajectory": trajectory,
                      "excess": excess, "position": position})
    return cases


def test_no_limit_is_exceeded_on_the_true_geometry(sweep):
    assert len(sweep) == COUNT
    worst = {}
    failures = []
    for case in sweep:
        for name, value in case["excess"].items():
            if value > worst.get(name, (-math.inf,))[0]:
                worst[name] = (value, case["index"])
            if value > EXCESS:
                failures.append(f"case {case['index']} ({case['kind']}) {name} +{value:.3g}: {case['c']!r}")
        # The robot is on the true curve within the builder's position tolerance (0.5 mm).
        assert case["position"] < 5.5e-4, (case["index"], case["position"])
    print("\nworst relative excess per limit on the true geometry:",
          {name: f"{value:.2e} (case {i})" for name, (value, i) in sorted(worst.items())})
    assert not failures, "\n".join(failures[:20])
    # Every limit kind was exercised, and bound somewhere.
    for name in ("velocity", "acceleration", "deceleration", "centripetal", "angular", "wheel_speed",
                 "wheel_acceleration", "jerk", "zone0"):
        assert name in worst, name
        assert worst[name][0] > -1e-3, (name, worst[name])


def test_no_limit_is_exceeded_across_the_joints_on_the_true_geometry(sweep):
    # The 1 ms samples above fall on a joint's 1 um step only where the robot crawls over it, out of
    # a stop (eq. 12c): here every joint of every case is sampled densely in time, from 2 um before
    # it to 4 um after (measured: 5,839 joints, worst 1.9e-13). Reproducer of eq. 11c and 12d of
    # docs/derivations/time_parameterization.md: with the path's cubic on those steps, cases 252,
    # 1096 and 1823 left their stops up to 4.2 % over the wheel acceleration limit, and cases 5,
    # 375, 1864 and 1939 crossed a joint up to 0.29 % over max_angular_velocity.
    failures = []
    worst = -math.inf
    checked = 0
    for case in sweep:
        trajectory, c, curve = case["trajectory"], case["c"], case["curve"]
        length = trajectory.length
        for joint, *_ in curve.joints():
            t0 = trajectory.time_at_distance(max(joint - 2e-6, 0.0))
            t1 = trajectory.time_at_distance(min(joint + 4e-6, length))
            samples = trajectory.sample_many(np.linspace(t0, t1, 65))
            excess = limits_excess(samples, curve.geometry(samples["s"]), c, -1.0 if c.reversed else 1.0)
            for name, value in excess.items():
                if name.endswith("_fd"):
                    continue  # differences over sub-millisecond intervals: rounding, not the limit
                worst = max(worst, value)
                if value > EXCESS:
                    failures.append(f"case {case['index']} ({case['kind']}) joint at {joint:.6f} m {name} +{value:.3g}")
            checked += 1
    print(f"\n{checked} joints, worst relative excess across them {worst:.2e}")
    assert checked > 1000, checked
    assert not failures, "\n".join(failures[:20])


@pytest.fixture(scope="module")
def optimality(sweep):
    """The jerk-free duration / the oracle's optimum of every case, and which have a wheel limit.

    With a jerk limit the trajectory is not time-optimal (docs/derivations/time_parameterization.md,
    section 7); its jerk_free_duration is the jerk-free trajectory tread plans for the same request,
    compared with the oracle's optimum of the request without the jerk limit."""
    requests = []
    durations = []
    for case in sweep:
        c = case["c"]
        if math.isfinite(c.max_jerk):
            c = tread.Constraints(**{**_fields(c), "max_jerk": math.inf})
            durations.append(case["trajectory"].jerk_free_duration)
        else:
            durations.append(case["trajectory"].duration)
        requests.append((case["curve"], c))
    ratios = np.array(durations) / np.array(optimal_durations(requests))
    wheel = np.array([math.isfinite(case["c"].max_wheel_acceleration) for case in sweep])
    for label, mask in (("without", ~wheel), ("with", wheel)):
        r = ratios[mask]
        print(f"\njerk-free duration / true optimum, {label} max_wheel_acceleration, {r.size} cases: "
              f"[{r.min():.6f}, {r.max():.6f}], median {np.median(r):.6f}, "
              f"outside 0.1 %: {int(np.sum(np.abs(r - 1) > OPTIMALITY))}")
    return ratios


def _fields(c: tread.Constraints) -> dict:
    names = ("max_velocity", "max_acceleration", "max_deceleration", "max_centripetal_acceleration",
             "max_angular_velocity", "track_width", "max_wheel_speed", "max_wheel_acceleration", "max_jerk",
             "start_velocity", "end_velocity", "reversed")
    out = {name: getattr(c, name) for name in names}
    out["velocity_zones"] = [(z.start_distance, z.end_distance, z.max_velocity) for z in c.velocity_zones]
    return {name: value for name, value in out.items() if value is not None}


def _outside(sweep, ratios, mask, bound):
    return [f"case {case['index']} ({case['kind']}) ratio {r:.6f}: {case['c']!r}"
            for case, r, m in zip(sweep, ratios, mask) if m and abs(r - 1) > bound]


def _wheel(sweep) -> np.ndarray:
    return np.array([math.isfinite(case["c"].max_wheel_acceleration) for case in sweep])


def test_duration_is_within_a_tenth_of_a_percent_of_the_true_optimum(sweep, optimality):
    # Every case without a wheel acceleration limit (1,368 of the 2,000; measured worst 1.0006).
    assert optimality.size == COUNT
    bad = _outside(sweep, optimality, ~_wheel(sweep), OPTIMALITY)
    assert not bad, f"{len(bad)} cases:\n" + "\n".join(bad[:20])


def test_duration_with_a_wheel_acceleration_limit_stays_within_two_tenths_of_a_percent(sweep, optimality):
    # A wider guard, so that a regression past 0.1 % shows how far it went (measured at 2,000 cases:
    # 632 with max_wheel_acceleration, 0.99955-1.00086).
    bad = _outside(sweep, optimality, _wheel(sweep), 2e-3)
    assert not bad, f"{len(bad)} cases:\n" + "\n".join(bad[:20])


def test_duration_with_a_wheel_acceleration_limit_is_within_a_tenth_of_a_percent(sweep, optimality):
    # Every case with a wheel acceleration limit (632 of the 2,000; measured 0.99955-1.00086; 18 were
    # beyond before the joint steps' rows of eq. 12d and the grid rule of eq. 14c,
    # docs/derivations/time_parameterization.md).
    bad = _outside(sweep, optimality, _wheel(sweep), OPTIMALITY)
    assert not bad, f"{len(bad)} cases:\n" + "\n".join(bad[:20])


def _near_cusp(rng: np.random.Generator):
    """Yields (spline, TrueCurve) for each quintic spline of 400 random pose lists whose true
    curvature exceeds 1e3 1/m somewhere (a near-cusp: |r'| dips toward 0 inside a segment).
    Lazily, so that a caller drawing from rng between splines changes the later pose lists."""
    for _ in range(400):
        poses = random_poses(rng, int(rng.integers(2, 9)))
        try:
            spline = tread.QuinticHermiteSpline.through(poses)
        except ValueError:
            continue
        curve = TrueCurve(spline.coefficients)
        if curve.max_curvature() >= 1e3:
            yield spline, curve


def _near_cusp_splines():
    """The near-cusp splines of the seeded pose lists alone (4 of them)."""
    return list(_near_cusp(np.random.default_rng(20261217)))


def test_near_cusp_paths_agree_with_the_true_curve():
    # Reproducer of an issue 9 finding: in case 1316 of the unfiltered sweep (|kappa| ~ 2.6e3 1/m
    # next to a waypoint) the 5-point rule took a step across the spike 2.4 µm short, so every
    # later sample sat 2.4 µm off its arc length and the curvature at one was 1.7 % off. With
    # eq. A5 of docs/paths.md (the adaptive rule where |r'| is not smooth across a step) the
    # samples' arc length, position and curvature are the true curve's (measured: length within
    # 1.1e-14 m, curvature within 6.3e-11 (1 + |kappa|)).
    splines = _near_cusp_splines()
    assert len(splines) >= 3
    worst = 0.0
    for spline, curve in splines:
        path = spline.to_path()
        assert abs(path.length - curve.length) < 1e-12 * curve.length
        s = np.asarray(path.s)
        g = curve.geometry(s)
        assert float(np.max(np.hypot(g["x"] - path.x, g["y"] - path.y))) < 1e-12
        worst = max(worst, float(np.max(np.abs(g["curvature"] - path.curvature) / (1 + np.abs(g["curvature"])))))
    assert worst < 1e-9, worst


# The 8th near-cusp spline of the trajectory test below: |kappa| up to 1.93e5 1/m (radius 5 µm).
SPIKE_POSES = [(-1.987130738491821, 1.2032548940484156, -0.8626257894477507),
               (-1.6767866604796717, -1.4441669696238484, -1.8320594221970474),
               (-2.0881568816719778, -1.8994817914155468, -1.6106191523113147),
               (-4.716227819218458, -0.8557131605263679, 1.7873967764658156),
               (-5.404449763740606, -2.417928582216973, -2.708880715759788)]


def test_a_near_cusp_spike_keeps_the_curvature_goal_between_samples():
    # Reproducer of an issue 9 finding: the sampler halved no step below 1 µm, and across this
    # spike (5 µm radius) steps of 0.85 µm left the path's cubic curvature 1.05e-4 (1 + |kappa|)
    # off the true curve between samples, 5x the goal, where the trajectory's margins reserve 2x
    # (docs/derivations/time_parameterization.md, eq. 11); its limits then failed by up to 4e-5
    # (angular, wheel speed) and 0.11 % (wheel acceleration). Only a segment with a stalled end
    # (where no step meets the goal) keeps the 1 µm floor now.
    spline = tread.QuinticHermiteSpline.through([tread.Pose2(*p) for p in SPIKE_POSES])
    curve = TrueCurve(spline.coefficients)
    assert curve.max_curvature() > 1.9e5
    path = spline.to_path()
    s = np.asarray(path.s)
    between = (s[:-1, None] + np.diff(s)[:, None] * (np.arange(1, 16) / 16.0)[None, :]).ravel()
    true = curve.geometry(between)["curvature"]
    ours = np.array([path.sample_at_distance(x).curvature for x in between])
    worst = float(np.max(np.abs(true - ours) / (1.0 + np.abs(true))))
    assert worst <= 2.0 * path.curvature_tolerance, worst


def test_near_cusp_trajectories_hold_every_limit_on_the_true_geometry():
    # 20 random requests on each near-cusp spline of 400 random pose lists, drawn from one
    # generator (8 splines, 160 trajectories). Failed (a strict xfail) until the sampler halved
    # steps below 1 µm across a spike (the test above): angular and wheel-speed limits by up to
    # 4e-5 relative, the wheel acceleration by 0.11 %.
    rng = np.random.default_rng(20261217)
    failures = []
    for spline, curve in _near_cusp(rng):
        path = spline.to_path()
        for _ in range(20):
            c = random_constraints(rng, path.length, jerk=rng.uniform() < 0.25)
            trajectory, c = generate(path, c)
            samples = trajectory.sample_many(sample_times(trajectory.duration))
            excess = limits_excess(samples, curve.geometry(samples["s"]), c, -1.0 if c.reversed else 1.0)
            failures += [f"{name} +{value:.3g}: {c!r}" for name, value in excess.items() if value > EXCESS]
    assert not failures, "\n".join(failures[:20])
