"""PathWeaver imports against WPILib's own spline (robotpy-wpimath): exact for two waypoints."""

import math

import numpy as np
import pytest

import tread
from tread import importers

wpimath_spline = pytest.importorskip("wpimath.spline")

HEADER = "X,Y,Tangent X,Tangent Y,Fixed Theta,Reversed,Name\n"


U = np.linspace(0.0, 1.0, 201)


def wpilib_curve(a, b, reversed_, offset):
    """Points of PathWeaver's spline: WPILib control vectors (x, tangent, 0), tangents negated when reversed."""
    sign = -1.0 if reversed_ else 1.0
    spline = wpimath_spline.QuinticHermiteSpline([a[0], sign * a[2], 0.0], [b[0], sign * b[2], 0.0],
                                                 [a[1] + offset, sign * a[3], 0.0], [b[1] + offset, sign * b[3], 0.0])
    points = []
    for u in U:
        pose = spline.getPoint(u)
        pose = pose[0] if isinstance(pose, tuple) else pose
        points.append((pose.X(), pose.Y()))
    return np.array(points)


@pytest.mark.parametrize("reversed_", [False, True])
@pytest.mark.parametrize("rows", [
    [(0.5, -3.0, 2.0, 0.5), (4.0, -1.0, 1.0, 1.5)],
    [(1.0, -1.0, 0.8, 0.0), (2.5, -2.0, 3.0, -1.0)],   # short tangent at the start, long at the end
])
def test_two_waypoint_pathweaver_path_is_wpilibs_spline(tmp_path, rows, reversed_):
    flag = "true" if reversed_ else "false"
    file = tmp_path / "Two"
    file.write_text(HEADER + "".join(f"{x},{y},{tx},{ty},true,{flag},\n" for x, y, tx, ty in rows))
    result = importers.load(file, field_height=8.0)
    (path,) = result.build().values()
    assert path.reversed is reversed_
    curve = wpilib_curve(*rows, reversed_, 8.0)
    # The route's quintic is WPILib's spline, parameter for parameter.
    entry = result.raw["paths"][0]
    assert entry["waypoints"][0][2] == pytest.approx(math.atan2(rows[0][3], rows[0][2]), abs=1e-15)  # the robot's
    flip = math.pi if reversed_ else 0.0  # a reversed route travels opposite to its headings
    assert entry["interior"] == "wpilib"
    spline = tread.QuinticHermiteSpline.through([(x, y, h + flip) for x, y, h in entry["waypoints"]],
                                                interior="wpilib", tangent_lengths=entry["tangent_lengths"])
    ours = np.array([[spline.evaluate(0, u).position.x, spline.evaluate(0, u).position.y] for u in U])
    assert np.max(np.hypot(*(ours - curve).T)) < 1e-12
    # The sampled path holds every WPILib point to about its chord error |kappa| ds^2 / 8
    # (docs/paths.md; the curvature peak can fall between samples, hence the margin).
    sagitta = np.max(np.abs(path.curvature)) * np.max(np.diff(path.s)) ** 2 / 8
    distance = max(path.closest(float(x), float(y)).distance for x, y in curve)
    assert distance <= 1.5 * sagitta
    assert math.hypot(path.x[-1] - curve[-1, 0], path.y[-1] - curve[-1, 1]) < 1e-12
    # WPILib's heading is the robot's; reversed, the path's (direction of travel) is opposite.
    tx, ty = rows[0][2], rows[0][3]
    heading = math.atan2(ty, tx) + (math.pi if reversed_ else 0.0)
    assert math.cos(path.heading[0] - heading) == pytest.approx(1.0, abs=1e-12)
