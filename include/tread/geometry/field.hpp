#pragma once
/**
 * @file
 * The field a routine runs on, for alliance symmetry: mirrored() and flipped() of Pose2, Path and
 * Trajectory (docs/routines.md, "Alliance symmetry").
 *
 * The field's origin is one corner, x runs along its length and y along its width (FRC's
 * blue-alliance origin; a VEX field with the origin in a corner). Two symmetries map one
 * alliance's side onto the other's:
 *
 *     mirrored: reflection about the centre line x = length / 2 (FRC 2024-style fields)
 *               (x, y, heading) -> (length - x, y, π - heading); curvature changes sign
 *     flipped:  rotation by 180° about the centre point (length / 2, width / 2) (FRC 2025-style)
 *               (x, y, heading) -> (length - x, width - y, heading + π); curvature is kept
 *
 * These are PathPlanner's FlippingUtil "mirrored" and "rotational" symmetries. flipped() then
 * mirrored() (either order) is the reflection about the long axis y = width / 2:
 * (x, y, heading) -> (x, width - y, -heading), the left/right mirror of PathPlanner's mirrorPath.
 */

namespace tread {

/** Field dimensions, meters. */
struct FieldSize {
  double length = 0.0;  ///< along x, meters, finite and > 0
  double width = 0.0;   ///< along y, meters, finite and > 0

  /** @throws InvalidArgument "field.length must be finite and > 0, got 0" (or field.width). */
  void validate() const;
  constexpr bool operator==(const FieldSize&) const = default;
};

}  // namespace tread
