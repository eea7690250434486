"""DC motor model: presets, derived constants, and agreement with WPILib's DCMotor."""
import math

import pytest

import tread

wpimath_plant = pytest.importorskip("wpimath.system.plant")

FRC_PRESETS = [
    ("cim", "CIM"),
    ("neo", "NEO"),
    ("falcon500", "falcon500"),
    ("kraken_x60", "krakenX60"),
]


@pytest.mark.parametrize("ours, theirs", FRC_PRESETS)
def test_frc_presets_match_wpilib_dcmotor(ours, theirs):
    params = getattr(tread.MotorParams, ours)()
    peer = getattr(wpimath_plant.DCMotor, theirs)(1)
    assert params.stall_torque == pytest.approx(peer.stallTorque, rel=1e-12)
    assert params.stall_current == pytest.approx(peer.stallCurrent, rel=1e-12)
    assert params.free_current == pytest.approx(peer.freeCurrent, rel=1e-12)
    assert params.free_speed == pytest.approx(peer.freeSpeed, rel=1e-12)
    assert params.nominal_voltage == pytest.approx(peer.nominalVoltage, rel=1e-12)
    motor = tread.DcMotor(params)
    # Same derivation of R, kv, kt from the data sheet as WPILib (drivetrain_sim.md eq. 1-3).
    assert motor.resistance == pytest.approx(peer.R, rel=1e-12)
    assert motor.velocity_constant == pytest.approx(peer.Kv, rel=1e-12)
    assert motor.torque_constant == pytest.approx(peer.Kt, rel=1e-12)


@pytest.mark.parametrize("ours, theirs", FRC_PRESETS)
def test_current_matches_wpilib_below_free_speed(ours, theirs):
    motor = tread.DcMotor(getattr(tread.MotorParams, ours)())
    peer = getattr(wpimath_plant.DCMotor, theirs)(1)
    for fraction in (0.0, 0.25, 0.5, 0.9):
        speed = fraction * motor.params.free_speed
        assert motor.current(12.0, speed) == pytest.approx(peer.current(speed, 12.0), rel=1e-9)


def test_v5_presets_by_name_and_enum_agree():
    for name, cartridge in [("red", tread.V5Cartridge.red), ("green", tread.V5Cartridge.green),
                            ("blue", tread.V5Cartridge.blue)]:
        a = tread.MotorParams.vex_v5(name)
        b = tread.MotorParams.vex_v5(cartridge)
        assert (a.stall_torque, a.free_speed, a.current_limit) == (b.stall_torque, b.free_speed,
                                                                   b.current_limit)
    red = tread.DcMotor(tread.MotorParams.vex_v5("red"))
    assert red.torque(12.0, 0.0) == pytest.approx(2.1)
    assert red.current(12.0, 0.0) == pytest.approx(2.5)
    assert tread.rad_per_s_to_rpm(red.params.free_speed) == pytest.approx(100.0)
    assert tread.v5_cartridge_rpm("blue") == 600.0
    assert tread.v5_encoder_ticks_per_revolution(tread.V5Cartridge.green) == 900.0


def test_v5_peak_power_is_eleven_watts():
    motor = tread.DcMotor(tread.MotorParams.vex_v5("green"))
    speeds = [motor.params.free_speed * i / 2000 for i in range(2001)]
    assert max(motor.torque(12.0, w) * w for w in speeds) == pytest.approx(11.0, rel=1e-3)


def test_motor_params_keywords_and_current_limit():
    params = tread.MotorParams(stall_torque=3.0, stall_current=100.0, free_speed=500.0,
                               free_current=2.0, nominal_voltage=12.0, current_limit=30.0)
    motor = tread.DcMotor(params)
    assert motor.current(12.0, 0.0) == 30.0
    assert motor.current(-12.0, 0.0) == -30.0
    params.current_limit = None
    assert tread.DcMotor(params).current_limit == math.inf


def test_bad_motor_params_raise_value_error_naming_the_field():
    with pytest.raises(ValueError, match=r"^stall_torque must be finite and in \[1e-04, 10000\], got -1$"):
        tread.DcMotor(tread.MotorParams(stall_torque=-1.0))
    with pytest.raises(ValueError, match=r"^free_current must be finite, >= 0 and < stall_current"):
        tread.DcMotor(tread.MotorParams(stall_current=5.0, free_current=6.0))
    with pytest.raises(ValueError, match=r"^current_limit must be finite and in \[0.001, 1e\+05\], got nan$"):
        tread.DcMotor(tread.MotorParams(current_limit=math.nan))
    with pytest.raises(ValueError, match=r"^cartridge must be 'red', 'green' or 'blue', got 'pink'$"):
        tread.MotorParams.vex_v5("pink")
