#include "tread/chassis/pose_source.hpp"

#include <cmath>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"

namespace tread {
namespace {

const ChassisReadings& checked(const ChassisReadings& r) {
  require_finite("initial_readings.left_distance", r.left_distance);
  require_finite("initial_readings.right_distance", r.right_distance);
  if (r.heading) require_finite("initial_readings.heading", *r.heading);
  return r;
}

const ChassisReadings& checked_wheels(const ChassisReadings& r) {
  require_finite("initial_readings.tracking_wheels.parallel", r.tracking_wheels.parallel);
  require_finite("initial_readings.tracking_wheels.second_parallel", r.tracking_wheels.second_parallel);
  require_finite("initial_readings.tracking_wheels.perpendicular", r.tracking_wheels.perpendicular);
  return checked(r);
}

EncoderReading encoder_reading(const ChassisReadings& r) noexcept {
  return {.left_distance = r.left_distance, .right_distance = r.right_distance, .heading = r.heading};
}

TrackingWheelReading wheel_reading(const ChassisReadings& r) noexcept {
  return {.parallel = r.tracking_wheels.parallel,
          .second_parallel = r.tracking_wheels.second_parallel,
          .perpendicular = r.tracking_wheels.perpendicular,
          .heading = r.heading};
}

}  // namespace

EncoderPoseSource::EncoderPoseSource(const EncoderOdometryConfig& config, const Pose2& pose,
                                     const ChassisReadings& readings)
    : odometry_(config, pose, checked(readings).left_distance, readings.right_distance, readings.heading) {
  restart_reference(odometry_.output().pose, readings.left_distance, readings.right_distance, readings.heading);
}

const OdometryOutput& EncoderPoseSource::update(const ChassisReadings& readings, double dt) noexcept {
  odometry_.update(readings.left_distance, readings.right_distance, dt, readings.heading);
  if (odometry_.output().accepted()) {
    last_left_ = readings.left_distance;
    last_right_ = readings.right_distance;
    if (readings.heading) last_imu_ = readings.heading;
    average_heading_at_rest(readings);
  }
  return odometry_.output();
}

bool EncoderPoseSource::set_pose(const Pose2& pose) noexcept {
  if (!odometry_.set_pose(pose)) return false;
  restart_reference(odometry_.output().pose, last_left_, last_right_, last_imu_);
  return true;
}

void EncoderPoseSource::restart_reference(const Pose2& pose, double left, double right,
                                          std::optional<double> imu) noexcept {
  rest_pose_ = pose;
  rest_left_ = last_left_ = left;
  rest_right_ = last_right_ = right;
  rest_imu_ = last_imu_ = (imu && std::isfinite(*imu)) ? imu : std::nullopt;
  imu_sum_ = 0.0;
  imu_count_ = rest_imu_ ? 1.0 : 0.0;
  at_rest_ = true;
}

void EncoderPoseSource::average_heading_at_rest(const ChassisReadings& readings) noexcept {
  if (!at_rest_) return;
  // Any encoder movement ends the averaging for good: from then on the odometry keeps the
  // reference it has, as it would have kept the first reading's.
  if (readings.left_distance != rest_left_ || readings.right_distance != rest_right_) {
    at_rest_ = false;
    return;
  }
  if (!readings.heading || !rest_imu_) return;
  // At rest the true heading is rest_pose_.heading on every reading, so their mean is a better
  // reference than any one of them: the noise of the reference falls as 1/sqrt(n).
  const double relative = angle_difference(*readings.heading, *rest_imu_);
  imu_sum_ += relative;
  imu_count_ += 1.0;
  const Pose2 here = odometry_.output().pose;
  odometry_.set_pose({here.x, here.y, wrap_angle(rest_pose_.heading + relative - imu_sum_ / imu_count_)});
}

EstimatorPoseSource::EstimatorPoseSource(const EncoderOdometryConfig& odometry, const PoseEstimatorConfig& config,
                                         const Pose2& pose, const ChassisReadings& readings)
    : estimator_(odometry, config, pose, encoder_reading(checked(readings))) {
  refresh();
}

EstimatorPoseSource::EstimatorPoseSource(const TrackingWheelConfig& odometry, const PoseEstimatorConfig& config,
                                         const Pose2& pose, const ChassisReadings& readings)
    : estimator_(odometry, config, pose, wheel_reading(checked_wheels(readings))) {
  refresh();
}

const OdometryOutput& EstimatorPoseSource::update(const ChassisReadings& readings, double dt) noexcept {
  if (estimator_.uses_tracking_wheels()) {
    (void)estimator_.update(wheel_reading(readings), dt);
  } else {
    (void)estimator_.update(encoder_reading(readings), dt);
  }
  refresh();
  return output_;
}

bool EstimatorPoseSource::set_pose(const Pose2& pose) noexcept {
  if (!estimator_.reset(pose)) return false;
  refresh();
  return true;
}

std::optional<MeasurementFault> EstimatorPoseSource::add_measurement(const Pose2& pose, double timestamp,
                                                                     const PoseStdDevs& std_devs) noexcept {
  const MeasurementFault fault = estimator_.add_measurement(pose, timestamp, std_devs);
  refresh();
  return fault;
}

// The odometry's output (speeds, accelerations, faults) around the fused pose: the field-frame
// values are the robot-frame ones rotated by the fused heading.
void EstimatorPoseSource::refresh() noexcept {
  output_ = estimator_.odometry_output();
  const PoseEstimate& fused = estimator_.estimate();
  output_.pose = fused.pose;
  output_.velocity_field = output_.velocity_robot.rotated(fused.pose.heading);
  output_.acceleration_field = output_.acceleration_robot.rotated(fused.pose.heading);
}

}  // namespace tread
