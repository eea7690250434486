#pragma once
/**
 * @file
 * What an odometry tick returns: the pose, its velocity and acceleration in the robot and field
 * frames, and the faults that made the tick's reading be rejected.
 */
#include <cstdint>

#include "tread/geometry/pose2.hpp"
#include "tread/geometry/vec2.hpp"

namespace tread {

/**
 * Why an odometry tick rejected its reading, as a bit set (combine with |, test with has_fault()).
 * A rejected reading is not integrated: the estimate is held and the next good reading integrates
 * relative to the last good one.
 */
enum class OdometryFault : std::uint8_t {
  none = 0,                ///< the reading was integrated
  non_finite = 1U << 0U,   ///< a distance or heading reading was NaN or infinite
  jump = 1U << 1U,         ///< a wheel moved more than max_wheel_step, or the heading turned
                           ///< more than max_heading_step, since the last good reading
  invalid_dt = 1U << 2U,   ///< dt was outside [kMinDt, kMaxDt] = [1e-6, 1] s (tread/tick.hpp)
  missing_heading = 1U << 3U,  ///< the odometry needs an IMU heading and the tick had none
  out_of_range = 1U << 4U, ///< a reading was finite but beyond kMaxReading (1e9 m or rad)
};

/** The union of two fault sets. */
constexpr OdometryFault operator|(OdometryFault a, OdometryFault b) noexcept {
  return static_cast<OdometryFault>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
/** The intersection of two fault sets. */
constexpr OdometryFault operator&(OdometryFault a, OdometryFault b) noexcept {
  return static_cast<OdometryFault>(static_cast<std::uint8_t>(a) & static_cast<std::uint8_t>(b));
}
/** Adds the faults of b to a. */
constexpr OdometryFault& operator|=(OdometryFault& a, OdometryFault b) noexcept {
  return a = a | b;
}
/** True when faults contains every bit of flag (and flag is not none). */
constexpr bool has_fault(OdometryFault faults, OdometryFault flag) noexcept {
  return flag != OdometryFault::none && (faults & flag) == flag;
}

/**
 * The state an odometry object reports after a tick.
 *
 * Velocities are the body motion of the last accepted step divided by its duration, low-pass
 * filtered in the robot frame (so a steady turn reads steady); accelerations are the filtered
 * finite differences of those velocities plus the turning term ω × v, so acceleration_robot is
 * the true acceleration of the tracking center expressed in robot axes (what an ideal
 * accelerometer there reads in the plane). Field-frame values are the robot-frame ones rotated by
 * the pose heading (docs/derivations/odometry.md, eq. 11-13). All are zero after a reset: the
 * robot is taken to be at rest there.
 */
struct OdometryOutput {
  Pose2 pose;                       ///< field pose of the tracking center (m, m, rad)
  Vec2 velocity_robot;              ///< m/s, x forward, y left, in the robot frame
  Vec2 velocity_field;              ///< m/s, in the field frame
  double angular_velocity = 0.0;    ///< rad/s, counter-clockwise
  Vec2 acceleration_robot;          ///< m/s², x forward, y left, in the robot frame
  Vec2 acceleration_field;          ///< m/s², in the field frame
  double angular_acceleration = 0.0;  ///< rad/s², counter-clockwise
  OdometryFault faults = OdometryFault::none;  ///< why this tick's reading was rejected, if it was
  std::uint32_t consecutive_rejections = 0;    ///< rejected ticks in a row, ending with this one

  /** True when the tick's reading was integrated. */
  constexpr bool accepted() const noexcept { return faults == OdometryFault::none; }
  constexpr bool operator==(const OdometryOutput&) const = default;
};

}  // namespace tread
