"""05_follow: the Follower driving a simulated VEX V5 robot tick by tick, exactly as the robot's
10 ms loop would drive the real one: read sensors, follower.update, send the voltages. Then the
same run through tread.simulate, which loops in C++. Twin of 05_follow.cpp.
    python examples/05_follow.py
"""

import math

import tread


def main() -> int:
    # The robot: a six-motor blue-cartridge V5 drive (see DrivetrainParams.vex_v5 for its figures).
    robot = tread.DrivetrainParams.vex_v5("blue")
    top_speed = tread.model_max_wheel_speed(robot)  # m/s on a full battery

    # Plan once, before the motion: path, then trajectory (keep 10% of top speed for corrections).
    path = tread.Path.quintic([(0.0, 0.0, 0.0), (1.2, 0.6, 0.8), (1.8, 1.6, 1.5708)])
    trajectory = tread.Trajectory.generate(path, tread.Constraints(
        max_velocity=1.2, max_acceleration=2.0, max_centripetal_acceleration=2.0,
        track_width=robot.track_width, max_wheel_speed=0.9 * top_speed))

    # The follower: the motor model as feedforward, a P loop on each wheel's speed.
    config = tread.FollowerConfig(track_width=robot.track_width, feedforward=tread.model_feedforward(robot),
                                  wheel_pid=tread.PidGains(kp=2.0))
    config.pursuit.max_wheel_speed = top_speed

    # Sensors as a real robot has them: quantized encoders and a noisy IMU.
    sensor_params = tread.SensorParams(encoder_ticks_per_revolution=300, imu_heading_noise=0.002, seed=1)
    sim = tread.DrivetrainSim(robot, sensor_params)
    sensors = sim.step(0.0, 0.0, 0.0).sensors
    follower = tread.Follower(path, trajectory, config, left_distance=sensors.left_distance,
                              right_distance=sensors.right_distance, heading=sensors.heading)

    dt = 0.01  # s
    sum_squared = max_error = 0.0
    ticks = 0
    while not follower.done and sim.time < trajectory.duration + 3.0:
        tick = follower.update(sensors.left_distance, sensors.right_distance, dt=dt, heading=sensors.heading,
                               left_velocity=sensors.left_velocity, right_velocity=sensors.right_velocity)
        step = sim.step(tick.left_voltage, tick.right_voltage, dt)
        sensors = step.sensors
        # How far the true robot is from the path (the follower only knows its estimate).
        error = path.closest(step.state.pose.x, step.state.pose.y).cross_track_error
        sum_squared += error * error
        max_error = max(max_error, abs(error))
        ticks += 1
    goal = trajectory.end_state.pose
    end = sim.pose
    print(f"trajectory: {trajectory.length:.4f} m in {trajectory.duration:.4f} s")
    print(f"finished in {ticks * dt:.2f} s ({ticks * dt - trajectory.duration:+.2f} s after the plan), "
          f"exit {follower.exit_reason.name}")
    print(f"cross-track error: RMS {1000.0 * math.sqrt(sum_squared / ticks):.2f} mm, "
          f"max {1000.0 * max_error:.2f} mm")
    print(f"final position error {1000.0 * math.hypot(end.x - goal.x, end.y - goal.y):.2f} mm, "
          f"heading error {1000.0 * abs(tread.angle_difference(end.heading, goal.heading)):.2f} mrad")

    # The same run in one call: tread.simulate loops in C++ and returns numpy telemetry.
    result = tread.simulate(trajectory, path=path, robot=tread.Robot(robot, sensor_params))
    summary = result.summary
    print(f"tread.simulate: finished in {summary['finish_time']:.2f} s, "
          f"RMS cross-track {1000.0 * summary['rms_cross_track_error']:.2f} mm over "
          f"{len(result.telemetry['time'])} ticks")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
