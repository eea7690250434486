"""EncoderOdometry speed and agreement, side by side with WPILib's DifferentialDriveOdometry.

    .venv/bin/python bench/bench_odometry.py [--quick]

Measures, through the Python bindings on the same seeded random stream (cumulative wheel
distances and an unwrapped gyro): updates per second when Python calls update() once per tick,
for tread and for robotpy-wpimath (both pay one binding call per tick), and tread's bulk run()
(the loop in C++, so close to the C++ cost of a tick); also the largest pose difference between
the two over the stream, with the gyro heading and with the heading from the encoders. Prints a
markdown table of medians.
"""

from __future__ import annotations

import math
import sys

import numpy as np

import tread
from timing import median_seconds

TRACK_WIDTH = 0.55
DT = 0.02
GYRO_AT_START = 1.3  # rad: the gyro's zero is not the field's


def stream(ticks: int):
    rng = np.random.default_rng(2024)
    left = np.cumsum(rng.uniform(-0.03, 0.05, ticks))
    right = np.cumsum(rng.uniform(-0.03, 0.05, ticks))
    gyro = GYRO_AT_START + np.cumsum(rng.uniform(-0.3, 0.3, ticks))
    return left, right, gyro


def main(argv: list[str]) -> int:
    from wpimath.geometry import Pose2d, Rotation2d
    from wpimath.kinematics import DifferentialDriveOdometry

    quick = "--quick" in argv
    ticks = 2000 if quick else 20000
    repeats = 3 if quick else 7
    left, right, gyro = stream(ticks)
    lefts, rights = left.tolist(), right.tolist()
    gyros = gyro.tolist()
    rotations = [Rotation2d(g) for g in gyros]  # built once: time the odometry, not Rotation2d()

    def tread_loop():
        odometry = tread.EncoderOdometry(TRACK_WIDTH, heading=GYRO_AT_START)
        update = odometry.update
        for l, r, g in zip(lefts, rights, gyros):
            update(l, r, DT, g)

    def tread_bulk():
        tread.EncoderOdometry(TRACK_WIDTH, heading=GYRO_AT_START).run(left, right, dt=DT, headings=gyro)

    def wpilib_loop():
        odometry = DifferentialDriveOdometry(Rotation2d(GYRO_AT_START), 0.0, 0.0, Pose2d())
        update = odometry.update
        for l, r, g in zip(lefts, rights, rotations):
            update(g, l, r)

    loop_s = median_seconds(tread_loop, repeats)
    bulk_s = median_seconds(tread_bulk, repeats)
    peer_s = median_seconds(wpilib_loop, repeats)

    # Agreement, every tick, both heading sources.
    worst = {}
    for label, use_gyro in (("gyro heading", True), ("heading from the encoders", False)):
        heading = gyro if use_gyro else (right - left) / TRACK_WIDTH
        start = GYRO_AT_START if use_gyro else 0.0
        theirs = DifferentialDriveOdometry(Rotation2d(start), 0.0, 0.0, Pose2d())
        ours = tread.EncoderOdometry(TRACK_WIDTH, heading=start if use_gyro else None)
        poses = ours.run(left, right, dt=DT, headings=heading if use_gyro else None)
        position = angle = 0.0
        assert ours.output.consecutive_rejections == 0
        for row, l, r, h in zip(poses, lefts, rights, heading.tolist()):
            p = theirs.update(Rotation2d(h), l, r)
            position = max(position, math.hypot(row[0] - p.x, row[1] - p.y))
            angle = max(angle, abs(tread.angle_difference(row[2], p.rotation().radians())))
        worst[label] = (position, angle)

    print("## Encoder odometry\n")
    print(f"{ticks} ticks of random wheel travel (up to 5 cm) and gyro turn (up to 0.3 rad), "
          f"medians of {repeats} runs.\n")
    print("| odometry | updates/s, Python loop | updates/s, bulk run() |")
    print("|---|---|---|")
    print(f"| tread EncoderOdometry | {ticks / loop_s:,.0f} | {ticks / bulk_s:,.0f} |")
    print(f"| wpimath DifferentialDriveOdometry | {ticks / peer_s:,.0f} | - |")
    print()
    print(f"tread update() loop / wpimath update() loop, updates per second: "
          f"{peer_s / loop_s:.2f}x; tread bulk run() / wpimath loop: {peer_s / bulk_s:.1f}x.\n")
    print("| agreement with WPILib over the stream | largest position difference | largest heading difference |")
    print("|---|---|---|")
    for label, (position, angle) in worst.items():
        print(f"| {label} | {position:.1e} m | {angle:.1e} rad |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
