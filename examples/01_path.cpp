// 01_path: three ways to build a Path, and the queries a follower makes on it.
// Twin of 01_path.py; both print the same figures.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tread/path/path.hpp"
#include "tread/path/smoothing.hpp"

namespace {

double max_abs_curvature(const tread::Path& path) {
  double largest = 0.0;
  for (double kappa : path.curvature()) largest = std::max(largest, std::abs(kappa));
  return largest;
}

}  // namespace

int main() {
  // 1. A quintic Hermite spline through three poses: x, y (m), heading (rad, CCW from +x).
  //    Curvature is continuous at the middle waypoint, so the wheels never need a speed jump.
  const tread::Path quintic = tread::Path::quintic({{0.0, 0.0, 0.0}, {1.5, 0.8, 0.6}, {3.0, 1.0, 0.0}});
  std::printf("quintic: length %.4f m, %zu samples, max |curvature| %.4f 1/m\n", quintic.length(),
              quintic.size(), max_abs_curvature(quintic));

  // Where is the path nearest to a robot standing at (1, 1)? Left of the path is positive.
  const tread::ClosestPoint near = quintic.closest({1.0, 1.0});
  std::printf("closest to (1, 1): (%.4f, %.4f) at s = %.4f m, distance %.4f m, cross-track %+.4f m\n",
              near.sample.x, near.sample.y, near.sample.s, near.distance, near.cross_track_error);
  const tread::PathSample middle = quintic.sample_at_distance(0.5 * quintic.length());
  std::printf("halfway: (%.4f, %.4f) heading %.4f rad, curvature %+.4f 1/m\n", middle.x, middle.y,
              middle.heading, middle.curvature);

  // 2. A cubic Bezier from anchor, control, control, anchor (PathPlanner's layout), meters.
  const tread::Path bezier = tread::Path::bezier({{0.0, 0.0}, {1.0, 0.0}, {2.0, 1.0}, {3.0, 1.0}});
  const tread::PathSample bezier_end = bezier.sample_at_distance(bezier.length());
  std::printf("bezier: length %.4f m, max |curvature| %.4f 1/m, ends at (%.4f, %.4f)\n", bezier.length(),
              max_abs_curvature(bezier), bezier_end.x, bezier_end.y);

  // 3. The seed paper's method: inject points every 5 cm along a polyline, then smooth them.
  //    A larger weight_smooth rounds the corner more (stable while data + 2 smooth < 2).
  const tread::SmoothingResult smoothed = tread::smooth_polyline(
      {{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}}, {.spacing = 0.05, .weight_data = 0.03, .weight_smooth = 0.95});
  std::printf("smoothed: %zu iterations, converged %s, length %.4f m, max |curvature| %.4f 1/m\n",
              smoothed.iterations, smoothed.converged ? "yes" : "no", smoothed.path.length(),
              max_abs_curvature(smoothed.path));
  return 0;
}
