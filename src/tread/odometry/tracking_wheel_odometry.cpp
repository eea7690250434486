#include "tread/odometry/tracking_wheel_odometry.hpp"

#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {
namespace {

detail::OdometryTuning tuning_of(const TrackingWheelConfig& config) {
  return {config.max_wheel_step, config.max_heading_step, config.velocity_time_constant,
          config.acceleration_time_constant};
}

const TrackingWheelConfig& validated(const TrackingWheelConfig& config) {
  require_range("parallel_offset", config.parallel_offset, range::kOffset);
  if (config.second_parallel_offset) {
    const double second = *config.second_parallel_offset;
    // Equal offsets leave the rotation unobservable (eq. 3 divides by their difference), and
    // nearly equal ones turn a millimetre of wheel noise into turns of heading.
    require_range("second_parallel_offset", second, range::kOffset);
    // The slack lets 0.12 and 0.11 (0.00999... apart in binary) through.
    if (!(std::abs(second - config.parallel_offset) >= range::kMinWheelSpacing * (1.0 - 1e-9))) {
      throw_invalid("second_parallel_offset",
                    "at least " + format_number(range::kMinWheelSpacing) + " m from parallel_offset (" +
                        format_number(config.parallel_offset) + ")",
                    second);
    }
  }
  if (config.perpendicular_offset) {
    require_range("perpendicular_offset", *config.perpendicular_offset, range::kOffset);
  }
  detail::validate_tuning(tuning_of(config));
  return config;
}

bool finite_pose(const Pose2& pose) noexcept {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.heading);
}

}  // namespace

TrackingWheelOdometry::TrackingWheelOdometry(const TrackingWheelConfig& config, const Pose2& pose,
                                             const TrackingWheelReading& reading)
    : config_(validated(config)), core_(tuning_of(config_), pose, reading.heading), last_(reading) {
  detail::validate_pose(pose);
  require_finite("reading.parallel", reading.parallel);
  if (config_.second_parallel_offset) {
    require_finite("reading.second_parallel", reading.second_parallel);
  }
  if (config_.perpendicular_offset) require_finite("reading.perpendicular", reading.perpendicular);
  if (reading.heading) require_finite("reading.heading", *reading.heading);
}

bool TrackingWheelOdometry::readings_finite(const TrackingWheelReading& reading) const noexcept {
  return std::isfinite(reading.parallel) &&
         (!config_.second_parallel_offset || std::isfinite(reading.second_parallel)) &&
         (!config_.perpendicular_offset || std::isfinite(reading.perpendicular)) &&
         (!reading.heading || std::isfinite(*reading.heading));
}

OdometryOutput TrackingWheelOdometry::update(const TrackingWheelReading& reading,
                                             double dt) noexcept {
  OdometryFault faults = detail::OdometryCore::check_dt(dt);
  Twist2 step;
  OdometryFault reading_faults = detail::OdometryCore::check_reading(reading.parallel);
  if (config_.second_parallel_offset) {
    reading_faults |= detail::OdometryCore::check_reading(reading.second_parallel);
  }
  if (config_.perpendicular_offset) {
    reading_faults |= detail::OdometryCore::check_reading(reading.perpendicular);
  }
  if (reading.heading) reading_faults |= detail::OdometryCore::check_reading(*reading.heading);
  if (reading_faults != OdometryFault::none) {
    faults |= reading_faults;
  } else {
    const double o1 = config_.parallel_offset;
    const double d1 = reading.parallel - last_.parallel;
    const double d2 =
        config_.second_parallel_offset ? reading.second_parallel - last_.second_parallel : 0.0;
    const double p =
        config_.perpendicular_offset ? reading.perpendicular - last_.perpendicular : 0.0;
    const double wheel_limit = core_.wheel_step_limit();
    if (std::abs(d1) > wheel_limit || std::abs(d2) > wheel_limit || std::abs(p) > wheel_limit) {
      faults |= OdometryFault::jump;
    }

    std::optional<double> wheel_rotation;
    if (config_.second_parallel_offset) {
      wheel_rotation = (d2 - d1) / (o1 - *config_.second_parallel_offset);  // odometry.md, eq. 3
    }
    std::optional<double> rotation = wheel_rotation;
    if (reading.heading) {
      // eq. 10; the tick that first sees the IMU takes the wheels' rotation (0 without a pair).
      rotation = core_.imu_rotation(*reading.heading);
      if (!rotation) rotation = wheel_rotation.value_or(0.0);
    }
    if (!rotation) {
      faults |= OdometryFault::missing_heading;
    } else {
      const double r = *rotation;
      if (std::abs(r) > core_.heading_step_limit()) faults |= OdometryFault::jump;
      // eq. 4: each parallel wheel's travel plus the part the rotation took away from it.
      step.dx = d1 + o1 * r;
      if (config_.second_parallel_offset) {
        step.dx = 0.5 * (step.dx + d2 + *config_.second_parallel_offset * r);
      }
      // eq. 5: the perpendicular wheel's travel minus the part the rotation swept it; no wheel
      // means no sideways slip.
      step.dy = config_.perpendicular_offset ? p - *config_.perpendicular_offset * r : 0.0;
      step.dtheta = r;
    }
  }
  if (faults != OdometryFault::none) return core_.reject(faults, dt);
  const OdometryOutput out = core_.accept(step, reading.heading, dt);
  if (out.accepted()) {
    last_.parallel = reading.parallel;
    last_.second_parallel = reading.second_parallel;
    last_.perpendicular = reading.perpendicular;
  }
  return out;
}

bool TrackingWheelOdometry::set_pose(const Pose2& pose) noexcept {
  if (!finite_pose(pose)) return false;
  core_.set_pose(pose);
  return true;
}

bool TrackingWheelOdometry::reset(const Pose2& pose) noexcept {
  if (!finite_pose(pose)) return false;
  core_.reset(pose, false, std::nullopt);
  return true;
}

bool TrackingWheelOdometry::reset(const Pose2& pose, const TrackingWheelReading& reading) noexcept {
  if (!finite_pose(pose) || !readings_finite(reading)) return false;
  core_.reset(pose, true, reading.heading);
  last_.parallel = reading.parallel;
  last_.second_parallel = reading.second_parallel;
  last_.perpendicular = reading.perpendicular;
  return true;
}

}  // namespace tread
