"""Issue 10, parts 1-3: every reproducer of the fuzz campaign, each run in a subprocess so that a
crash (the segfaults of part 1) fails its test instead of killing pytest.

Each case is a snippet that must raise the named exception type with a message naming the field,
or (for accepted input) return only finite numbers.
"""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import textwrap

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

PRELUDE = """
import math, tread
def chain():
    return tread.CubicBezierChain.from_points([(0, 0), (1, 0), (2, 1), (3, 1)])
def spline():
    return tread.QuinticHermiteSpline.through([(0, 0, 0), (2, 1, 0)])
def traj():
    path = tread.Path.quintic([(0, 0, 0), (2, 1, 0)])
    return tread.Trajectory.generate(path, tread.Constraints(max_velocity=2.0, max_acceleration=2.0))
def expect(kind, words, call):
    try:
        result = call()
    except kind as error:
        text = str(error)
        missing = [w for w in words if w not in text]
        assert not missing, f"{kind.__name__} message {text!r} lacks {missing}"
        print("OK", kind.__name__, text[:200])
        return
    except BaseException as error:
        raise AssertionError(f"expected {kind.__name__}, got {type(error).__name__}: {error}") from None
    raise AssertionError(f"expected {kind.__name__}, got a result {result!r}")
"""


def run_case(body: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
    """Runs PRELUDE + body in a fresh interpreter (the same sys.path as this one)."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    return subprocess.run([sys.executable, "-c", PRELUDE + textwrap.dedent(body)], capture_output=True,
                          text=True, timeout=timeout, env=env)


def check(body: str, timeout: float = 60.0) -> None:
    done = run_case(body, timeout)
    assert done.returncode == 0, f"exit {done.returncode}\nstdout: {done.stdout}\nstderr: {done.stderr[-3000:]}"


# --- Part 1: indices that cross into the core -----------------------------------------------------

INDEX_CASES = {
    "bezier_evaluate_huge": "expect(ValueError, ['segment', '[0, 0]', '2147483648'], lambda: chain().evaluate(2**31, 0.5))",
    "bezier_evaluate_one_past": "expect(ValueError, ['segment', '[0, 0]', 'got 1'], lambda: chain().evaluate(1, 0.5))",
    "bezier_evaluate_negative": "expect(ValueError, ['segment', '[0, 0]', '-1'], lambda: chain().evaluate(-1, 0.5))",
    "bezier_evaluate_bigint": "expect(ValueError, ['segment', '[0, 0]'], lambda: chain().evaluate(10**30, 0.5))",
    "bezier_evaluate_u": "expect(ValueError, ['u', '[0, 1]'], lambda: chain().evaluate(0, 1e300))",
    "bezier_evaluate_type": "expect(TypeError, ['segment'], lambda: chain().evaluate('0', 0.5))",
    "hermite_evaluate": "expect(ValueError, ['segment', '[0, 0]', '2147483648'], lambda: spline().evaluate(2**31, 0.5))",
    "hermite_evaluate_one_past": "expect(ValueError, ['segment', '[0, 0]', 'got 1'], lambda: spline().evaluate(1, 0.5))",
    "hermite_knot": "expect(ValueError, ['k', '[0, 1]', 'got 2'], lambda: spline().knot_second_derivative(2))",
    "hermite_knot_huge": "expect(ValueError, ['k', '[0, 1]'], lambda: spline().knot_second_derivative(2**63))",
    "closest_forward": ("expect(ValueError, ['start_index'], lambda: tread.Path.quintic([(0, 0, 0), (2, 1, 0)])"
                        ".closest_forward(1, 1, 2**40, 1.0))"),
    "smoothing_iterations": ("expect(ValueError, ['max_iterations'], lambda: tread.Path.smoothed("
                             "[(0, 0), (1, 1), (2, 0)], max_iterations=2**62))"),
}


@pytest.mark.parametrize("name", sorted(INDEX_CASES))
def test_index_is_checked(name):
    check(INDEX_CASES[name])


def test_valid_indices_still_work():
    check("""
    c = chain(); d = c.evaluate(0, 1.0)
    assert abs(d.position.x - 3) < 1e-12 and abs(d.position.y - 1) < 1e-12
    s = spline(); assert s.segment_count == 1
    assert math.isfinite(s.evaluate(0, 0.5).position.x) and math.isfinite(s.knot_second_derivative(1).x)
    """)


# --- Part 2: wrong types are TypeError naming the field -------------------------------------------

TYPE_CASES = {
    "pursuit_gain": "expect(TypeError, ['along_track_gain'], lambda: tread.PurePursuitConfig(along_track_gain='x'))",
    "pursuit_ticks": "expect(TypeError, ['max_rejected_ticks'], lambda: tread.PurePursuitConfig(max_rejected_ticks='3'))",
    "pursuit_ticks_huge": "expect(ValueError, ['max_rejected_ticks'], lambda: tread.PurePursuitConfig(max_rejected_ticks=2**40))",
    "follower_battery": "expect(TypeError, ['battery_voltage'], lambda: tread.FollowerConfig(battery_voltage=None))",
    "follower_pursuit_dict": ("expect(TypeError, ['pursuit.time_lead'], "
                              "lambda: tread.FollowerConfig(pursuit={'time_lead': [1]}))"),
    "follower_feedforward": ("expect(TypeError, ['feedforward.ks'], "
                             "lambda: tread.FollowerConfig(feedforward={'ks': 'a'}))"),
    "follower_output_min": ("expect(TypeError, ['wheel_pid_config.output_min'], "
                            "lambda: tread.FollowerConfig(wheel_pid_config={'output_min': 'low'}))"),
    "follower_pursuit_obj": "expect(TypeError, ['pursuit'], lambda: tread.FollowerConfig(pursuit=3))",
    "quintic_pose": "expect(TypeError, ['poses[1][0]'], lambda: tread.Path.quintic([(0, 0, 0), ('1', 1, 0)]))",
    "bezier_point": "expect(TypeError, ['points[2][1]'], lambda: tread.Path.bezier([(0, 0), (1, 0), (2, None), (3, 1)]))",
    "trapezoid_start": ("expect(TypeError, ['start'], lambda: tread.TrapezoidProfile(1, 1, start='ab', goal=(1, 0)))"),
    "trapezoid_start_item": ("expect(TypeError, ['start[0]'], "
                             "lambda: tread.TrapezoidProfile(1, 1, start=('a', 0), goal=(1, 0)))"),
    "join_none": "expect(TypeError, ['parts[1]'], lambda: tread.Trajectory.join([traj(), None]))",
    "zone_item": ("expect(TypeError, ['velocity_zones[0][2]'], lambda: tread.Constraints(max_velocity=1, "
                  "max_acceleration=1, velocity_zones=[(0, 1, 'fast')]))"),
    "dict_key": "expect(TypeError, ['pursuit'], lambda: tread.FollowerConfig(pursuit={1: 2}))",
    "sim_pose": ("expect(TypeError, ['pose'], lambda: tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot(), "
                 "tread.SensorParams(), ('a', 0, 0)))"),
    "huge_int_field": "expect(ValueError, ['along_track_gain'], lambda: tread.PurePursuitConfig(along_track_gain=10**400))",
}


@pytest.mark.parametrize("name", sorted(TYPE_CASES))
def test_wrong_type_is_type_error(name):
    check(TYPE_CASES[name])


# --- Part 2: sizes and steps with an upper bound ---------------------------------------------------

BOUND_CASES = {
    "telemetry_capacity": ("expect(ValueError, ['telemetry_capacity', '262144'], "
                           "lambda: tread.FollowerConfig(track_width=0.5, telemetry_capacity=2**40).validate())"),
    "telemetry_capacity_type": "expect(TypeError, ['telemetry_capacity'], lambda: tread.FollowerConfig(telemetry_capacity=1.5))",
    "path_from_trajectory": ("expect(ValueError, ['spacing'], "
                             "lambda: tread.path_from_trajectory(traj(), spacing=1e-12))"),
    "to_csv": ("from tread.trajectory_export import to_csv\n"
               "expect(ValueError, ['dt', 'samples'], lambda: to_csv(traj(), 1e-9))"),
    "to_csv_none": ("from tread.trajectory_export import to_csv\n"
                    "expect(TypeError, ['trajectory'], lambda: to_csv(None))"),
    "to_csv_huge_dt": ("from tread.trajectory_export import to_csv\n"
                       "expect(ValueError, ['dt'], lambda: to_csv(traj(), 10**400))"),
    "simulate_dt": "expect(ValueError, ['dt'], lambda: tread.simulate(traj(), dt=1e-9))",
    "simulate_huge_dt": "expect(ValueError, ['dt'], lambda: tread.simulate(traj(), dt=10**400))",
    "simulate_max_time": "expect(ValueError, ['max_time'], lambda: tread.simulate(traj(), dt=0.01, max_time=1e300))",
    "simulate_controller": ("expect(TypeError, ['controller'], "
                            "lambda: tread.simulate(traj(), controller=lambda t, pose, ref: (1.0,), dt=0.01))"),
}


def test_a_controller_returning_nan_is_a_tick_fault_not_a_motor_command():
    """At tick time nothing raises: the NaN command is rejected and the motors get finite volts."""
    check("""
    import numpy as np
    r = tread.simulate(traj(), controller=lambda t, pose, ref: (math.nan, 0.0), dt=0.01)
    volts = np.concatenate([r.telemetry["left_voltage"], r.telemetry["right_voltage"]])
    assert volts.size and np.isfinite(volts).all(), volts
    """)


def closed_loop(dt: str) -> str:
    return f"""
    t = traj(); path = tread.path_from_trajectory(t); robot = tread.Robot.frc_kitbot()
    sim = tread.DrivetrainSim(robot.drivetrain, tread.SensorParams(), t.start_state.pose)
    from tread.simulate import follower_config
    f = tread.Follower(path, t, follower_config(robot), initial_pose=t.start_state.pose)
    expect(ValueError, ['dt'], lambda: tread.run_closed_loop(f, sim, {dt}, 5.0))
    """


BOUND_CASES["run_closed_loop_tiny"] = closed_loop("1e-12")
BOUND_CASES["run_closed_loop_denormal"] = closed_loop("1e-300")


@pytest.mark.parametrize("name", sorted(BOUND_CASES))
def test_size_and_step_are_bounded(name):
    check(BOUND_CASES[name])


def test_route_nested_too_deep_and_huge_integer(tmp_path):
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 2000 + "]" * 2000)
    big = tmp_path / "big.json"
    big.write_text('{"format": "tread-route", "version": 1, "paths": {"a": {"type": "quintic", "poses": '
                   '[[0, 0, 0], [' + "9" * 400 + ', 0, 0]]}}}')
    check(f"""
    from tread.route import load_route
    expect(ValueError, ['deep.json', 'nested'], lambda: load_route({str(deep)!r}))
    expect(ValueError, ['big.json'], lambda: load_route({str(big)!r}))
    """)


# --- Part 3: accepted input never gives a non-finite result ---------------------------------------

RANGE_CASES = {
    "constraints_tiny_velocity": ("expect(ValueError, ['max_velocity', '1e-06'], "
                                  "lambda: tread.Constraints(max_velocity=1e-300, max_acceleration=1).validate())"),
    "constraints_tiny_accel": ("expect(ValueError, ['max_acceleration'], "
                               "lambda: tread.Constraints(max_velocity=1, max_acceleration=1e-300).validate())"),
    "constraints_tiny_jerk": ("expect(ValueError, ['max_jerk'], "
                              "lambda: tread.Constraints(max_velocity=1, max_acceleration=1, max_jerk=1e-300).validate())"),
    "constraints_track": ("expect(ValueError, ['track_width'], "
                          "lambda: tread.Constraints(max_velocity=1, max_acceleration=1, track_width=1e300).validate())"),
    "sim_nan_pose": ("expect(ValueError, ['pose.x'], lambda: tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot(), "
                     "tread.SensorParams(), tread.Pose2(math.nan, 0, 0)))"),
    "sim_reset_nan": ("sim = tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot())\n"
                      "expect(ValueError, ['pose.y'], lambda: sim.reset(tread.Pose2(0, math.nan, 0)))"),
    "sim_far_pose": ("expect(ValueError, ['pose.x'], lambda: tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot(), "
                     "tread.SensorParams(), tread.Pose2(1e300, 0, 0)))"),
    "wheel_radius_denormal": ("expect(ValueError, ['wheel_radius', '0.001'], "
                              "lambda: tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot(wheel_radius=5e-324)))"),
    "ticks_denormal": ("expect(ValueError, ['encoder_ticks_per_revolution'], lambda: tread.DrivetrainSim("
                       "tread.DrivetrainParams.frc_kitbot(), tread.SensorParams(encoder_ticks_per_revolution=5e-324)))"),
    "free_speed_denormal": ("expect(ValueError, ['free_speed'], lambda: tread.DrivetrainSim("
                            "tread.DrivetrainParams.frc_kitbot(motor=tread.MotorParams(free_speed=5e-324))))"),
    "kitbot_huge_wheel": ("expect(ValueError, ['wheel_radius'], "
                          "lambda: tread.Robot.frc_kitbot(wheel_radius=1e300).max_wheel_speed())"),
    "circle_far": ("path = tread.Path.quintic([(0, 0, 0), (2, 1, 0)])\n"
                   "expect(ValueError, ['x'], lambda: path.circle_intersection(1e300, 0, 0.5))"),
    "circle_radius": ("path = tread.Path.quintic([(0, 0, 0), (2, 1, 0)])\n"
                      "expect(ValueError, ['radius'], lambda: path.circle_intersection(0, 0, 1e300))"),
}


@pytest.mark.parametrize("name", sorted(RANGE_CASES))
def test_out_of_range_is_value_error(name):
    check(RANGE_CASES[name])


def test_edges_of_the_ranges_give_finite_results():
    """The documented range ends are accepted and give finite trajectories, poses and speeds."""
    check("""
    import numpy as np
    path = tread.Path.quintic([(0, 0, 0), (2, 1, 0)])
    for limits in (dict(max_velocity=1e-6, max_acceleration=1e-6), dict(max_velocity=1e6, max_acceleration=1e6),
                   dict(max_velocity=1, max_acceleration=1, max_jerk=1e-6),
                   dict(max_velocity=1, max_acceleration=1, track_width=10.0, max_wheel_speed=1.0)):
        t = tread.Trajectory.generate(path, tread.Constraints(**limits))
        assert math.isfinite(t.duration), limits
        s = t.sample_many(np.linspace(0, t.duration, 50))
        assert all(np.isfinite(v).all() for v in s.values()), limits
    for radius in (1e-3, 1.0):
        robot = tread.Robot.frc_kitbot(wheel_radius=radius)
        assert math.isfinite(robot.max_wheel_speed()) and robot.max_wheel_speed() > 0
        sim = tread.DrivetrainSim(robot.drivetrain)
        for _ in range(20):
            r = sim.step(12.0, 11.0, 0.01)
        assert all(math.isfinite(v) for v in (r.state.pose.x, r.state.pose.y, r.state.pose.heading))
    hit = path.circle_intersection(1e6, 0, 1e6 - 1.0)
    assert hit is None or math.isfinite(hit.x)
    """)
