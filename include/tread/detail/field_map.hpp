#pragma once
/**
 * @file
 * The two alliance symmetries of tread/geometry/field.hpp as one map of positions, headings and
 * curvatures, shared by Pose2, Path and Trajectory so that all three transform alike.
 */
#include "tread/geometry/angle.hpp"
#include "tread/geometry/field.hpp"

namespace tread::detail {

/** mirrored() or flipped(), for a validated field. */
class FieldMap {
 public:
  enum class Kind { mirror, flip };

  /** @throws InvalidArgument for a field size that is not finite and > 0. */
  FieldMap(Kind kind, const FieldSize& field) : kind_(kind), field_(field) { field.validate(); }

  double x(double x) const noexcept { return field_.length - x; }
  double y(double y) const noexcept { return kind_ == Kind::flip ? field_.width - y : y; }
  /** A direction's angle, radians, wrapped to (-π, π]. */
  double heading(double heading) const noexcept {
    return wrap_angle(kind_ == Kind::mirror ? kPi - heading : heading + kPi);
  }
  /**
   * The factor of every signed turning quantity (curvature, dκ/ds, dheading/ds, angular
   * velocity): a reflection reverses the sense of rotation, a rotation keeps it.
   */
  double turn_sign() const noexcept { return kind_ == Kind::mirror ? -1.0 : 1.0; }

 private:
  Kind kind_;
  FieldSize field_;
};

}  // namespace tread::detail
