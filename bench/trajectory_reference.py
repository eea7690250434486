"""Reference measurements for trajectories along a path, shared by bench_trajectory.py and the pytest
comparison against WPILib (tests/python/test_trajectory_wpilib.py).

* ``DenseCurve``: a path's true geometry, the analytic spline sampled every 0.1 mm of arc length
  (tread's quintic Hermite spline, or WPILib's optimized quintic splines).
* ``optimal_duration``: the exact time-optimal total time for the velocity limits (max velocity,
  wheel speed through the track width, centripetal acceleration, angular velocity) and bounded
  tangential acceleration: a forward-backward pass on a fine arc-length grid (0.5 mm by default).
* ``worst_violations``: the largest relative excess over every limit of states sampled in time,
  with the curvature taken from the true geometry at each state's arc length.

Everything is plain numpy; nothing here re-implements tread (the reference must be independent).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np


@dataclasses.dataclass
class Limits:
    """The limits shared by tread and WPILib in the comparison (SI units; inf: not applied)."""

    max_velocity: float
    max_acceleration: float
    max_deceleration: float | None = None
    max_centripetal_acceleration: float = math.inf
    max_angular_velocity: float = math.inf
    track_width: float = 0.0
    max_wheel_speed: float = math.inf

    @classmethod
    def from_scenario(cls, constraints: dict) -> "Limits":
        return cls(**constraints)

    @property
    def deceleration(self) -> float:
        return self.max_acceleration if self.max_deceleration is None else self.max_deceleration

    def speed_limit_squared(self, curvature: np.ndarray) -> np.ndarray:
        """Pointwise bound on v² at each |curvature|."""
        k = np.abs(np.asarray(curvature, dtype=float))
        u = np.full(k.shape, self.max_velocity**2)
        with np.errstate(divide="ignore"):
            u = np.minimum(u, np.where(k > 0, self.max_centripetal_acceleration / k, np.inf))
            u = np.minimum(u, np.where(k > 0, (self.max_angular_velocity / k) ** 2, np.inf))
        u = np.minimum(u, (self.max_wheel_speed / (1.0 + k * self.track_width / 2.0)) ** 2)
        return u


@dataclasses.dataclass
class DenseCurve:
    """A curve sampled densely by arc length: s, x, y, curvature (float64 arrays)."""

    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    curvature: np.ndarray

    @property
    def length(self) -> float:
        return float(self.s[-1])

    @staticmethod
    def _from_segments(evaluate, segments: int, chords: list[float], spacing: float) -> "DenseCurve":
        s_parts, x_parts, y_parts, k_parts = [], [], [], []
        s0 = 0.0
        for seg in range(segments):
            # Sample u finely enough that every arc-length step is well below `spacing`.
            n = max(64, int(math.ceil(3.0 * chords[seg] / spacing)))
            u = np.linspace(0.0, 1.0, n + 1)
            x, y, dx, dy, ddx, ddy = evaluate(seg, u)
            speed = np.hypot(dx, dy)
            # Arc length by the composite trapezoid rule on the fine u grid (error ~1e-12 m).
            ds = 0.5 * (speed[1:] + speed[:-1]) * np.diff(u)
            s = s0 + np.concatenate(([0.0], np.cumsum(ds)))
            k = (dx * ddy - dy * ddx) / speed**3
            start = 0 if seg == 0 else 1
            s_parts.append(s[start:])
            x_parts.append(x[start:])
            y_parts.append(y[start:])
            k_parts.append(k[start:])
            s0 = float(s[-1])
        return DenseCurve(np.concatenate(s_parts), np.concatenate(x_parts), np.concatenate(y_parts),
                          np.concatenate(k_parts))

    @classmethod
    def from_tread(cls, poses, spacing: float = 1e-4) -> "DenseCurve":
        """tread's curvature-continuous quintic Hermite spline through poses (Path.quintic's curve)."""
        import tread

        spline = tread.QuinticHermiteSpline.through([tuple(p) for p in poses])
        chords = [math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(poses[:-1], poses[1:])]

        def evaluate(seg, u):
            out = np.empty((6, u.size))
            for i, ui in enumerate(u):
                d = spline.evaluate(seg, float(ui))
                out[:, i] = (d.position.x, d.position.y, d.d1.x, d.d1.y, d.d2.x, d.d2.y)
            return out

        return cls._from_segments(evaluate, spline.segment_count, chords, spacing)

    @classmethod
    def from_wpilib(cls, poses, spacing: float = 1e-4) -> "DenseCurve":
        """The splines WPILib's TrajectoryGenerator builds from poses (curvature-optimized quintics)."""
        from wpimath.geometry import Pose2d, Rotation2d
        from wpimath.spline import SplineHelper

        waypoints = [Pose2d(x, y, Rotation2d(h)) for x, y, h in poses]
        splines = SplineHelper.optimizeCurvature(SplineHelper.quinticSplinesFromWaypoints(waypoints))
        chords = [math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(poses[:-1], poses[1:])]
        coefficients = [np.asarray(sp.coefficients()) for sp in splines]

        def evaluate(seg, u):
            cx, cy = coefficients[seg][0], coefficients[seg][1]  # highest power first
            dcx, dcy = np.polyder(cx), np.polyder(cy)
            return (np.polyval(cx, u), np.polyval(cy, u), np.polyval(dcx, u), np.polyval(dcy, u),
                    np.polyval(np.polyder(dcx), u), np.polyval(np.polyder(dcy), u))

        return cls._from_segments(evaluate, len(splines), chords, spacing)

    def curvature_at(self, s: np.ndarray) -> np.ndarray:
        return np.interp(s, self.s, self.curvature)

    def project(self, x: np.ndarray, y: np.ndarray, s_guess: np.ndarray, window: float = 0.05) -> np.ndarray:
        """Arc length of the nearest curve point to each (x, y), searched within ±window of s_guess."""
        step = float(np.median(np.diff(self.s)))
        offsets = np.arange(-int(window / step), int(window / step) + 1)
        centre = np.searchsorted(self.s, s_guess)
        idx = np.clip(centre[:, None] + offsets[None, :], 0, self.s.size - 1)
        d2 = (self.x[idx] - x[:, None]) ** 2 + (self.y[idx] - y[:, None]) ** 2
        best = idx[np.arange(idx.shape[0]), np.argmin(d2, axis=1)]
        return self.s[best]


def optimal_duration(curve: DenseCurve, limits: Limits, spacing: float = 5e-4,
                     start_velocity: float = 0.0, end_velocity: float = 0.0) -> float:
    """Exact time-optimal total time: forward-backward pass on a uniform `spacing` grid.

    Both passes are min-plus recurrences with a constant slope, u[i+1] <= u[i] + 2 a ds, so they
    are computed in closed form with running minima: u_f[i] = 2 a s[i] + min_{j<=i}(U[j] - 2 a s[j]).
    """
    n = int(math.ceil(curve.length / spacing))
    s = np.linspace(0.0, curve.length, n + 1)
    u = limits.speed_limit_squared(curve.curvature_at(s))
    u[0] = min(u[0], start_velocity**2)
    u[-1] = min(u[-1], end_velocity**2)
    a, d = limits.max_acceleration, limits.deceleration
    backward = -2.0 * d * s + np.minimum.accumulate((u + 2.0 * d * s)[::-1])[::-1]
    u = np.minimum(u, backward)
    forward = 2.0 * a * s + np.minimum.accumulate(u - 2.0 * a * s)
    u = np.maximum(np.minimum(u, forward), 0.0)
    v = np.sqrt(u)
    return float(np.sum(2.0 * np.diff(s) / (v[1:] + v[:-1])))


def worst_violations(s: np.ndarray, velocity: np.ndarray, acceleration: np.ndarray, curve: DenseCurve,
                     limits: Limits, reported_curvature: np.ndarray | None = None) -> dict[str, float]:
    """Largest relative excess over each limit (0 when it holds) of the sampled states.

    The curvature is the true geometry's at each state's arc length s; with reported_curvature the
    same is measured with the curvature the trajectory reports ("*_reported").
    """

    def excess(value, limit):
        if not math.isfinite(limit):
            return 0.0
        return float(max(0.0, np.max(value) / limit - 1.0))

    speed = np.abs(velocity)
    out = {"velocity": excess(speed, limits.max_velocity)}
    # Speed over the pointwise speed limit of the true geometry (how the README states it).
    out["speed_limit"] = float(max(0.0, np.max(speed / np.sqrt(
        limits.speed_limit_squared(curve.curvature_at(s)))) - 1.0))
    curvatures = {"": np.abs(curve.curvature_at(s))}
    if reported_curvature is not None:
        curvatures["_reported"] = np.abs(reported_curvature)
    for suffix, k in curvatures.items():
        out["centripetal" + suffix] = excess(speed**2 * k, limits.max_centripetal_acceleration)
        out["angular" + suffix] = excess(speed * k, limits.max_angular_velocity)
        if limits.track_width > 0:
            out["wheel_speed" + suffix] = excess(speed * (1.0 + k * limits.track_width / 2.0),
                                                 limits.max_wheel_speed)
    out["acceleration"] = excess(np.abs(acceleration), max(limits.max_acceleration, limits.deceleration))
    out["worst"] = max(v for k, v in out.items() if not k.endswith("_reported"))
    reported = [v for k, v in out.items() if k.endswith("_reported")]
    if reported:
        out["worst_reported"] = max(reported + [out["velocity"], out["acceleration"]])
    return out


def wpilib_trajectory(poses, limits: Limits):
    """WPILib's TrajectoryGenerator with the same limits (kinematics and centripetal constraints)."""
    from wpimath.geometry import Pose2d, Rotation2d
    from wpimath.trajectory import TrajectoryGenerator

    waypoints = [Pose2d(x, y, Rotation2d(h)) for x, y, h in poses]
    return TrajectoryGenerator.generateTrajectory(waypoints, wpilib_config(limits))


def wpilib_config(limits: Limits):
    from wpimath.kinematics import DifferentialDriveKinematics
    from wpimath.trajectory import TrajectoryConfig
    from wpimath.trajectory.constraint import (CentripetalAccelerationConstraint,
                                               DifferentialDriveKinematicsConstraint)

    config = TrajectoryConfig(limits.max_velocity, limits.max_acceleration)
    if limits.track_width > 0 and math.isfinite(limits.max_wheel_speed):
        config.addConstraint(DifferentialDriveKinematicsConstraint(
            DifferentialDriveKinematics(limits.track_width), limits.max_wheel_speed))
    if math.isfinite(limits.max_centripetal_acceleration):
        config.addConstraint(CentripetalAccelerationConstraint(limits.max_centripetal_acceleration))
    return config


def sample_wpilib(trajectory, dt: float = 1e-3) -> dict[str, np.ndarray]:
    """WPILib's trajectory sampled every dt (and at its end) as arrays."""
    total = trajectory.totalTime()
    times = np.append(np.arange(0.0, total, dt), total)
    t, x, y, v, a, k = (np.empty(times.size) for _ in range(6))
    for i, ti in enumerate(times):
        st = trajectory.sample(float(ti))
        t[i], x[i], y[i] = st.t, st.pose.X(), st.pose.Y()
        v[i], a[i], k[i] = st.velocity, st.acceleration, st.curvature
    return {"t": t, "x": x, "y": y, "velocity": v, "acceleration": a, "curvature": k}


def wpilib_arc_length(samples: dict[str, np.ndarray], curve: DenseCurve) -> np.ndarray:
    """Arc length of WPILib's sampled states on the true curve: integrate |v|, then project."""
    v = np.abs(samples["velocity"])
    guess = np.concatenate(([0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(samples["t"]))))
    return curve.project(samples["x"], samples["y"], guess)
