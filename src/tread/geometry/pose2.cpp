#include "tread/geometry/pose2.hpp"

#include <cmath>

#include "tread/detail/field_map.hpp"
#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"

namespace tread {
namespace {

// Below this |θ| the closed forms lose digits to cancellation; the series are exact to
// double precision there (the first omitted term is θ⁴/120 < 1e-18 relative).
constexpr double kSmallAngle = 1e-4;

// sin(θ)/θ and (1 - cos θ)/θ, with their Taylor series near 0 (se2.md, eq. 2).
double sin_over_theta(double theta) {
  if (std::abs(theta) < kSmallAngle) return 1.0 - theta * theta / 6.0;
  return std::sin(theta) / theta;
}
double one_minus_cos_over_theta(double theta) {
  if (std::abs(theta) < kSmallAngle) return theta / 2.0 - theta * theta * theta / 24.0;
  // 1 - cos θ = 2 sin²(θ/2): no cancellation for small θ (se2.md, eq. 3).
  const double half_sin = std::sin(0.5 * theta);
  return 2.0 * half_sin * half_sin / theta;
}

}  // namespace

Pose2 Pose2::make(double x_m, double y_m, double heading_rad) noexcept {
  return Pose2{x_m, y_m, wrap_angle(heading_rad)};
}

Pose2 Pose2::compose(const Pose2& other) const noexcept {
  const Vec2 moved = transform_point(other.translation());
  return Pose2{moved.x, moved.y, wrap_angle(heading + other.heading)};
}

Pose2 Pose2::inverse() const noexcept {
  const Vec2 back = Vec2{-x, -y}.rotated(-heading);
  return Pose2{back.x, back.y, wrap_angle(-heading)};
}

Pose2 Pose2::relative_to(const Pose2& base) const noexcept { return base.inverse().compose(*this); }

Vec2 Pose2::transform_point(Vec2 local) const noexcept { return local.rotated(heading) + translation(); }

Vec2 Pose2::inverse_transform_point(Vec2 world) const noexcept {
  return (world - translation()).rotated(-heading);
}

Pose2 Pose2::exp(const Twist2& twist) const noexcept { return compose(tread::exp(twist)); }

Twist2 Pose2::log(const Pose2& end) const noexcept { return tread::log(end.relative_to(*this)); }

Pose2 exp(const Twist2& twist) noexcept {
  // se2.md eq. 1: [x y]ᵀ = V(θ) [dx dy]ᵀ with V = [[s, -c], [c, s]], s = sinθ/θ, c = (1-cosθ)/θ.
  const double s = sin_over_theta(twist.dtheta);
  const double c = one_minus_cos_over_theta(twist.dtheta);
  return Pose2{s * twist.dx - c * twist.dy, c * twist.dx + s * twist.dy, wrap_angle(twist.dtheta)};
}

Twist2 log(const Pose2& pose) noexcept {
  // se2.md eq. 4: invert V(θ); V⁻¹ = 1/(s² + c²) [[s, c], [-c, s]].
  const double theta = pose.heading;
  const double s = sin_over_theta(theta);
  const double c = one_minus_cos_over_theta(theta);
  const double det = s * s + c * c;
  return Twist2{(s * pose.x + c * pose.y) / det, (-c * pose.x + s * pose.y) / det, theta};
}

void FieldSize::validate() const {
  require_positive("field.length", length);
  require_positive("field.width", width);
}

Pose2 Pose2::mirrored(const FieldSize& field) const {
  const detail::FieldMap map(detail::FieldMap::Kind::mirror, field);
  return {map.x(x), map.y(y), map.heading(heading)};
}

Pose2 Pose2::flipped(const FieldSize& field) const {
  const detail::FieldMap map(detail::FieldMap::Kind::flip, field);
  return {map.x(x), map.y(y), map.heading(heading)};
}

Pose2 pose_from_compass(double x_in, double y_in, double compass_degrees) noexcept {
  return {in_to_m(x_in), in_to_m(y_in), compass_deg_to_rad(compass_degrees)};
}

CompassPose to_compass_pose(const Pose2& pose) noexcept {
  return {m_to_in(pose.x), m_to_in(pose.y), rad_to_compass_deg(pose.heading)};
}

}  // namespace tread
