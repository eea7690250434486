#include "tread/chassis/chassis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/tick.hpp"

namespace tread {
namespace {

// The drive's sub-config names its own fields; the chassis says where it sits ("drive.").
FollowerConfig normalized_drive(const FollowerConfig& drive) {
  try {
    return drive.normalized();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("drive.") + e.what());
  }
}

const ChassisConfig& validated(const ChassisConfig& config) {
  config.validate();
  return config;
}

// The validated config with the drive's track widths, loop limits and sensing limit filled in.
ChassisConfig normalized(const ChassisConfig& config) {
  ChassisConfig c = validated(config);
  c.drive = normalized_drive(c.drive);
  return c;
}

std::unique_ptr<PoseSource> not_null(std::unique_ptr<PoseSource> source) {
  if (!source) throw_invalid_message("pose_source must not be null");
  return source;
}

double finite_or_zero(double value) noexcept { return std::isfinite(value) ? value : 0.0; }

}  // namespace

void ChassisConfig::validate() const {
  (void)normalized_drive(drive);
  require_range("max_wheel_speed", max_wheel_speed, range::kLimit);
  require_range("max_wheel_acceleration", max_wheel_acceleration, range::kLimit);
  require_range("max_wheel_jerk", max_wheel_jerk, range::kLimit);
  validate_gains(heading_pid, "heading_pid.");
  validate_gains(distance_pid, "distance_pid.");
  require_range("sensor_latency", sensor_latency, Range{0.0, 10.0});
}

MotionContext ChassisConfig::context() const {
  const FollowerConfig normalized = normalized_drive(drive);
  validate();
  return {.track_width = drive.track_width,
          .max_wheel_speed = max_wheel_speed,
          .max_wheel_acceleration = max_wheel_acceleration,
          .max_wheel_jerk = max_wheel_jerk,
          .plan_wheel_acceleration = plan_wheel_acceleration(),
          .heading_pid = heading_pid,
          .distance_pid = distance_pid,
          .sensor_latency = sensor_latency,
          .wheel_speed_cap = normalized.pursuit.max_wheel_speed,
          .pursuit = normalized.pursuit};
}

double ChassisConfig::plan_wheel_acceleration() const {
  const FollowerConfig normalized = normalized_drive(drive);
  validate();
  // docs/routines.md eq. A1: a wheel's feedforward is
  //   V_left = L (kv_lin/2 + kv_ang/w) + R (kv_lin/2 - kv_ang/w) (+ the same in accelerations),
  // whose largest magnitude over |L|, |R| <= v is v max(kv_lin, 2 kv_ang / w).
  const DifferentialFeedforwardConfig& ff = normalized.feedforward;
  const double w = ff.track_width;
  const double kv = std::max(ff.kv_linear, 2.0 * ff.kv_angular / w);
  const double ka = std::max(ff.ka_linear, 2.0 * ff.ka_angular / w);
  const double spare = (1.0 - kPlanVoltageHeadroom) * normalized.battery_voltage - ff.ks - kv * max_wheel_speed;
  if (ka <= 0.0 || spare <= 0.0) return max_wheel_acceleration;
  return std::min(max_wheel_acceleration, spare / ka);
}

Chassis::Chassis(const ChassisConfig& config, const Pose2& initial_pose, const ChassisReadings& initial_readings)
    : Chassis(config,
              std::make_unique<EncoderPoseSource>(normalized_drive(validated(config).drive).odometry, initial_pose,
                                                  initial_readings),
              initial_readings) {}

Chassis::Chassis(const ChassisConfig& config, std::unique_ptr<PoseSource> pose_source,
                 const ChassisReadings& initial_readings)
    : config_(normalized(config)),
      context_(config_.context()),
      pose_source_(not_null(std::move(pose_source))),
      wheels_(config_.drive.feedforward, config_.drive.wheel_pid,
              config_.drive.wheel_pid_config, config_.drive.battery_voltage),
      sensing_(initial_readings.left_distance, initial_readings.right_distance,
               config_.drive.wheel_velocity_time_constant, config_.drive.max_wheel_speed_reading),
      telemetry_(config_.drive.telemetry_capacity) {
  require_finite("initial_readings.left_distance", initial_readings.left_distance);
  require_finite("initial_readings.right_distance", initial_readings.right_distance);
  last_.estimate = pose_source_->output();
  last_.left_distance = initial_readings.left_distance;
  last_.right_distance = initial_readings.right_distance;
  last_.imu_heading = initial_readings.heading.value_or(std::numeric_limits<double>::quiet_NaN());
}

MotionState Chassis::measured() const noexcept {
  // The speeds from the wheels, not from the pose estimate: a noisy IMU heading differentiated
  // over 10 ms reads tenths of a rad/s at rest, and a motion planned from that would start with a
  // lurch (docs/routines.md, "The chassis").
  const double left = last_.left_measured_velocity;
  const double right = last_.right_measured_velocity;
  return {.pose = last_.estimate.pose,
          .velocity = 0.5 * (left + right),
          .angular_velocity = (right - left) / config_.drive.track_width,
          .left_velocity = last_.left_measured_velocity,
          .right_velocity = last_.right_measured_velocity};
}

void Chassis::finish(MotionExit exit) noexcept {
  active_ = false;
  last_exit_ = exit;
}

void Chassis::accumulate_travel(const Pose2& pose) noexcept {
  // Along the mean heading of the step, so a drive backwards counts as travel and sideways
  // jitter of the estimate does not.
  const double dx = pose.x - travel_pose_.x;
  const double dy = pose.y - travel_pose_.y;
  const double turned = angle_difference(pose.heading, travel_pose_.heading);
  const double mid = travel_pose_.heading + 0.5 * turned;
  const double forward = dx * std::cos(mid) + dy * std::sin(mid);
  if (std::isfinite(forward) && std::isfinite(turned)) {
    forward_travel_ += forward;
    heading_travel_ += turned;
  }
  travel_pose_ = pose;
}

MotionProgress Chassis::progress() const noexcept {
  MotionProgress p;
  p.motion = motion_count_;
  p.running = active_;
  if (!motion_) return p;
  p.time = motion_time_;
  p.unit = motion_->travel_unit();
  p.travel = std::abs(p.unit == TravelUnit::radians ? heading_travel_ : forward_travel_);
  const double duration = motion_->planned_duration();
  p.fraction = duration > 0.0 ? motion_time_ / duration : 1.0;
  return p;
}

void Chassis::start(std::unique_ptr<Motion> motion) {
  if (!motion) throw_invalid_message("motion must not be null");
  if (active_) finish(MotionExit::cancelled);
  motion_ = std::move(motion);
  ++motion_count_;
  motion_time_ = 0.0;
  forward_travel_ = 0.0;
  heading_travel_ = 0.0;
  travel_pose_ = last_.estimate.pose;
  last_exit_ = MotionExit::none;
  hold_time_ = kChainHoldTime;
  active_ = motion_->start(measured(), context_);
  if (!active_) last_exit_ = MotionExit::fault;
}

void Chassis::turn_to_heading(double heading, const TurnOptions& options) {
  start(tread::turn_to_heading(heading, options));
}

void Chassis::turn_to_point(Vec2 point, const TurnOptions& options) { start(tread::turn_to_point(point, options)); }

void Chassis::swing_to_heading(double heading, SwingSide side, const TurnOptions& options) {
  start(tread::swing_to_heading(heading, side, options));
}

void Chassis::drive_distance(double distance, const DriveOptions& options) {
  start(tread::drive_distance(distance, options));
}

void Chassis::follow(Path path, Trajectory trajectory, const FollowOptions& options) {
  start(tread::follow(std::move(path), std::move(trajectory), config_.drive.pursuit, options));
}

void Chassis::follow(Trajectory trajectory, const FollowOptions& options) {
  Path path = path_from_trajectory(trajectory);
  follow(std::move(path), std::move(trajectory), options);
}

void Chassis::follow(FollowMotion::Tracker tracker, const FollowOptions& options) {
  start(tread::follow(std::move(tracker), options));
}

void Chassis::follow(Path path, const Constraints& constraints, const FollowPathOptions& options) {
  start(tread::follow_path(std::move(path), constraints, options));
}

void Chassis::move_to_point(double x, double y, const MoveOptions& options) {
  start(tread::move_to_point({x, y}, options));
}

void Chassis::move_to_pose(double x, double y, double heading, const MoveOptions& options) {
  start(tread::move_to_pose(Pose2{x, y, heading}, options));
}

void Chassis::cancel() noexcept {
  if (active_) finish(MotionExit::cancelled);
  hold_time_ = kChainHoldTime;  // and no chained hold either
}

bool Chassis::set_pose(const Pose2& pose) noexcept {
  if (!pose_source_->set_pose(pose)) return false;
  last_.estimate.pose = pose_source_->output().pose;
  travel_pose_ = last_.estimate.pose;  // a fix is not travel
  return true;
}

std::optional<MeasurementFault> Chassis::add_pose_measurement(const Pose2& pose, double timestamp,
                                                             const PoseStdDevs& std_devs) noexcept {
  const std::optional<MeasurementFault> fault = pose_source_->add_measurement(pose, timestamp, std_devs);
  last_.estimate.pose = pose_source_->output().pose;
  travel_pose_ = last_.estimate.pose;  // a correction is not travel
  return fault;
}

const ChassisRecord& Chassis::tick(const ChassisReadings& readings, double dt) noexcept {
  ChassisRecord rec;
  rec.dt = dt;
  rec.left_distance = readings.left_distance;
  rec.right_distance = readings.right_distance;
  rec.imu_heading = readings.heading.value_or(std::numeric_limits<double>::quiet_NaN());
  rec.estimate = pose_source_->update(readings, dt);
  const bool good_dt = valid_dt(dt);
  const MeasuredWheelSpeeds speeds =
      sensing_.update(readings.left_distance, readings.right_distance, readings.left_velocity,
                      readings.right_velocity, rec.estimate.accepted(), good_dt, dt);
  rec.left_measured_velocity = speeds.left;
  rec.right_measured_velocity = speeds.right;
  rec.wheel_velocity_rejected = speeds.reading_rejected;
  rec.sensor_lost = rec.estimate.consecutive_rejections > config_.drive.max_rejected_readings;
  if (!good_dt) {  // nothing to integrate over: hold the last command
    rec.time = time_;
    rec.dt_rejected = true;
    rec.left_voltage = last_.left_voltage;
    rec.right_voltage = last_.right_voltage;
    last_ = rec;
    telemetry_.push(rec);
    return last_;
  }
  time_ += dt;
  rec.time = time_;
  last_ = rec;  // the motion sees this tick's estimate through measured()
  if (active_ && rec.sensor_lost) finish(MotionExit::fault);

  WheelDriveOutput w;
  if (active_) {
    motion_time_ += dt;
    accumulate_travel(rec.estimate.pose);
    MotionCommand cmd = motion_->update({.state = measured(), .time = motion_time_, .dt = dt});
    // Never a non-finite target to the wheel loops: a motion that gives one ends on a fault.
    const bool finite = std::isfinite(cmd.left_velocity) && std::isfinite(cmd.right_velocity) &&
                        std::isfinite(cmd.left_acceleration) && std::isfinite(cmd.right_acceleration);
    if (!finite) {
      cmd = MotionCommand{.remaining = cmd.remaining, .exit = MotionExit::fault};
    }
    rec.motion = motion_count_;
    rec.motion_time = motion_time_;
    rec.motion_travel = std::abs(motion_->travel_unit() == TravelUnit::radians ? heading_travel_ : forward_travel_);
    rec.command = cmd;
    w = wheels_.update(cmd.left_velocity, cmd.right_velocity, cmd.left_acceleration, cmd.right_acceleration,
                       rec.left_measured_velocity, rec.right_measured_velocity, dt);
    if (cmd.exit != MotionExit::none) finish(cmd.exit);
    if (cmd.exit == MotionExit::chained) {
      hold_left_ = cmd.left_velocity;
      hold_right_ = cmd.right_velocity;
      hold_time_ = 0.0;
    }
  } else if (last_exit_ == MotionExit::chained && hold_time_ < kChainHoldTime && !rec.sensor_lost) {
    hold_time_ += dt;  // a chain whose next motion starts from another task, a sleep later
    w = wheels_.update(hold_left_, hold_right_, 0.0, 0.0, rec.left_measured_velocity, rec.right_measured_velocity, dt);
  } else {
    w = wheels_.stop();
  }
  rec.left_feedforward = finite_or_zero(w.feedforward.left);
  rec.right_feedforward = finite_or_zero(w.feedforward.right);
  rec.left_pid = w.left_pid;
  rec.right_pid = w.right_pid;
  rec.left_voltage = w.left_voltage;
  rec.right_voltage = w.right_voltage;
  rec.voltage_limited = w.voltage_limited;
  last_ = rec;
  telemetry_.push(rec);
  return last_;
}

}  // namespace tread
