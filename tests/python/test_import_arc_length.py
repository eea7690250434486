"""Waypoint-relative positions (segment index + Bezier parameter) to arc length."""

import math

import numpy as np
import pytest

import tread
from tread.importers import bezier_arc_length_at
from tread.importers._common import partial_segment_length, split_cubic


def straight(a, b, controls):
    a, b = np.asarray(a, float), np.asarray(b, float)
    if controls == "thirds":
        return np.array([a, a + (b - a) / 3, a + 2 * (b - a) / 3, b])
    mid = (a + b) / 2
    return np.array([a, mid, mid, b])


@pytest.mark.parametrize("u", [0.0, 1e-9, 1e-4, 0.1, 0.25, 0.5, 0.77, 0.999, 1.0])
def test_straight_segment_with_controls_at_the_thirds_has_s_equal_u_times_length(u):
    p = straight((1.0, 2.0), (4.0, 6.0), "thirds")  # length 5
    assert partial_segment_length(p, u) == pytest.approx(5.0 * u, rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("u", [1e-7, 0.1, 0.3, 0.5, 0.9, 1.0])
def test_straight_segment_with_both_controls_at_the_midpoint_follows_its_cubic_speed_law(u):
    # B(u) = a + (b - a) f(u) with f = 3u(1-u)^2/2 + 3u^2(1-u)/2 + u^3 = 1.5u - 1.5u^2 + u^3,
    # increasing (f' > 0), so s(u) = L f(u): what path.jerryio writes for a linear segment.
    p = straight((0.0, 0.0), (-2.0, 0.0), "midpoint")
    assert partial_segment_length(p, u) == pytest.approx(2.0 * (1.5 * u - 1.5 * u**2 + u**3), rel=1e-12)


def test_split_gives_the_first_half_of_the_cubic():
    p = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    half = split_cubic(p, 0.3)
    bezier = lambda q, t: ((1 - t) ** 3 * q[0] + 3 * (1 - t) ** 2 * t * q[1]  # noqa: E731
                           + 3 * (1 - t) * t**2 * q[2] + t**3 * q[3])
    for t in np.linspace(0, 1, 11):
        assert np.allclose(bezier(half, t), bezier(p, 0.3 * t), atol=1e-15)


def test_curved_partial_lengths_agree_with_quadrature_and_with_the_built_path():
    p = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    path = tread.Path.bezier(p)
    nodes, weights = np.polynomial.legendre.leggauss(64)
    # between samples the path is a chord: off the curve by at most |kappa| ds^2 / 8 (docs/paths.md)
    sagitta = np.max(np.abs(path.curvature)) * np.max(np.diff(path.s)) ** 2 / 8
    for u in (0.05, 0.3, 0.5, 0.8):
        t = 0.5 * u * (nodes + 1)
        d = (3 * (1 - t) ** 2)[:, None] * (p[1] - p[0]) + (6 * (1 - t) * t)[:, None] * (p[2] - p[1]) \
            + (3 * t**2)[:, None] * (p[3] - p[2])
        quadrature = 0.5 * u * np.sum(weights * np.hypot(d[:, 0], d[:, 1]))
        s = partial_segment_length(p, u)
        assert s == pytest.approx(quadrature, rel=1e-12)
        point = split_cubic(p, u)[3]
        at = path.sample(s)
        assert math.hypot(at.x - point[0], at.y - point[1]) < sagitta + 1e-12
    assert partial_segment_length(p, 1.0) == pytest.approx(path.length, rel=1e-12)


def test_a_first_half_too_short_for_the_builder_is_measured_by_quadrature():
    p = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    u = 1e-7  # first half ~2.2e-7 m: below the builder's 1e-6 m between anchors
    assert partial_segment_length(p, u) == pytest.approx(u * 3 * math.hypot(1.0, 2.0), rel=1e-6)


def test_waypoint_relative_positions_map_to_knots_and_are_clamped():
    points = np.array([[0, 0], [1, 0], [2, 0], [3, 0], [3, 1], [3, 2], [3, 3]], dtype=float)  # two straight segments
    path = tread.Path.bezier(points)
    knot_s = path.knot_s
    assert bezier_arc_length_at(points, knot_s, 0.0) == 0.0
    assert bezier_arc_length_at(points, knot_s, 1.0) == knot_s[1] == pytest.approx(3.0, rel=1e-12)
    assert bezier_arc_length_at(points, knot_s, 1.5) == pytest.approx(4.5, rel=1e-12)
    assert bezier_arc_length_at(points, knot_s, 2.0) == knot_s[2]
    assert bezier_arc_length_at(points, knot_s, 7.0) == knot_s[2]  # past the end
    assert bezier_arc_length_at(points, knot_s, -1.0) == 0.0
