"""move_to_point and move_to_pose from Python: the planned moves and the boomerang on the simulated V5
drive with noise and latency, and the errors (pytest mirror of tests/cpp/chassis/move_to_test.cpp)."""

import math

import pytest

import tread

DT = 0.01


def make_rig(seed=1):
    robot = tread.DrivetrainParams.vex_v5("blue")
    sensor_params = tread.SensorParams(encoder_ticks_per_revolution=300, imu_heading_noise=0.002,
                                       imu_rate_noise=0.01, imu_drift_rate=0.0005, latency=0.01, seed=seed)
    sim = tread.DrivetrainSim(robot, sensor_params)
    config = tread.ChassisConfig(
        drive=tread.FollowerConfig(track_width=robot.track_width, feedforward=tread.model_feedforward(robot),
                                   wheel_pid=tread.PidGains(kp=2.0)),
        max_wheel_speed=1.4, max_wheel_acceleration=5.0, max_wheel_jerk=60.0, sensor_latency=0.01)
    sensors = sim.step(0.0, 0.0, 0.0).sensors
    chassis = tread.Chassis(config, left_distance=sensors.left_distance,
                            right_distance=sensors.right_distance, heading=sensors.heading)
    state = {"sensors": sensors}

    def run(max_time=15.0, coast=30):
        t = 0.0
        while chassis.is_in_motion and t < max_time:
            tick = chassis.tick_from_sensors(state["sensors"], DT)
            state["sensors"] = sim.step(tick.left_voltage, tick.right_voltage, DT).sensors
            t += DT
        for _ in range(coast):  # coast to rest
            tick = chassis.tick_from_sensors(state["sensors"], DT)
            state["sensors"] = sim.step(tick.left_voltage, tick.right_voltage, DT).sensors
        return sim.pose

    run.sim = sim
    return chassis, run


@pytest.mark.parametrize("target", [(1.2, 0.6, math.radians(90)), (-0.8, 0.3, 0.0), (0.0, -0.7, -math.pi / 2)])
def test_move_to_pose_ends_within_a_centimetre_and_a_degree(target):
    chassis, run = make_rig()
    chassis.move_to_pose(*target)
    assert chassis.is_in_motion
    end = run()
    assert chassis.last_exit == tread.MotionExit.settled
    assert math.hypot(end.x - target[0], end.y - target[1]) < 0.01
    assert abs(math.degrees(tread.angle_difference(end.heading, target[2]))) < 1.0


def test_move_to_point_backwards_and_the_boomerang():
    chassis, run = make_rig(2)
    chassis.move_to_point(-0.6, 0.0, forwards=False)
    end = run()
    assert chassis.last_exit == tread.MotionExit.settled
    assert math.hypot(end.x + 0.6, end.y) < 0.01
    assert abs(tread.angle_difference(end.heading, 0.0)) < math.radians(2)   # backed up, not turned round
    chassis.move_to_pose(0.4, 0.5, math.pi / 2, lead=0.6, max_speed=1.0)
    end = run()
    assert chassis.last_exit in (tread.MotionExit.settled, tread.MotionExit.stopped)
    assert math.hypot(end.x - 0.4, end.y - 0.5) < 0.02


def test_a_move_chains_at_min_speed():
    chassis, run = make_rig()
    chassis.move_to_point(1.0, 0.0, min_speed=0.6, early_exit_range=0.03)
    run(coast=0)
    assert chassis.last_exit == tread.MotionExit.chained
    assert run.sim.state.velocity >= 0.6
    chassis.move_to_pose(1.6, 0.4, math.radians(45))    # planned from the measured speed
    end = run()
    assert chassis.last_exit == tread.MotionExit.settled
    assert math.hypot(end.x - 1.6, end.y - 0.4) < 0.01


def test_bad_options_raise_value_error_naming_the_field():
    chassis, _ = make_rig()
    with pytest.raises(ValueError, match="lead must be finite and in \\[0, 1\\], got 1.5"):
        chassis.move_to_pose(1.0, 0.0, 0.0, lead=1.5)
    with pytest.raises(ValueError, match="min_speed must be <= max_speed"):
        chassis.move_to_point(1.0, 0.0, max_speed=0.5, min_speed=0.6)
    with pytest.raises(TypeError):
        chassis.move_to_point("a", 0.0)


def test_plan_wheel_acceleration_comes_from_the_motor_model():
    robot = tread.DrivetrainParams.vex_v5("blue")
    ff = tread.model_feedforward(robot)
    config = tread.ChassisConfig(drive=tread.FollowerConfig(track_width=robot.track_width, feedforward=ff),
                                 max_wheel_speed=1.4, max_wheel_acceleration=5.0)
    w = robot.track_width
    kv = max(ff["kv_linear"], 2 * ff["kv_angular"] / w)
    ka = max(ff["ka_linear"], 2 * ff["ka_angular"] / w)
    expected = (0.9 * 12.0 - ff["ks"] - kv * 1.4) / ka          # docs/routines.md eq. A1
    assert config.plan_wheel_acceleration == pytest.approx(expected, rel=1e-12)
    config.max_wheel_acceleration = 2.0
    assert config.plan_wheel_acceleration == 2.0


def test_follow_a_path_from_off_it_drives_onto_it_first():
    robot = tread.DrivetrainParams.vex_v5("blue")
    start = tread.Pose2(0.2, -1.2, 0.3)
    sim = tread.DrivetrainSim(robot, tread.SensorParams(), start)
    config = tread.ChassisConfig(
        drive=tread.FollowerConfig(track_width=robot.track_width, feedforward=tread.model_feedforward(robot),
                                   wheel_pid=tread.PidGains(kp=2.0)),
        max_wheel_speed=1.4, max_wheel_acceleration=5.0, max_wheel_jerk=60.0)
    chassis = tread.Chassis(config, initial_pose=start)
    path = tread.Path.quintic([(0.0, 0.0, 0.0), (3.0, 0.5, 0.0)])
    limits = tread.Constraints(max_velocity=1.2, max_acceleration=2.5, track_width=robot.track_width,
                               max_wheel_speed=1.4)
    chassis.follow(tread.Trajectory.generate(path, limits), path=path)     # planned beforehand: faults
    sensors = sim.step(0.0, 0.0, 0.0).sensors
    chassis.tick_from_sensors(sensors, DT)
    assert chassis.last_exit == tread.MotionExit.fault
    chassis.follow(path, constraints=limits)                               # planned at start: approaches
    while chassis.is_in_motion:
        tick = chassis.tick_from_sensors(sensors, DT)
        sensors = sim.step(tick.left_voltage, tick.right_voltage, DT).sensors
    assert chassis.last_exit == tread.MotionExit.settled
    assert math.hypot(sim.pose.x - 3.0, sim.pose.y - 0.5) < 0.02
    assert chassis.set_pose((0.0, -1.5, 0.0))
    chassis.follow(path, constraints=limits, max_approach_distance=1.0)   # 1.5 m off: beyond the bound
    assert chassis.last_exit == tread.MotionExit.fault
    with pytest.raises(TypeError, match="a tread.Path with constraints="):
        chassis.follow(path)
