#include "tread/follow/follower.hpp"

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

// Runs f, putting prefix before the message of any InvalidArgument it throws (the sub-objects
// name their own fields; the follower names where they sit in its config).
template <typename F>
auto prefixed(const char* prefix, F&& f) {
  try {
    return f();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string(prefix) + e.what());
  }
}

void inherit_track_width(const char* name, double& field, double track_width) {
  if (field == 0.0) {
    field = track_width;
  } else if (field != track_width) {
    throw_invalid(name, "0 (inherit) or track_width (" + format_number(track_width) + ")", field);
  }
}

// The validated config with every track width filled in and the wheel loop limits set.
FollowerConfig normalized(const FollowerConfig& config) {
  config.validate();
  FollowerConfig c = config;
  c.pursuit.track_width = c.track_width;
  c.odometry.track_width = c.track_width;
  c.feedforward.track_width = c.track_width;
  const double v = c.battery_voltage;
  c.wheel_pid_config.output_min = std::max(c.wheel_pid_config.output_min, -v);
  c.wheel_pid_config.output_max = std::min(c.wheel_pid_config.output_max, v);
  if (!(c.wheel_pid_config.output_max > c.wheel_pid_config.output_min)) {
    throw_invalid("wheel_pid_config.output_max",
                  "> output_min within ±battery_voltage (" +
                      format_number(c.wheel_pid_config.output_min) + ")",
                  c.wheel_pid_config.output_max);
  }
  return c;
}

void validate_readings(const FollowerReadings& r) {
  require_finite("initial_readings.left_distance", r.left_distance);
  require_finite("initial_readings.right_distance", r.right_distance);
  if (r.heading) require_finite("initial_readings.heading", *r.heading);
}

Pose2 validated_pose(const std::optional<Pose2>& pose, const Trajectory& trajectory) {
  if (!pose) return trajectory.start_state().pose;
  require_finite("initial_pose.x", pose->x);
  require_finite("initial_pose.y", pose->y);
  require_finite("initial_pose.heading", pose->heading);
  return Pose2::make(pose->x, pose->y, pose->heading);
}

double finite_or(std::optional<double> value, double fallback) noexcept {
  return value && std::isfinite(*value) ? *value : fallback;
}

// FollowerConfig::max_wheel_speed_reading, with 0 resolved from the robot (see its comment).
double speed_reading_limit(const FollowerConfig& c) noexcept {
  if (c.max_wheel_speed_reading > 0.0) return c.max_wheel_speed_reading;
  if (c.feedforward.kv_linear > 0.0) return 2.0 * c.battery_voltage / c.feedforward.kv_linear;
  if (std::isfinite(c.pursuit.max_wheel_speed)) return 2.0 * c.pursuit.max_wheel_speed;
  return 50.0;
}

}  // namespace

FollowerConfig FollowerConfig::normalized() const {
  FollowerConfig c = tread::normalized(*this);
  c.max_wheel_speed_reading = speed_reading_limit(c);
  return c;
}

void FollowerConfig::validate() const {
  require_range("track_width", track_width, range::kTrackWidth);
  PurePursuitConfig p = pursuit;
  inherit_track_width("pursuit.track_width", p.track_width, track_width);
  p.validate("pursuit.");
  EncoderOdometryConfig o = odometry;
  inherit_track_width("odometry.track_width", o.track_width, track_width);
  prefixed("odometry.", [&] { return EncoderOdometry(o); });
  DifferentialFeedforwardConfig f = feedforward;
  inherit_track_width("feedforward.track_width", f.track_width, track_width);
  prefixed("feedforward.", [&] { return DifferentialFeedforward(f); });
  validate_gains(wheel_pid, "wheel_pid.");
  prefixed("wheel_pid_config.", [&] { return Pid(wheel_pid, wheel_pid_config); });
  require_range("battery_voltage", battery_voltage, range::kVoltage);
  require_range("wheel_velocity_time_constant", wheel_velocity_time_constant, range::kTime);
  if (telemetry_capacity > range::kMaxTelemetryCapacity) {
    throw_invalid("telemetry_capacity", "at most " + std::to_string(range::kMaxTelemetryCapacity) + " records",
                  static_cast<double>(telemetry_capacity));
  }
  require_range("max_wheel_speed_reading", max_wheel_speed_reading, range::kSpeed);
  if (max_rejected_readings < 1) {
    throw_invalid("max_rejected_readings", ">= 1", static_cast<double>(max_rejected_readings));
  }
}

Follower::Follower(Path path, const Constraints& constraints, const FollowerConfig& config,
                   std::optional<Pose2> initial_pose, const FollowerReadings& initial_readings)
    : Follower(path, Trajectory::generate(path, constraints), config, initial_pose,
               initial_readings) {}

Follower::Follower(Trajectory trajectory, const FollowerConfig& config,
                   std::optional<Pose2> initial_pose, const FollowerReadings& initial_readings)
    : Follower(path_from_trajectory(trajectory), trajectory, config, initial_pose,
               initial_readings) {}

Follower::Follower(Path path, Trajectory trajectory, const FollowerConfig& config,
                   std::optional<Pose2> initial_pose, const FollowerReadings& initial_readings)
    : config_(normalized(config)),
      pursuit_(std::move(path), std::move(trajectory), config_.pursuit),
      odometry_((validate_readings(initial_readings), config_.odometry),
                validated_pose(initial_pose, pursuit_.trajectory()), initial_readings.left_distance,
                initial_readings.right_distance, initial_readings.heading),
      wheels_(config_.feedforward, config_.wheel_pid, config_.wheel_pid_config, config_.battery_voltage),
      telemetry_(config_.telemetry_capacity),
      sensing_(initial_readings.left_distance, initial_readings.right_distance,
               config_.wheel_velocity_time_constant, speed_reading_limit(config_)) {
  last_.odometry = odometry_.output();
  last_.pursuit = pursuit_.output();
  last_.left_distance = initial_readings.left_distance;
  last_.right_distance = initial_readings.right_distance;
  last_.imu_heading = finite_or(initial_readings.heading, std::numeric_limits<double>::quiet_NaN());
}

bool Follower::set_pose(const Pose2& pose) noexcept { return odometry_.set_pose(pose); }

const TelemetryRecord& Follower::update(const FollowerReadings& readings, double dt) noexcept {
  TelemetryRecord rec;
  rec.dt = dt;
  rec.left_distance = readings.left_distance;
  rec.right_distance = readings.right_distance;
  rec.imu_heading = readings.heading ? *readings.heading : std::numeric_limits<double>::quiet_NaN();

  rec.odometry = odometry_.update(readings.left_distance, readings.right_distance, dt, readings.heading);
  const bool good_dt = valid_dt(dt);
  const MeasuredWheelSpeeds speeds = sensing_.update(readings.left_distance, readings.right_distance, readings.left_velocity,
                                             readings.right_velocity, rec.odometry.accepted(), good_dt, dt);
  rec.left_measured_velocity = speeds.left;
  rec.right_measured_velocity = speeds.right;
  rec.wheel_velocity_rejected = speeds.reading_rejected;
  if (rec.odometry.consecutive_rejections > config_.max_rejected_readings) {
    pursuit_.stop(PursuitFault::sensor_lost);
  }

  rec.pursuit = pursuit_.update(rec.odometry.pose, dt, rec.odometry.velocity_robot.x);
  const PursuitOutput& p = rec.pursuit;
  const WheelDriveOutput w =
      p.done ? wheels_.stop()
             : wheels_.update(p.left_velocity, p.right_velocity, p.left_acceleration, p.right_acceleration,
                              rec.left_measured_velocity, rec.right_measured_velocity, dt);
  rec.left_feedforward = w.feedforward.left;
  rec.right_feedforward = w.feedforward.right;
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
