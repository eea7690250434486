#pragma once
/** @file Odometry from the drive wheels' encoders, with the heading from them or from an IMU. */
#include <optional>

#include "tread/geometry/pose2.hpp"
#include "tread/odometry/odometry_core.hpp"
#include "tread/odometry/odometry_output.hpp"

namespace tread {

/**
 * Settings of an EncoderOdometry, validated when it is built.
 * @code
 * tread::EncoderOdometryConfig config{.track_width = 0.30, .max_wheel_step = 0.05};
 * @endcode
 */
struct EncoderOdometryConfig {
  /** Distance between the left and right wheel contact lines, m, in [0.01, 10]. */
  double track_width = 0.0;
  /**
   * Largest plausible travel of one wheel in one tick, m (in [1e-6, 1e6]; inf disables the check). A
   * reading that moves further is rejected as OdometryFault::jump.
   */
  double max_wheel_step = 0.5;
  /** Largest plausible rotation in one tick, rad (in [1e-6, 2π]; inf disables the check). */
  double max_heading_step = 1.0;
  /** Time constant of the low-pass filter on the velocity estimates, s (in [0, 1e6]; 0 = raw). */
  double velocity_time_constant = 0.02;
  /** Time constant of the low-pass filter on the acceleration estimates, s (in [0, 1e6]). */
  double acceleration_time_constant = 0.05;
};

/**
 * Pose of a differential drive from its cumulative left and right wheel distances, and optionally
 * an IMU heading, integrated exactly along each tick's arc with the SE(2) exponential
 * (docs/derivations/odometry.md, eq. 6-7).
 *
 * The heading comes from the IMU whenever update() is given one, else from the wheels
 * ((right - left) / track_width). IMU readings are used relative to the reading at the last
 * construction or reset, as WPILib's DifferentialDriveOdometry does: heading = pose heading at
 * reset + (reading - reading at reset) (eq. 10). Without a reading at reset, the first IMU reading
 * received becomes the reference (that tick's rotation comes from the wheels).
 *
 * A reading that is not finite or beyond kMaxReading (1e9 m or rad, tread/tick.hpp), or moves a
 * wheel more than max_wheel_step (turns more than max_heading_step) since the last good reading,
 * is rejected: the estimate is held, the fault is reported, and the next good reading integrates
 * relative to the last good one. The limits grow by one step per rejected tick, so a robot still
 * moving is picked up again; the heading limit stops at a quarter turn
 * (OdometryCore::kMaxHeadingGap) or max_heading_step if larger, so a heading that flipped during
 * an outage is never integrated. If readings keep being rejected (an encoder was re-zeroed), call
 * reset() with the new readings.
 *
 * @code
 * tread::EncoderOdometry odometry({.track_width = 0.30}, tread::Pose2{0.5, 1.0, 0.0});
 * // every 10 ms:
 * tread::OdometryOutput out = odometry.update(left_m, right_m, 0.01, imu_heading_rad);
 * if (!out.accepted()) log_fault(out.faults);
 * @endcode
 */
class EncoderOdometry {
 public:
  /**
   * @param config validated settings.
   * @param pose starting field pose (finite).
   * @param left_distance left wheel's cumulative distance at pose, m (finite).
   * @param right_distance right wheel's cumulative distance at pose, m (finite).
   * @param heading the IMU reading at pose, rad (finite), if an IMU is used and already known.
   * @throws InvalidArgument "track_width must be finite and > 0, got 0", the tuning messages
   *         (see EncoderOdometryConfig), "pose.x must be finite, got nan",
   *         "left_distance must be finite, got inf", "heading must be finite, got nan".
   */
  explicit EncoderOdometry(const EncoderOdometryConfig& config, const Pose2& pose = {},
                           double left_distance = 0.0, double right_distance = 0.0,
                           std::optional<double> heading = std::nullopt);

  /**
   * Integrates one tick of readings.
   * @param left_distance left wheel's cumulative distance, m, forward positive.
   * @param right_distance right wheel's cumulative distance, m, forward positive.
   * @param dt time since the previous tick, s, kMinDt to kMaxDt (1e-6 to 1; else the tick is
   *        rejected as OdometryFault::invalid_dt).
   * @param heading IMU heading, rad, counter-clockwise, any range; nullopt = from the wheels.
   * @return the new state; faults says whether and why the reading was rejected.
   */
  OdometryOutput update(double left_distance, double right_distance, double dt,
                        std::optional<double> heading = std::nullopt) noexcept;

  /**
   * Moves the estimate to pose (e.g. a vision fix), keeping wheel and IMU references and the
   * motion estimates; later IMU readings continue from pose's heading.
   * @return false (and nothing changes) if pose is not finite.
   */
  bool set_pose(const Pose2& pose) noexcept;

  /**
   * Starts over at pose at rest, keeping the last good wheel readings as the reference.
   * @return false (and nothing changes) if pose is not finite.
   */
  bool reset(const Pose2& pose) noexcept;

  /**
   * Starts over at pose at rest with new reference readings (e.g. after re-zeroing encoders).
   * @param heading the IMU reading at pose, rad; nullopt forgets the IMU reference.
   * @return false (and nothing changes) if any argument is not finite.
   */
  bool reset(const Pose2& pose, double left_distance, double right_distance,
             std::optional<double> heading = std::nullopt) noexcept;

  /** The last tick's output (or the reset state). */
  const OdometryOutput& output() const noexcept { return core_.output(); }
  /** The current pose estimate. */
  const Pose2& pose() const noexcept { return core_.output().pose; }
  /** The validated settings. */
  const EncoderOdometryConfig& config() const noexcept { return config_; }

 private:
  EncoderOdometryConfig config_;
  detail::OdometryCore core_;
  double left_ = 0.0;   // m, last good reading
  double right_ = 0.0;  // m, last good reading
};

}  // namespace tread
