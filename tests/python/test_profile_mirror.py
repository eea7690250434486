"""Both profiles are exact in every direction: the mirrored problem gives the mirrored profile."""

import numpy as np
import pytest

import tread


def _velocity(rng, limit, beyond):
    u = rng.uniform()
    if u < 0.1:
        return 0.0
    if u < 0.15:
        return limit
    if u < 0.2:
        return -limit
    return beyond * limit * rng.uniform(-1.0, 1.0)


def test_trapezoid_of_the_mirrored_problem_is_the_mirrored_profile():
    rng = np.random.default_rng(1909)
    for n in range(2000):
        v_max, a_max = rng.uniform(0.1, 4.0), rng.uniform(0.1, 8.0)
        p0, pf = rng.uniform(-5.0, 5.0, size=2)
        v0, vf = _velocity(rng, v_max, 1.5), _velocity(rng, v_max, 1.0)
        if n % 4 == 0 and abs(v0) <= v_max:
            pf = p0 + abs(vf - v0) * (v0 + vf) / (2.0 * a_max)  # the direct ramp, exactly
        forward = tread.TrapezoidProfile(v_max, a_max, start=(p0, v0), goal=(pf, vf))
        mirrored = tread.TrapezoidProfile(v_max, a_max, start=(-p0, -v0), goal=(-pf, -vf))
        total = forward.duration
        assert mirrored.duration == pytest.approx(total, rel=1e-12, abs=1e-12), n
        t = np.linspace(0.0, total, 41)
        f, m = forward.sample_many(t), mirrored.sample_many(t)
        scale = 1.0 + abs(p0) + abs(pf) + v_max * total
        np.testing.assert_allclose(m["position"], -f["position"], rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(m["velocity"], -f["velocity"], rtol=0, atol=1e-12 * (1 + v_max))


def test_scurve_of_the_mirrored_problem_is_the_mirrored_profile():
    rng = np.random.default_rng(2718)
    compared = 0
    while compared < 1000:
        v_max, a_max, j_max = np.exp(rng.uniform(np.log([0.05, 0.05, 0.1]), np.log([10.0, 30.0, 1000.0])))
        start = (rng.uniform(-5, 5), _velocity(rng, v_max, 1.4), _velocity(rng, a_max, 1.4))
        goal = (rng.uniform(-5, 5), _velocity(rng, v_max, 1.0), _velocity(rng, a_max, 1.0))
        if abs(goal[1] - goal[2] * abs(goal[2]) / (2 * j_max)) > v_max:
            continue
        compared += 1
        forward = tread.SCurveProfile(v_max, a_max, j_max, start=start, goal=goal)
        mirrored = tread.SCurveProfile(v_max, a_max, j_max, start=tuple(-x for x in start),
                                       goal=tuple(-x for x in goal))
        total = forward.duration
        assert mirrored.duration == pytest.approx(total, rel=1e-9, abs=1e-9), compared
        assert [s[2] for s in mirrored.segments] == [-s[2] for s in forward.segments]
        t = np.linspace(0.0, total, 41)
        f, m = forward.sample_many(t), mirrored.sample_many(t)
        scale = 1.0 + abs(start[0]) + abs(goal[0])
        np.testing.assert_allclose(m["position"], -f["position"], rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(m["velocity"], -f["velocity"], rtol=0, atol=1e-9 * (1 + v_max))
