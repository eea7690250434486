"""Trajectory generation: tread vs WPILib's TrajectoryGenerator, same poses, same limits, one process.

For each reference path of tests/data/scenarios.json (`paths[*]`, poses and constraints):
  - tread: Path.quintic(poses) + Trajectory.generate(path, Constraints(max_velocity,
    max_acceleration, max_centripetal_acceleration, track_width, max_wheel_speed)); the time
    includes building the path from the poses;
  - WPILib (robotpy-wpimath): TrajectoryGenerator.generateTrajectory(poses, TrajectoryConfig(max
    velocity, max acceleration) + DifferentialDriveKinematicsConstraint(track width, max wheel
    speed) + CentripetalAccelerationConstraint).
Reported: median generation time of each and the ratio (WPILib / tread: above 1 means tread is
faster); total time over the exact optimum T* of each library's own spline geometry (a
forward-backward pass on a 0.5 mm grid, bench/trajectory_reference.py); and the worst constraint
violation over 1 ms samples, measured on the true spline geometry (the speed over the pointwise
speed limit, and the worst relative excess over any single limit), and for WPILib also with the
curvature its states report.

    python bench/bench_trajectory.py [--quick] [--repeat N]
"""

from __future__ import annotations

import argparse
import json
import pathlib
import statistics
import sys

import numpy as np

import tread
from timing import median_seconds

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import trajectory_reference as ref  # noqa: E402

sys.path.insert(0, str(HERE.parent / "tests"))
from data_dir import DATA  # noqa: E402

SCENARIOS = DATA / "scenarios.json"


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    parser.add_argument("--repeat", type=int, default=None, help="timing repetitions per path")
    args = parser.parse_args(argv)
    repeat = args.repeat or (30 if args.quick else 300)
    scenarios = json.loads(SCENARIOS.read_text())

    from wpimath.geometry import Pose2d, Rotation2d
    from wpimath.trajectory import TrajectoryGenerator

    rows = []
    for case in scenarios["paths"]:
        poses = case["poses"]
        limits = ref.Limits.from_scenario(case["constraints"])
        constraints = tread.Constraints(**case["constraints"])
        waypoints = [Pose2d(x, y, Rotation2d(h)) for x, y, h in poses]
        config = ref.wpilib_config(limits)
        quintic = tread.Path.quintic
        generate = tread.Trajectory.generate
        wpilib_generate = TrajectoryGenerator.generateTrajectory

        def run_tread():
            return generate(quintic(poses), constraints)

        def run_wpilib():
            return wpilib_generate(waypoints, config)

        built = quintic(poses)

        def run_generate_only():
            return generate(built, constraints)

        # Interleave the runs so load changes on the machine hit all of them alike.
        tread_times, wpilib_times, generate_times = [], [], []
        for _ in range(max(1, repeat // 10)):
            tread_times.append(median_seconds(run_tread, 10))
            wpilib_times.append(median_seconds(run_wpilib, 10))
            generate_times.append(median_seconds(run_generate_only, 10))
        tread_s, wpilib_s = statistics.median(tread_times), statistics.median(wpilib_times)
        generate_s = statistics.median(generate_times)

        trajectory = run_tread()
        tread_curve = ref.DenseCurve.from_tread(poses)
        times = np.append(np.arange(0.0, trajectory.duration, 1e-3), trajectory.duration)
        states = trajectory.sample_many(times)
        tread_v = ref.worst_violations(states["s"], states["velocity"], states["acceleration"], tread_curve,
                                       limits, states["curvature"])
        wpilib = run_wpilib()
        wpilib_curve = ref.DenseCurve.from_wpilib(poses)
        samples = ref.sample_wpilib(wpilib)
        wpilib_v = ref.worst_violations(ref.wpilib_arc_length(samples, wpilib_curve), samples["velocity"],
                                        samples["acceleration"], wpilib_curve, limits, samples["curvature"])
        rows.append({
            "id": case["id"], "tread_us": tread_s * 1e6, "wpilib_us": wpilib_s * 1e6,
            "generate_us": generate_s * 1e6, "samples": built.size,
            "tread_ratio": trajectory.duration / ref.optimal_duration(tread_curve, limits),
            "wpilib_ratio": wpilib.totalTime() / ref.optimal_duration(wpilib_curve, limits),
            "tread_v": tread_v, "wpilib_v": wpilib_v,
        })

    print("## Trajectory generation: tread vs WPILib TrajectoryGenerator\n")
    print(f"{len(rows)} reference paths, medians of {repeat} runs each (tread includes Path.quintic). "
          "T* is the exact time-optimal total time on each library's own spline; violations are the "
          "worst over 1 ms samples on the true spline geometry (speed / pointwise speed limit - 1, and "
          "the worst relative excess over any one limit), and for WPILib with its states' own curvature.\n")
    print("| path | path samples | tread µs (path + trajectory) | of which Trajectory.generate µs | WPILib µs | "
          "speedup | tread T/T* | WPILib T/T* | tread speed excess | "
          "WPILib speed excess | tread worst excess | WPILib worst excess | WPILib excess (own curvature) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['id']} | {r['samples']} | {r['tread_us']:.1f} | {r['generate_us']:.1f} | {r['wpilib_us']:.1f} | "
              f"{r['wpilib_us'] / r['tread_us']:.2f}x | "
              f"{r['tread_ratio']:.5f} | {r['wpilib_ratio']:.5f} | {r['tread_v']['speed_limit']:.1e} | "
              f"{r['wpilib_v']['speed_limit']:.2%} | {r['tread_v']['worst']:.1e} | {r['wpilib_v']['worst']:.2%} | "
              f"{r['wpilib_v']['worst_reported']:.2%} |")
    speedups = [r["wpilib_us"] / r["tread_us"] for r in rows]
    generate_speedups = [r["wpilib_us"] / r["generate_us"] for r in rows]
    print(f"\nMedian speedup (WPILib time / tread time): {statistics.median(speedups):.2f}x "
          f"(range {min(speedups):.2f}x to {max(speedups):.2f}x); Trajectory.generate alone on a built path: "
          f"{statistics.median(generate_speedups):.2f}x. "
          f"tread T/T* in [{min(r['tread_ratio'] for r in rows):.5f}, {max(r['tread_ratio'] for r in rows):.5f}], "
          f"WPILib in [{min(r['wpilib_ratio'] for r in rows):.5f}, {max(r['wpilib_ratio'] for r in rows):.5f}]; "
          f"worst excess tread {max(r['tread_v']['worst'] for r in rows):.1e}, "
          f"WPILib {max(r['wpilib_v']['worst'] for r in rows):.2%}.")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
