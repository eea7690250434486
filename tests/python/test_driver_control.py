"""Driver control from Python: the C++ DriverControl through the bindings (tread/chassis)."""

import math

import pytest

import tread


def lemlib_counts(value, deadband, min_output, curve):
    """LemLib's ExpoDriveCurve in joystick counts, written from its published formula (oracle)."""
    if abs(value) <= deadband:
        return 0.0
    g = abs(value) - deadband
    g_full = 127.0 - deadband
    i = curve ** (g - 127.0) * g
    i_full = curve ** (g_full - 127.0) * g_full
    return math.copysign((127.0 - min_output) * i / i_full + min_output, value)


def test_arcade_tank_and_curvature_mix_the_sticks():
    driver = tread.DriverControl()
    assert tuple(driver.arcade(0.4, 0.2)) == pytest.approx((0.2, 0.6))
    assert tuple(driver.tank(0.3, -0.7)) == (0.3, -0.7)
    assert tuple(driver.curvature(0.0, 1.0)) == (0.0, 0.0)
    assert tuple(driver.curvature(0.0, 1.0, quick_turn=True)) == (-1.0, 1.0)
    assert tuple(driver.curvature(0.5, 0.5)) == pytest.approx((0.25, 0.75))


def test_desaturation_keeps_the_ratio():
    command = tread.DriverControl().arcade(1.0, 0.5)
    assert command.right == 1.0
    assert command.left == pytest.approx(1.0 / 3.0)


def test_lemlib_curve_matches_lemlib_at_every_count():
    driver = tread.DriverControl(throttle=tread.InputCurve.lemlib(3, 10, 1.019))
    for counts in range(-127, 128):
        assert driver.shape_throttle(counts / 127) == pytest.approx(
            lemlib_counts(counts, 3, 10, 1.019) / 127, abs=1e-12)


def test_power_curve_and_deadband():
    driver = tread.DriverControl(turn=tread.InputCurve.power(2.0, deadband=0.2))
    assert driver.shape_turn(0.2) == 0.0
    assert driver.shape_turn(0.6) == pytest.approx(0.25)
    assert driver.shape_turn(-1.0) == -1.0
    assert driver.turn == tread.InputCurve.power(2.0, deadband=0.2)
    assert driver.turn.shape == tread.CurveShape.power


def test_curve_from_fields_equals_the_factory():
    assert tread.InputCurve("power", deadband=0.1, exponent=3.0) == tread.InputCurve.power(3.0, 0.1)
    assert tread.InputCurve(tread.CurveShape.exponential, gain=4.0) == tread.InputCurve.exponential(4.0)
    assert tread.InputCurve() == tread.InputCurve.linear()
    with pytest.raises(ValueError, match=r"^shape must be one of 'linear', 'power', 'exponential', got 'cubic'$"):
        tread.InputCurve("cubic")
    with pytest.raises((TypeError, ValueError), match="shape"):
        tread.InputCurve(3)


def test_bad_inputs_are_flagged_never_nan():
    driver = tread.DriverControl()
    command = driver.arcade(float("nan"), 0.5)
    assert tuple(command) == (-0.5, 0.5)
    assert command.faults == tread.DriverInputFault.non_finite and not command.ok
    clamped = driver.tank(1.5, -float("inf"))
    assert tuple(clamped) == (1.0, 0.0)
    assert clamped.faults == tread.DriverInputFault.non_finite | tread.DriverInputFault.out_of_range
    assert driver.tank(1.0, -1.0).ok


def test_bad_curves_raise_value_error_naming_the_field():
    with pytest.raises(ValueError, match=r"^throttle.deadband must be finite and in \[0, 1\), got 1$"):
        tread.DriverControl(throttle=tread.InputCurve.linear(1.0))
    with pytest.raises(ValueError, match=r"^turn.gain must be finite and >= 1, got 0.5$"):
        tread.DriverControl(turn=tread.InputCurve.exponential(0.5))
    with pytest.raises(ValueError, match=r"^curve must be finite and >= 1"):
        tread.InputCurve.lemlib(3, 10, 0.9)
    with pytest.raises(TypeError):
        tread.DriverControl().arcade("fast", 0.0)


def test_names_are_exported():
    for name in ("CurveShape", "DriveCommand", "DriverControl", "DriverInputFault", "InputCurve"):
        assert name in tread.__all__
