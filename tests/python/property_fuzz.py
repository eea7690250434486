"""Property fuzzing of every config field and constructor of tread's Python face (issue 10).

Throws values of every type (None, strings, bools, NaN, inf, denormals, huge and negative
integers, 10**400, lists, extreme floats) at each field and argument, and checks two properties:

1. only ValueError or TypeError comes out (no RuntimeError, OverflowError, MemoryError, ...);
2. when the input is accepted, every number the call returns (and the trajectory, path or
   simulation it builds) is finite.

Run it as a script (``python tests/python/property_fuzz.py --examples 40``): a crash kills only
this process, and tests/python/test_property_fuzz.py runs it in a subprocess. It prints one
line per target and a summary; the exit status is the number of targets with a failure (capped).
"""

from __future__ import annotations

import argparse
import math
import sys
import traceback
from typing import Any, Callable

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import tread
from tread.trajectory_export import to_csv

FINITE = st.floats(allow_nan=False, allow_infinity=False)
EDGES = st.sampled_from([0.0, -0.0, 5e-324, -5e-324, 1e-300, 1e-12, 1e-6, 1e6, 1e300, -1e300, math.nan, math.inf,
                         -math.inf, 2**31, 2**63, -1, 10**400, -(10**400), 0.5, 1.0, 3.0, 12.0])
WEIRD = st.one_of(
    st.none(), st.booleans(), st.text(max_size=4), st.binary(max_size=3), EDGES, FINITE,
    st.floats(), st.integers(min_value=-(2**70), max_value=2**70), st.lists(FINITE, max_size=3),
    st.tuples(FINITE, FINITE), st.dictionaries(st.text(max_size=3), FINITE, max_size=2),
)


def finite_everywhere(value: Any, where: str = "result") -> None:
    """Raises AssertionError naming the first non-finite number inside value."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return
    if isinstance(value, (int, float)):
        assert math.isfinite(value), f"{where} is {value!r}"
    elif isinstance(value, np.ndarray):
        if value.dtype.kind == "f":
            assert np.isfinite(value).all(), f"{where} has non-finite entries"
    elif isinstance(value, dict):
        for key, item in value.items():
            finite_everywhere(item, f"{where}[{key!r}]")
    elif isinstance(value, (list, tuple)):
        for i, item in enumerate(value):
            finite_everywhere(item, f"{where}[{i}]")
    else:
        raise AssertionError(f"{where}: cannot check a {type(value).__name__}")


# --- What an accepted object must give --------------------------------------------------------

PATH = tread.Path.quintic([(0, 0, 0), (2, 1, 0.3), (3, 3, 1.2)])
LIMITS = dict(max_velocity=2.0, max_acceleration=2.0)


def pose_numbers(pose) -> list[float]:
    return [pose.x, pose.y, pose.heading]


def trajectory_numbers(trajectory) -> list[Any]:
    times = np.linspace(0.0, trajectory.duration, 40)
    return [trajectory.duration, trajectory.length, trajectory.sample_many(times)]


def path_numbers(path) -> list[Any]:
    return [path.length, np.asarray(path.x), np.asarray(path.y), np.asarray(path.heading),
            np.asarray(path.curvature)]


def sim_numbers(sim) -> list[float]:
    out = []
    for _ in range(25):
        step = sim.step(12.0, 10.0, 0.01)
        out += pose_numbers(step.state.pose) + [step.state.velocity, step.sensors.left_distance,
                                                step.sensors.heading, step.left_current]
    return out


def make_trajectory(**limits):
    return tread.Trajectory.generate(PATH, tread.Constraints(**{**LIMITS, **limits}))


TRAJECTORY = make_trajectory()


def follower_numbers(config) -> list[Any]:
    config.validate()
    follower = tread.Follower(PATH, TRAJECTORY, config)
    out = []
    for k in range(30):
        d = 0.01 * k
        tick = follower.update(d, d, dt=0.01)
        out += [tick.left_voltage, tick.right_voltage]
    return out


# --- Targets: (name, call(value)) -----------------------------------------------------------------

Target = tuple[str, Callable[[Any], Any]]


def public_fields(obj) -> list[str]:
    names = []
    for name in dir(obj):
        if name.startswith("_"):
            continue
        try:
            value = getattr(obj, name)
        except Exception:
            continue
        if not callable(value):
            names.append(name)
    return names


def config_targets() -> list[Target]:
    targets: list[Target] = []
    for field in public_fields(tread.PurePursuitConfig()):
        def call(v, field=field):
            c = tread.PurePursuitConfig(**{field: v})
            c.validate()
            return follower_numbers(tread.FollowerConfig(track_width=0.5, pursuit=c))
        targets.append((f"PurePursuitConfig.{field}", call))
    for field in public_fields(tread.FollowerConfig()):
        def call(v, field=field):
            kwargs = {"track_width": 0.5, field: v}
            return follower_numbers(tread.FollowerConfig(**kwargs))
        targets.append((f"FollowerConfig.{field}", call))
    for sub in ("distance", "speed_gain", "min_distance", "max_distance"):
        targets.append((f"FollowerConfig.pursuit.lookahead.{sub}",
                        lambda v, sub=sub: follower_numbers(tread.FollowerConfig(
                            track_width=0.5, pursuit={"lookahead": {sub: v}}))))
    for sub in ("ks", "kv_linear", "ka_linear", "velocity_deadband"):
        targets.append((f"FollowerConfig.feedforward.{sub}", lambda v, sub=sub: follower_numbers(
            tread.FollowerConfig(track_width=0.5, feedforward={"kv_linear": 2.0, sub: v}))))
    return targets


CONSTRAINT_FIELDS = ("max_velocity", "max_acceleration", "max_deceleration", "max_centripetal_acceleration",
                     "max_angular_velocity", "track_width", "max_wheel_speed", "max_wheel_acceleration", "max_jerk",
                     "start_velocity", "end_velocity")


def constraint_targets() -> list[Target]:
    targets: list[Target] = []
    for field in CONSTRAINT_FIELDS:
        def call(v, field=field):
            extra = {"track_width": 0.5} if field in ("max_wheel_speed", "max_wheel_acceleration") else {}
            return trajectory_numbers(make_trajectory(**{**extra, field: v}))
        targets.append((f"Constraints.{field}", call))
    targets.append(("Constraints.velocity_zones[0][2]",
                    lambda v: trajectory_numbers(make_trajectory(velocity_zones=[(0.5, 1.5, v)]))))
    return targets


def sim_targets() -> list[Target]:
    targets: list[Target] = []
    for field in public_fields(tread.DrivetrainParams.frc_kitbot()):
        if field == "motor":
            continue
        targets.append((f"DrivetrainParams.{field}", lambda v, field=field: sim_numbers(
            tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot(**{field: v})))))
    for field in public_fields(tread.MotorParams.cim()):
        def call(v, field=field):
            motor = tread.MotorParams.cim()
            setattr(motor, field, v)
            return sim_numbers(tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot(motor=motor)))
        targets.append((f"MotorParams.{field}", call))
    for field in public_fields(tread.SensorParams()):
        targets.append((f"SensorParams.{field}", lambda v, field=field: sim_numbers(
            tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot(), tread.SensorParams(**{field: v})))))
    for i, name in enumerate(("x", "y", "heading")):
        def pose(v, i=i):
            values = [0.0, 0.0, 0.0]
            values[i] = v
            return values
        targets.append((f"DrivetrainSim(pose.{name})", lambda v, pose=pose: sim_numbers(
            tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot(), tread.SensorParams(), tuple(pose(v))))))

        def reset(v, pose=pose):
            sim = tread.DrivetrainSim(tread.DrivetrainParams.frc_kitbot())
            sim.reset(tread.Pose2(*pose(v)))
            return sim_numbers(sim)
        targets.append((f"DrivetrainSim.reset(pose.{name})", reset))
    targets.append(("Robot.frc_kitbot(wheel_radius).max_wheel_speed",
                    lambda v: tread.Robot.frc_kitbot(wheel_radius=v).max_wheel_speed()))
    return targets


def path_targets() -> list[Target]:
    chain = tread.CubicBezierChain.from_points([(0, 0), (1, 0), (2, 1), (3, 1)])
    spline = tread.QuinticHermiteSpline.through([(0, 0, 0), (2, 1, 0), (3, 3, 1)])

    def derivatives(d) -> list[float]:
        return [d.position.x, d.position.y, d.d1.x, d.d1.y, d.d2.x, d.d2.y, d.d3.x, d.d3.y]

    targets: list[Target] = [
        ("CubicBezierChain.evaluate(segment)", lambda v: derivatives(chain.evaluate(v, 0.5))),
        ("CubicBezierChain.evaluate(u)", lambda v: derivatives(chain.evaluate(0, v))),
        ("QuinticHermiteSpline.evaluate(segment)", lambda v: derivatives(spline.evaluate(v, 0.5))),
        ("QuinticHermiteSpline.evaluate(u)", lambda v: derivatives(spline.evaluate(1, v))),
        ("QuinticHermiteSpline.knot_second_derivative(k)",
         lambda v: [spline.knot_second_derivative(v).x, spline.knot_second_derivative(v).y]),
        ("Path.quintic(poses[1][0])", lambda v: path_numbers(tread.Path.quintic([(0, 0, 0), (v, 1, 0)]))),
        ("Path.quintic(poses[1][2])", lambda v: path_numbers(tread.Path.quintic([(0, 0, 0), (2, 1, v)]))),
        ("Path.quintic(poses[1])", lambda v: path_numbers(tread.Path.quintic([(0, 0, 0), v]))),
        ("Path.quintic(spacing)", lambda v: path_numbers(tread.Path.quintic([(0, 0, 0), (2, 1, 0)], spacing=v))),
        ("Path.quintic(tolerance)", lambda v: path_numbers(tread.Path.quintic([(0, 0, 0), (2, 1, 0)], tolerance=v))),
        ("Path.bezier(points[2][1])",
         lambda v: path_numbers(tread.Path.bezier([(0, 0), (1, 0), (2, v), (3, 1)]))),
        ("Path.smoothed(points[1][0])", lambda v: path_numbers(tread.Path.smoothed([(0, 0), (v, 1), (2, 0)]))),
        ("Path.smoothed(weight_smooth)",
         lambda v: path_numbers(tread.Path.smoothed([(0, 0), (1, 1), (2, 0)], weight_smooth=v))),
        ("Path.smoothed(max_iterations)",
         lambda v: path_numbers(tread.Path.smoothed([(0, 0), (1, 1), (2, 0)], max_iterations=v))),
        ("Path.circle_intersection(x)", lambda v: circle(PATH.circle_intersection(v, 0.0, 0.5))),
        ("Path.circle_intersection(radius)", lambda v: circle(PATH.circle_intersection(1.0, 0.5, v))),
        ("Path.closest(x)", lambda v: closest(PATH.closest(v, 0.0))),
        ("Path.closest_forward(start_index)", lambda v: closest(PATH.closest_forward(1.0, 0.5, v, 1.0))),
        ("Path.sample(s)", lambda v: sample(PATH.sample(v))),
        ("path_from_trajectory(spacing)", lambda v: path_numbers(tread.path_from_trajectory(TRAJECTORY, spacing=v))),
        ("Trajectory.join(parts[1])", lambda v: trajectory_numbers(tread.Trajectory.join([TRAJECTORY, v]))),
        ("Trajectory.sample(t)", lambda v: pose_numbers(TRAJECTORY.sample(v).pose)),
        ("to_csv(dt)", lambda v: len(to_csv(TRAJECTORY, v))),
        ("Path.from_samples(x[1])", lambda v: path_numbers(tread.Path.from_samples(
            [0.0, 1.0, 2.0], [0.0, v, 2.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]))),
        ("Path.from_samples(curvature[1])", lambda v: trajectory_numbers(tread.Trajectory.generate(
            tread.Path.from_samples([0.0, 1.0, 2.0], [0.0, 1.0, 2.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, v, 0.0]),
            tread.Constraints(**LIMITS)))),
        ("simulate(dt)", lambda v: list(tread.simulate(TRAJECTORY, dt=v, max_time=0.2).summary.values())),
        ("simulate(max_time)", lambda v: list(tread.simulate(TRAJECTORY, dt=0.01, max_time=v).summary.values())),
        ("run_closed_loop(dt)", closed_loop),
        ("to_csv(trajectory)", lambda v: len(to_csv(v))),
    ]
    return targets


def closed_loop(dt) -> dict:
    from tread.simulate import follower_config

    robot = tread.Robot.frc_kitbot()
    sim = tread.DrivetrainSim(robot.drivetrain, tread.SensorParams(), TRAJECTORY.start_state.pose)
    follower = tread.Follower(PATH, TRAJECTORY, follower_config(robot))
    return tread.run_closed_loop(follower, sim, dt, 0.2)


def sample(s) -> list[float]:
    return [s.s, s.x, s.y, s.heading, s.curvature, s.dcurvature]


def circle(hit) -> list[float]:
    return [] if hit is None else sample(hit)


def closest(c) -> list[float]:
    return sample(c.sample) + [c.distance, c.cross_track_error]


def profile_targets() -> list[Target]:
    def trapezoid(args) -> list[Any]:
        p = tread.TrapezoidProfile(*args[:2], start=args[2], goal=args[3])
        t = np.linspace(0.0, p.duration, 20)
        return [p.duration, p.sample_many(t)]

    def scurve(args) -> list[Any]:
        p = tread.SCurveProfile(*args[:3], start=args[3], goal=args[4])
        t = np.linspace(0.0, p.duration, 20)
        return [p.duration, p.sample_many(t)]

    base_t = [2.0, 1.0, (0.0, 0.0), (3.0, 0.0)]
    base_s = [2.0, 1.0, 5.0, (0.0, 0.0, 0.0), (3.0, 0.0, 0.0)]
    targets: list[Target] = []
    for i, name in enumerate(("max_velocity", "max_acceleration", "start", "goal")):
        targets.append((f"TrapezoidProfile({name})",
                        lambda v, i=i: trapezoid(base_t[:i] + [v] + base_t[i + 1:])))
    targets.append(("TrapezoidProfile(start[0])", lambda v: trapezoid(base_t[:2] + [(v, 0.0), (3.0, 0.0)])))
    for i, name in enumerate(("max_velocity", "max_acceleration", "max_jerk", "start", "goal")):
        targets.append((f"SCurveProfile({name})", lambda v, i=i: scurve(base_s[:i] + [v] + base_s[i + 1:])))
    return targets


def all_targets() -> list[Target]:
    return config_targets() + constraint_targets() + sim_targets() + path_targets() + profile_targets()


def check_target(name: str, call: Callable[[Any], Any], examples: int) -> str | None:
    """Runs the two properties on one target; None if they hold, else the failure's text."""

    @settings(max_examples=examples, derandomize=True, deadline=None, database=None, print_blob=False,
              suppress_health_check=list(HealthCheck))
    @given(value=WEIRD)
    def prop(value):
        try:
            result = call(value)
        except (ValueError, TypeError):
            return
        finite_everywhere(result, f"{name} with {value!r}")

    try:
        prop()
    except BaseException as error:  # noqa: BLE001 - every other type is the finding
        lines = traceback.format_exception_only(type(error), error)
        return "".join(lines).strip()
    return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", type=int, default=40, help="Hypothesis examples per target")
    parser.add_argument("--only", default="", help="run only targets whose name contains this")
    args = parser.parse_args(argv)
    failures = []
    targets = [t for t in all_targets() if args.only in t[0]]
    for name, call in targets:
        failure = check_target(name, call, args.examples)
        print(f"{'FAIL' if failure else 'ok  '} {name}" + (f"\n     {failure}" if failure else ""), flush=True)
        if failure:
            failures.append(name)
    print(f"{len(targets)} targets x {args.examples} examples: {len(failures)} failing", flush=True)
    return min(len(failures), 100)


if __name__ == "__main__":
    sys.exit(main())
