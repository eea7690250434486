"""Path building: tread's quintic builder vs WPILib's spline generation, same poses, same run.

For each reference path of shared/reference/scenarios.json (`paths[*].poses`):
  - tread: Path.quintic(poses) (curvature-continuous quintic Hermite, exact arc-length samples every
    5 mm), and the same at WPILib's sample density (spacing = length / WPILib's point count);
  - WPILib (robotpy-wpimath): SplineHelper.quinticSplinesFromWaypoints + optimizeCurvature (what
    TrajectoryGenerator does) + SplineParameterizer.parameterize on every spline.
Each is timed `repeat` times; the table shows medians and the ratio of medians (tread / WPILib;
below 1 means tread is faster), plus the largest curvature jump at an interior waypoint for each.

    python bench/bench_path.py [--quick] [--repeat N]
"""

import argparse
import json
import math
import pathlib
import sys

import tread
from timing import median_seconds
from wpimath.geometry import Pose2d, Rotation2d
from wpimath.spline import SplineHelper, SplineParameterizer

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENARIOS = ROOT.parent / "shared" / "reference" / "scenarios.json"


def wpilib_build(poses):
    splines = SplineHelper.optimizeCurvature(SplineHelper.quinticSplinesFromWaypoints(poses))
    points = []
    for spline in splines:
        points.extend(SplineParameterizer.parameterize(spline))
    return splines, points


def wpilib_knot_jump(splines):
    jumps = [abs(b.getPoint(0.0)[1] - a.getPoint(1.0)[1]) for a, b in zip(splines[:-1], splines[1:])]
    return max(jumps, default=0.0)


def tread_knot_jump(spline):
    def curvature(segment, u):
        d = spline.evaluate(segment, u)
        return (d.d1.x * d.d2.y - d.d1.y * d.d2.x) / math.hypot(d.d1.x, d.d1.y) ** 3

    count = spline.segment_count
    return max((abs(curvature(k, 0.0) - curvature(k - 1, 1.0)) for k in range(1, count)), default=0.0)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="few repetitions (a smoke run)")
    parser.add_argument("--repeat", type=int, default=None, help="repetitions per measurement (default 200)")
    parser.add_argument("--scenarios", type=pathlib.Path, default=SCENARIOS)
    args = parser.parse_args(argv)
    repeat = args.repeat or (5 if args.quick else 200)
    cases = json.loads(args.scenarios.read_text())["paths"]

    rows = []
    for case in cases:
        poses = case["poses"]
        wp_poses = [Pose2d(x, y, Rotation2d(h)) for x, y, h in poses]
        splines, points = wpilib_build(wp_poses)
        path = tread.Path.quintic(poses)
        sparse_spacing = path.length / max(len(points) - 1, 1)
        t_wpilib = median_seconds(lambda: wpilib_build(wp_poses), repeat)
        t_tread = median_seconds(lambda: tread.Path.quintic(poses), repeat)
        t_sparse = median_seconds(lambda: tread.Path.quintic(poses, spacing=sparse_spacing), repeat)
        rows.append(
            (
                case["id"],
                len(poses),
                len(path),
                t_tread * 1e6,
                len(points),
                t_sparse * 1e6,
                t_wpilib * 1e6,
                t_tread / t_wpilib,
                t_sparse / t_wpilib,
                tread_knot_jump(tread.QuinticHermiteSpline.through(poses)),
                wpilib_knot_jump(splines),
            )
        )

    print("## Path building (quintic splines)\n")
    print(f"Medians of {repeat} runs per cell (µs); ratio = tread / WPILib (< 1: tread faster). tread samples "
          "every 5 mm at exact arc length; WPILib's SplineParameterizer is adaptive and sparser, so the "
          "same-density column gives tread WPILib's point count.\n")
    print(
        "| path | poses | tread samples (5 mm) | tread µs | WPILib points | tread at WPILib density µs "
        "| WPILib µs | ratio (5 mm) | ratio (same density) | max κ jump at a knot, tread (1/m) "
        "| max κ jump at a knot, WPILib (1/m) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print(
            f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.1f} | {r[4]} | {r[5]:.1f} | {r[6]:.1f} | {r[7]:.2f} | {r[8]:.2f} "
            f"| {r[9]:.1e} | {r[10]:.3f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
