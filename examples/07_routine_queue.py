"""07_routine_queue: an autonomous written as a tread.Routine, LemLib's way (each motion starts when
the previous one ends, the steps after it run while it drives), run by tread.run_routine on the
simulated VEX V5 drive (encoders, a noisy IMU, 10 ms of sensor latency): a chained drive with an
intake started 0.3 m into it, a turn, a move to a pose while a lift rises, a path with an event
marker, a wait on that event, a swing. Prints when each step ran and each event fired.
Twin of 07_routine_queue.cpp.
    python examples/07_routine_queue.py
"""

import math

import tread


def main() -> int:
    robot = tread.DrivetrainParams.vex_v5("blue")
    sim = tread.DrivetrainSim(robot, tread.SensorParams(encoder_ticks_per_revolution=300, imu_heading_noise=0.002,
                                                        latency=0.01, seed=1))
    config = tread.ChassisConfig(
        drive=tread.FollowerConfig(track_width=robot.track_width, feedforward=tread.model_feedforward(robot),
                                   wheel_pid=tread.PidGains(kp=2.0)),
        max_wheel_speed=1.4, max_wheel_acceleration=5.0, max_wheel_jerk=60.0, sensor_latency=0.01)
    sensors = sim.step(0.0, 0.0, 0.0).sensors
    chassis = tread.Chassis(config, left_distance=sensors.left_distance, right_distance=sensors.right_distance,
                            heading=sensors.heading)
    path = tread.Path.quintic([(0.6, 0.9, 0.0), (1.4, 1.2, 0.3)])
    trajectory = tread.Trajectory.generate(path, tread.Constraints(max_velocity=1.2, max_acceleration=2.5,
                                                                   track_width=robot.track_width,
                                                                   max_wheel_speed=1.4))

    routine = (tread.Routine()
               .drive_distance(0.6, min_speed=0.5, early_exit_range=0.03)  # chains into the turn
               .wait_until(distance=0.3).command("intake_on")               # 0.3 m into the drive
               .turn_to_heading(math.radians(90))
               .parallel([tread.Routine().move_to_pose(0.6, 0.9, 0.0),        # the lift rises meanwhile
                          tread.Routine().wait(0.2).command("lift_up")])
               .follow(trajectory, path=path,
                       markers=[tread.EventMarker("intake_off", tread.MarkerAnchor.distance, 0.4)])
               .wait_until(event="intake_off").command("score")
               .swing_to_heading(0.0, "right")
               .wait_until_done())
    actions = []
    commands = {name: (lambda name=name: actions.append(name)) for name in ("intake_on", "lift_up", "intake_off",
                                                                            "score")}
    record = tread.run_routine(chassis, routine, sim, dt=0.01, timeout=30.0, commands=commands)

    for step in record.steps:
        exit_name = f" {step.exit.name}" if step.motion else ""  # a motion step: how its motion ended
        print(f"step {step.index} {'  ' * step.depth}{step.name}: {step.started:.2f} s to {step.finished:.2f} s"
              f"{exit_name}")
    for event in record.events:
        print(f"event {record.event_name(event)} at {event.time:.2f} s, motion {event.motion}, "
              f"travel {event.travel:.3f}")
    truth = sim.pose
    print(f"routine: {len(record.steps)} steps in {record.finished - record.started:.2f} s, true pose "
          f"({truth.x:.3f}, {truth.y:.3f}, {math.degrees(truth.heading):.2f} deg), commands {' '.join(actions)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
