"""tread.Path: arrays, queries, builders and their error messages."""

import math

import numpy as np
import pytest

import tread


def quintic_slalom():
    return [(0.0, 0.0, 0.0), (1.0, 0.5, 0.0), (2.0, -0.5, 0.0), (3.0, 0.5, 0.0)]


def test_arrays_are_read_only_float64_views():
    path = tread.Path.quintic(quintic_slalom())
    for name in ("s", "x", "y", "heading", "curvature", "dcurvature"):
        array = getattr(path, name)
        assert array.dtype == np.float64
        assert array.shape == (len(path),)
        assert not array.flags.writeable
    assert path.knot_s.shape == (4,)
    assert path.length == path.s[-1]
    assert path.size == len(path)
    # A view keeps its path alive.
    x = tread.Path.quintic([(0, 0, 0), (2, 0, 0)]).x
    assert x[-1] == pytest.approx(2.0, abs=1e-12)


def test_poses_as_pose2_or_tuples_give_the_same_path():
    a = tread.Path.quintic([tread.Pose2(*p) for p in quintic_slalom()])
    b = tread.Path.quintic(quintic_slalom())
    np.testing.assert_array_equal(a.x, b.x)
    np.testing.assert_array_equal(a.curvature, b.curvature)


def test_quintic_passes_through_every_pose_with_its_heading():
    poses = quintic_slalom()
    path = tread.Path.quintic(poses)
    for (x, y, heading), s in zip(poses, path.knot_s):
        at = path.sample(s)
        assert (at.x, at.y) == pytest.approx((x, y), abs=1e-4)
        assert tread.angle_difference(at.heading, heading) == pytest.approx(0.0, abs=1e-3)
        assert {"s", "x", "y", "heading", "curvature"} <= set(dir(at))


def test_straight_line_has_zero_curvature():
    path = tread.Path.quintic([(0, 0, 0), (5, 0, 0)])
    assert path.length == pytest.approx(5.0, abs=1e-12)
    assert np.all(path.curvature == 0.0)
    assert np.all(path.y == 0.0)


def test_sample_clamps_and_interpolates():
    path = tread.Path.quintic([(0, 0, 0), (5, 0, 0)])
    assert path.sample(-1.0).s == 0.0
    assert path.sample(99.0).x == pytest.approx(5.0)
    assert path.sample(2.5).x == pytest.approx(2.5, abs=1e-12)


def test_closest_is_exact_on_the_curve_and_signed():
    path = tread.Path.from_samples([0.0, 4.0], [0.0, 4.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    left = path.closest(1.3, 0.25)
    assert (left.s, left.x, left.y, left.heading, left.curvature) == pytest.approx((1.3, 1.3, 0.0, 0.0, 0.0))
    assert left.distance == pytest.approx(0.25)
    assert left.cross_track_error == pytest.approx(0.25)
    assert path.closest(2.0, -0.5).cross_track_error == pytest.approx(-0.5)
    assert left.index == 0


def test_closest_matches_brute_force_on_random_points():
    path = tread.Path.quintic([(0, 0, 0), (2, 1, 1.0), (0, 2, 3.0)], spacing=0.02)
    xy = np.column_stack([path.x, path.y])
    rng = np.random.default_rng(3)
    for qx, qy in rng.uniform(-1.0, 3.0, size=(100, 2)):
        c = path.closest(qx, qy)
        a, b = xy[:-1], xy[1:]
        d = b - a
        t = np.clip(np.einsum("ij,ij->i", np.array([qx, qy]) - a, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)
        brute = np.min(np.hypot(a[:, 0] + t * d[:, 0] - qx, a[:, 1] + t * d[:, 1] - qy))
        assert c.distance == pytest.approx(brute, abs=1e-12)


def test_adaptive_sampling_follows_the_bends_and_the_tolerance():
    poses = [(0, 0, 0), (1, 0.5, 0), (2, -0.5, 0), (3, 0, 0)]
    path = tread.Path.quintic(poses)
    steps = np.diff(path.s)
    assert steps.max() <= tread.DEFAULT_PATH_SPACING + 1e-12
    # Denser where it bends: the tightest steps sit where |curvature| is largest.
    assert steps.min() < 0.5 * steps.max()
    assert path.curvature_tolerance == tread.PATH_CURVATURE_TOLERANCE
    # The curve's own points (a denser path) lie within the tolerance of the polyline.
    dense = tread.Path.quintic(poses, tolerance=1e-6)
    assert dense.size > 5 * path.size
    worst = max(path.closest(x, y).distance for x, y in zip(dense.x, dense.y))
    assert tread.DEFAULT_PATH_TOLERANCE * 0.2 < worst <= tread.DEFAULT_PATH_TOLERANCE * 1.05
    # Between samples the curvature is the cubic Hermite of (curvature, dcurvature): close to
    # the curve's at the dense path's samples.
    for s, k in zip(dense.s[::7], dense.curvature[::7]):
        assert path.sample(s).curvature == pytest.approx(k, abs=2 * tread.PATH_CURVATURE_TOLERANCE * (1 + abs(k)))
    with pytest.raises(ValueError, match=r"tolerance must be finite and >= 1e-9 m, got 0"):
        tread.Path.quintic(poses, tolerance=0)
    with pytest.raises(ValueError, match=r"curvature_tolerance must be finite and >= 0, got -1"):
        tread.Path.from_samples([0, 1], [0, 1], [0, 0], [0, 0], [0, 0], curvature_tolerance=-1)


def test_closest_forward_and_circle_intersection():
    path = tread.Path.quintic([(0, 0, 0), (10, 0, 0)], spacing=0.01)
    start = int(np.searchsorted(path.s, 5.0))
    near = path.closest_forward(2.0, 0.1, start, 1.0)
    assert near.s == pytest.approx(path.s[start], abs=1e-9)  # never looks behind s[start] >= 5 m
    assert path.closest_forward(2.0, 0.1, start, 1.0, 0.5).s == pytest.approx(2.0, abs=1e-9)  # recovery
    hit = path.circle_intersection(5.0, 0.0, 1.0, min_s=4.5)
    assert hit.x == pytest.approx(6.0, abs=1e-9)
    assert path.circle_intersection(5.0, 0.0, 1.0, min_s=4.5, max_s=5.9) is None
    assert path.circle_intersection(5.0, 3.0, 1.0) is None


def test_reversed_flag():
    path = tread.Path.quintic([(0, 0, 0), (1, 0, 0)], reversed=True)
    assert path.reversed
    assert not path.with_reversed(False).reversed
    assert not tread.Path.quintic([(0, 0, 0), (1, 0, 0)]).reversed


def test_from_samples_accepts_numpy_arrays():
    s = np.linspace(0.0, 1.0, 11)
    zeros = np.zeros_like(s)
    path = tread.Path.from_samples(s, s, zeros, zeros, zeros, knot_s=np.array([0.0, 1.0]))
    assert len(path) == 11
    np.testing.assert_array_equal(path.knot_s, [0.0, 1.0])
    with pytest.raises(ValueError, match=r"^s\[0\] must be 0, got 0.5$"):
        tread.Path.from_samples(s + 0.5, s, zeros, zeros, zeros)


def test_bezier_flat_list_and_waypoints():
    flat = [(0.0, 0.0), (1.0 / 3, 0.0), (2.0 / 3, 1.0 / 3), (1.0, 1.0)]
    path = tread.Path.bezier(flat)
    exact = math.sqrt(5) / 2 + math.asinh(2) / 4  # arc length of y = x^2 on [0, 1]
    assert path.length == pytest.approx(exact, rel=1e-14)  # docs/paths.md: "to 1e-14 relative"
    np.testing.assert_allclose(path.y, path.x**2, atol=1e-12)
    same = tread.Path.bezier(
        [tread.BezierWaypoint((0.0, 0.0), next_control=flat[1]), tread.BezierWaypoint((1.0, 1.0), flat[2])]
    )
    np.testing.assert_array_equal(same.x, path.x)
    np.testing.assert_array_equal(tread.Path.bezier(np.array(flat)).x, path.x)


def test_smoothed_reports_iterations_and_keeps_endpoints():
    corner = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0)]
    result = tread.smooth_polyline(corner, spacing=0.05)
    assert result.converged and result.iterations > 1
    path = tread.Path.smoothed(corner, spacing=0.05, weight_data=0.1, weight_smooth=0.3, tolerance=1e-8)
    assert (path.x[0], path.y[0]) == (0.0, 0.0)
    assert (path.x[-1], path.y[-1]) == (2.0, 2.0)
    raw = tread.Path.smoothed(corner, spacing=0.05, weight_smooth=0.0, max_iterations=1)
    assert np.max(np.abs(path.curvature)) < np.max(np.abs(raw.curvature))
    injected = tread.inject_points(corner, 0.3)
    assert injected.shape == (15, 2) and injected.dtype == np.float64


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: tread.Path.quintic([(0, 0, 0)]), "number of waypoints must be at least 2, got 1"),
        (lambda: tread.Path.quintic([(0, 0, 0), (1, math.nan, 0)]), "y must be finite and in [-1e+06, 1e+06], got nan (waypoint 1)"),
        (
            lambda: tread.Path.quintic([(0, 0, 0), (1, 0, 0), (1, 0, 0)]),
            "distance to the previous waypoint must be >= 1e-06 m, got 0 (waypoint 2)",
        ),
        (lambda: tread.Path.quintic([(0, 0, 0), (1, 0, 0)], spacing=0), "spacing must be finite and > 0, got 0"),
        (
            lambda: tread.Path.quintic([(0, 0, 0), (1, 0, 0)], tangent_scales=[1.0, -1.0]),
            "tangent_scale must be finite and in [1e-06, 1e+06], got -1 (waypoint 1)",
        ),
        (
            lambda: tread.Path.smoothed([(0, 0), (1, 0), (1, 1)], weight_data=0.5, weight_smooth=0.75),
            "weight_data + 2 weight_smooth must be < 2 for the smoothing to converge, got 2",
        ),
        (
            lambda: tread.Path.smoothed([(0, 0), (1, 0), (1, 1)], weight_smooth=-1),
            "weight_smooth must be finite and >= 0, got -1",
        ),
        (lambda: tread.Path.smoothed([(0, 0), (1, 0)], weight_data=0), "weight_data must be finite and > 0, got 0"),
        (
            lambda: tread.Path.bezier([(0, 0), (1, 0), (2, 0)]),
            "number of control points must be 3n + 1 with n >= 1 (4, 7, 10, ...), got 3",
        ),
    ],
)
def test_bad_input_raises_value_error_with_its_message(call, message):
    with pytest.raises(ValueError) as error:
        call()
    assert str(error.value) == message


def test_wrong_types_raise_type_error_naming_the_item():
    with pytest.raises(TypeError) as error:
        tread.Path.quintic([(0, 0, 0), "ab"])
    assert str(error.value) == "poses[1] must be a Pose2 or an (x, y, heading) tuple, got 'ab' (str)"
    with pytest.raises(TypeError, match=r"^poses\[1\]\[0\] must be a number, got '1' \(str\)$"):
        tread.Path.quintic([(0, 0, 0), ("1", 1, 0)])


def test_cusp_is_rejected_with_the_waypoint():
    with pytest.raises(ValueError, match=r"^spline speed \|dr/du\| must be >= 1e-3 x segment length; .* \(waypoint 0\)$"):
        tread.Path.quintic([(0, 0, 0), (1, 0, math.pi)])
