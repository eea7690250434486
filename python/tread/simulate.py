"""Closed-loop simulation: a path follower driving tread's drivetrain simulator.

    import tread
    path = tread.Path.quintic([(0, 0, 0), (3, 2, 0)])
    limits = tread.Constraints(max_velocity=3.0, max_acceleration=2.5, track_width=0.56, max_wheel_speed=3.0)
    result = tread.simulate(tread.Trajectory.generate(path, limits), path=path, robot=tread.Robot.frc_kitbot())
    result.summary["rms_cross_track_error"]       # meters
    result.telemetry["true_x"]                    # numpy arrays, one entry per controller tick

With controller=None, tread's Follower runs the whole tick in C++ (odometry, adaptive pure
pursuit, per-wheel PID on the model feedforward). Any other controller runs in the same wheel
loop, also in C++ (tread.run_tracking_loop: the Follower's odometry, wheel PIDF on the same
feedforward, the same battery clamp, and the same true-path error metric), so a comparison
measures the path follower alone:

- a tread.ChassisTracker: tread.PursuitTracker(tread.PurePursuit(...)), or
  tread.ReferenceTracker(path, trajectory, tread.LtvUnicycle(...) | tread.Ramsete(), time_lead=...);
- a callable ``controller(t, pose_estimate, reference_state)`` returning a tread.ChassisCommand,
  ``(v, omega)`` or ``(v, omega, done)``, called back from the C++ loop every tick. Without an
  acceleration in the command, the wheel feedforward uses the change of the command over dt.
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
    """telemetry: dict of numpy arrays, one entry per controller tick (see COMMON_COLUMNS; tread's
    follower adds every TelemetryRecord field, other controllers run_tracking_loop's columns).
    summary: the tracking figures."""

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

    controller: None for tread's Follower, else a tread.ChassisTracker or a callable (see the
    module doc).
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
    return _simulate_tracker(path, trajectory, controller, robot, dt, initial_pose, limit, progress)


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


def _simulate_tracker(path, trajectory, controller, robot, dt, initial_pose, max_time, progress) -> SimResult:
    pose, sim, _ = _start(robot, trajectory, initial_pose)
    telemetry = _core.run_tracking_loop(controller, path, sim, follower_config(robot), dt=dt, max_time=max_time,
                                        trajectory=trajectory, use_imu=robot.use_imu)
    telemetry["time"] = telemetry["sim_time"]
    done = np.flatnonzero(telemetry["done"])
    finish = float(telemetry["time"][done[0]]) if len(done) else None
    if progress:
        progress(1.0)
    return SimResult(telemetry, summarize(telemetry, trajectory, finish), path, trajectory)


def telemetry_to_csv(telemetry: dict[str, np.ndarray]) -> str:
    """CSV text of a telemetry dict: a header of the column names, one row per tick (SI units)."""
    import io

    names = list(telemetry)
    table = np.column_stack([np.asarray(telemetry[name], dtype=np.float64) for name in names])
    buffer = io.StringIO()
    buffer.write(",".join(names) + "\n")
    np.savetxt(buffer, table, delimiter=",", fmt="%.9g")
    return buffer.getvalue()
