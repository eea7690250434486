"""Trajectory exports as text: CSV, tread's JSON, and WPILib's trajectory JSON.

Each function samples the trajectory every ``dt`` seconds (and at its end) and returns a string;
writing files is the caller's job (use ``tread.io.atomic_write_text``)::

    from tread.io import atomic_write_text
    from tread.trajectory_export import to_wpilib_json

    atomic_write_text("deploy/paths/auto.wpilib.json", to_wpilib_json(trajectory, dt=0.02))

WPILib's format (PathWeaver's ``*.wpilib.json``, read by ``TrajectoryUtil.fromPathweaverJson`` in
Java/C++ and ``TrajectoryUtil.deserializeTrajectory`` in Python) is a list of states
``{"time", "velocity", "acceleration", "pose": {"translation": {"x", "y"}, "rotation":
{"radians"}}, "curvature"}`` in meters, seconds and radians, with WPILib's signs (negative velocity
when driving backwards, robot heading, robot-frame curvature) -- the same signs tread uses. WPILib
interpolates between states with each state's acceleration held until the next one, so a state's
"acceleration" here is the mean over the interval that follows it ((v[i+1] - v[i]) / dt); the last
state carries the instantaneous acceleration at the end.
"""

from __future__ import annotations

import json

import numpy as np

from . import _core
from ._checks import MAX_EXPORT_SAMPLES, number, step_count

#: The columns of to_csv and to_json, in order, with their units.
COLUMNS: tuple[tuple[str, str], ...] = (
    ("t", "s"),
    ("s", "m"),
    ("x", "m"),
    ("y", "m"),
    ("heading", "rad"),
    ("velocity", "m/s"),
    ("angular_velocity", "rad/s"),
    ("acceleration", "m/s^2"),
    ("jerk", "m/s^3"),
    ("curvature", "1/m"),
    ("left_velocity", "m/s"),
    ("right_velocity", "m/s"),
    ("left_acceleration", "m/s^2"),
    ("right_acceleration", "m/s^2"),
)

#: Schema tag of to_json's output.
JSON_SCHEMA = "tread-trajectory/1"


def sample_times(trajectory, dt: float) -> np.ndarray:
    """0, dt, 2 dt, ... up to the trajectory's duration, which is always the last time (seconds).

    TypeError unless trajectory is a tread.Trajectory and dt a number; ValueError unless dt is
    finite, > 0 and gives at most MAX_EXPORT_SAMPLES (500,000) samples.
    """
    if not isinstance(trajectory, _core.Trajectory):
        raise TypeError(f"trajectory must be a tread.Trajectory, got {type(trajectory).__name__}")
    dt = number("dt", dt, positive=True)
    duration = trajectory.duration
    step_count("dt", dt, duration, MAX_EXPORT_SAMPLES, f"the duration {duration:.6g} s")
    times = np.arange(0.0, duration, dt)
    if times.size == 0 or duration - times[-1] > 1e-9 * max(1.0, duration):
        times = np.append(times, duration)
    else:
        times[-1] = duration
    return times


def _states(trajectory, dt: float) -> dict[str, np.ndarray]:
    times = sample_times(trajectory, dt)  # checks trajectory and dt first
    return trajectory.sample_many(times)


def to_csv(trajectory, dt: float = 0.01) -> str:
    """CSV text: a header row of COLUMNS names, then one row per sample (shortest exact floats)."""
    states = _states(trajectory, dt)
    names = [name for name, _ in COLUMNS]
    columns = [states[name].tolist() for name in names]
    lines = [",".join(names)]
    lines.extend(",".join(repr(value) for value in row) for row in zip(*columns))
    return "\n".join(lines) + "\n"


def to_json(trajectory, dt: float = 0.01) -> str:
    """tread's JSON: summary figures and one array per column of COLUMNS (units in "units")."""
    states = _states(trajectory, dt)
    document = {
        "schema": JSON_SCHEMA,
        "duration": trajectory.duration,
        "jerk_free_duration": trajectory.jerk_free_duration,
        "length": trajectory.length,
        "dt": float(dt),
        "units": {name: unit for name, unit in COLUMNS},
        "states": {name: states[name].tolist() for name, _ in COLUMNS},
    }
    return json.dumps(document, indent=1) + "\n"


def to_wpilib_json(trajectory, dt: float = 0.02) -> str:
    """WPILib's trajectory JSON (PathWeaver format) sampled every dt seconds, as one line."""
    states = _states(trajectory, dt)
    t = states["t"]
    v = states["velocity"]
    acceleration = states["acceleration"].copy()
    if t.size > 1:
        acceleration[:-1] = np.diff(v) / np.diff(t)
    out = [
        {
            "time": float(t[i]),
            "velocity": float(v[i]),
            "acceleration": float(acceleration[i]),
            "pose": {
                "translation": {"x": float(states["x"][i]), "y": float(states["y"][i])},
                "rotation": {"radians": float(states["heading"][i])},
            },
            "curvature": float(states["curvature"][i]),
        }
        for i in range(t.size)
    ]
    return json.dumps(out, separators=(",", ":"))
