"""Closed-loop simulation: a path follower driving tread's drivetrain simulator.

    import tread
    path = tread.Path.quintic([(0, 0, 0), (3, 2, 0)])
    limits = tread.Constraints(max_velocity=3.0, max_acceleration=2.5, track_width=0.56, max_wheel_speed=3.0)
    result = tread.simulate(tread.Trajectory.generate(path, limits), path=path, robot=tread.Robot.frc_kitbot())
    result.summary["rms_cross_track_error"]       # meters
    result.telemetry["true_x"]                    # numpy arrays, one entry per controller tick

With controller=None, tread's Follower runs the whole tick in C++ (odometry, adaptive pure
pursuit, per-wheel PID on the model feedforward). Any other controller is a callable
``controller(t, pose_estimate, reference_state) -> (v, omega)`` or ``(v, omega, done)``: it gets
the same robot, the same sensors, the same odometry and the same wheel-level control as tread's
follower (per-wheel velocity PID with the same gains on the same feedforward), so a comparison
measures the path follower alone.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Callable

import numpy as np

from . import _core
from ._checks import MAX_STEPS, describe, number, step_count
from .robot import Robot

# Columns every simulation's telemetry has (tread's follower records many more).
COMMON_COLUMNS = ("time", "true_x", "true_y", "true_heading", "x", "y", "heading", "v", "omega",
                  "left_target_velocity", "right_target_velocity", "left_measured_velocity",
                  "right_measured_velocity", "left_voltage", "right_voltage", "true_cross_track_error")


@dataclasses.dataclass
class SimResult:
    """telemetry: dict of float64 numpy arrays, one entry per controller tick (see COMMON_COLUMNS;
    tread's follower adds every TelemetryRecord field). summary: the tracking figures."""

    telemetry: dict[str, np.ndarray]
    summary: dict[str, float]
    path: Any = None
    trajectory: Any = None


def summarize(telemetry: dict[str, np.ndarray], trajectory, finish_time: float | None = None) -> dict[str, float]:
    """RMS and max cross-track error (m, true pose against the path), final position (m) and
    heading (rad) error against the trajectory's end pose, finish time and its excess over the
    trajectory's duration (s)."""
    cte = telemetry["true_cross_track_error"]
    goal = trajectory.end_state.pose
    final_heading = abs(_core.angle_difference(float(telemetry["true_heading"][-1]), goal.heading))
    finish = float(telemetry["time"][-1] if finish_time is None else finish_time)
    return {
        "rms_cross_track_error": float(np.sqrt(np.mean(cte**2))),
        "max_cross_track_error": float(np.max(np.abs(cte))),
        "final_position_error": math.hypot(telemetry["true_x"][-1] - goal.x, telemetry["true_y"][-1] - goal.y),
        "final_heading_error": final_heading,
        "finish_time": finish,
        "duration": trajectory.duration,
        "finish_excess": finish - trajectory.duration,
    }


def follower_config(robot: Robot, trajectory=None, **pursuit_overrides) -> "_core.FollowerConfig":
    """tread's FollowerConfig for robot: its track width, feedforward and wheel PID gains, and the
    robot's follower overrides (robot.follower, then pursuit_overrides)."""
    pursuit = dict(robot.follower)
    pursuit.update(pursuit_overrides)
    pursuit.setdefault("max_wheel_speed", robot.max_wheel_speed())
    return _core.FollowerConfig(
        track_width=robot.track_width, feedforward=robot.feedforward_gains(),
        wheel_pid=_core.PidGains(kp=robot.wheel_kp, ki=robot.wheel_ki, kd=robot.wheel_kd), pursuit=pursuit)


def _start(sim_robot: Robot, trajectory, initial_pose):
    pose = initial_pose if initial_pose is not None else trajectory.start_state.pose
    if isinstance(pose, (tuple, list)):
        pose = _core.Pose2(*pose)
    sim = _core.DrivetrainSim(sim_robot.drivetrain, sim_robot.sensors or _core.SensorParams(), pose)
    return pose, sim, sim.step(0.0, 0.0, 0.0).sensors


def simulate(plan, robot: Robot | None = None, controller: Callable | None = None, dt: float = 0.01, *,
             path=None, constraints=None, initial_pose=None, max_time: float | None = None,
             settle_time: float = 3.0, progress: Callable[[float], None] | None = None) -> SimResult:
    """Simulate following plan (a tread.Trajectory, or a tread.Path with constraints) with robot.

    controller: None for tread's Follower, else a chassis-speed controller (see the module doc).
    path: the geometry the cross-track error is measured against (default: the plan's path).
    initial_pose: where the robot really starts (default: the trajectory's start).
    max_time: stop after this long (default: duration + settle_time). progress(fraction) is
    called as the run advances. Raises ValueError for a bad plan, robot, dt or max_time (a run is
    at most MAX_STEPS = 500,000 ticks and max_time at most 1e6 s), TypeError for a wrong type.
    """
    robot = robot or Robot.frc_kitbot()
    dt = number("dt", dt, positive=True)
    if max_time is not None:
        max_time = number("max_time", max_time, 0.0, 1e6, positive=True)
    settle_time = number("settle_time", settle_time, 0.0, 1e6)
    if isinstance(plan, _core.Path):
        if constraints is None:
            raise ValueError("constraints must be given to simulate a Path (or pass a Trajectory)")
        path, trajectory = plan, _core.Trajectory.generate(plan, constraints)
    elif isinstance(plan, _core.Trajectory):
        trajectory = plan
        path = path if path is not None else _core.path_from_trajectory(trajectory)
    else:
        raise TypeError(f"plan must be a tread.Trajectory or a tread.Path, got {type(plan).__name__}")
    limit = max_time if max_time is not None else trajectory.duration + settle_time
    span_name = "max_time" if max_time is not None else "duration + settle_time"
    if dt > limit:
        raise ValueError(f"dt must be at most {span_name} = {limit:.6g} s (one tick at least), got {dt!r}")
    step_count("dt", dt, limit, MAX_STEPS, span_name)
    if controller is None:
        return _simulate_follower(path, trajectory, robot, dt, initial_pose, limit, progress)
    return _simulate_chassis(path, trajectory, controller, robot, dt, initial_pose, limit, progress)


def _simulate_follower(path, trajectory, robot, dt, initial_pose, max_time, progress) -> SimResult:
    pose, sim, first = _start(robot, trajectory, initial_pose)
    follower = _core.Follower(path, trajectory, follower_config(robot), initial_pose=pose,
                              left_distance=first.left_distance, right_distance=first.right_distance,
                              heading=first.heading if robot.use_imu else None)
    chunk = max(0.5, 50 * dt)  # run in C++ a chunk at a time, so progress can be reported
    parts = []
    elapsed = 0.0
    while elapsed < max_time - 1e-9:
        span = min(chunk, max_time - elapsed)
        part = _core.run_closed_loop(follower, sim, dt, span, use_imu=robot.use_imu)
        if len(part["time"]) == 0:
            break
        parts.append(part)
        elapsed += span
        if progress:
            progress(min(1.0, elapsed / max_time))
        if part["done"][-1] and len(part["time"]) < round(span / dt) - 1:
            break  # finished and at rest inside this chunk
    telemetry = {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
    telemetry["time"] = telemetry.get("sim_time", telemetry["time"])
    done = np.flatnonzero(telemetry["done"])
    finish = float(telemetry["time"][done[0]]) if len(done) else None
    if progress:
        progress(1.0)
    return SimResult(telemetry, summarize(telemetry, trajectory, finish), path, trajectory)


def _simulate_chassis(path, trajectory, controller, robot, dt, initial_pose, max_time, progress,
                      stop_speed: float = 0.01) -> SimResult:
    kinematics = _core.DifferentialKinematics(robot.track_width)
    ff = _core.DifferentialFeedforward(**robot.feedforward_gains())
    pids = [_core.Pid(kp=robot.wheel_kp, ki=robot.wheel_ki, kd=robot.wheel_kd) for _ in range(2)]
    pose0, sim, readings = _start(robot, trajectory, initial_pose)
    odometry = _core.EncoderOdometry(robot.track_width, pose=pose0, left_distance=readings.left_distance,
                                     right_distance=readings.right_distance,
                                     heading=readings.heading if robot.use_imu else None)
    rows = []
    t = 0.0
    prev_v = prev_omega = 0.0
    finish = None
    ticks = int(math.ceil(max_time / dt))
    for tick in range(ticks):
        pose = odometry.update(readings.left_distance, readings.right_distance,
                               readings.heading if robot.use_imu else None, dt=dt)
        v, omega, done = _command(controller(t, pose, trajectory.sample(t)))
        done = t >= trajectory.duration if done is None else done
        a, alpha = (v - prev_v) / dt, (omega - prev_omega) / dt
        prev_v, prev_omega = v, omega
        wheels = kinematics.to_wheel_speeds(v, omega)
        volts = ff.calculate(v, omega, a, alpha)
        left = volts.left + pids[0].update(wheels.left, readings.left_velocity, dt)
        right = volts.right + pids[1].update(wheels.right, readings.right_velocity, dt)
        step = sim.step(left, right, dt)
        truth = step.state.pose
        readings = step.sensors
        t += dt
        cte = path.closest(truth.x, truth.y).cross_track_error
        rows.append((t, truth.x, truth.y, truth.heading, pose.x, pose.y, pose.heading, v, omega, wheels.left,
                     wheels.right, readings.left_velocity, readings.right_velocity, step.left_voltage,
                     step.right_voltage, cte))
        if progress and tick % 100 == 0:
            progress(tick / ticks)
        if done and max(abs(readings.left_velocity), abs(readings.right_velocity)) < stop_speed:
            finish = t  # done and at rest
            break
    table = np.array(rows, dtype=np.float64)
    telemetry = {name: np.ascontiguousarray(table[:, i]) for i, name in enumerate(COMMON_COLUMNS)}
    if progress:
        progress(1.0)
    return SimResult(telemetry, summarize(telemetry, trajectory, finish), path, trajectory)


def _command(command) -> tuple[float, float, bool | None]:
    """(v, omega, done or None) from a controller's return value; TypeError/ValueError naming it."""
    if isinstance(command, (str, bytes)) or not hasattr(command, "__len__") or len(command) not in (2, 3):
        raise TypeError(f"controller must return (v, omega) or (v, omega, done), got {describe(command)}")
    v = number("controller's v", command[0])
    omega = number("controller's omega", command[1])
    return v, omega, (bool(command[2]) if len(command) == 3 else None)


def telemetry_to_csv(telemetry: dict[str, np.ndarray]) -> str:
    """CSV text of a telemetry dict: a header of the column names, one row per tick (SI units)."""
    import io

    names = list(telemetry)
    table = np.column_stack([np.asarray(telemetry[name], dtype=np.float64) for name in names])
    buffer = io.StringIO()
    buffer.write(",".join(names) + "\n")
    np.savetxt(buffer, table, delimiter=",", fmt="%.9g")
    return buffer.getvalue()
