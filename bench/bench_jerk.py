"""Jerk-limited trajectories: their duration against the jerk-free optimum of the same request.

    PYTHONPATH=build/dev/python .venv/bin/python bench/bench_jerk.py [--quick] [--count N]

A seeded sweep of random paths and limits (tests/python/random_paths.py: quintic splines and G1
Bezier chains of 2-8 waypoints, tight and loose limits of every kind, the same generator as the
oracle sweep of tests/python/test_trajectory_oracle.py) with max_jerk on every case. Reported,
overall and by kind (with and without a wheel acceleration limit, by curve type), the median,
90th percentile and worst of two ratios:

- duration / jerk_free_duration (Trajectory.jerk_free_duration: the same request without
  max_jerk). This is not a measure of optimality alone: for a short move with a small max_jerk
  the jerk-limited optimum itself is several times the jerk-free one (a straight 0.5 m from rest
  to rest at 3 m/s², 2 m/s³ takes 1.8x; the ramps a/J dominate).
- duration / lower bound, the bound being the larger of the jerk-free optimum and the 1-D
  time-optimal S-curve over the path's length (tread.SCurveProfile with max_velocity, the larger
  of max_acceleration and max_deceleration, max_jerk, start and end speed): any jerk-limited
  motion along the path takes at least this long, so the ratio bounds how far from the
  jerk-limited optimum tread is.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import numpy as np

import tread

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))
from random_paths import random_constraints, random_curve  # noqa: E402


def sweep(count: int, seed: int = 20261218) -> list[dict]:
    rng = np.random.default_rng(seed)
    rows = []
    while len(rows) < count:
        curve_object, _, kind = random_curve(rng)
        path = curve_object.to_path()
        c = random_constraints(rng, path.length, jerk=True)
        try:
            trajectory = tread.Trajectory.generate(path, c)
        except ValueError:
            c.start_velocity = 0.0
            c.end_velocity = 0.0
            try:
                trajectory = tread.Trajectory.generate(path, c)
            except ValueError:
                continue  # max_jerk too small to hold a start speed: not a ratio to measure
        decel = c.max_acceleration if c.max_deceleration is None else c.max_deceleration
        scurve = tread.SCurveProfile(max_velocity=c.max_velocity, max_acceleration=max(c.max_acceleration, decel),
                                     max_jerk=c.max_jerk, start=(0.0, c.start_velocity),
                                     goal=(path.length, c.end_velocity))
        bound = max(trajectory.jerk_free_duration, scurve.duration)
        rows.append({
            "kind": kind,
            "wheel": bool(np.isfinite(c.max_wheel_acceleration)),
            "ratio": trajectory.duration / trajectory.jerk_free_duration,
            "bound": trajectory.duration / bound,
            "c": c,
        })
    return rows


def line(label: str, rows: list[dict]) -> str:
    if not rows:
        return f"| {label} | 0 | | | | | | |"
    out = f"| {label} | {len(rows)} |"
    for key in ("ratio", "bound"):
        r = np.array([row[key] for row in rows])
        out += f" {np.median(r):.3f} | {np.percentile(r, 90):.3f} | {r.max():.3f} |"
    return out


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="500 cases instead of 2000")
    parser.add_argument("--count", type=int, default=None)
    args = parser.parse_args(argv)
    count = args.count or (500 if args.quick else 2000)
    rows = sweep(count)
    print("## Jerk-limited trajectories: duration / jerk-free optimum\n")
    print(f"{count} seeded random requests (quintic and G1 Bezier paths of 2-8 waypoints, tight and "
          "loose limits of every kind, max_jerk 2-200 m/s³), bench/bench_jerk.py.\n")
    print("| cases | count | T / jerk-free: median | 90th pct | worst | T / lower bound: median | 90th pct | worst |")
    print("|---|---|---|---|---|---|---|---|")
    print(line("all", rows))
    print(line("with max_wheel_acceleration", [r for r in rows if r["wheel"]]))
    print(line("without max_wheel_acceleration", [r for r in rows if not r["wheel"]]))
    print(line("quintic", [r for r in rows if r["kind"] == "quintic"]))
    print(line("bezier", [r for r in rows if r["kind"] == "bezier"]))
    for key, name in (("ratio", "jerk-free time"), ("bound", "lower bound")):
        worst = max(rows, key=lambda r: r[key])
        print(f"\nWorst against the {name} ({worst['kind']}): {worst[key]:.3f}x, {worst['c']!r}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
