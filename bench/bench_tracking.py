"""Path tracking side by side in tread's drivetrain simulator, and the follower's per-tick cost.

    .venv/bin/python bench/bench_tracking.py [--quick]

1. The 8 reference paths of tests/data/scenarios.json, with and without the scenarios' initial
   offsets, on tread.DrivetrainSim (FRC kitbot preset at the scenarios' 0.6 m track width, exact
   model feedforward, per-wheel velocity PID kp 2 V/(m/s), encoder odometry with IMU heading,
   controller period 5 ms). One tread trajectory per path is the reference for every controller.
   Every controller runs in the same C++ wheel loop (tread.run_tracking_loop through
   tread.simulate: the Follower's odometry, wheel PIDF and battery clamp) and is measured the same
   way (the true pose's distance to the path, one search for all); the tread Follower row is the
   Follower itself (the same loop with its own pursuit). tread's LTV and Ramsete are C++ to
   WPILib's equations; WPILib's rows are robotpy-wpimath called back from the loop. Every
   controller gets the same information: the trajectory's acceleration feedforward, and the
   same lead (none here: the feedforward is the drive's exact model, tread's default time_lead is 0).
   Figures: RMS and max true cross-track error, final position and heading error, finish time
   (done) minus the trajectory's duration.
2. The follower's cost per tick against path length (100 to 100,000 samples) beside one
   full-scan closest-point search (Path.closest) per tick, and closed-loop ticks per second.
"""

from __future__ import annotations

import math
import pathlib
import statistics
import sys

import numpy as np

import tread
from timing import median_seconds
from tread.simulate import follower_config

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import tracking_peers as peers  # noqa: E402

sys.path.insert(0, str(HERE.parent / "tests"))
from data_dir import scenarios as reference_scenarios  # noqa: E402


def pursuit_tracker(path, trajectory, robot, lead, **fields):
    """tread's PurePursuit as a ChassisTracker (for the shared wheel loop)."""
    fields.setdefault("max_wheel_speed", robot.max_wheel_speed())
    config = tread.PurePursuitConfig(track_width=robot.track_width, time_lead=lead, **fields)
    return tread.PursuitTracker(tread.PurePursuit(path, trajectory, config))


def controllers(path, trajectory, robot, dt, lead):
    fixed = tread.LookaheadConfig(distance=0.5, speed_gain=0.0, min_distance=0.5, max_distance=0.5)
    ltv = tread.LtvUnicycle(tread.LtvUnicycleConfig(dt=dt))
    return [
        ("tread Follower (adaptive pure pursuit)", None),
        ("tread adaptive pure pursuit (PursuitTracker)", pursuit_tracker(path, trajectory, robot, lead)),
        ("tread classic fixed-lookahead pure pursuit (0.5 m)",
         pursuit_tracker(path, trajectory, robot, lead, steering="pure", lookahead=fixed)),
        ("tread LtvUnicycle (C++, WPILib's equations)", tread.ReferenceTracker(path, trajectory, ltv, time_lead=lead)),
        ("WPILib LTVUnicycleController (Python callback)", peers.ltv_unicycle(path, trajectory, dt, lead)),
        ("tread Ramsete (C++, b 2, zeta 0.7)", tread.ReferenceTracker(path, trajectory, tread.Ramsete(), time_lead=lead)),
        ("WPILib RamseteController (Python callback)", peers.ramsete(path, trajectory, lead)),
    ]


def tracking_table(scenarios, quick: bool, use_offsets: bool = True) -> str:
    tracking = scenarios["tracking"]
    dt = tracking["dt"]
    robot = tread.Robot.frc_kitbot(track_width=tracking["track_width"])
    results: dict[str, list[dict]] = {}
    per_path = []
    for case in scenarios["paths"][: 4 if quick else None]:
        path = tread.Path.quintic([tuple(p) for p in case["poses"]])
        trajectory = tread.Trajectory.generate(path, tread.Constraints(**case["constraints"]))
        start = trajectory.start_state.pose
        off = tracking["initial_offsets"][case["id"]] if use_offsets else (0.0, 0.0, 0.0)
        initial = tread.Pose2(start.x + off[0], start.y + off[1], start.heading + off[2])
        for name, controller in controllers(path, trajectory, robot, dt, lead=0.0):
            r = tread.simulate(trajectory, robot, controller, dt=dt, path=path, initial_pose=initial,
                               settle_time=tracking["settle_time_max"])
            results.setdefault(name, []).append(r.summary)
            per_path.append((case["id"], name, r.summary))
    start_text = "scenarios' initial offsets" if use_offsets else "robot on the path at the start"
    lines = [f"## Path tracking in tread's simulator ({start_text}), one C++ wheel loop for everyone\n",
             f"FRC kitbot preset, track width {tracking['track_width']} m, model feedforward, wheel kp "
             f"{robot.wheel_kp} V/(m/s), dt {dt} s, {start_text}; every controller in the same C++ loop "
             "with the same acceleration feedforward and no lead, the same true-path metric; means over "
             f"{len(per_path) // len(results)} paths (finish: worst). `python bench/bench_tracking.py`\n",
             "| controller | RMS cross-track (cm) | max cross-track (cm) | final position (cm) | "
             "final heading (deg) | finish - duration (s) |", "|---|---|---|---|---|---|"]
    for name, rows in results.items():
        mean = lambda key: statistics.fmean(r[key] for r in rows)  # noqa: E731
        worst_finish = max(r["finish_excess"] for r in rows)
        lines.append(f"| {name} | {100 * mean('rms_cross_track_error'):.2f} | "
                     f"{100 * mean('max_cross_track_error'):.2f} | {100 * mean('final_position_error'):.2f} | "
                     f"{math.degrees(mean('final_heading_error')):.2f} | {worst_finish:+.2f} |")
    lines += ["", "<details><summary>per path</summary>\n",
              "| path | controller | RMS (cm) | max (cm) | final (cm) | finish - duration (s) |",
              "|---|---|---|---|---|---|"]
    for case_id, name, s in per_path:
        lines.append(f"| {case_id} | {name} | {100 * s['rms_cross_track_error']:.2f} | "
                     f"{100 * s['max_cross_track_error']:.2f} | {100 * s['final_position_error']:.2f} | "
                     f"{s['finish_excess']:+.2f} |")
    lines.append("\n</details>\n")
    return "\n".join(lines)


def cost_table(quick: bool) -> str:
    robot = tread.Robot.frc_kitbot()
    config = follower_config(robot)
    ticks = 200 if quick else 1000
    lines = ["## Follower cost per tick against path length\n",
             f"Straight paths sampled every 5 mm; {ticks} ticks of Follower.update (odometry, pursuit, wheel "
             "PIDF) driving 1 m/s along the path, called from Python, against one full-scan Path.closest "
             "per tick. Medians of 5 runs, µs per tick (Python call overhead included in both).\n",
             "| path samples | Follower.update (µs) | full-scan closest point (µs) | full scan / follower |",
             "|---|---|---|---|"]
    for n in (100, 1_000, 10_000, 100_000):
        s = np.arange(n) * 0.005
        zeros = np.zeros(n)
        path = tread.Path.from_samples(s, s, zeros, zeros, zeros)
        trajectory = tread.Trajectory.generate(path, tread.Constraints(max_velocity=2.0, max_acceleration=2.0))
        distances = np.minimum(np.arange(ticks) * 0.01 * 1.0, path.length)

        followers = [tread.Follower(path, trajectory, config) for _ in range(5)]  # built untimed

        def run_follower():
            follower = followers.pop()
            for d in distances:
                follower.update(float(d), float(d), 0.01, heading=0.0)

        def run_scan():
            for d in distances:
                path.closest(float(d), 0.01)

        f = median_seconds(run_follower, 5) / ticks * 1e6
        g = median_seconds(run_scan, 5) / ticks * 1e6
        lines.append(f"| {n:,} | {f:.2f} | {g:.2f} | {g / f:.1f} |")
    # Closed-loop ticks per second: follower + simulator in C++.
    path = tread.Path.quintic([(0, 0, 0), (4, 2, 0), (8, 0, 0)])
    trajectory = tread.Trajectory.generate(path, tread.Constraints(max_velocity=3, max_acceleration=2.5,
                                                                   track_width=robot.track_width,
                                                                   max_wheel_speed=3))

    def closed_loop():
        tread.simulate(trajectory, robot, None, 0.01, path=path)

    elapsed = median_seconds(closed_loop, 5)
    n_ticks = len(tread.simulate(trajectory, robot, None, 0.01, path=path).telemetry["time"])
    lines += ["", f"Closed loop (Follower + DrivetrainSim with 1 ms RK4 steps, in C++ through tread.simulate): "
                  f"{n_ticks / elapsed:,.0f} controller ticks per second ({n_ticks} ticks of 10 ms in "
                  f"{1e3 * elapsed:.1f} ms, {n_ticks * 0.01 / elapsed:,.0f}x real time).\n"]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    quick = "--quick" in argv
    scenarios = reference_scenarios()
    print(tracking_table(scenarios, quick, use_offsets=True))
    print(tracking_table(scenarios, quick, use_offsets=False))
    print(cost_table(quick))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
