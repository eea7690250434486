"""DrivetrainSim through the Python binding: shapes, physics sanity, determinism, errors."""
import math

import numpy as np
import pytest

import tread


def make_sim(**sensor_fields):
    return tread.DrivetrainSim(tread.DrivetrainParams.vex_v5("blue"),
                               tread.SensorParams(**sensor_fields))


def test_step_returns_truth_and_readings_as_objects():
    sim = make_sim(encoder_ticks_per_revolution=225.0)
    result = sim.step(6.0, 8.0, 0.01)
    assert isinstance(result, tread.SimStepResult)
    assert isinstance(result.state.pose, tread.Pose2)
    assert result.state.time == pytest.approx(0.01)
    assert result.sensors.timestamp == pytest.approx(0.01)
    assert result.state.pose == sim.pose
    assert result.left_voltage == 6.0 and result.right_voltage == 8.0
    assert not result.voltage_fault and not result.dt_fault
    for name in ("left_distance", "right_distance", "left_velocity", "right_velocity", "heading",
                 "heading_rate", "timestamp"):
        assert math.isfinite(getattr(result.sensors, name))


def test_keyword_construction_and_presets():
    params = tread.DrivetrainParams(mass=10.0, moment_of_inertia=0.5, wheel_radius=0.05,
                                    gear_ratio=1.0, motors_per_side=2,
                                    motor=tread.MotorParams.vex_v5("green"), track_width=0.35)
    assert params.traction_coefficient is None
    sim = tread.DrivetrainSim(params, initial_pose=tread.Pose2(1.0, 2.0, 0.5))
    assert tuple(sim.pose) == (1.0, 2.0, 0.5)
    kitbot = tread.DrivetrainParams.frc_kitbot(mass=60.0, traction_coefficient=1.1)
    assert kitbot.mass == 60.0 and kitbot.traction_coefficient == 1.1
    assert kitbot.motors_per_side == 2
    red = tread.DrivetrainParams.vex_v5(tread.V5Cartridge.red, gear_ratio=1.0)
    assert red.gear_ratio == 1.0
    assert tread.rad_per_s_to_rpm(red.motor.free_speed) == pytest.approx(100.0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'masss'"):
        tread.DrivetrainParams.vex_v5("blue", masss=3.0)


def test_free_speed_with_no_friction():
    params = tread.DrivetrainParams.vex_v5("green", rolling_resistance=0.0)
    sim = tread.DrivetrainSim(params)
    for _ in range(500):
        result = sim.step(12.0, 12.0, 0.01)
    expected = params.motor.free_speed / params.gear_ratio * params.wheel_radius
    assert result.state.velocity == pytest.approx(expected, rel=1e-9)
    assert result.state.angular_velocity == 0.0


def test_run_returns_numpy_columns_matching_step():
    voltages = np.column_stack([np.linspace(0, 12, 300), np.linspace(12, -4, 300)])
    a = make_sim(imu_heading_noise=0.01, seed=2)
    b = make_sim(imu_heading_noise=0.01, seed=2)
    out = a.run(voltages, 0.01)
    assert out["x"].shape == (300,) and out["x"].dtype == np.float64
    assert out["voltage_fault"].dtype == np.bool_
    for key, column in out.items():
        assert column.shape == (300,), key
    for i in range(300):
        r = b.step(voltages[i, 0], voltages[i, 1], 0.01)
        assert out["x"][i] == r.state.pose.x
        assert out["sensor_heading"][i] == r.sensors.heading
    assert out["time"][-1] == pytest.approx(3.0)
    assert np.all(np.diff(out["time"]) > 0)


def test_run_flags_non_finite_voltages_and_keeps_everything_finite():
    voltages = np.full((50, 2), 6.0)
    voltages[10, 0] = np.nan
    voltages[20, 1] = np.inf
    out = make_sim().run(voltages, 0.01)
    assert out["voltage_fault"].nonzero()[0].tolist() == [10, 20]
    assert out["left_voltage"][10] == 0.0
    for column in out.values():
        assert np.all(np.isfinite(column))


def test_run_rejects_wrong_shape():
    with pytest.raises(ValueError, match=r"voltages must have shape \(N, 2\)"):
        make_sim().run(np.zeros((5, 3)), 0.01)


def test_same_seed_same_readings_different_seed_different_noise():
    def headings(seed):
        sim = make_sim(imu_heading_noise=0.02, imu_rate_noise=0.01, seed=seed)
        return np.array([sim.step(5.0, 7.0, 0.01).sensors.heading for _ in range(100)])

    assert np.array_equal(headings(1), headings(1))
    assert np.all(headings(1) != headings(2))


def test_reset_restarts_the_same_experiment():
    sim = make_sim(imu_heading_noise=0.05, seed=4)
    first = [sim.step(9.0, 3.0, 0.01).sensors.heading for _ in range(50)]
    sim.reset(tread.Pose2(0.0, 0.0, 0.0))
    assert sim.time == 0.0 and sim.state.velocity == 0.0
    again = [sim.step(9.0, 3.0, 0.01).sensors.heading for _ in range(50)]
    assert first == again


def test_latency_shifts_readings_by_the_delay():
    now = make_sim()
    late = make_sim(latency=0.03)
    assert late.latency_steps == 30
    live = [now.step(8.0, 4.0, 0.01).sensors for _ in range(20)]
    delayed = [late.step(8.0, 4.0, 0.01).sensors for _ in range(20)]
    for i in range(3, 20):
        assert delayed[i].left_distance == live[i - 3].left_distance
        assert delayed[i].timestamp == pytest.approx(live[i].timestamp - 0.03)


def test_encoder_quantization_step():
    ticks = 360.0
    sim = make_sim(encoder_ticks_per_revolution=ticks)
    tick = 2 * math.pi * sim.params.wheel_radius / ticks
    for _ in range(100):
        r = sim.step(7.0, 5.0, 0.01)
        count = r.sensors.left_distance / tick
        assert count == pytest.approx(round(count), abs=1e-9)
        assert r.state.left_wheel_distance - tick < r.sensors.left_distance <= r.state.left_wheel_distance


def test_traction_limit_caps_acceleration():
    params = tread.DrivetrainParams.frc_kitbot(traction_coefficient=0.5)
    sim = tread.DrivetrainSim(params)
    out = sim.run(np.full((40, 2), 12.0), 0.01)
    accel = (out["velocity"][-1] - out["velocity"][9]) / 0.3
    assert 0.97 * 0.5 * 9.80665 < accel <= 0.5 * 9.80665
    # The wheels outrun the ground and the encoders see the wheels.
    assert out["sensor_left_distance"][-1] > out["x"][-1]


@pytest.mark.parametrize("field, value, message", [
    ("mass", 0.0, "mass must be finite and in [0.01, 10000], got 0"),
    ("moment_of_inertia", math.nan, "moment_of_inertia must be finite and in [1e-06, 1e+05], got nan"),
    ("wheel_radius", -0.05, "wheel_radius must be finite and in [0.001, 1], got -0.05"),
    ("gear_ratio", -1.0, "gear_ratio must be finite and in [0.01, 1000], got -1"),
    ("motors_per_side", 0, "motors_per_side must be in [1, 100], got 0"),
    ("track_width", 0.0, "track_width must be finite and in [0.01, 10], got 0"),
    ("rolling_resistance", -1.0, "rolling_resistance must be finite and in [0, 10], got -1"),
    ("traction_coefficient", 0.0, "traction_coefficient must be finite and in [0.001, 10], got 0"),
    ("battery_voltage", math.inf, "battery_voltage must be finite and in [1, 1000], got inf"),
    ("max_internal_step", 0.002, "max_internal_step must be finite and in (0, 0.001], got 0.002"),
])
def test_bad_drivetrain_params_raise_value_error(field, value, message):
    params = tread.DrivetrainParams.vex_v5("blue")
    setattr(params, field, value)
    with pytest.raises(ValueError) as info:
        tread.DrivetrainSim(params)
    assert str(info.value) == message


def test_bad_motor_inside_drivetrain_names_the_nested_field():
    params = tread.DrivetrainParams.vex_v5("blue")
    motor = params.motor
    motor.free_speed = -3.0
    params.motor = motor
    with pytest.raises(ValueError, match=r"^motor.free_speed must be finite and in \[1, 1e\+05\], got -3$"):
        tread.DrivetrainSim(params)


@pytest.mark.parametrize("field, value, message", [
    ("encoder_ticks_per_revolution", -1.0, "encoder_ticks_per_revolution must be in [1, 1e+09] or 0 (ideal encoder), got -1"),
    ("imu_heading_noise", math.nan, "imu_heading_noise must be finite and in [0, 1000], got nan"),
    ("imu_drift_rate", math.inf, "imu_drift_rate must be finite and in [-1000, 1000], got inf"),
    ("latency", 20.0, "latency must be finite and in [0, 10], got 20"),
])
def test_bad_sensor_params_raise_value_error(field, value, message):
    with pytest.raises(ValueError) as info:
        make_sim(**{field: value})
    assert str(info.value) == message


def test_bad_dt_is_flagged_not_raised():
    sim = make_sim()
    result = sim.step(5.0, 5.0, -1.0)
    assert result.dt_fault and sim.time == 0.0


def test_frictionless_drive_matches_wpilib_linear_velocity_model():
    plant_module = pytest.importorskip("wpimath.system.plant")
    params = tread.DrivetrainParams.frc_kitbot(rolling_resistance=0.0, wheel_inertia=0.0)
    motor = params.motor
    motor.free_current = 0.0  # WPILib's model has no friction torque
    params.motor = motor
    peer_motor = plant_module.DCMotor(motor.nominal_voltage, motor.stall_torque,
                                      motor.stall_current, motor.free_current, motor.free_speed,
                                      params.motors_per_side)
    plant = plant_module.LinearSystemId.drivetrainVelocitySystem(
        peer_motor, params.mass, params.wheel_radius, params.track_width / 2,
        params.moment_of_inertia, params.gear_ratio)
    t = np.arange(300) * 0.01
    volts = np.column_stack([6 + 5 * np.sin(1.3 * t), 6 - 5 * np.cos(0.7 * t)])
    out = tread.DrivetrainSim(params).run(volts, 0.01)
    x = np.zeros((2, 1))
    for i, (left, right) in enumerate(volts):
        x = np.ravel(plant.calculateX(x, np.array([[left], [right]]), 0.01)).reshape(2, 1)
        r = params.wheel_radius
        assert out["left_wheel_angular_velocity"][i] * r == pytest.approx(x[0, 0], abs=1e-9)
        assert out["right_wheel_angular_velocity"][i] * r == pytest.approx(x[1, 0], abs=1e-9)
