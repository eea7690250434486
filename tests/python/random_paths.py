"""Seeded random paths and limits for the trajectory oracle sweep and bench/bench_jerk.py.

random_curve: a quintic Hermite spline (tread.QuinticHermiteSpline) or a G1 cubic Bezier chain
(collinear handles, tread.CubicBezierChain) of 2-8 waypoints with its TrueCurve (the oracle's own
evaluation of the builder's coefficients); random_constraints: tight or loose limits of every kind.
"""

from __future__ import annotations

import math

import numpy as np

import tread
from oracle_geometry import TrueCurve, bezier_coefficients


def random_poses(rng: np.random.Generator, count: int) -> list[tuple[float, float, float]]:
    poses = [(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-math.pi, math.pi))]
    direction = poses[0][2]
    for _ in range(count - 1):
        direction += rng.uniform(-1.6, 1.6)
        step = rng.uniform(0.4, 3.0)
        x, y, _ = poses[-1]
        poses.append((x + step * math.cos(direction), y + step * math.sin(direction), 0.0))
    # Headings near the direction of travel through each waypoint (up to ~57 degrees off).
    out = []
    for k, (x, y, h) in enumerate(poses):
        if k == 0:
            heading = h
        else:
            px, py, _ = poses[k - 1]
            heading = math.atan2(y - py, x - px) + rng.uniform(-1.0, 1.0)
        out.append((x, y, heading))
    return out


# Curves tighter than this somewhere (a radius under 5 mm: a near-cusp the builder accepts) are
# drawn again. Through such a spike the Path's samples are on the true curve
# (test_trajectory_oracle.py::test_near_cusp_paths_agree_with_the_true_curve), but the
# trajectory's limits between them hold only to ~1e-4 relative, 0.5 % for wheel acceleration
# (the strict xfail test_near_cusp_trajectories_hold_every_limit_on_the_true_geometry), not 1e-9.
MAX_CURVATURE = 200.0


def random_curve(rng: np.random.Generator):
    """A (spline or chain, TrueCurve, kind) of 2-8 waypoints; G1 Bezier joints (collinear handles)."""
    count = int(rng.integers(2, 9))
    while True:
        poses = random_poses(rng, count)
        try:
            if rng.uniform() < 0.5:
                spline = tread.QuinticHermiteSpline.through(poses)
                curve = TrueCurve(spline.coefficients)
                if curve.max_curvature() > MAX_CURVATURE:
                    continue
                return spline, curve, "quintic"
            points = []
            for k, (x, y, h) in enumerate(poses):
                tangent = np.array([math.cos(h), math.sin(h)])
                anchor = np.array([x, y])
                if k > 0:
                    chord = math.dist(poses[k - 1][:2], (x, y))
                    points.append(anchor - tangent * chord * rng.uniform(0.15, 0.5))
                points.append(anchor)
                if k + 1 < count:
                    chord = math.dist(poses[k + 1][:2], (x, y))
                    points.append(anchor + tangent * chord * rng.uniform(0.15, 0.5))
            chain = tread.CubicBezierChain.from_points(points)
            curve = TrueCurve(bezier_coefficients(chain.control_points))
            if curve.max_curvature() > MAX_CURVATURE:
                continue
            return chain, curve, "bezier"
        except ValueError:
            continue  # a cusp or a reversal: draw again


def random_constraints(rng: np.random.Generator, length: float, jerk: bool) -> tread.Constraints:
    """Tight (limits that bind in every bend) or loose (limits that rarely bind) limits of every kind."""
    tight = rng.uniform() < 0.5
    u = rng.uniform
    kw: dict = {"max_velocity": u(0.5, 4.0), "max_acceleration": u(0.5, 4.0)}
    if u() < 0.5:
        kw["max_deceleration"] = u(0.5, 5.0)
    if u() < 0.8:
        kw["max_centripetal_acceleration"] = u(0.3, 3.0) if tight else u(3.0, 30.0)
    if u() < 0.4:
        kw["max_angular_velocity"] = u(0.5, 3.0) if tight else u(3.0, 20.0)
    if u() < 0.7:
        kw["track_width"] = u(0.2, 0.8)
        kw["max_wheel_speed"] = kw["max_velocity"] * (u(0.7, 1.2) if tight else u(1.2, 3.0))
    if u() < 0.3:
        kw["track_width"] = kw.get("track_width", u(0.2, 0.8))
        kw["max_wheel_acceleration"] = u(1.0, 6.0) if tight else u(6.0, 50.0)
    if jerk:
        kw["max_jerk"] = u(2.0, 30.0) if tight else u(30.0, 200.0)
    if u() < 0.3:
        start = u(0.0, length * 0.8)
        kw["velocity_zones"] = [(start, start + u(0.05, length * 0.5), u(0.2, 2.0))]
    if u() < 0.3:
        kw["start_velocity"] = u(0.0, 0.4)
    if u() < 0.3:
        kw["end_velocity"] = u(0.0, 0.4)
    kw["reversed"] = bool(u() < 0.15)
    return tread.Constraints(**kw)


def jerk_sweep(count: int, ramp: tuple[float, float] | None, seed: int):
    """count jerk-limited requests (bench/bench_jerk.py, tests/python/test_jerk_limited.py).

    Yields dicts of path, curve (TrueCurve), kind, c, trajectory and infeasible. ramp: max_jerk is
    set to max(max_acceleration, max_deceleration) / ramp time, uniform in (lo, hi) seconds (drawn
    from a second generator, so the paths and other limits are those of ramp=None), else the
    generator's own max_jerk. A request whose start or end speed the jerk limit refuses is
    infeasible and is planned from rest instead (a request refused from rest too is drawn again).
    """
    rng = np.random.default_rng(seed)
    ramps = np.random.default_rng(seed + 1)
    made = 0
    while made < count:
        curve_object, curve, kind = random_curve(rng)
        path = curve_object.to_path()
        c = random_constraints(rng, path.length, jerk=True)
        if ramp is not None:
            decel = c.max_acceleration if c.max_deceleration is None else c.max_deceleration
            c.max_jerk = max(c.max_acceleration, decel) / ramps.uniform(*ramp)
        infeasible = False
        try:
            trajectory = tread.Trajectory.generate(path, c)
        except ValueError as error:
            assert str(error).startswith(("max_jerk", "start_velocity", "end_velocity")), str(error)
            infeasible = True
            c.start_velocity = 0.0
            c.end_velocity = 0.0
            try:
                trajectory = tread.Trajectory.generate(path, c)
            except ValueError:
                continue
        made += 1
        yield {"path": path, "curve": curve, "kind": kind, "c": c, "trajectory": trajectory,
               "infeasible": infeasible}
