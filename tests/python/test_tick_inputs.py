"""Per-tick inputs from Python (issue 10 part 4, issue 9 part 5): one dt range for every per-tick
call, dt explicit and in the C++ position, and the flags a rejected input sets."""

import math

import numpy as np
import pytest

import tread

ROBOT = tread.DrivetrainParams.frc_kitbot()
DT = 0.01
BAD_DTS = [0.0, -0.01, math.nan, math.inf, 5e-324, 1e-300, 9e-7, 1.01, 1e4, 1e300]


def follower_and_sim():
    path = tread.Path.quintic([(0.0, 0.0, 0.0), (3.0, 2.0, 0.0)])
    trajectory = tread.Trajectory.generate(path, tread.Constraints(
        max_velocity=3.0, max_acceleration=2.5, max_centripetal_acceleration=2.0,
        track_width=ROBOT.track_width, max_wheel_speed=3.0))
    config = tread.FollowerConfig(track_width=ROBOT.track_width, feedforward=tread.model_feedforward(ROBOT),
                                  wheel_pid=tread.PidGains(kp=2.0))
    config.pursuit.max_wheel_speed = 3.0
    sim = tread.DrivetrainSim(ROBOT, tread.SensorParams(), trajectory.start_state.pose)
    first = sim.step(0.0, 0.0, 0.0).sensors
    follower = tread.Follower(path, trajectory, config, left_distance=first.left_distance,
                              right_distance=first.right_distance, heading=first.heading)
    return follower, sim, first


def drive(follower, sim, readings, ticks, tamper):
    records = []
    for k in range(ticks):
        left_velocity, right_velocity, dt = readings.left_velocity, readings.right_velocity, DT
        left_velocity, right_velocity, dt = tamper(k, left_velocity, right_velocity, dt)
        rec = follower.update(readings.left_distance, readings.right_distance, dt,
                              heading=readings.heading, left_velocity=left_velocity,
                              right_velocity=right_velocity)
        records.append(rec)
        readings = sim.step(rec.left_voltage, rec.right_voltage, DT).sensors
        if follower.done and abs(sim.state.velocity) < 0.01:
            break
    return records


def test_the_range_is_one_definition_exposed_once():
    assert (tread.MIN_DT, tread.MAX_DT, tread.MAX_READING) == (1e-6, 1.0, 1e9)
    assert tread.valid_dt(tread.MIN_DT) and tread.valid_dt(tread.MAX_DT) and tread.valid_dt(DT)
    assert not any(tread.valid_dt(dt) for dt in BAD_DTS)
    assert tread.plausible_reading(-1e9) and not tread.plausible_reading(1e300)
    assert not tread.plausible_reading(math.nan)


@pytest.mark.parametrize("dt", BAD_DTS)
def test_every_per_tick_object_rejects_and_flags_a_bad_dt(dt):
    pid = tread.Pid(kp=1.0)
    held = pid.update(1.0, 0.0, DT)
    assert pid.update(1.0, 0.5, dt) == held and pid.terms.fault

    ramp = tread.SlewRateLimiter(10.0)
    ramp.update(1.0, DT)
    assert ramp.update(1.0, dt) == pytest.approx(0.1) and ramp.rejected

    for exit_condition, args in ((tread.ErrorExit(0.1, 0.05), (0.0,)), (tread.SpeedExit(0.1, 0.05), (0.0,)),
                                 (tread.TimeoutExit(0.5), ()),
                                 (tread.ExitConditions(timeout=tread.TimeoutExit(0.5)), (0.0, 0.0))):
        exit_condition.update(*args, dt)
        assert exit_condition.rejected, exit_condition

    encoder = tread.EncoderOdometry(0.3)
    assert tread.OdometryFault.invalid_dt in encoder.update(0.01, 0.01, dt).faults
    wheels = tread.TrackingWheelOdometry(0.0)
    assert tread.OdometryFault.invalid_dt in wheels.update(0.01, dt, heading=0.0).faults

    follower, sim, first = follower_and_sim()
    records = drive(follower, sim, first, 40, lambda k, lv, rv, tick: (lv, rv, dt if k == 30 else tick))
    assert records[30].input_rejected and records[30].pursuit.input_rejected
    assert tread.OdometryFault.invalid_dt in records[30].odometry.faults
    assert records[30].left_voltage == records[29].left_voltage

    sim = tread.DrivetrainSim(ROBOT)
    assert sim.step(6.0, 6.0, dt).dt_fault == (dt != 0.0) and sim.time == 0.0


def test_one_huge_dt_does_not_end_the_pursuit_as_a_timeout():
    follower, sim, first = follower_and_sim()
    records = drive(follower, sim, first, 1000, lambda k, lv, rv, dt: (lv, rv, 1e4 if k == 100 else dt))
    assert records[100].input_rejected
    assert follower.exit_reason == tread.ExitReason.error_within_tolerance
    goal, pose = follower.goal, sim.pose
    assert math.hypot(goal.x - pose.x, goal.y - pose.y) < 0.01


def test_wheel_speed_readings_that_are_nan_or_spikes_are_rejected_and_flagged():
    follower, sim, first = follower_and_sim()

    def tamper(k, lv, rv, dt):
        if k == 50:
            lv = math.nan
        if 60 <= k < 70:
            rv = 1e3
        return lv, rv, dt

    records = drive(follower, sim, first, 1000, tamper)
    assert records[50].wheel_velocity_rejected and math.isfinite(records[50].left_measured_velocity)
    assert all(r.wheel_velocity_rejected for r in records[60:70])
    assert not records[49].wheel_velocity_rejected and not records[70].wheel_velocity_rejected
    assert max(abs(r.right_voltage) for r in records[60:70]) < ROBOT.battery_voltage
    assert follower.exit_reason == tread.ExitReason.error_within_tolerance
    arrays = follower.telemetry()
    assert arrays["wheel_velocity_rejected"].dtype == np.bool_ and arrays["wheel_velocity_rejected"][50]


def test_a_motion_stopped_on_a_fault_reports_the_fault_exit_reason():
    follower, sim, first = follower_and_sim()
    follower.stop(tread.PursuitFault.sensor_lost)
    rec = follower.update(first.left_distance, first.right_distance, DT)
    assert follower.state == tread.PursuitState.fault
    assert follower.exit_reason == tread.ExitReason.fault == rec.pursuit.exit_reason


def test_a_cpp_style_odometry_call_reads_dt_as_dt():
    """Issue 9 part 5: update(left, right, dt, heading) is the C++ order in Python too."""
    odometry = tread.EncoderOdometry(0.3, heading=0.0)
    out = odometry.update(0.02, 0.02, 0.02, 0.0)
    assert out.accepted and out.velocity_robot.x > 0.0 and out.pose.heading == 0.0


def test_pid_limits_have_the_cpp_names():
    pid = tread.Pid(kp=100.0, output_min=-2.0, output_max=3.0)
    assert (pid.output_min, pid.output_max) == (-2.0, 3.0)
    assert pid.update(1.0, 0.0, DT) == 3.0
    with pytest.raises(TypeError):
        tread.Pid(kp=1.0, output_limits=(-1.0, 1.0))
    config = tread.FollowerConfig(track_width=0.5, wheel_pid_config={"output_min": -4.0, "output_max": 4.0})
    assert (config.wheel_pid_config["output_min"], config.wheel_pid_config["output_max"]) == (-4.0, 4.0)


def test_the_remaining_cpp_python_differences_are_as_docs_api_md_says():
    import sys
    from tread.simulate import SimResult  # a from-import reaches the module ...
    assert callable(tread.simulate)        # ... while tread.simulate is the function
    assert sys.modules["tread.simulate"].SimResult is SimResult is tread.SimResult
    # The tracking-wheel odometry takes the C++ struct, or its fields, with dt second either way.
    a, b = tread.TrackingWheelOdometry(0.0), tread.TrackingWheelOdometry(0.0)
    from_struct = a.update(tread.TrackingWheelReading(parallel=0.02, heading=0.01), 0.02)
    from_fields = b.update(0.02, 0.02, heading=0.01)
    assert from_struct == from_fields and from_struct.accepted


def test_the_wheel_speed_bound_is_a_follower_setting():
    config = tread.FollowerConfig(track_width=0.5, max_wheel_speed_reading=4.0)
    assert config.max_wheel_speed_reading == 4.0
    with pytest.raises(ValueError, match=r"^max_wheel_speed_reading must be finite and in \[0, 1e\+06\], got -1$"):
        tread.FollowerConfig(track_width=0.5, max_wheel_speed_reading=-1.0).validate()
