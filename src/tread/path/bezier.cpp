#include "tread/path/bezier.hpp"

#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "validate.hpp"

namespace tread {
namespace {
constexpr double kMaxJointTurn = 170.0 * kPi / 180.0;
}  // namespace

CubicBezierChain CubicBezierChain::from_points(const std::vector<Vec2>& points) {
  const std::size_t n = points.size();
  if (n <= 1) path_detail::require_waypoint_count(n);
  if (n < 4 || (n - 1) % 3 != 0) {
    throw_invalid("number of control points", "3n + 1 with n >= 1 (4, 7, 10, ...)",
                  static_cast<double>(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    // Control points belong to the anchor they leave from or arrive at.
    const std::size_t anchor = (i + 1) / 3;
    path_detail::require_finite_point(points[i], anchor);
  }
  std::vector<std::array<Vec2, 4>> segments;
  for (std::size_t i = 0; i + 3 < n; i += 3) {
    segments.push_back({points[i], points[i + 1], points[i + 2], points[i + 3]});
  }
  return from_segments(std::move(segments));
}

CubicBezierChain CubicBezierChain::from_waypoints(const std::vector<BezierWaypoint>& waypoints) {
  const std::size_t n = waypoints.size();
  path_detail::require_waypoint_count(n);
  for (std::size_t k = 0; k < n; ++k) {
    const BezierWaypoint& w = waypoints[k];
    path_detail::require_finite_point(w.anchor, k, "anchor.x", "anchor.y");
    if (k > 0 && !w.prev_control) {
      throw_invalid_message("prev_control must be given except on the first waypoint, got none (waypoint " +
                            std::to_string(k) + ")");
    }
    if (k + 1 < n && !w.next_control) {
      throw_invalid_message("next_control must be given except on the last waypoint, got none (waypoint " +
                            std::to_string(k) + ")");
    }
    // A control that is given is checked even where the chain does not use it (the first
    // waypoint's prev_control, the last one's next_control): bad input is never accepted silently.
    if (w.prev_control) path_detail::require_finite_point(*w.prev_control, k, "prev_control.x", "prev_control.y");
    if (w.next_control) path_detail::require_finite_point(*w.next_control, k, "next_control.x", "next_control.y");
  }
  std::vector<std::array<Vec2, 4>> segments;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    segments.push_back({waypoints[k].anchor, *waypoints[k].next_control, *waypoints[k + 1].prev_control,
                        waypoints[k + 1].anchor});
  }
  return from_segments(std::move(segments));
}

CubicBezierChain CubicBezierChain::from_segments(std::vector<std::array<Vec2, 4>> segments) {
  for (std::size_t k = 0; k < segments.size(); ++k) {
    path_detail::require_distinct(segments[k][0], segments[k][3], k + 1);
  }
  CubicBezierChain chain;
  chain.segments_ = std::move(segments);
  require_no_cusp(chain);
  // A joint that turns back by more than 170 degrees is a reversal (PathPlanner's isReversal puts
  // both controls on one side: exactly 180); sharper-than-usual corners (real path.jerryio files
  // have up to 137.5 degrees) are kinks and stay.
  for (std::size_t k = 1; k < chain.segments_.size(); ++k) {
    const Vec2 in = chain.evaluate(k - 1, 1.0).d1;
    const Vec2 out = chain.evaluate(k, 0.0).d1;
    const double turn = std::abs(std::atan2(in.cross(out), in.dot(out)));
    if (turn > kMaxJointTurn) {
      throw_invalid("heading change at an anchor", "<= 170 degrees (split a reversal into two paths)",
                    rad_to_deg(turn), k);
    }
  }
  return chain;
}

std::size_t CubicBezierChain::segment_count() const noexcept { return segments_.size(); }

const std::array<Vec2, 4>& CubicBezierChain::segment(std::size_t k) const noexcept {
  return segments_[k];
}

CurveDerivatives CubicBezierChain::evaluate(std::size_t segment, double u) const noexcept {
  const std::array<Vec2, 4>& p = segments_[segment];
  // De Casteljau: each level interpolates the previous one at u. The differences of the control
  // points are the control points of the derivative curves (the hodographs), evaluated the same way.
  const Vec2 a = lerp(p[0], p[1], u), b = lerp(p[1], p[2], u), c = lerp(p[2], p[3], u);
  const Vec2 ab = lerp(a, b, u), bc = lerp(b, c, u);
  const Vec2 q0 = p[1] - p[0], q1 = p[2] - p[1], q2 = p[3] - p[2];
  const Vec2 r0 = q1 - q0, r1 = q2 - q1;
  CurveDerivatives d;
  d.position = lerp(ab, bc, u);
  d.d1 = lerp(lerp(q0, q1, u), lerp(q1, q2, u), u) * 3.0;
  d.d2 = lerp(r0, r1, u) * 6.0;
  d.d3 = (r1 - r0) * 6.0;
  return d;
}

Path CubicBezierChain::to_path(double spacing, bool reversed, double tolerance) const {
  return curve_to_path(*this, spacing, reversed, tolerance);
}

Path Path::bezier(const std::vector<Vec2>& points, const BezierParams& params) {
  require_positive("spacing", params.spacing);
  return CubicBezierChain::from_points(points).to_path(params.spacing, params.reversed, params.tolerance);
}

Path Path::bezier(const std::vector<BezierWaypoint>& waypoints, const BezierParams& params) {
  require_positive("spacing", params.spacing);
  return CubicBezierChain::from_waypoints(waypoints).to_path(params.spacing, params.reversed, params.tolerance);
}

}  // namespace tread
