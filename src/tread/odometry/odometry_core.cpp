#include "tread/odometry/odometry_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/tick.hpp"

namespace tread::detail {
namespace {

// Weight of the new sample in a first-order low-pass with time constant tau over a step of dt:
// the exact response of dy/dt = (u - y)/tau to an input held for dt (odometry.md, eq. 11).
double filter_weight(double time_constant, double dt) noexcept {
  if (time_constant <= 0.0) return 1.0;
  return -std::expm1(-dt / time_constant);
}

bool finite(const Twist2& t) noexcept {
  return std::isfinite(t.dx) && std::isfinite(t.dy) && std::isfinite(t.dtheta);
}

std::uint32_t saturating_increment(std::uint32_t n) noexcept {
  return n == std::numeric_limits<std::uint32_t>::max() ? n : n + 1U;
}

}  // namespace

void validate_tuning(const OdometryTuning& tuning) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  require_range_or("max_wheel_step", tuning.max_wheel_step, range::kLength, kInf, "no check");
  require_range_or("max_heading_step", tuning.max_heading_step, range::kHeadingStep, kInf, "no check");
  require_range("velocity_time_constant", tuning.velocity_time_constant, range::kTime);
  require_range("acceleration_time_constant", tuning.acceleration_time_constant, range::kTime);
}

void validate_pose(const Pose2& pose) {
  require_finite("pose.x", pose.x);
  require_finite("pose.y", pose.y);
  require_finite("pose.heading", pose.heading);
}

OdometryCore::OdometryCore(const OdometryTuning& tuning, const Pose2& pose,
                           std::optional<double> imu_heading) noexcept
    : tuning_(tuning) {
  reset(pose, true, imu_heading);
}

OdometryFault OdometryCore::check_dt(double dt) noexcept {
  return valid_dt(dt) ? OdometryFault::none : OdometryFault::invalid_dt;
}

OdometryFault OdometryCore::check_reading(double value) noexcept {
  if (!std::isfinite(value)) return OdometryFault::non_finite;
  return plausible_reading(value) ? OdometryFault::none : OdometryFault::out_of_range;
}

double OdometryCore::wheel_step_limit() const noexcept {
  return tuning_.max_wheel_step * static_cast<double>(ticks_since_good_);
}

double OdometryCore::heading_step_limit() const noexcept {
  const double cap = std::max(tuning_.max_heading_step, kMaxHeadingGap);
  return std::min(tuning_.max_heading_step * static_cast<double>(ticks_since_good_), cap);
}

std::optional<double> OdometryCore::imu_rotation(double imu_heading) const noexcept {
  if (!imu_offset_) return std::nullopt;
  return angle_difference(imu_heading + *imu_offset_, output_.pose.heading);
}

OdometryOutput OdometryCore::reject(OdometryFault faults, double dt) noexcept {
  output_.faults = faults;
  output_.consecutive_rejections = saturating_increment(output_.consecutive_rejections);
  ticks_since_good_ = saturating_increment(ticks_since_good_);
  // The next good reading spans the rejected ticks too; its velocity divides by all of them.
  if (check_dt(dt) == OdometryFault::none) pending_dt_ += dt;
  return output_;
}

OdometryOutput OdometryCore::accept(const Twist2& step, std::optional<double> imu_heading,
                                    double dt) noexcept {
  Pose2 next = output_.pose.exp(step);  // odometry.md, eq. 7
  // Only reachable with the jump checks off and absurd readings: never report a non-finite pose.
  if (!(std::isfinite(next.x) && std::isfinite(next.y))) {
    return reject(OdometryFault::non_finite, dt);
  }
  if (imu_heading) {
    if (imu_offset_) {
      // The IMU is the heading source: take its heading exactly rather than the sum of wrapped
      // differences, so the estimate cannot drift from it (eq. 10).
      next.heading = wrap_angle(*imu_heading + *imu_offset_);
    } else {
      imu_offset_ = angle_difference(next.heading, *imu_heading);
    }
  }
  output_.pose = next;
  output_.faults = OdometryFault::none;
  output_.consecutive_rejections = 0;
  update_motion(step, pending_dt_ + dt);
  pending_dt_ = 0.0;
  ticks_since_good_ = 1;
  return output_;
}

void OdometryCore::update_motion(const Twist2& step, double total_dt) noexcept {
  // eq. 11: the step's body velocity is constant along its arc; filter it in the robot frame.
  const double wv = filter_weight(tuning_.velocity_time_constant, total_dt);
  const Twist2 raw{step.dx / total_dt, step.dy / total_dt, step.dtheta / total_dt};
  const Twist2 filtered{body_velocity_.dx + wv * (raw.dx - body_velocity_.dx),
                        body_velocity_.dy + wv * (raw.dy - body_velocity_.dy),
                        body_velocity_.dtheta + wv * (raw.dtheta - body_velocity_.dtheta)};
  // eq. 12: finite difference of the filtered velocity, filtered again.
  const double wa = filter_weight(tuning_.acceleration_time_constant, total_dt);
  const Twist2 raw_rate{(filtered.dx - body_velocity_.dx) / total_dt,
                        (filtered.dy - body_velocity_.dy) / total_dt,
                        (filtered.dtheta - body_velocity_.dtheta) / total_dt};
  const Twist2 rate{body_velocity_rate_.dx + wa * (raw_rate.dx - body_velocity_rate_.dx),
                    body_velocity_rate_.dy + wa * (raw_rate.dy - body_velocity_rate_.dy),
                    body_velocity_rate_.dtheta +
                        wa * (raw_rate.dtheta - body_velocity_rate_.dtheta)};
  // A huge step over a tiny dt could overflow: keep the last finite estimate, never report inf.
  if (!finite(filtered) || !finite(rate)) return;
  body_velocity_ = filtered;
  body_velocity_rate_ = rate;

  const double omega = body_velocity_.dtheta;
  output_.velocity_robot = {body_velocity_.dx, body_velocity_.dy};
  output_.angular_velocity = omega;
  // eq. 12: the frame turns with the robot, so d/dt of the robot-frame velocity misses ω × v.
  output_.acceleration_robot = {body_velocity_rate_.dx - omega * body_velocity_.dy,
                                body_velocity_rate_.dy + omega * body_velocity_.dx};
  output_.angular_acceleration = body_velocity_rate_.dtheta;
  // eq. 13
  output_.velocity_field = output_.velocity_robot.rotated(output_.pose.heading);
  output_.acceleration_field = output_.acceleration_robot.rotated(output_.pose.heading);
}

void OdometryCore::set_pose(const Pose2& pose) noexcept {
  const Pose2 target = Pose2::make(pose.x, pose.y, pose.heading);
  if (imu_offset_) {
    imu_offset_ = wrap_angle(*imu_offset_ + angle_difference(target.heading, output_.pose.heading));
  }
  output_.pose = target;
  output_.velocity_field = output_.velocity_robot.rotated(target.heading);
  output_.acceleration_field = output_.acceleration_robot.rotated(target.heading);
}

void OdometryCore::reset(const Pose2& pose, bool rebase_imu,
                         std::optional<double> imu_heading) noexcept {
  const Pose2 target = Pose2::make(pose.x, pose.y, pose.heading);
  if (rebase_imu) {
    imu_offset_.reset();
    if (imu_heading) imu_offset_ = angle_difference(target.heading, *imu_heading);
  } else if (imu_offset_) {
    imu_offset_ = wrap_angle(*imu_offset_ + angle_difference(target.heading, output_.pose.heading));
  }
  output_ = OdometryOutput{};
  output_.pose = target;
  body_velocity_ = {};
  body_velocity_rate_ = {};
  pending_dt_ = 0.0;
  ticks_since_good_ = 1;
}

}  // namespace tread::detail
