#pragma once
/**
 * @file
 * PoseSource: where the Chassis gets its pose estimate each tick. tread's encoder odometry
 * (EncoderPoseSource) is the default; EstimatorPoseSource fuses drive encoders or tracking wheels
 * and the IMU with GPS or vision fixes and their latency (PoseEstimator), the fixes given through
 * Chassis::add_pose_measurement beside the tick. Any other source implements the same calls.
 */
#include <optional>

#include "tread/geometry/pose2.hpp"
#include "tread/odometry/encoder_odometry.hpp"
#include "tread/odometry/odometry_output.hpp"
#include "tread/odometry/pose_estimator.hpp"
#include "tread/odometry/tracking_wheel_odometry.hpp"

namespace tread {

/** Cumulative tracking-wheel travels, m (as TrackingWheelReading, whose heading is the readings' own). */
struct TrackingWheelDistances {
  double parallel = 0.0;         ///< m, forward positive (first parallel wheel)
  double second_parallel = 0.0;  ///< m, forward positive
  double perpendicular = 0.0;    ///< m, positive to the left
};

/**
 * One tick of the Chassis's sensor readings: drive encoders, IMU, wheel speeds (the fields of a
 * FollowerReadings, in its order) and, for a tracking-wheel pose source, the tracking wheels.
 */
struct ChassisReadings {
  double left_distance = 0.0;   ///< m, cumulative left wheel travel, forward positive
  double right_distance = 0.0;  ///< m, cumulative right wheel travel
  /** rad, IMU heading (counter-clockwise, any range); nullopt: heading from the wheels. */
  std::optional<double> heading = std::nullopt;
  /** m/s, measured left wheel speed (a smart motor's velocity); nullopt: from the encoders. */
  std::optional<double> left_velocity = std::nullopt;
  std::optional<double> right_velocity = std::nullopt;  ///< m/s, see left_velocity
  /** Read only by a tracking-wheel pose source (EstimatorPoseSource on a TrackingWheelConfig). */
  TrackingWheelDistances tracking_wheels = {};
};

/**
 * A per-tick pose estimate from the chassis's readings. update() must be noexcept, allocate
 * nothing and reject (not integrate) a bad reading, flagging it in the output's faults and
 * counting consecutive_rejections, as the odometry classes do.
 */
class PoseSource {
 public:
  virtual ~PoseSource() = default;
  /** One tick: integrates readings over dt (s). @return the estimate after it. */
  virtual const OdometryOutput& update(const ChassisReadings& readings, double dt) noexcept = 0;
  /** Moves the estimate to pose (a reset at the start of a routine, a field fix). @return false if not finite. */
  virtual bool set_pose(const Pose2& pose) noexcept = 0;
  /** The last estimate. */
  virtual const OdometryOutput& output() const noexcept = 0;
  /**
   * Fuses an absolute pose measurement (GPS, vision) taken at timestamp (s on the source's clock,
   * the sum of the accepted dt, which is the Chassis's ChassisRecord::time).
   * @return nullopt when this source fuses no measurements (the default, encoder odometry), else
   *         MeasurementFault::none when applied or why it was rejected (nothing changed).
   */
  virtual std::optional<MeasurementFault> add_measurement(const Pose2& pose, double timestamp,
                                                          const PoseStdDevs& std_devs) noexcept {
    (void)pose, (void)timestamp, (void)std_devs;
    return std::nullopt;
  }

 protected:
  PoseSource() = default;
  PoseSource(const PoseSource&) = default;
  PoseSource& operator=(const PoseSource&) = default;
};

/**
 * EncoderOdometry as a PoseSource: the drive encoders, and the IMU heading when the readings carry
 * one. Until the encoders first move (the robot waiting at its start pose, or at the pose last
 * given to set_pose), the IMU's reference is the mean of its readings there rather than the one
 * reading at construction: a single reading's noise would otherwise offset every heading after it
 * (docs/routines.md, "The chassis").
 * @code
 * auto odometry = std::make_unique<tread::EncoderPoseSource>(
 *     tread::EncoderOdometryConfig{.track_width = 0.30}, start_pose, first_readings);
 * @endcode
 */
class EncoderPoseSource final : public PoseSource {
 public:
  /**
   * @param config the odometry's settings. @param pose where the robot starts (finite).
   * @param readings the readings there (the encoder and IMU references).
   * @throws InvalidArgument naming the field.
   */
  EncoderPoseSource(const EncoderOdometryConfig& config, const Pose2& pose, const ChassisReadings& readings);
  const OdometryOutput& update(const ChassisReadings& readings, double dt) noexcept override;
  bool set_pose(const Pose2& pose) noexcept override;
  const OdometryOutput& output() const noexcept override { return odometry_.output(); }
  const EncoderOdometry& odometry() const noexcept { return odometry_; }

 private:
  /** While at rest since the reference: the heading from the mean IMU reading there. */
  void average_heading_at_rest(const ChassisReadings& readings) noexcept;
  void restart_reference(const Pose2& pose, double left, double right, std::optional<double> imu) noexcept;

  EncoderOdometry odometry_;
  Pose2 rest_pose_;                 // the pose the robot waits at (start, or the last set_pose)
  double rest_left_ = 0.0;          // m, the encoder readings there
  double rest_right_ = 0.0;
  std::optional<double> rest_imu_;  // rad, the first IMU reading there
  double imu_sum_ = 0.0;            // rad, the sum of the readings there, relative to rest_imu_
  double imu_count_ = 0.0;
  bool at_rest_ = true;             // the encoders have not moved since the reference
  double last_left_ = 0.0, last_right_ = 0.0;
  std::optional<double> last_imu_;
};

/**
 * A PoseEstimator as a PoseSource: drive encoders (+ IMU) or tracking wheels (+ IMU) as the
 * odometry, fused with the absolute measurements given to add_measurement() (a VEX GPS sensor,
 * vision) with their latency and standard deviations. The output is the odometry's, with the
 * fused pose and the field velocity and acceleration rotated by the fused heading.
 * @code
 * auto source = std::make_unique<tread::EstimatorPoseSource>(
 *     tread::TrackingWheelConfig{.parallel_offset = 0.0, .perpendicular_offset = -0.05},
 *     tread::PoseEstimatorConfig{}, start_pose, first_readings);
 * tread::Chassis chassis(config, std::move(source), first_readings);
 * // beside the tick, when the GPS has a reading 40 ms old:
 * chassis.add_pose_measurement(gps_pose, chassis.last().time - 0.04, {0.02, 0.02, 0.03});
 * @endcode
 */
class EstimatorPoseSource final : public PoseSource {
 public:
  /**
   * On the drive encoders (readings.left_distance, right_distance, heading).
   * @throws InvalidArgument naming the field (PoseEstimator's messages, "initial_readings.*").
   */
  EstimatorPoseSource(const EncoderOdometryConfig& odometry, const PoseEstimatorConfig& config, const Pose2& pose,
                      const ChassisReadings& readings);
  /** On tracking wheels (readings.tracking_wheels and heading). @throws InvalidArgument naming the field. */
  EstimatorPoseSource(const TrackingWheelConfig& odometry, const PoseEstimatorConfig& config, const Pose2& pose,
                      const ChassisReadings& readings);
  const OdometryOutput& update(const ChassisReadings& readings, double dt) noexcept override;
  /** Restarts the estimator at pose (its history and applied measurements forgotten). */
  bool set_pose(const Pose2& pose) noexcept override;
  const OdometryOutput& output() const noexcept override { return output_; }
  std::optional<MeasurementFault> add_measurement(const Pose2& pose, double timestamp,
                                                  const PoseStdDevs& std_devs) noexcept override;
  /** The estimator (its clock, history, counts of applied and rejected measurements). */
  const PoseEstimator& estimator() const noexcept { return estimator_; }

 private:
  void refresh() noexcept;

  PoseEstimator estimator_;
  OdometryOutput output_;
};

}  // namespace tread
