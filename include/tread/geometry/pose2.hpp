#pragma once
/** @file Rigid motions of the plane: Pose2 (SE(2) element) and Twist2 (its tangent). */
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
};

/**
 * SE(2) exponential: the pose reached from the origin by moving along the constant-curvature arc
 * described by twist. Uses a Taylor series when |dtheta| is tiny so it stays exact near straight
 * lines (docs/derivations/se2.md, eq. 1-3).
 */
Pose2 exp(const Twist2& twist) noexcept;

/** SE(2) logarithm: the twist whose exp() is pose (docs/derivations/se2.md, eq. 4). */
Twist2 log(const Pose2& pose) noexcept;

}  // namespace tread
