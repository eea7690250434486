"""tread's quintic builder against WPILib's (robotpy-wpimath): same two-pose geometry, and
curvature continuity at interior waypoints where WPILib's curvature jumps."""

import math

import numpy as np
import pytest

import tread

wpimath = pytest.importorskip("wpimath")
from wpimath.geometry import Pose2d, Rotation2d  # noqa: E402
from wpimath.spline import SplineHelper, SplineParameterizer  # noqa: E402
from wpimath.trajectory import TrajectoryConfig, TrajectoryGenerator  # noqa: E402

TWO_POSE_CASES = [
    [(0.0, 0.0, 0.0), (5.0, 0.0, 0.0)],
    [(0.0, 0.0, 0.0), (3.0, 2.0, 0.0)],
    [(0.0, 0.0, 0.0), (2.0, 2.0, math.pi / 2)],
    [(1.0, -2.0, 2.5), (-1.5, 0.5, -2.0)],
    [(0.3, 0.1, -0.7), (4.0, 1.0, 0.9)],
]


def wpilib_splines(poses, optimize=False):
    splines = SplineHelper.quinticSplinesFromWaypoints([Pose2d(x, y, Rotation2d(h)) for x, y, h in poses])
    return SplineHelper.optimizeCurvature(splines) if optimize else splines


def wpilib_point(spline, u):
    pose, curvature = spline.getPoint(u)
    return np.array([pose.X(), pose.Y()]), curvature


def distance_to_wpilib_curve(spline, point):
    """Distance from point to the WPILib spline: dense scan, then Newton on the squared distance."""
    coefficients = np.asarray(spline.coefficients())  # rows x, y, x', y', x'', y'' (highest power first)
    x, y = np.poly1d(coefficients[0]), np.poly1d(coefficients[1])
    dx, dy, ddx, ddy = x.deriv(), y.deriv(), x.deriv(2), y.deriv(2)
    grid = np.linspace(0.0, 1.0, 2001)
    u = grid[np.argmin(np.hypot(x(grid) - point[0], y(grid) - point[1]))]
    for _ in range(20):
        ex, ey = x(u) - point[0], y(u) - point[1]
        g = ex * dx(u) + ey * dy(u)
        h = dx(u) ** 2 + dy(u) ** 2 + ex * ddx(u) + ey * ddy(u)
        u = float(np.clip(u - g / h, 0.0, 1.0))
    return math.hypot(x(u) - point[0], y(u) - point[1])


def wpilib_length(spline):
    coefficients = np.asarray(spline.coefficients())
    dx, dy = np.poly1d(coefficients[0]).deriv(), np.poly1d(coefficients[1]).deriv()
    nodes, weights = np.polynomial.legendre.leggauss(32)
    total = 0.0
    for a in np.linspace(0.0, 1.0, 65)[:-1]:
        u = a + (nodes + 1.0) / 128.0
        total += np.sum(weights * np.hypot(dx(u), dy(u))) / 128.0
    return total


@pytest.mark.parametrize("poses", TWO_POSE_CASES)
def test_two_pose_quintic_is_wpilib_geometry(poses):
    ours = tread.QuinticHermiteSpline.through(poses)
    theirs = wpilib_splines(poses)[0]
    for u in np.linspace(0.0, 1.0, 41):
        d = ours.evaluate(0, u)
        point, curvature = wpilib_point(theirs, u)
        assert math.hypot(d.position.x - point[0], d.position.y - point[1]) < 1e-9
        speed = math.hypot(d.d1.x, d.d1.y)
        our_curvature = (d.d1.x * d.d2.y - d.d1.y * d.d2.x) / speed**3
        assert our_curvature == pytest.approx(curvature, rel=1e-9, abs=1e-9)
    # Every sample of the arc-length Path lies on WPILib's curve.
    path = tread.Path.quintic(poses)
    for i in range(0, len(path), 25):
        assert distance_to_wpilib_curve(theirs, (path.x[i], path.y[i])) < 1e-6
    # And the two curves have the same length (WPILib's by composite Gauss-Legendre in numpy).
    assert path.length == pytest.approx(wpilib_length(theirs), rel=1e-9)


def test_scenario_two_pose_paths_match_wpilib(scenarios):
    for case in scenarios["paths"]:
        if len(case["poses"]) != 2:
            continue
        theirs = wpilib_splines(case["poses"])[0]
        path = tread.Path.quintic(case["poses"])
        worst = max(distance_to_wpilib_curve(theirs, (path.x[i], path.y[i])) for i in range(0, len(path), 10))
        assert worst < 1e-6, case["id"]


def knot_curvature_jumps_wpilib(poses):
    splines = wpilib_splines(poses, optimize=True)
    return [abs(wpilib_point(b, 0.0)[1] - wpilib_point(a, 1.0)[1]) for a, b in zip(splines[:-1], splines[1:])]


def test_wpilib_curvature_jumps_at_the_tight_slalom_knots_and_tread_does_not(scenarios):
    poses = next(p for p in scenarios["paths"] if p["id"] == "tight_slalom")["poses"]
    # WPILib's TrajectoryGenerator optimizes interior second derivatives per segment parameter;
    # with unequal chords that leaves a curvature jump at the knot (2.4 1/m here).
    jumps = knot_curvature_jumps_wpilib(poses)
    assert max(jumps) == pytest.approx(2.40, abs=0.01)
    # The generated trajectory carries the jump: consecutive states around x = 1 differ by > 1 1/m.
    trajectory = TrajectoryGenerator.generateTrajectory([Pose2d(x, y, Rotation2d(h)) for x, y, h in poses],
                                                        TrajectoryConfig(3.0, 2.5))
    kappa = np.array([state.curvature for state in trajectory.states()])
    assert np.max(np.abs(np.diff(kappa))) > 1.0

    spline = tread.QuinticHermiteSpline.through(poses)

    def curvature(segment, u):
        d = spline.evaluate(segment, u)
        return (d.d1.x * d.d2.y - d.d1.y * d.d2.x) / math.hypot(d.d1.x, d.d1.y) ** 3

    for k in range(1, len(poses) - 1):
        assert abs(curvature(k - 1, 1.0) - curvature(k, 0.0)) < 1e-13  # README: "less than 1e-13 1/m"
        for eps in (1e-3, 1e-5):  # on each side of the knot, converging together
            assert abs(curvature(k - 1, 1.0 - eps) - curvature(k, eps)) < 20 * eps
    # And on the sampled Path: neighbours across each knot differ by no more than dκ/ds × Δs.
    path = tread.Path.quintic(poses)
    for knot in path.knot_s[1:-1]:
        after = int(np.searchsorted(path.s, knot, side="right"))
        before = after - 1
        bound = max(abs(path.dcurvature[before]), abs(path.dcurvature[after])) * (path.s[after] - path.s[before])
        assert abs(path.curvature[after] - path.curvature[before]) <= 1.5 * bound + 1e-9


def test_parameterizer_points_lie_on_tread_paths(scenarios):
    """SplineParameterizer's samples of a two-pose spline sit on tread's Path (polyline error only)."""
    for case in scenarios["paths"]:
        if len(case["poses"]) != 2:
            continue
        path = tread.Path.quintic(case["poses"])
        peak = float(np.max(np.abs(path.curvature)))
        chord_error = peak * (path.s[1] - path.s[0]) ** 2 / 8
        for pose, _ in SplineParameterizer.parameterize(wpilib_splines(case["poses"])[0]):
            assert path.closest(pose.X(), pose.Y()).distance <= chord_error + 1e-9
