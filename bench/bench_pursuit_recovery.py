"""Recovery after a shove on routes that come back near themselves (issue 9, part 2).

    .venv/bin/python bench/bench_pursuit_recovery.py [--quick]

The reviewer's hairpin (3 m out, a U-turn of radius 0.25 m, 3 m back) shoved sideways 0.2-0.8 m
at t = 1.5 s, toward its return leg and away from it, with PurePursuit on a kinematic robot whose
wheels lag 0.05 s and with the Follower on DrivetrainSim (FRC kit-of-parts, a pose fix tells the
follower of the shove). For each run: how it ended, the largest forward step of the progress
(closest-point arc length) in one tick, and the robot's nearest approach to the U-turn's tip
(3.25, 0.25): a run that skips the U-turn never comes within 1.6 m of it. The same checks are
asserted, over more shoves and routes, by tests/cpp/pursuit/recovery_test.cpp. Prints a markdown
section.
"""

from __future__ import annotations

import math
import sys

import numpy as np

import tread

DT = 0.01
TIP = (3.25, 0.25)
ROBOT = tread.DrivetrainParams.frc_kitbot()


def hairpin(spacing: float = 0.005) -> tread.Path:
    leg = np.arange(0.0, 3.0, spacing)
    phi = np.arange(0.0, math.pi, spacing / 0.25)
    back = np.arange(0.0, 3.0 + spacing / 2, spacing)
    s = np.concatenate([leg, 3.0 + 0.25 * phi, 3.0 + 0.25 * math.pi + back])
    x = np.concatenate([leg, 3.0 + 0.25 * np.sin(phi), 3.0 - back])
    y = np.concatenate([np.zeros_like(leg), 0.25 - 0.25 * np.cos(phi), np.full_like(back, 0.5)])
    heading = np.concatenate([np.zeros_like(leg), phi, np.full_like(back, math.pi)])
    curvature = np.concatenate([np.zeros_like(leg), np.full_like(phi, 4.0), np.zeros_like(back)])
    return tread.Path.from_samples(s, x, y, heading, curvature)


def limits(track_width: float) -> tread.Constraints:
    return tread.Constraints(max_velocity=1.0, max_acceleration=2.0, max_centripetal_acceleration=2.0,
                             track_width=track_width, max_wheel_speed=2.0)


def shoved(pose: tread.Pose2, sideways: float) -> tread.Pose2:
    return tread.Pose2(pose.x - sideways * math.sin(pose.heading),
                       pose.y + sideways * math.cos(pose.heading), pose.heading)


def outcome(state, exit_reason, fault) -> str:
    if state == tread.PursuitState.fault:
        return f"fault {fault.name}"
    return exit_reason.name


def run_pursuit(path: tread.Path, shove: float) -> tuple[str, float, float]:
    plan = tread.Trajectory.generate(path, limits(0.5))
    pursuit = tread.PurePursuit(path, plan, tread.PurePursuitConfig(track_width=0.5))
    pose = plan.start_state.pose
    left = right = 0.0
    lag = 1.0 - math.exp(-DT / 0.05)
    progress, tip = [], math.inf
    for tick in range(int((plan.duration + 6.0) / DT)):
        if tick == 150:
            pose = shoved(pose, shove)
        out = pursuit.update(pose, dt=DT)
        progress.append(out.closest.s)
        tip = min(tip, math.hypot(pose.x - TIP[0], pose.y - TIP[1]))
        if out.done:
            break
        left += (out.left_velocity - left) * lag
        right += (out.right_velocity - right) * lag
        pose = pose.exp(tread.Twist2((left + right) / 2 * DT, 0.0, (right - left) / 0.5 * DT))
    step = float(np.max(np.diff(progress))) if len(progress) > 1 else 0.0
    return outcome(pursuit.state, pursuit.exit_reason, pursuit.fault), step, tip


def run_follower(path: tread.Path, shove: float) -> tuple[str, float, float]:
    plan = tread.Trajectory.generate(path, limits(ROBOT.track_width))
    config = tread.FollowerConfig(track_width=ROBOT.track_width, feedforward=tread.model_feedforward(ROBOT),
                                  wheel_pid=tread.PidGains(kp=2.0))
    config.pursuit.max_wheel_speed = 3.0
    start = plan.start_state.pose
    sim = tread.DrivetrainSim(ROBOT, tread.SensorParams(), start)
    sensors = sim.step(0.0, 0.0, 0.0).sensors
    follower = tread.Follower(path, plan, config, initial_pose=start, left_distance=sensors.left_distance,
                              right_distance=sensors.right_distance, heading=sensors.heading)
    left_offset = right_offset = 0.0
    progress, tip = [], math.inf
    for tick in range(int((plan.duration + 6.0) / DT)):
        if tick == 150:
            # reset() zeroes the encoders and stops the robot: keep the readings continuous.
            left_offset += sensors.left_distance
            right_offset += sensors.right_distance
            sim.reset(shoved(sim.pose, shove))
            sensors = sim.step(0.0, 0.0, 0.0).sensors
            follower.set_pose(shoved(follower.pose, shove))
        rec = follower.update(sensors.left_distance + left_offset, sensors.right_distance + right_offset,
                              dt=DT, heading=sensors.heading, left_velocity=sensors.left_velocity,
                              right_velocity=sensors.right_velocity)
        progress.append(rec.pursuit.closest.s)
        pose = sim.pose
        tip = min(tip, math.hypot(pose.x - TIP[0], pose.y - TIP[1]))
        if follower.done:
            break
        sensors = sim.step(rec.left_voltage, rec.right_voltage, DT).sensors
    step = float(np.max(np.diff(progress))) if len(progress) > 1 else 0.0
    return outcome(follower.state, follower.exit_reason, follower.fault), step, tip


def main(argv: list[str]) -> int:
    quick = "--quick" in argv
    path = hairpin()
    shoves = [0.2, 0.31, 0.5, 0.8] if quick else [0.2, 0.29, 0.31, 0.4, 0.5, 0.6, 0.7, 0.8]
    lines = [
        "## Recovery after a shove (bench_pursuit_recovery.py)",
        "",
        "The hairpin (3 m out, U-turn of radius 0.25 m, 3 m back) shoved sideways at t = 1.5 s "
        "(1.25 m along the first leg). Positive: to the left, toward the return leg (0.5 m away). "
        "Largest step: the largest forward move of the progress in one tick (a skip to the return "
        "leg would be 4.3 m). Tip: the robot's nearest approach to the U-turn's tip (a skip never "
        "comes within 1.6 m).",
        "",
        "| shove (m) | PurePursuit: end | largest step (m) | tip (m) | Follower on DrivetrainSim: end "
        "| largest step (m) | tip (m) |",
        "|---|---|---|---|---|---|---|",
    ]
    for magnitude in shoves:
        for shove in (magnitude, -magnitude):
            p_end, p_step, p_tip = run_pursuit(path, shove)
            f_end, f_step, f_tip = run_follower(path, shove)
            lines.append(f"| {shove:+.2f} | {p_end} | {p_step:.3f} | {p_tip:.3f} | {f_end} | "
                         f"{f_step:.3f} | {f_tip:.3f} |")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
