#pragma once
/** @file Rigid motions of the plane: Pose2 (SE(2) element) and Twist2 (its tangent). */
#include "tread/geometry/field.hpp"
#include "tread/geometry/vec2.hpp"

namespace tread {

/**
 * A velocity-like displacement in a body frame: forward dx, left dy (meters), and rotation
 * dtheta (radians). exp() turns it into the Pose2 reached by moving along a constant-curvature arc.
 */
struct Twist2 {
  double dx = 0.0;      ///< meters, forward
  double dy = 0.0;      ///< meters, left
  double dtheta = 0.0;  ///< radians, counter-clockwise
  constexpr bool operator==(const Twist2&) const = default;
};

/**
 * A position (meters) and heading (radians, counter-clockwise from +x, kept in (-π, π]).
 *
 * Composition follows frames: `a.compose(b)` is b expressed in a's frame moved to the world,
 * so `world_from_robot.compose(robot_from_sensor)` is `world_from_sensor`.
 * @code
 * tread::Pose2 robot{1.0, 2.0, tread::kPi / 2};
 * tread::Vec2 ahead = robot.transform_point({0.5, 0.0});  // (1.0, 2.5)
 * tread::Pose2 moved = robot.exp({0.3, 0.0, 0.1});         // drive a 0.3 m arc
 * @endcode
 */
struct Pose2 {
  double x = 0.0;        ///< meters
  double y = 0.0;        ///< meters
  double heading = 0.0;  ///< radians in (-π, π]

  /** A pose; the heading is wrapped to (-π, π]. */
  static Pose2 make(double x, double y, double heading) noexcept;

  constexpr Vec2 translation() const noexcept { return {x, y}; }
  constexpr bool operator==(const Pose2&) const = default;

  /** This pose followed by other (other given in this pose's frame). */
  Pose2 compose(const Pose2& other) const noexcept;
  /** The pose that composes with this one to the identity. */
  Pose2 inverse() const noexcept;
  /** This pose expressed in the frame of base: base.inverse().compose(*this). */
  Pose2 relative_to(const Pose2& base) const noexcept;
  /** A point given in this pose's frame, expressed in the world frame. */
  Vec2 transform_point(Vec2 local) const noexcept;
  /** A world point expressed in this pose's frame. */
  Vec2 inverse_transform_point(Vec2 world) const noexcept;
  /** The pose reached from this one by following twist (in this pose's frame) for unit time. */
  Pose2 exp(const Twist2& twist) const noexcept;
  /** The twist that takes this pose to end: exp(log(end)) == end. */
  Twist2 log(const Pose2& end) const noexcept;

  /**
   * This pose on the other alliance's side of a mirrored field: reflected about the centre line
   * x = field.length / 2, (length - x, y, π - heading) (tread/geometry/field.hpp).
   * @throws InvalidArgument for a field size that is not finite and > 0.
   */
  Pose2 mirrored(const FieldSize& field) const;
  /**
   * This pose on the other alliance's side of a rotationally symmetric field: rotated 180° about
   * the centre point, (length - x, width - y, heading + π) (tread/geometry/field.hpp).
   * @throws InvalidArgument for a field size that is not finite and > 0.
   */
  Pose2 flipped(const FieldSize& field) const;
};

/**
 * SE(2) exponential: the pose reached from the origin by moving along the constant-curvature arc
 * described by twist. Uses a Taylor series when |dtheta| is tiny so it stays exact near straight
 * lines (docs/derivations/se2.md, eq. 1-3).
 */
Pose2 exp(const Twist2& twist) noexcept;

/** SE(2) logarithm: the twist whose exp() is pose (docs/derivations/se2.md, eq. 4). */
Twist2 log(const Pose2& pose) noexcept;

/**
 * A pose as LemLib and EZ-Template write it: position in inches on the same field axes as tread,
 * heading in compass degrees (0 = +y, clockwise positive, in [0, 360)).
 */
struct CompassPose {
  double x = 0.0;        ///< inches
  double y = 0.0;        ///< inches
  double heading = 0.0;  ///< compass degrees in [0, 360)
  constexpr bool operator==(const CompassPose&) const = default;
};

/**
 * A LemLib-style pose (inches, compass degrees) as a Pose2 (meters, radians counter-clockwise
 * from +x): in_to_m() on x and y, compass_deg_to_rad() on the heading.
 * @code
 * tread::Pose2 start = tread::pose_from_compass(-60.0, -36.0, 90.0);  // LemLib's setPose(-60, -36, 90)
 * // start == {-1.524, -0.9144, 0}
 * @endcode
 */
Pose2 pose_from_compass(double x_in, double y_in, double compass_degrees) noexcept;

/** The inverse of pose_from_compass(): a Pose2 in inches and compass degrees in [0, 360). */
CompassPose to_compass_pose(const Pose2& pose) noexcept;

}  // namespace tread
