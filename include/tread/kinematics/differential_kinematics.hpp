#pragma once
/**
 * @file
 * Differential-drive kinematics: chassis speeds (v, ω) <-> left/right wheel speeds, and
 * desaturation of wheel speeds to a motor's top speed.
 *
 * With track width w (distance between the left and right wheel contacts):
 *
 *     left  = v - ω w/2          v = (left + right) / 2
 *     right = v + ω w/2          ω = (right - left) / w
 *
 * The same maps turn chassis accelerations into wheel accelerations.
 */

namespace tread {

/** Chassis velocity in the robot frame. */
struct ChassisSpeeds {
  double v = 0.0;      ///< forward velocity, m/s
  double omega = 0.0;  ///< angular velocity, rad/s, counter-clockwise positive
  constexpr bool operator==(const ChassisSpeeds&) const = default;
};

/** Left and right wheel (side) speeds. */
struct WheelSpeeds {
  double left = 0.0;   ///< m/s, forward positive
  double right = 0.0;  ///< m/s, forward positive
  constexpr bool operator==(const WheelSpeeds&) const = default;
};

/**
 * The kinematics of a differential (tank, skid-steer) drive with a fixed track width.
 *
 * For a skid-steer drive use the effective track width (measured by spinning in place), which is
 * wider than the wheel spacing because the wheels scrub.
 * @code
 * tread::DifferentialKinematics drive{0.3};
 * tread::WheelSpeeds wheels = drive.to_wheel_speeds(1.0, 2.0);  // {0.7, 1.3}
 * wheels = tread::DifferentialKinematics::desaturate(wheels, 1.2);  // {0.646, 1.2}, same arc
 * @endcode
 */
class DifferentialKinematics {
 public:
  /**
   * @param track_width meters, in [0.01, 10].
   * @throws InvalidArgument "track_width must be finite and in [0.01, 10], got 0".
   */
  explicit DifferentialKinematics(double track_width);

  /** Wheel speeds for a chassis speed (m/s, rad/s -> m/s). NaN propagates; see desaturate(). */
  WheelSpeeds to_wheel_speeds(const ChassisSpeeds& chassis) const noexcept;
  /** Wheel speeds for v (m/s) and omega (rad/s). */
  WheelSpeeds to_wheel_speeds(double v, double omega) const noexcept { return to_wheel_speeds({v, omega}); }
  /** Chassis speed for wheel speeds (m/s -> m/s, rad/s). */
  ChassisSpeeds to_chassis_speeds(const WheelSpeeds& wheels) const noexcept;
  /** Chassis speed for left and right wheel speeds, m/s. */
  ChassisSpeeds to_chassis_speeds(double left, double right) const noexcept {
    return to_chassis_speeds(WheelSpeeds{left, right});
  }

  /**
   * Scales both wheels by the same factor so that neither exceeds max_wheel_speed. The ratio of
   * the wheels, and so the curvature ω/v of the arc, is kept: the robot drives the same arc,
   * slower. This is the right choice while following a path.
   * @param wheels m/s.  @param max_wheel_speed m/s, > 0 (inf: no limit).
   * @return m/s with max(|left|, |right|) <= max_wheel_speed; {0, 0} when an input is NaN or
   *   infinite (wheels) or max_wheel_speed is not > 0, so nothing non-finite reaches a motor.
   */
  static WheelSpeeds desaturate(const WheelSpeeds& wheels, double max_wheel_speed) noexcept;

  /**
   * Desaturates giving priority to the angular velocity: the turning part (right - left)/2 is
   * kept and the forward part is cut until both wheels fit; only if turning alone exceeds
   * max_wheel_speed is it cut too (to a turn in place at full speed). The curvature changes (the
   * arc gets tighter); use it where heading matters more than the path (turn-to-heading,
   * correcting a large heading error). Same input and output rules as desaturate().
   */
  static WheelSpeeds desaturate_angular_priority(const WheelSpeeds& wheels,
                                                 double max_wheel_speed) noexcept;

  double track_width() const noexcept { return track_width_; }  ///< meters

 private:
  double track_width_;
};

}  // namespace tread
