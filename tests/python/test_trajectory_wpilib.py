"""tread's trajectories on the reference paths, against the exact optimum and against WPILib's
TrajectoryGenerator: total time vs the time-optimal bound for both, worst constraint violation at
1 ms for both, measured on each library's true spline geometry (bench/trajectory_reference.py).
Only tread's figures are asserted; WPILib's are printed here and reported by bench/bench_trajectory.py."""

import pathlib
import sys

import numpy as np
import pytest

import tread

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "bench"))
import trajectory_reference as ref  # noqa: E402

wpimath = pytest.importorskip("wpimath")


@pytest.fixture(scope="module")
def measurements(scenarios):
    rows = {}
    for case in scenarios["paths"]:
        poses = case["poses"]
        limits = ref.Limits.from_scenario(case["constraints"])
        trajectory = tread.Trajectory.generate(tread.Path.quintic(poses),
                                               tread.Constraints(**case["constraints"]))
        tread_curve = ref.DenseCurve.from_tread(poses)
        times = np.append(np.arange(0.0, trajectory.duration, 1e-3), trajectory.duration)
        states = trajectory.sample_many(times)
        wpilib = ref.wpilib_trajectory(poses, limits)
        wpilib_curve = ref.DenseCurve.from_wpilib(poses)
        samples = ref.sample_wpilib(wpilib)
        rows[case["id"]] = {
            "tread_ratio": trajectory.duration / ref.optimal_duration(tread_curve, limits),
            "tread": ref.worst_violations(states["s"], states["velocity"], states["acceleration"],
                                          tread_curve, limits, states["curvature"]),
            "wpilib_ratio": wpilib.totalTime() / ref.optimal_duration(wpilib_curve, limits),
            "wpilib": ref.worst_violations(ref.wpilib_arc_length(samples, wpilib_curve), samples["velocity"],
                                           samples["acceleration"], wpilib_curve, limits, samples["curvature"]),
            "tread_length_error": abs(trajectory.length - tread_curve.length),
        }
    print("\n| path | tread T/T* | tread worst excess | WPILib T/T* | WPILib worst excess (true) | WPILib (reported) |")
    for name, row in rows.items():
        print(f"| {name} | {row['tread_ratio']:.5f} | {row['tread']['worst']:.1e} | {row['wpilib_ratio']:.5f} | "
              f"{row['wpilib']['worst']:.2e} | {row['wpilib']['worst_reported']:.2e} |")
    return rows


def test_reference_scenarios_are_all_measured(scenarios, measurements):
    assert set(measurements) == {case["id"] for case in scenarios["paths"]}
    for row in measurements.values():
        assert row["tread_length_error"] < 1e-6  # the Path is the spline's true arc length


def test_tread_is_within_a_tenth_of_a_percent_of_the_optimum(measurements):
    # The README claims 0.05 % on the reference paths (measured 1.00000-1.00043).
    for name, row in measurements.items():
        assert 0.9995 < row["tread_ratio"] < 1.0005, name


def test_tread_never_exceeds_a_limit_on_the_true_geometry(measurements):
    for name, row in measurements.items():
        # The README: worst relative excess on the true geometry below 1e-12 (measured 1.2e-13).
        assert row["tread"]["worst"] < 1e-12, (name, row["tread"])
        assert row["tread"]["worst_reported"] < 1e-12, (name, row["tread"])

