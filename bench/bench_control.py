"""Per-tick cost of tread's Pid against WPILib's PIDController, both through Python, same process.

    PYTHONPATH=build/dev/python python bench/bench_control.py [--ticks N] [--repeats R]

Prints a markdown table of medians (and the worst repeat) in microseconds per tick. Python-level
timings are dominated by the binding call; `Pid.replay` shows the per-tick cost without it.
"""

from __future__ import annotations

import argparse
import statistics

import numpy as np

import tread
from timing import time_calls


def timed(fn, repeats):
    samples = time_calls(fn, repeats)
    return statistics.median(samples), max(samples)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=20000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--quick", action="store_true", help="2000 ticks, 3 repeats (bench/run.py --quick)")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(0)
    if args.quick:
        args.ticks, args.repeats = 2000, 3
    setpoints = rng.uniform(-1, 1, args.ticks)
    measurements = rng.uniform(-1, 1, args.ticks)
    sp_list, meas_list = setpoints.tolist(), measurements.tolist()
    dt = 0.01

    def tread_loop():
        pid = tread.Pid(kp=1.3, ki=0.7, kd=0.05, anti_windup="none", derivative_on="error")
        update = pid.update
        for r, y in zip(sp_list, meas_list):
            update(r, y, dt)

    def tread_full_loop():
        pid = tread.Pid(kp=1.3, ki=0.7, kd=0.05, output_min=-1, output_max=1,
                        anti_windup="back_calculation", derivative_filter_time=0.02,
                        max_output_rate=50.0)
        update = pid.update
        for r, y in zip(sp_list, meas_list):
            update(r, y, dt)

    def tread_replay():
        pid = tread.Pid(kp=1.3, ki=0.7, kd=0.05, output_min=-1, output_max=1,
                        anti_windup="back_calculation", derivative_filter_time=0.02)
        pid.replay(setpoints, measurements, dt)

    rows = []
    try:
        from wpimath.controller import PIDController

        def wpilib_loop():
            pid = PIDController(1.3, 0.7, 0.05, dt)
            calculate = pid.calculate
            for r, y in zip(sp_list, meas_list):
                calculate(y, r)

        peer = timed(wpilib_loop, args.repeats)
        rows.append(("WPILib PIDController.calculate (Python loop)", peer))
    except ImportError:
        peer = None
    ours = timed(tread_loop, args.repeats)
    rows.append(("tread Pid.update, plain PID (Python loop)", ours))
    rows.append(("tread Pid.update, limits + back-calc + filter + slew (Python loop)",
                 timed(tread_full_loop, args.repeats)))
    rows.append(("tread Pid.replay, limits + back-calc + filter (in C++)",
                 timed(tread_replay, args.repeats)))

    print(f"{args.ticks} ticks, {args.repeats} repeats\n")
    print("| what | median µs/tick | worst repeat µs/tick | ratio to WPILib |")
    print("|---|---|---|---|")
    for name, (median, worst) in rows:
        ratio = f"{median / peer[0]:.2f}" if peer else "n/a"
        print(f"| {name} | {1e6 * median / args.ticks:.3f} | {1e6 * worst / args.ticks:.3f} | {ratio} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
