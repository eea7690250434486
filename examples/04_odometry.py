"""04_odometry: the pose from drive encoders (with and without an IMU) and from tracking wheels,
fed the readings of a robot driving a quarter circle. Twin of 04_odometry.cpp.
    python examples/04_odometry.py
"""

import math

import tread

RADIUS = 1.0  # m, the arc the robot drives (center at (0, 1))
SPEED = 1.0  # m/s
TRACK_WIDTH = 0.30  # m
DT = 0.01  # s
TICKS = 157  # 1.57 s: a quarter circle


def encoder(meters: float, wheel_diameter_in: float) -> float:
    """What an encoder reports: the wheel's travel rounded to whole ticks (360 per revolution), m."""
    meters_per_tick = math.pi * (wheel_diameter_in * 0.0254) / 360.0  # 1 in = 0.0254 m
    return round(meters / meters_per_tick) * meters_per_tick


def report(label: str, pose, truth) -> None:
    print(f"{label:<18} ({pose.x:.4f}, {pose.y:.4f}, {pose.heading:.4f} rad), "
          f"error {1000.0 * math.hypot(pose.x - truth.x, pose.y - truth.y):.2f} mm, "
          f"{1000.0 * abs(tread.angle_difference(pose.heading, truth.heading)):.2f} mrad")


def main() -> int:
    wheels_only = tread.EncoderOdometry(TRACK_WIDTH)
    with_imu = tread.EncoderOdometry(TRACK_WIDTH, left_distance=0.0, right_distance=0.0, heading=0.0)
    # Tracking wheels 12 cm either side of the center, a sideways one 5 cm behind it.
    tracking = tread.TrackingWheelOdometry(parallel_offset=0.12, second_parallel_offset=-0.12,
                                           perpendicular_offset=-0.05)
    rejected = 0
    theta = 0.0
    for tick in range(1, TICKS + 1):
        theta = SPEED * tick * DT / RADIUS  # rad turned so far
        # Each wheel at lateral offset y travels (R - y) theta; 3.25 in drive wheels.
        left = encoder((RADIUS - TRACK_WIDTH / 2) * theta, 3.25)
        right = encoder((RADIUS + TRACK_WIDTH / 2) * theta, 3.25)
        if tick == 80:
            left = math.nan  # a dropped reading
        wheels_only.update(left, right, DT)
        rejected += not with_imu.update(left, right, DT, heading=theta).accepted
        # 2.75 in tracking wheels; the sideways wheel moves b theta for a wheel b ahead of the center.
        tracking.update(tread.TrackingWheelReading(parallel=encoder((RADIUS - 0.12) * theta, 2.75),
                                                   second_parallel=encoder((RADIUS + 0.12) * theta, 2.75),
                                                   perpendicular=encoder(-0.05 * theta, 2.75)),
                        DT)
    truth = tread.Pose2(RADIUS * math.sin(theta), RADIUS * (1.0 - math.cos(theta)), theta)
    print(f"after {TICKS * DT:.2f} s on a {RADIUS:.1f} m arc the robot is at "
          f"({truth.x:.4f}, {truth.y:.4f}, {truth.heading:.4f} rad)")
    report("encoders:", wheels_only.pose, truth)
    report("encoders + IMU:", with_imu.pose, truth)
    report("tracking wheels:", tracking.pose, truth)
    out = with_imu.output
    print(f"rejected readings: {rejected}; speed {out.velocity_robot.x:.3f} m/s, "
          f"turn rate {out.angular_velocity:.3f} rad/s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
