"""Jerk-limited trajectories on a seeded sweep of realistic jerk limits (bench/bench_jerk.py's).

Not a timing test: each case's duration is compared with the jerk-free optimum of the same
request (Trajectory.jerk_free_duration), and every limit, the jerk included, is checked at 1 ms
samples on the true geometry by the oracle of tests/python/oracle_geometry.py (which shares no
code with tread's planner). The ramp time max(a, d) / max_jerk is drawn from 0.05-0.5 s, as in the
bench (whose docstring says why); the paths and the other limits are those of the oracle sweep's
generator (tests/python/random_paths.py).

TREAD_JERK_SWEEP=<count> runs another number of cases (default 150).
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from oracle_geometry import limits_excess
from random_paths import jerk_sweep

COUNT = int(os.environ.get("TREAD_JERK_SWEEP", "150"))
RAMP = (0.05, 0.5)
EXCESS = 1e-9
WORST_RATIO = 2.0


@pytest.fixture(scope="module")
def sweep():
    cases = []
    for case in jerk_sweep(COUNT, RAMP, seed=20261219):
        trajectory = case["trajectory"]
        c = case["c"]
        times = np.append(np.arange(0.0, trajectory.duration, 1e-3), trajectory.duration)
        samples = trajectory.sample_many(times)
        geometry = case["curve"].geometry(samples["s"])
        case["excess"] = limits_excess(samples, geometry, c, -1.0 if c.reversed else 1.0)
        case["ratio"] = trajectory.duration / trajectory.jerk_free_duration
        cases.append(case)
    return cases


def test_every_limit_holds_on_the_true_geometry(sweep):
    failures = [f"{name} +{value:.3g}: {case['c']!r}"
                for case in sweep for name, value in case["excess"].items() if value > EXCESS]
    assert not failures, "\n".join(failures[:20])
    # The jerk limit binds somewhere (the check can fail).
    assert max(case["excess"]["jerk"] for case in sweep) > -1e-6


def test_duration_is_within_twice_the_jerk_free_optimum(sweep):
    ratios = np.array([case["ratio"] for case in sweep])
    worst = sweep[int(np.argmax(ratios))]
    print(f"\nT / jerk-free over {len(sweep)} cases: median {np.median(ratios):.3f}, worst {ratios.max():.3f}")
    assert np.all(ratios >= 1.0 - 1e-9)
    assert ratios.max() < WORST_RATIO, f"{ratios.max():.3f}x: {worst['c']!r}"
    assert np.median(ratios) < 1.15


def test_a_straight_move_is_the_time_optimal_s_curve():
    # A rest-to-rest straight move that reaches both limits: L/v + v/a + a/J (eq. 19), to 2e-7
    # (the grid's rounding; main gives the same 4.2000009 s).
    import tread

    path = tread.Path.quintic([(0, 0, 0), (6, 0, 0)])
    c = tread.Constraints(max_velocity=2.0, max_acceleration=2.0, max_jerk=10.0)
    trajectory = tread.Trajectory.generate(path, c)
    assert trajectory.duration == pytest.approx(6 / 2 + 2 / 2 + 2 / 10, rel=1e-6)
    assert math.isclose(trajectory.jerk_free_duration, 6 / 2 + 2 / 2, rel_tol=1e-9)


def test_a_start_and_end_speed_cost_no_more_than_a_start_from_rest():
    # Case 49 of bench/bench_jerk.py's realistic sweep: a 12.9 m quintic path with a start and an
    # end speed, whose motion cannot be dilated (eq. 22). It took 2.92x its jerk-free time, against
    # 1.33x from rest to rest, until such a plan was made again under slowed limits (eq. 25).
    import tread
    from oracle_geometry import TrueCurve

    poses = [(-1.919283, 0.832561, 0.587388), (0.289923, 0.946951, -0.57154), (1.966778, 2.407745, 0.90837),
             (2.529266, 2.045927, 0.417775), (3.766251, 3.259506, 1.190314), (5.030388, 5.702378, 2.017237),
             (5.207895, 6.576331, 2.089989)]
    spline = tread.QuinticHermiteSpline.through(poses)
    path = spline.to_path()
    limits = dict(max_velocity=1.6888, max_acceleration=2.3882, max_centripetal_acceleration=1.6651,
                  max_angular_velocity=1.7738, track_width=0.5593, max_wheel_speed=1.6605,
                  max_wheel_acceleration=5.1534, max_jerk=5.854)
    moving = tread.Constraints(**limits, start_velocity=0.277, end_velocity=0.3625)
    trajectory = tread.Trajectory.generate(path, moving)
    from_rest = tread.Trajectory.generate(path, tread.Constraints(**limits))
    ratio = trajectory.duration / trajectory.jerk_free_duration
    rest_ratio = from_rest.duration / from_rest.jerk_free_duration
    assert ratio < 1.5, ratio
    assert ratio < rest_ratio * 1.05, (ratio, rest_ratio)
    assert trajectory.start_state.velocity == pytest.approx(0.277, abs=1e-12)
    assert trajectory.end_state.velocity == pytest.approx(0.3625, abs=1e-12)
    times = np.append(np.arange(0.0, trajectory.duration, 1e-3), trajectory.duration)
    samples = trajectory.sample_many(times)
    geometry = TrueCurve(spline.coefficients).geometry(samples["s"])
    excess = limits_excess(samples, geometry, moving, 1.0)
    assert max(excess.values()) <= EXCESS, excess
