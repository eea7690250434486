"""1-D profiles side by side with their peers, on the reference scenarios.

    PYTHONPATH=build/dev/python .venv/bin/python bench/bench_profile.py [--quick]

S-curve: tread.SCurveProfile vs Ruckig 1-DOF (default settings) on profiles_1d.jerk_limited:
durations compared, and the time to plan one profile through each Python binding (all inputs
passed in, as a caller would). Trapezoid: tread.TrapezoidProfile + sample(t_query) vs WPILib's
TrapezoidProfile(...).calculate(t_query, ...) on profiles_1d.trapezoid. Per problem the best of
three batches is kept; the table shows the median and the worst over problems. The C++ rows time
the construction alone in a C++ loop (tread._core._bench_*), without the Python call.
"""

from __future__ import annotations

import pathlib
import sys
import time

import numpy as np

import tread
from tread import _core

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from data_dir import scenarios, scurve_ruckig_divergences  # noqa: E402




def per_call(fn, repeats: int) -> float:
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter_ns()
        for _ in range(repeats):
            fn()
        best = min(best, (time.perf_counter_ns() - start) / repeats)
    return best * 1e-9


def us(seconds: float) -> str:
    return f"{seconds * 1e6:.2f}"


def bench_scurve(cases, repeats):
    import ruckig

    otg, inp, traj = ruckig.Ruckig(1), ruckig.InputParameter(1), ruckig.Trajectory(1)
    tread_times, ruckig_times, ruckig_calc_times, differences = [], [], [], []
    for c in cases:
        V, A, J = c["max_velocity"], c["max_acceleration"], c["max_jerk"]
        start, goal = (c["p0"], c["v0"], c["a0"]), (c["pf"], c["vf"], c["af"])

        def plan_tread():
            return tread.SCurveProfile(V, A, J, start=start, goal=goal)

        def plan_ruckig():
            inp.current_position, inp.current_velocity, inp.current_acceleration = [c["p0"]], [c["v0"]], [c["a0"]]
            inp.target_position, inp.target_velocity, inp.target_acceleration = [c["pf"]], [c["vf"]], [c["af"]]
            inp.max_velocity, inp.max_acceleration, inp.max_jerk = [V], [A], [J]
            return otg.calculate(inp, traj)

        plan_ruckig()
        differences.append(abs(plan_tread().duration - traj.duration))
        tread_times.append(per_call(plan_tread, repeats))
        ruckig_times.append(per_call(plan_ruckig, repeats))
        ruckig_calc_times.append(per_call(lambda: otg.calculate(inp, traj), repeats))
    rows = np.array([[c[k] for k in ("p0", "v0", "a0", "pf", "vf", "af", "max_velocity",
                                     "max_acceleration", "max_jerk")] for c in cases])
    cpp_times = _core._bench_scurve(rows, repeats * 10)
    return (np.array(tread_times), np.array(ruckig_times), np.array(ruckig_calc_times),
            np.asarray(cpp_times), max(differences))


def bench_trapezoid(cases, repeats):
    from wpimath.trajectory import TrapezoidProfile as Wpi

    tread_times, wpi_times, differences = [], [], []
    for c in cases:
        V, A, t = c["max_velocity"], c["max_acceleration"], c["t_query"]
        start, goal = (c["start_pos"], c["start_vel"]), (c["goal_pos"], c["goal_vel"])

        def plan_tread():
            return tread.TrapezoidProfile(V, A, start=start, goal=goal).sample(t)

        def plan_wpi():
            return Wpi(Wpi.Constraints(V, A)).calculate(t, Wpi.State(*start), Wpi.State(*goal))

        profile = Wpi(Wpi.Constraints(V, A))
        profile.calculate(0.0, Wpi.State(*start), Wpi.State(*goal))
        differences.append(abs(tread.TrapezoidProfile(V, A, start=start, goal=goal).duration
                               - profile.totalTime()))
        tread_times.append(per_call(plan_tread, repeats))
        wpi_times.append(per_call(plan_wpi, repeats))
    rows = np.array([[c[k] for k in ("start_pos", "start_vel", "goal_pos", "goal_vel",
                                     "max_velocity", "max_acceleration")] for c in cases])
    cpp_times = _core._bench_trapezoid(rows, repeats * 10)
    return np.array(tread_times), np.array(wpi_times), np.asarray(cpp_times), max(differences)


def main(argv: list[str]) -> int:
    quick = "--quick" in argv
    repeats = 20 if quick else 200
    data = scenarios()["profiles_1d"]
    jerk_cases = data["jerk_limited"][: 50 if quick else None]
    trap_cases = data["trapezoid"][: 50 if quick else None]

    t_tread, t_ruckig, t_ruckig_calc, t_cpp, d_scurve = bench_scurve(jerk_cases, repeats)
    p_tread, p_wpi, p_cpp, d_trap = bench_trapezoid(trap_cases, repeats)

    med = np.median
    print("## 1-D profiles\n")
    print(f"{'quick' if quick else 'full'} run: {len(jerk_cases)} jerk-limited and "
          f"{len(trap_cases)} trapezoid scenario problems, best of 3 x {repeats} calls each; "
          "times per profile in µs.\n")
    print("| profile | tread median | tread worst | peer | peer median | peer worst | "
          "median ratio peer/tread | max abs duration difference |")
    print("|---|---|---|---|---|---|---|---|")
    print(f"| S-curve, Python call | {us(med(t_tread))} | {us(t_tread.max())} | Ruckig (inputs + calculate) | "
          f"{us(med(t_ruckig))} | {us(t_ruckig.max())} | {med(t_ruckig) / med(t_tread):.2f} | {d_scurve:.2e} s |")
    print(f"| S-curve, Python call | {us(med(t_tread))} | {us(t_tread.max())} | Ruckig (calculate only) | "
          f"{us(med(t_ruckig_calc))} | {us(t_ruckig_calc.max())} | {med(t_ruckig_calc) / med(t_tread):.2f} | |")
    print(f"| S-curve, C++ only | {us(med(t_cpp))} | {us(t_cpp.max())} | | | | | |")
    print(f"| trapezoid + one sample, Python call | {us(med(p_tread))} | {us(p_tread.max())} | WPILib TrapezoidProfile.calculate | "
          f"{us(med(p_wpi))} | {us(p_wpi.max())} | {med(p_wpi) / med(p_tread):.2f} | {d_trap:.2e} s |")
    print(f"| trapezoid, C++ only | {us(med(p_cpp))} | {us(p_cpp.max())} | | | | | |")
    print()
    print("Ratios above 1 mean tread is faster. Absolute times vary between runs; compare ratios.")
    print_divergences()
    return 0


def print_divergences() -> None:
    """Both libraries on the S-curve problems where their durations differ (tests/data)."""
    import ruckig

    otg, inp, traj = ruckig.Ruckig(1), ruckig.InputParameter(1), ruckig.Trajectory(1)
    print("\n### S-curve problems where tread and Ruckig differ\n")
    print("From tests/data/scurve_ruckig_divergences.json (found by the random sweep of "
          "tests/python/test_profile_scurve.py, which asserts tread's side only).\n")
    print("| group | tread duration (s) | Ruckig duration (s) | tread end - goal (m) | Ruckig end - goal (m) |")
    print("|---|---|---|---|---|")
    data = scurve_ruckig_divergences()
    for group in ("not_shortest", "misses_position"):
        for c in data[group]:
            profile = tread.SCurveProfile(c["max_velocity"], c["max_acceleration"], c["max_jerk"],
                                          start=(c["p0"], c["v0"], c["a0"]), goal=(c["pf"], c["vf"], c["af"]))
            inp.current_position, inp.current_velocity, inp.current_acceleration = [c["p0"]], [c["v0"]], [c["a0"]]
            inp.target_position, inp.target_velocity, inp.target_acceleration = [c["pf"]], [c["vf"]], [c["af"]]
            inp.max_velocity, inp.max_acceleration, inp.max_jerk = [c["max_velocity"]], [c["max_acceleration"]], [c["max_jerk"]]
            otg.calculate(inp, traj)
            ours = profile.sample(profile.duration).position - c["pf"]
            theirs = traj.at_time(traj.duration)[0][0] - c["pf"]
            print(f"| {group} | {profile.duration:.9g} | {traj.duration:.9g} | {ours:.2e} | {theirs:.2e} |")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
