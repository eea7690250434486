"""Running a route's routine: its steps as a ``tread.Routine``, and ``tread sim`` of a routine.

``routine_from_route(route)`` maps each step of the route file's ``routine`` section
(tread.route_routine.RoutineStep, SI units) to the builder call of the same name with the same
keyword options (the routine contract): the data layer is 1:1 with the C++ ``tread::Routine``,
and all motion logic (planning from the measured pose, exits, waits, parallel groups) is the
core's. A ``follow`` step gets its path's time-optimal plan and markers from the route.

``simulate_routine(route)`` runs it with a ``tread.RoutineRunner`` on the route's robot in
``tread.DrivetrainSim`` (a Chassis with the robot's follower configuration), one tick per ``dt``:
the loop a robot program runs, with the simulator standing in for the motors and sensors.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Callable

import numpy as np

from . import _core
from .route import Route, RouteError

# The builder's positional arguments of each motion step, from the step's fields (the rest are
# keyword options of the same names).
_POSITIONAL: dict[str, Callable[[dict[str, Any]], tuple]] = {
    "turn_to_heading": lambda f: (f.pop("heading"),),
    "turn_to_point": lambda f: ((f.pop("x"), f.pop("y")),),
    "swing_to_heading": lambda f: (f.pop("heading"), f.pop("side")),
    "drive_distance": lambda f: (f.pop("distance"),),
    "move_to_point": lambda f: (f.pop("x"), f.pop("y")),
    "move_to_pose": lambda f: (f.pop("x"), f.pop("y"), f.pop("heading")),
}


@dataclasses.dataclass(frozen=True)
class FollowPlan:
    """The plan a follow step drives: the path, its trajectory and its markers (SI)."""

    path: Any
    trajectory: Any
    markers: list


def follow_plans(route: Route, track_width: float | None = None) -> dict[str, FollowPlan]:
    """The plan of every path the routine follows, by name (planned once each, as ``tread plan``
    plans them: track_width fills in a path's missing one). Raises RouteError naming the path."""
    from .route_routine import walk

    names = [s.fields["path"] for s in walk(route.routine or ()) if s.step == "follow"]
    plans = {}
    for name in dict.fromkeys(names):
        spec = route.path(name)
        path = spec.build()
        trajectory = spec.plan(path, track_width)
        spec.marker_schedule(trajectory)  # a marker beyond the path's end fails here, naming it
        plans[name] = FollowPlan(path, trajectory, spec.event_markers())
    return plans


def routine_from_route(route: Route, track_width: float | None = None,
                       plans: dict[str, FollowPlan] | None = None) -> "_core.Routine":
    """The route's routine as a tread.Routine (one builder call per step, with the step's
    options). track_width (m) fills in a followed path's missing one (default: the route's
    robot's). Raises RouteError naming the step (``route.json: routine[3]: ...``) for a route
    without a routine or a step the builder refuses."""
    if route.routine is None:
        raise RouteError(f"{route.source}: has no routine section")
    if track_width is None:
        track_width = route.robot_track_width()
    plans = plans if plans is not None else follow_plans(route, track_width)
    return _build(route, route.routine, plans)


def _build(route: Route, steps, plans) -> "_core.Routine":
    routine = _core.Routine()
    for step in steps:
        fields = dict(step.fields)
        fields.pop("description", None)
        try:
            if step.step == "follow":
                plan = plans[fields.pop("path")]
                routine.follow(plan.trajectory, path=plan.path, markers=plan.markers, **fields)
            elif step.step in _POSITIONAL:
                getattr(routine, step.step)(*_POSITIONAL[step.step](fields), **fields)
            elif step.step == "parallel":
                branches = [_build(route, branch, plans) for branch in step.branches]
                routine.parallel(branches, until=fields.get("until", "all"))
            elif step.step in ("wait", "command"):
                getattr(routine, step.step)(*fields.values())
            else:  # wait_until (keyword condition), wait_until_done, cancel_all
                getattr(routine, step.step)(**fields)
        except (ValueError, TypeError) as error:
            if isinstance(error, RouteError):
                raise
            raise RouteError(f"{route.source}: {step.where}: {error}") from None
    return routine


def chassis_config(robot) -> "_core.ChassisConfig":
    """The Chassis configuration of a tread.robot.Robot: its follower configuration (track width,
    feedforward, wheel PID, pursuit) as the drive, its top wheel speed, its sensor latency; the
    other limits and gains at ChassisConfig's defaults."""
    from .simulate import follower_config

    latency = getattr(robot.sensors, "latency", 0.0) if robot.sensors is not None else 0.0
    return _core.ChassisConfig(drive=follower_config(robot), max_wheel_speed=robot.max_wheel_speed(),
                               sensor_latency=latency)


@dataclasses.dataclass
class RoutineRun:
    """A simulated run of a route's routine.

    record: the tread.RoutineRecord (each step's start, end and exit; each event). telemetry:
    numpy arrays per tick (time, true_x, true_y, true_heading, x, y, heading, left_voltage,
    right_voltage). commands: (name, time s) of each named command the routine ran (markers'
    included). plans: the followed paths' plans. start: the start pose (m, m, rad)."""

    record: Any
    telemetry: dict[str, np.ndarray]
    commands: list[tuple[str, float]]
    plans: dict[str, FollowPlan]
    start: tuple[float, float, float]


def simulate_routine(route: Route, dt: float = 0.01, timeout: float = 120.0,
                     progress: Callable[[float], None] | None = None) -> RoutineRun:
    """Run the route's routine on its robot in the simulator until it is done or timeout s.
    Raises RouteError for a route without a routine or a bad step."""
    robot = route.robot()
    plans = follow_plans(route, robot.track_width)
    routine = routine_from_route(route, robot.track_width, plans)
    start = route.start_pose()
    sim = _core.DrivetrainSim(robot.drivetrain, robot.sensors or _core.SensorParams(), _core.Pose2(*start))
    sensors = sim.step(0.0, 0.0, 0.0).sensors
    chassis = _core.Chassis(chassis_config(robot), initial_pose=start, left_distance=sensors.left_distance,
                            right_distance=sensors.right_distance,
                            heading=sensors.heading if robot.use_imu else None)
    ran: list[tuple[str, float]] = []
    clock = [0.0]
    commands = {name: (lambda name=name: ran.append((name, clock[0]))) for name in route.commands}
    runner = _core.RoutineRunner(routine, commands)
    runner.start(chassis)
    columns: dict[str, list[float]] = {key: [] for key in ("time", "true_x", "true_y", "true_heading", "x", "y",
                                                            "heading", "left_voltage", "right_voltage")}
    ticks = int(math.ceil(timeout / dt))
    for k in range(ticks):
        clock[0] = (k + 1) * dt
        tick = runner.tick_from_sensors(chassis, sensors, dt)
        sensors = sim.step(tick.left_voltage, tick.right_voltage, dt).sensors
        truth, estimate = sim.state.pose, chassis.pose
        for key, value in (("time", clock[0]), ("true_x", truth.x), ("true_y", truth.y),
                           ("true_heading", truth.heading), ("x", estimate.x), ("y", estimate.y),
                           ("heading", estimate.heading), ("left_voltage", tick.left_voltage),
                           ("right_voltage", tick.right_voltage)):
            columns[key].append(value)
        if progress and k % 100 == 0:
            progress(k / ticks)
        if runner.done:
            break
    if progress:
        progress(1.0)
    telemetry = {key: np.asarray(values, dtype=np.float64) for key, values in columns.items()}
    return RoutineRun(runner.record, telemetry, ran, plans, start)


def step_lines(run: RoutineRun) -> list[str]:
    """One line per step and event of a run, in time order (what ``tread sim`` prints)."""
    record = run.record
    lines = []
    for step in record.steps:
        indent = "  " * (step.depth + 1)
        if math.isnan(step.started):
            lines.append((math.inf, f"{indent}step {step.index} {step.name}: not reached"))
            continue
        end = "" if math.isnan(step.finished) else f" to {step.finished:.2f} s"
        exit_ = f" ({step.exit.name})" if step.name not in ("wait", "wait_until", "wait_until_done", "command",
                                                            "parallel", "cancel_all") else ""
        lines.append((step.started, f"{indent}step {step.index} {step.name}: {step.started:.2f} s{end}{exit_}"))
    for event in record.events:
        lines.append((event.time, f"  event {record.event_name(event)!r} at {event.time:.2f} s "
                                  f"(step {event.step}, travel {event.travel:.3f})"))
    return [text for _, text in sorted(lines, key=lambda item: item[0])]
