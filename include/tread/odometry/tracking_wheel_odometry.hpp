#pragma once
/**
 * @file
 * Odometry from unpowered tracking wheels (and optionally an IMU), as VEX teams build it.
 */
#include <optional>

#include "tread/geometry/pose2.hpp"
#include "tread/odometry/odometry_core.hpp"
#include "tread/odometry/odometry_output.hpp"

namespace tread {

/**
 * Where the tracking wheels sit, and the plausibility and filter settings; validated when the
 * odometry is built.
 *
 * Offsets are measured from the tracking center (the point whose pose is reported; usually the
 * center of rotation of the drive). A parallel wheel rolls forward; its offset is lateral, left
 * positive. A perpendicular wheel rolls sideways (positive when the robot moves left); its offset
 * is longitudinal, forward positive.
 *
 * Supported layouts:
 * - two parallel wheels (+ one perpendicular): heading from the parallel pair (eq. 3), or from an
 *   IMU whenever update() gets one;
 * - one parallel wheel + IMU (+ one perpendicular): every update() needs an IMU heading;
 * - with no perpendicular wheel the robot is assumed not to slip sideways (eq. 5).
 *
 * @code
 * // Left and right wheels 12 cm either side, a sideways wheel 5 cm behind the center:
 * tread::TrackingWheelConfig two_wheels{
 *     .parallel_offset = 0.12, .second_parallel_offset = -0.12, .perpendicular_offset = -0.05};
 * // One centered wheel plus an IMU, sideways wheel 8 cm ahead:
 * tread::TrackingWheelConfig with_imu{.parallel_offset = 0.0, .perpendicular_offset = 0.08};
 * @endcode
 */
struct TrackingWheelConfig {
  /** Lateral offset of the (first) parallel wheel, m, left positive, in [-10, 10]. */
  double parallel_offset = 0.0;
  /**
   * Lateral offset of a second parallel wheel, m, left positive, in [-10, 10] and at least 0.01 m from parallel_offset;
   * nullopt when there is one parallel wheel and the heading comes from an IMU.
   */
  std::optional<double> second_parallel_offset = std::nullopt;
  /** Longitudinal offset of the perpendicular wheel, m, forward positive, in [-10, 10], or nullopt. */
  std::optional<double> perpendicular_offset = std::nullopt;
  /** Largest plausible travel of one wheel in one tick, m (in [1e-6, 1e6]; inf disables the check). */
  double max_wheel_step = 0.5;
  /** Largest plausible rotation in one tick, rad (in [1e-6, 2π]; inf disables the check). */
  double max_heading_step = 1.0;
  /** Time constant of the low-pass filter on the velocity estimates, s (in [0, 1e6]; 0 = raw). */
  double velocity_time_constant = 0.02;
  /** Time constant of the low-pass filter on the acceleration estimates, s (in [0, 1e6]). */
  double acceleration_time_constant = 0.05;
};

/** One tick of tracking-wheel sensor readings. Readings of wheels the config lacks are ignored. */
struct TrackingWheelReading {
  double parallel = 0.0;         ///< m, cumulative, forward positive (first parallel wheel)
  double second_parallel = 0.0;  ///< m, cumulative, forward positive
  double perpendicular = 0.0;    ///< m, cumulative, positive to the left
  std::optional<double> heading = std::nullopt;  ///< IMU heading, rad, counter-clockwise, any range
};

/**
 * Pose from tracking wheels: each tick the wheel travels give the body-frame step exactly
 * (docs/derivations/odometry.md, eq. 1-5), which is integrated along its arc with the SE(2)
 * exponential (eq. 7-8). Heading, reference and rejection rules are those of EncoderOdometry:
 * an IMU heading, when given, is the heading source, relative to the reading at reset (the first
 * one received, if none was given; with a single parallel wheel that tick's rotation is taken as
 * zero); bad readings are rejected, held and reported in OdometryOutput::faults, and a tick that
 * needs an IMU heading and has none reports OdometryFault::missing_heading.
 *
 * @code
 * tread::TrackingWheelOdometry odometry(
 *     {.parallel_offset = 0.0, .perpendicular_offset = -0.05}, tread::Pose2{0.0, 0.0, 0.0});
 * // every 10 ms:
 * auto out = odometry.update({.parallel = vertical_m, .perpendicular = horizontal_m,
 *                             .heading = imu_rad}, 0.01);
 * @endcode
 */
class TrackingWheelOdometry {
 public:
  /**
   * @param config validated layout and settings.
   * @param pose starting field pose of the tracking center (finite).
   * @param reading the wheel (and IMU) readings at pose (finite where used).
   * @throws InvalidArgument "parallel_offset must be finite, got nan",
   *         "second_parallel_offset must be finite and != parallel_offset (0.1), got 0.1",
   *         "perpendicular_offset must be finite, got inf", the tuning messages (see
   *         EncoderOdometryConfig), "pose.x must be finite, got nan",
   *         "reading.parallel must be finite, got nan" (and the other readings).
   */
  explicit TrackingWheelOdometry(const TrackingWheelConfig& config, const Pose2& pose = {},
                                 const TrackingWheelReading& reading = {});

  /**
   * Integrates one tick of readings.
   * @param reading cumulative wheel distances (m) and optional IMU heading (rad).
   * @param dt time since the previous tick, s, kMinDt to kMaxDt (1e-6 to 1; else the tick is
   *        rejected as OdometryFault::invalid_dt).
   * @return the new state; faults says whether and why the reading was rejected.
   */
  OdometryOutput update(const TrackingWheelReading& reading, double dt) noexcept;

  /** As EncoderOdometry::set_pose. @return false (nothing changes) if pose is not finite. */
  bool set_pose(const Pose2& pose) noexcept;
  /** Starts over at pose at rest, keeping the last good readings as the reference. */
  bool reset(const Pose2& pose) noexcept;
  /**
   * Starts over at pose at rest with new reference readings; a reading without heading forgets
   * the IMU reference. @return false (nothing changes) if a used value is not finite.
   */
  bool reset(const Pose2& pose, const TrackingWheelReading& reading) noexcept;

  /** The last tick's output (or the reset state). */
  const OdometryOutput& output() const noexcept { return core_.output(); }
  /** The current pose estimate. */
  const Pose2& pose() const noexcept { return core_.output().pose; }
  /** The validated settings. */
  const TrackingWheelConfig& config() const noexcept { return config_; }
  /** True when the layout can measure the heading without an IMU (two parallel wheels). */
  bool has_wheel_heading() const noexcept { return config_.second_parallel_offset.has_value(); }

 private:
  bool readings_finite(const TrackingWheelReading& reading) const noexcept;

  TrackingWheelConfig config_;
  detail::OdometryCore core_;
  TrackingWheelReading last_;  // last good wheel readings, m (heading unused)
};

}  // namespace tread
