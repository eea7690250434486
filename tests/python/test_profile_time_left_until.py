"""time_left_until(position) on both profiles, against an oracle that samples the profile."""

import math

import numpy as np
import pytest

import tread


def test_trapezoid_hand_solution_and_unreachable_positions():
    profile = tread.TrapezoidProfile(1.0, 2.0, start=(0.0, 0.0), goal=(3.0, 0.0))
    assert profile.time_left_until(0.0) == 0.0
    assert profile.time_left_until(0.25) == pytest.approx(0.5, abs=1e-15)
    assert profile.time_left_until(1.75) == pytest.approx(2.0, abs=1e-15)
    assert profile.time_left_until(3.0) == 3.5
    assert profile.time_left_until(3.0 + 1e-9) is None
    assert profile.time_left_until(float("nan")) is None


def test_trapezoid_overshoot_is_found_on_the_way_out():
    profile = tread.TrapezoidProfile(3.0, 1.0, start=(0.0, 2.0), goal=(0.1, 0.0))
    assert profile.time_left_until(0.1) == pytest.approx(2.0 - math.sqrt(3.8), abs=1e-15)
    assert profile.time_left_until(2.0) == pytest.approx(2.0, abs=1e-12)


def test_scurve_rest_to_rest_halfway_is_half_the_duration():
    profile = tread.SCurveProfile(2.0, 4.0, 20.0, start=(0.0, 0.0, 0.0), goal=(3.0, 0.0, 0.0))
    assert profile.time_left_until(1.5) == pytest.approx(profile.duration / 2, abs=1e-12)
    assert profile.time_left_until(3.0) == pytest.approx(profile.duration, abs=1e-12)
    assert profile.time_left_until(-0.1) is None


def _oracle(profile, targets, samples=4001):
    """First sample at or past each target (and the one before), from sample_many alone."""
    t = np.linspace(0.0, profile.duration, samples)
    position = profile.sample_many(t)["position"]
    offset = position[None, :] - np.asarray(targets)[:, None]
    tol = 1e-12 * (1.0 + np.abs(np.asarray(targets)))[:, None]
    crossed = (np.sign(offset) != np.sign(offset[:, :1])) | (np.abs(offset) <= tol)
    out = []
    for row in crossed:
        k = int(np.argmax(row)) if row.any() else None
        out.append(None if k is None else (t[max(k - 1, 0)], t[k]))
    return out


@pytest.mark.parametrize("kind", ["trapezoid", "scurve"])
def test_random_profiles_agree_with_the_sampled_oracle(kind):
    rng = np.random.default_rng(4242 if kind == "trapezoid" else 4343)
    for n in range(200):
        v_max, a_max = rng.uniform(0.1, 4.0), rng.uniform(0.2, 8.0)
        p0, pf = rng.uniform(-5, 5, size=2)
        v0, vf = rng.uniform(-1.3, 1.3) * v_max, rng.uniform(-1.0, 1.0) * v_max
        if kind == "trapezoid":
            profile = tread.TrapezoidProfile(v_max, a_max, start=(p0, v0), goal=(pf, vf))
        else:
            profile = tread.SCurveProfile(v_max, a_max, rng.uniform(1.0, 100.0),
                                          start=(p0, v0, rng.uniform(-1, 1) * a_max), goal=(pf, vf, 0.0))
        reached = profile.sample_many(np.linspace(0.0, profile.duration, 101))["position"]
        lo, hi = reached.min(), reached.max()
        targets = list(rng.uniform(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo), size=8)) + [pf]
        for target, bracket in zip(targets, _oracle(profile, targets)):
            got = profile.time_left_until(float(target))
            if bracket is not None:
                assert got is not None, (n, target)
                assert bracket[0] - 1e-12 <= got <= bracket[1] + 1e-12, (n, target, got, bracket)
            if got is not None:
                assert 0.0 <= got <= profile.duration
                assert profile.sample(got).position == pytest.approx(target, abs=1e-9 * (1 + abs(target)))
