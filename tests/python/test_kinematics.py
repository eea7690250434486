import math

import numpy as np
import pytest

import tread


def test_wheel_speeds_for_a_chassis_speed():
    k = tread.DifferentialKinematics(0.3)
    w = k.to_wheel_speeds(1.0, 2.0)
    assert (w.left, w.right) == pytest.approx((0.7, 1.3))
    assert k.to_wheel_speeds(tread.ChassisSpeeds(1.0, 2.0)) == w
    c = k.to_chassis_speeds(0.7, 1.3)
    assert (c.v, c.omega) == pytest.approx((1.0, 2.0))
    assert tuple(k.to_chassis_speeds(w)) == pytest.approx((1.0, 2.0))
    assert k.track_width == 0.3


def test_bulk_round_trip_with_float64_arrays():
    k = tread.DifferentialKinematics(0.42)
    rng = np.random.default_rng(0)
    v = rng.uniform(-3, 3, 100)
    omega = rng.uniform(-5, 5, 100)
    left, right = k.to_wheel_speeds(v, omega)
    assert left.dtype == np.float64 and left.shape == (100,)
    np.testing.assert_allclose(right - left, omega * 0.42)
    v2, omega2 = k.to_chassis_speeds(left, right)
    np.testing.assert_allclose(v2, v, atol=1e-12)
    np.testing.assert_allclose(omega2, omega, atol=1e-12)


def test_desaturate_keeps_curvature():
    k = tread.DifferentialKinematics(0.3)
    w = tread.DifferentialKinematics.desaturate(k.to_wheel_speeds(2.0, 3.0), 1.5)
    assert max(abs(w.left), abs(w.right)) == 1.5
    c = k.to_chassis_speeds(w)
    assert c.omega / c.v == pytest.approx(1.5)


def test_desaturate_angular_priority_keeps_the_turn():
    k = tread.DifferentialKinematics(0.4)
    w = k.desaturate_angular_priority(k.to_wheel_speeds(2.0, 3.0), 1.5)
    c = k.to_chassis_speeds(w)
    assert c.omega == pytest.approx(3.0)
    assert c.v == pytest.approx(0.9)


def test_bulk_desaturate_respects_the_limit():
    rng = np.random.default_rng(2)
    left, right = rng.uniform(-4, 4, (2, 500))
    for f in (tread.DifferentialKinematics.desaturate,
              tread.DifferentialKinematics.desaturate_angular_priority):
        a, b = f(left, right, 1.0)
        assert np.all(np.abs(a) <= 1.0) and np.all(np.abs(b) <= 1.0)
    with pytest.raises(ValueError, match="left and right must have the same length, got 3 and 2"):
        tread.DifferentialKinematics.desaturate(np.zeros(3), np.zeros(2), 1.0)


def test_desaturate_never_passes_nan():
    w = tread.DifferentialKinematics.desaturate(tread.WheelSpeeds(math.nan, 1.0), 1.0)
    assert (w.left, w.right) == (0.0, 0.0)


def test_rejects_bad_track_width():
    for bad, text in ((0.0, "0"), (-1.0, "-1"), (math.nan, "nan"), (math.inf, "inf")):
        with pytest.raises(ValueError, match=rf"track_width must be finite and in \[0.01, 10\], got {text}"):
            tread.DifferentialKinematics(bad)


def test_matches_wpilib_differential_drive_kinematics():
    kinematics = pytest.importorskip("wpimath.kinematics")
    theirs = kinematics.DifferentialDriveKinematics(0.55)
    ours = tread.DifferentialKinematics(0.55)
    rng = np.random.default_rng(9)
    for v, omega in rng.uniform(-4, 4, (50, 2)):
        w = theirs.toWheelSpeeds(kinematics.ChassisSpeeds(v, 0.0, omega))
        mine = ours.to_wheel_speeds(v, omega)
        assert (mine.left, mine.right) == pytest.approx((w.left, w.right), abs=1e-12)
        w.desaturate(2.0)
        mine = ours.desaturate(mine, 2.0)
        assert (mine.left, mine.right) == pytest.approx((w.left, w.right), abs=1e-12)
        c = theirs.toChassisSpeeds(kinematics.DifferentialDriveWheelSpeeds(v, omega))
        assert tuple(ours.to_chassis_speeds(v, omega)) == pytest.approx((c.vx, c.omega), abs=1e-12)
