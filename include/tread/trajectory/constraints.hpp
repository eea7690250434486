#pragma once
/**
 * @file
 * Constraints: the limits a trajectory along a Path must respect at every instant.
 *
 * Velocity limits (max velocity, velocity zones, centripetal acceleration, angular velocity,
 * wheel speed through the track width) bound the speed as a function of the path's curvature;
 * acceleration limits (tangential acceleration and deceleration, wheel acceleration) bound how
 * fast the speed may change; max_jerk bounds how fast the acceleration may change. A limit left at
 * infinity is not applied. See docs/derivations/time_parameterization.md.
 */
#include <limits>
#include <optional>
#include <vector>

namespace tread {

/**
 * A speed limit over a range of arc length, as PathPlanner's constraint zones.
 * @code
 * tread::VelocityZone slow_at_intake{.start_distance = 2.0, .end_distance = 3.5, .max_velocity = 0.8};
 * @endcode
 */
struct VelocityZone {
  double start_distance = 0.0;  ///< arc length where the zone starts, meters, >= 0
  double end_distance = 0.0;    ///< arc length where it ends, meters, > start_distance (clamped to the path length)
  double max_velocity = 0.0;    ///< speed limit inside [start_distance, end_distance], m/s, finite and > 0

  constexpr bool operator==(const VelocityZone&) const = default;
};

/**
 * The limits of a trajectory, validated once by validate() (and by Trajectory::generate).
 *
 * max_velocity and max_acceleration are required; every other limit defaults to infinity (not
 * applied). Speeds (start_velocity, end_velocity, zone limits) are magnitudes: when the robot
 * drives backwards the trajectory gives its velocities a negative sign.
 * @code
 * tread::Constraints limits{.max_velocity = 3.0,
 *                           .max_acceleration = 2.5,
 *                           .max_centripetal_acceleration = 2.0,
 *                           .track_width = 0.6,
 *                           .max_wheel_speed = 3.0};
 * @endcode
 */
struct Constraints {
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();

  /** Speed limit along the path, m/s, in [1e-6, 1e6] (infinity allowed when other limits bound the speed). */
  double max_velocity = 0.0;
  /** Tangential acceleration limit while speeding up, m/s², in [1e-6, 1e6]. */
  double max_acceleration = 0.0;
  /** Tangential deceleration limit while slowing down, m/s², in [1e-6, 1e6]; unset: max_acceleration. */
  std::optional<double> max_deceleration = std::nullopt;
  /** Lateral (centripetal) acceleration limit v²|κ|, m/s², in [1e-6, 1e6] or infinity. */
  double max_centripetal_acceleration = kNoLimit;
  /** Angular velocity limit |v κ|, rad/s, in [1e-6, 1e6] or infinity. */
  double max_angular_velocity = kNoLimit;
  /** Distance between the left and right wheel contact lines, meters, in [0.01, 10], or 0: no wheels modelled. */
  double track_width = 0.0;
  /** Wheel speed limit |v (1 ± κ w/2)|, m/s, in [1e-6, 1e6] or infinity; needs track_width > 0. */
  double max_wheel_speed = kNoLimit;
  /** Wheel acceleration limit, m/s², in [1e-6, 1e6] or infinity; needs track_width > 0. */
  double max_wheel_acceleration = kNoLimit;
  /** Tangential jerk limit |da/dt|, m/s³, in [1e-6, 1e6] or infinity (infinity: constant acceleration pieces). */
  double max_jerk = kNoLimit;
  /** Speed at the start of the path, m/s, in [0, 1e6]. */
  double start_velocity = 0.0;
  /** Speed at the end of the path, m/s, in [0, 1e6]. */
  double end_velocity = 0.0;
  /** Extra speed limits over arc-length ranges. */
  std::vector<VelocityZone> velocity_zones = {};
  /** Drive the path backwards (also implied by Path::reversed()). */
  bool reversed = false;

  /** max_deceleration, or max_acceleration when it is unset, m/s². */
  double deceleration() const noexcept { return max_deceleration.value_or(max_acceleration); }

  /**
   * Checks every field on its own (path-independent rules; the ranges of include/tread/ranges.hpp).
   * @throws InvalidArgument naming the field and the rule, e.g.
   *         "max_acceleration must be finite and > 0, got 0".
   */
  void validate() const;

  bool operator==(const Constraints&) const = default;
};

}  // namespace tread
