#pragma once
/**
 * @file
 * The part every odometry shares: the pose, the IMU heading reference, the reading guard (held
 * estimate, rejection count, time since the last good reading) and the velocity and acceleration
 * filters. EncoderOdometry and TrackingWheelOdometry turn their wheel readings into a body-frame
 * step and hand it here. Not meant to be used directly.
 */
#include <cstdint>
#include <optional>

#include "tread/geometry/pose2.hpp"
#include "tread/odometry/odometry_output.hpp"

namespace tread::detail {

/** The plausibility limits and filter settings every odometry config carries. */
struct OdometryTuning {
  double max_wheel_step = 0.0;              ///< m per tick
  double max_heading_step = 0.0;            ///< rad per tick
  double velocity_time_constant = 0.0;      ///< s, 0 = unfiltered
  double acceleration_time_constant = 0.0;  ///< s, 0 = unfiltered
};

/**
 * Validates the tuning fields (the names are the config fields' names).
 * @throws InvalidArgument "max_wheel_step must be > 0 (inf disables the check), got 0", and the
 *         same for max_heading_step; "velocity_time_constant must be finite and >= 0, got -1",
 *         and the same for acceleration_time_constant.
 */
void validate_tuning(const OdometryTuning& tuning);

/**
 * Validates a pose given at construction.
 * @throws InvalidArgument "pose.x must be finite, got nan" (and pose.y, pose.heading).
 */
void validate_pose(const Pose2& pose);

/** Pose, heading reference, reading guard and motion filters shared by the odometry classes. */
class OdometryCore {
 public:
  /**
   * @param tuning validated limits and filter settings.
   * @param pose starting field pose (finite, heading is wrapped).
   * @param imu_heading the IMU reading at this pose (rad), if known; it anchors later readings.
   */
  OdometryCore(const OdometryTuning& tuning, const Pose2& pose,
               std::optional<double> imu_heading) noexcept;

  /** OdometryFault::invalid_dt unless valid_dt(dt) (tread/tick.hpp). */
  static OdometryFault check_dt(double dt) noexcept;

  /**
   * OdometryFault::non_finite for a NaN or infinite reading, out_of_range for a finite one beyond
   * kMaxReading (tread/tick.hpp), none otherwise.
   */
  static OdometryFault check_reading(double value) noexcept;

  /**
   * Largest rotation the heading limit grows to, rad: a quarter turn. A wrapped heading
   * difference near half a turn no longer says which way the robot turned, so a heading that
   * flipped while readings were rejected is never taken as motion, however long the outage.
   */
  static constexpr double kMaxHeadingGap = 1.5707963267948966;

  /** Largest plausible wheel travel since the last good reading, m (grows per rejected tick). */
  double wheel_step_limit() const noexcept;
  /**
   * The largest plausible rotation since the last good reading, rad: max_heading_step per tick
   * since then, but at most max(max_heading_step, kMaxHeadingGap).
   */
  double heading_step_limit() const noexcept;

  /**
   * The rotation since the last accepted tick implied by an IMU reading (eq. 10), or nullopt
   * when no IMU reference is known yet (none at construction or reset, none received since).
   */
  std::optional<double> imu_rotation(double imu_heading) const noexcept;

  /** Holds the estimate and records the faults of a rejected reading. */
  OdometryOutput reject(OdometryFault faults, double dt) noexcept;

  /**
   * Integrates an accepted body-frame step along its arc (eq. 7) and updates the filters. A step
   * that would make the pose non-finite (only possible with the jump checks off) is rejected as
   * OdometryFault::non_finite instead; check the returned output's accepted().
   * @param step body-frame displacement since the last good reading (m, m, rad).
   * @param imu_heading the tick's IMU reading, if any; the heading then follows it exactly and,
   *        the first time, it becomes the reference.
   * @param dt this tick's duration, s (finite, > 0).
   */
  OdometryOutput accept(const Twist2& step, std::optional<double> imu_heading, double dt) noexcept;

  /**
   * Moves the estimate to pose, keeping readings and motion. The IMU reference shifts by the same
   * rotation, so later IMU readings continue from the new heading.
   */
  void set_pose(const Pose2& pose) noexcept;

  /**
   * Starts over at pose at rest: motion estimates and guard are cleared.
   * @param rebase_imu when true imu_heading is the IMU reading at pose (nullopt forgets the
   *        reference); when false the IMU reference shifts as in set_pose().
   */
  void reset(const Pose2& pose, bool rebase_imu, std::optional<double> imu_heading) noexcept;

  /** The output of the last tick (or the reset state). */
  const OdometryOutput& output() const noexcept { return output_; }

 private:
  void update_motion(const Twist2& step, double total_dt) noexcept;

  OdometryTuning tuning_;
  OdometryOutput output_;
  std::optional<double> imu_offset_;  // field heading minus IMU reading, rad (eq. 10)
  Twist2 body_velocity_;              // filtered (vx m/s, vy m/s, ω rad/s)
  Twist2 body_velocity_rate_;         // filtered d/dt of body_velocity_
  double pending_dt_ = 0.0;           // s, rejected ticks since the last good reading
  std::uint32_t ticks_since_good_ = 1;
};

}  // namespace tread::detail
