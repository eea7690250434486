"""Closed-loop simulation: any path follower driving tread's drivetrain simulator.

Every controller gets the same robot, the same sensors, the same odometry and the same
wheel-level control (per-wheel velocity PID on top of the drivetrain's exact model feedforward),
so a comparison measures the path follower alone.

    result = tread.simulate(trajectory, path=path, robot=tread.Robot.frc_kitbot())
    print(result.summary)
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Callable, Protocol

import numpy as np

from . import _core
from .robot import Robot


class ChassisController(Protocol):
    """A path follower that commands chassis speeds: (v m/s, omega rad/s) from the pose estimate."""

    def __call__(self, t: float, pose: "_core.Pose2", reference: Any) -> tuple[float, float]: ...


@dataclasses.dataclass
class SimResult:
    """Telemetry arrays (float64, one entry per controller tick) and summary figures."""

    telemetry: dict[str, np.ndarray]
    summary: dict[str, float]


def _path_errors(path, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.array([path.closest(float(xi), float(yi)).cross_track_error for xi, yi in zip(x, y)])


def summarize(path, telemetry: dict[str, np.ndarray], duration: float, goal) -> dict[str, float]:
    """Tracking figures of a run: RMS and max cross-track error (m), final position (m) and
    heading (rad) error against the goal pose, finish time and its excess over duration (s)."""
    cte = _path_errors(path, telemetry["x"], telemetry["y"])
    final_position = math.hypot(telemetry["x"][-1] - goal.x, telemetry["y"][-1] - goal.y)
    final_heading = abs(_core.angle_difference(float(telemetry["heading"][-1]), goal.heading))
    finish = float(telemetry["t"][-1])
    return {
        "rms_cross_track_error": float(np.sqrt(np.mean(cte**2))),
        "max_cross_track_error": float(np.max(np.abs(cte))),
        "final_position_error": final_position,
        "final_heading_error": final_heading,
        "finish_time": finish,
        "duration": duration,
        "finish_excess": finish - duration,
    }


def simulate_chassis_controller(trajectory, path, controller: Callable, robot: Robot, dt: float = 0.01,
                                initial_pose=None, settle_time: float = 3.0, stop_speed: float = 0.01,
                                reference: Callable | None = None) -> SimResult:
    """Drive the simulator with a chassis-speed controller, tick by tick (a Python loop).

    controller(t, pose_estimate, reference_state) -> (v, omega), where reference_state is
    trajectory.sample(t) (or reference(t) when given). The motion ends once t >= duration and
    both wheels are below stop_speed (m/s), or settle_time seconds after the duration.
    """
    kinematics = _core.DifferentialKinematics(robot.track_width)
    ff = _core.DifferentialFeedforward(**robot.feedforward_gains())
    pids = [_core.Pid(kp=robot.wheel_kp, ki=robot.wheel_ki, kd=robot.wheel_kd) for _ in range(2)]
    start = trajectory.sample(0.0)
    start_pose = _core.Pose2(start.x, start.y, start.heading)
    pose0 = initial_pose if initial_pose is not None else start_pose
    sim = _core.DrivetrainSim(robot.drivetrain, robot.sensors or _core.SensorParams(), pose0)
    first = sim.step(0.0, 0.0, 0.0).sensors
    odometry = _core.EncoderOdometry(robot.track_width, pose=pose0, left_distance=first.left_distance,
                                     right_distance=first.right_distance,
                                     heading=first.heading if robot.use_imu else None)
    sample = reference or trajectory.sample
    duration = trajectory.duration
    columns = ("t", "x", "y", "heading", "x_est", "y_est", "heading_est", "v_cmd", "omega_cmd",
               "left_target", "right_target", "left_velocity", "right_velocity", "left_voltage",
               "right_voltage")
    rows: list[tuple] = []
    t = 0.0
    prev_v = prev_omega = 0.0
    readings = first
    voltages = (0.0, 0.0)
    max_ticks = int(math.ceil((duration + settle_time) / dt)) + 1
    for _ in range(max_ticks):
        pose = odometry.update(readings.left_distance, readings.right_distance,
                               readings.heading if robot.use_imu else None, dt=dt)
        v, omega = controller(t, pose, sample(t))
        a, alpha = (v - prev_v) / dt, (omega - prev_omega) / dt
        prev_v, prev_omega = v, omega
        left_target, right_target = kinematics.to_wheel_speeds(v, omega)
        volts = ff.calculate(v, omega, a, alpha)
        voltages = (volts.left + pids[0].update(left_target, readings.left_velocity, dt),
                    volts.right + pids[1].update(right_target, readings.right_velocity, dt))
        step = sim.step(voltages[0], voltages[1], dt)
        truth = step.state.pose
        readings = step.sensors
        t += dt
        rows.append((t, truth.x, truth.y, truth.heading, pose.x, pose.y, pose.heading, v, omega,
                     left_target, right_target, readings.left_velocity, readings.right_velocity,
                     step.left_voltage, step.right_voltage))
        stopped = max(abs(readings.left_velocity), abs(readings.right_velocity)) < stop_speed
        if t >= duration and stopped:
            break
    table = np.array(rows, dtype=np.float64)
    telemetry = {name: np.ascontiguousarray(table[:, i]) for i, name in enumerate(columns)}
    end = trajectory.sample(duration)
    goal = _core.Pose2(end.x, end.y, end.heading)
    return SimResult(telemetry, summarize(path, telemetry, duration, goal))
