"""Path building: tread's quintic builder vs WPILib's spline generation, same poses, same run.

For each reference path of tests/data/scenarios.json (`paths[*].poses`):
  - tread: Path.quintic(poses) (curvature-continuous quintic Hermite, adaptive samples at exact arc
    length, default spacing and tolerance);
  - WPILib (robotpy-wpimath): SplineHelper.quinticSplinesFromWaypoints + optimizeCurvature (what
    TrajectoryGenerator does) + SplineParameterizer.parameterize on every spline.
Each is timed `repeat` times; the table shows medians and the ratio of medians (tread / WPILib;
below 1 means tread is faster), how far each library's polyline (its points joined by chords, as
both interpolate poses) strays from its own spline (2,000 points per spline segment, each
projected on the polyline), and the largest curvature jump at an interior waypoint for each.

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
sys.path.insert(0, str(ROOT / "tests"))
from data_dir import DATA  # noqa: E402

SCENARIOS = DATA / "scenarios.json"


def wpilib_build(poses):
    splines = SplineHelper.optimizeCurvature(SplineHelper.quinticSplinesFromWaypoints(poses))
    points = []
    for spline in splines:
        points.extend(SplineParameterizer.parameterize(spline))
    return splines, points


def wpilib_knot_jump(splines):
    jumps = [abs(b.getPoint(0.0)[1] - a.getPoint(1.0)[1]) for a, b in zip(splines[:-1], splines[1:])]
    return max(jumps, default=0.0)


def polyline_of(xs, ys):
    """A tread.Path through points (chord-length s), only for its exact polyline distance."""
    s, kept_x, kept_y = [0.0], [xs[0]], [ys[0]]
    for x, y in zip(xs[1:], ys[1:]):
        step = math.hypot(x - kept_x[-1], y - kept_y[-1])
        if step > 1e-9:  # WPILib repeats each joint: the end of one spline and the start of the next
            s.append(s[-1] + step)
            kept_x.append(x)
            kept_y.append(y)
    zeros = [0.0] * len(s)
    return tread.Path.from_samples(s, kept_x, kept_y, zeros, zeros)


def wpilib_deviation(splines, points, per_segment=2000):
    line = polyline_of([p.X() for p, _ in points], [p.Y() for p, _ in points])
    worst = 0.0
    for spline in splines:
        for j in range(per_segment + 1):
            pose, _ = spline.getPoint(j / per_segment)
            worst = max(worst, line.closest(pose.X(), pose.Y()).distance)
    return worst


def tread_deviation(poses, path, per_segment=2000):
    spline = tread.QuinticHermiteSpline.through(poses)
    worst = 0.0
    for k in range(spline.segment_count):
        for j in range(per_segment + 1):
            d = spline.evaluate(k, j / per_segment)
            worst = max(worst, path.closest(d.position.x, d.position.y).distance)
    return worst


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
        t_wpilib = median_seconds(lambda: wpilib_build(wp_poses), repeat)
        t_tread = median_seconds(lambda: tread.Path.quintic(poses), repeat)
        rows.append(
            (
                case["id"],
                len(poses),
                len(path),
                t_tread * 1e6,
                len(points),
                t_wpilib * 1e6,
                t_tread / t_wpilib,
                tread_deviation(poses, path) * 1e3,
                wpilib_deviation(splines, points) * 1e3,
                tread_knot_jump(tread.QuinticHermiteSpline.through(poses)),
                wpilib_knot_jump(splines),
            )
        )

    print("## Path building (quintic splines)\n")
    print(f"Medians of {repeat} runs per cell (µs); ratio = tread / WPILib (< 1: tread faster). Both sample "
          "adaptively: tread keeps its polyline within 0.5 mm of its spline (and heading and curvature, "
          "interpolated by cubic Hermite, within 1e-5 rad and 2e-5 (1 + |k|) 1/m); WPILib's "
          "SplineParameterizer bounds its steps to 12.7 cm, 1.27 mm across and 0.087 rad. The deviation "
          "columns are measured: the farthest of 2,000 points per spline segment from the library's "
          "polyline.\n")
    print(
        "| path | poses | tread samples | tread µs | WPILib points | WPILib µs | ratio "
        "| tread polyline deviation (mm) | WPILib polyline deviation (mm) "
        "| max κ jump at a knot, tread (1/m) | max κ jump at a knot, WPILib (1/m) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print(
            f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.1f} | {r[4]} | {r[5]:.1f} | {r[6]:.2f} | {r[7]:.3f} | {r[8]:.3f} "
            f"| {r[9]:.1e} | {r[10]:.3f} |"
        )
    ratios = sorted(r[6] for r in rows)
    print(f"\nMedian ratio {(ratios[3] + ratios[4]) / 2 if len(ratios) == 8 else ratios[len(ratios) // 2]:.2f} "
          f"(tread {1 / ratios[-1]:.1f}x to {1 / ratios[0]:.1f}x faster); polyline deviation tread "
          f"<= {max(r[7] for r in rows):.3f} mm, WPILib <= {max(r[8] for r in rows):.3f} mm.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
