"""01_path: three ways to build a Path, and the queries a follower makes on it.

Twin of 01_path.cpp; both print the same figures.
    python examples/01_path.py
"""

import numpy as np

import tread


def max_abs_curvature(path: tread.Path) -> float:
    return float(np.max(np.abs(path.curvature)))  # path.curvature is a float64 numpy array


def main() -> int:
    # 1. A quintic Hermite spline through three poses: x, y (m), heading (rad, CCW from +x).
    #    Curvature is continuous at the middle waypoint, so the wheels never need a speed jump.
    quintic = tread.Path.quintic([(0.0, 0.0, 0.0), (1.5, 0.8, 0.6), (3.0, 1.0, 0.0)])
    print(f"quintic: length {quintic.length:.4f} m, {quintic.size} samples, "
          f"max |curvature| {max_abs_curvature(quintic):.4f} 1/m")

    # Where is the path nearest to a robot standing at (1, 1)? Left of the path is positive.
    near = quintic.closest(1.0, 1.0)
    print(f"closest to (1, 1): ({near.x:.4f}, {near.y:.4f}) at s = {near.s:.4f} m, "
          f"distance {near.distance:.4f} m, cross-track {near.cross_track_error:+.4f} m")
    middle = quintic.sample_at_distance(0.5 * quintic.length)
    print(f"halfway: ({middle.x:.4f}, {middle.y:.4f}) heading {middle.heading:.4f} rad, "
          f"curvature {middle.curvature:+.4f} 1/m")

    # 2. A cubic Bezier from anchor, control, control, anchor (PathPlanner's layout), meters.
    bezier = tread.Path.bezier([(0.0, 0.0), (1.0, 0.0), (2.0, 1.0), (3.0, 1.0)])
    end = bezier.sample_at_distance(bezier.length)
    print(f"bezier: length {bezier.length:.4f} m, max |curvature| {max_abs_curvature(bezier):.4f} 1/m, "
          f"ends at ({end.x:.4f}, {end.y:.4f})")

    # 3. The seed paper's method: inject points every 5 cm along a polyline, then smooth them.
    #    A larger weight_smooth rounds the corner more (stable while data + 2 smooth < 2).
    smoothed = tread.smooth_polyline([(0.0, 0.0), (2.0, 0.0), (2.0, 2.0)], spacing=0.05,
                                     weight_data=0.03, weight_smooth=0.95)
    print(f"smoothed: {smoothed.iterations} iterations, converged {'yes' if smoothed.converged else 'no'}, "
          f"length {smoothed.path.length:.4f} m, max |curvature| {max_abs_curvature(smoothed.path):.4f} 1/m")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
