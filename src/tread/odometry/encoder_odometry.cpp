#include "tread/odometry/encoder_odometry.hpp"

#include <cmath>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {
namespace {

detail::OdometryTuning tuning_of(const EncoderOdometryConfig& config) {
  return {config.max_wheel_step, config.max_heading_step, config.velocity_time_constant,
          config.acceleration_time_constant};
}

const EncoderOdometryConfig& validated(const EncoderOdometryConfig& config) {
  require_range("track_width", config.track_width, range::kTrackWidth);
  detail::validate_tuning(tuning_of(config));
  return config;
}

bool finite_pose(const Pose2& pose) noexcept {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.heading);
}

}  // namespace

EncoderOdometry::EncoderOdometry(const EncoderOdometryConfig& config, const Pose2& pose,
                                 double left_distance, double right_distance,
                                 std::optional<double> heading)
    : config_(validated(config)),
      core_(tuning_of(config_), pose, heading),
      left_(left_distance),
      right_(right_distance) {
  detail::validate_pose(pose);
  require_finite("left_distance", left_distance);
  require_finite("right_distance", right_distance);
  if (heading) require_finite("heading", *heading);
}

OdometryOutput EncoderOdometry::update(double left_distance, double right_distance, double dt,
                                       std::optional<double> heading) noexcept {
  OdometryFault faults = detail::OdometryCore::check_dt(dt);
  double dtheta = 0.0;
  double forward = 0.0;
  OdometryFault reading_faults = detail::OdometryCore::check_reading(left_distance) |
                                detail::OdometryCore::check_reading(right_distance);
  if (heading) reading_faults |= detail::OdometryCore::check_reading(*heading);
  if (reading_faults != OdometryFault::none) {
    faults |= reading_faults;
  } else {
    const double dl = left_distance - left_;
    const double dr = right_distance - right_;
    const double wheel_limit = core_.wheel_step_limit();
    if (std::abs(dl) > wheel_limit || std::abs(dr) > wheel_limit) faults |= OdometryFault::jump;
    forward = 0.5 * (dl + dr);                   // odometry.md, eq. 6
    dtheta = (dr - dl) / config_.track_width;  // eq. 6; replaced by the IMU's rotation (eq. 10)
    if (heading) dtheta = core_.imu_rotation(*heading).value_or(dtheta);
    if (std::abs(dtheta) > core_.heading_step_limit()) faults |= OdometryFault::jump;
  }
  if (faults != OdometryFault::none) return core_.reject(faults, dt);
  const OdometryOutput out = core_.accept(Twist2{forward, 0.0, dtheta}, heading, dt);
  if (out.accepted()) {
    left_ = left_distance;
    right_ = right_distance;
  }
  return out;
}

bool EncoderOdometry::set_pose(const Pose2& pose) noexcept {
  if (!finite_pose(pose)) return false;
  core_.set_pose(pose);
  return true;
}

bool EncoderOdometry::reset(const Pose2& pose) noexcept {
  if (!finite_pose(pose)) return false;
  core_.reset(pose, false, std::nullopt);
  return true;
}

bool EncoderOdometry::reset(const Pose2& pose, double left_distance, double right_distance,
                            std::optional<double> heading) noexcept {
  if (!finite_pose(pose) || !std::isfinite(left_distance) || !std::isfinite(right_distance) ||
      (heading && !std::isfinite(*heading))) {
    return false;
  }
  core_.reset(pose, true, heading);
  left_ = left_distance;
  right_ = right_distance;
  return true;
}

}  // namespace tread
