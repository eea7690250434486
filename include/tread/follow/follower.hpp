#pragma once
/**
 * @file
 * Follower: the whole per-tick pipeline of a differential drive following a trajectory,
 * sensor readings -> odometry -> pure pursuit -> wheel targets -> per-wheel PIDF with motor
 * feedforward -> left and right voltages, with a telemetry record of every tick.
 */
#include <cstddef>
#include <cstdint>
#include <optional>

#include "tread/control/feedforward.hpp"
#include "tread/control/pid.hpp"
#include "tread/follow/telemetry.hpp"
#include "tread/follow/wheel_drive.hpp"
#include "tread/odometry/encoder_odometry.hpp"
#include "tread/path/path.hpp"
#include "tread/pursuit/pure_pursuit.hpp"
#include "tread/pursuit/trajectory_path.hpp"
#include "tread/trajectory/constraints.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread {

/**
 * Settings of a Follower, validated when it is built; messages name the field with its path
 * ("pursuit.lookahead.distance must be finite and > 0, got 0", "wheel_pid.kp must be finite and
 * >= 0, got nan").
 *
 * track_width is given once: the pursuit, odometry and feedforward track widths may be left 0
 * (they take it) or must equal it.
 * @code
 * tread::FollowerConfig config{
 *     .track_width = 0.56,
 *     .feedforward = {.ks = 0.3, .kv_linear = 2.9, .ka_linear = 0.4,
 *                     .kv_angular = 0.81, .ka_angular = 0.1},
 *     .wheel_pid = {.kp = 2.0},
 *     .battery_voltage = 12.0};
 * config.pursuit.max_wheel_speed = 3.5;
 * @endcode
 */
struct FollowerConfig {
  /** Distance between the left and right wheel contact lines, m, finite and > 0. */
  double track_width = 0.0;
  /** The path tracker (track_width: 0 or equal to the above). */
  PurePursuitConfig pursuit = {};
  /** Encoder odometry (track_width: 0 or equal to the above). */
  EncoderOdometryConfig odometry = {.max_wheel_step = 0.1};
  /**
   * Motor model of each side (track_width: 0 or equal to the above). For per-wheel gains
   * V = ks sign(v) + kv v + ka a use DifferentialFeedforward::from_wheel({ks, kv, ka}, w).config().
   */
  DifferentialFeedforwardConfig feedforward = {};
  /** Gains of each wheel's velocity loop, volts per (m/s) of wheel speed error and so on. */
  PidGains wheel_pid = {.kp = 1.0};
  /** Settings of the wheel loops; infinite output limits become ±battery_voltage. */
  PidConfig wheel_pid_config = {};
  /** Voltage commands are clamped to ±battery_voltage, V, finite and > 0. */
  double battery_voltage = 12.0;
  /**
   * Time constant of the low-pass filter on wheel speeds differentiated from the encoders (when
   * the readings carry no wheel speed), s, finite and >= 0.
   */
  double wheel_velocity_time_constant = 0.01;
  /**
   * Fastest plausible wheel-speed reading, m/s, > 0; 0 (the default) derives it from the robot:
   * twice the free speed of the feedforward model (2 battery_voltage / feedforward.kv_linear)
   * when kv_linear > 0, else twice pursuit.max_wheel_speed when that is finite, else 50 m/s. A
   * FollowerReadings::left_velocity or right_velocity that is not finite or faster is rejected:
   * the speed differentiated from the encoders is used instead, and the record's
   * wheel_velocity_rejected is set.
   */
  double max_wheel_speed_reading = 0.0;
  /** Odometry readings rejected in a row before the motion stops with PursuitFault::sensor_lost, >= 1. */
  std::uint32_t max_rejected_readings = 10;
  /**
   * Telemetry records kept on the robot (a ring buffer, sized at construction), in [0, 262144]. The
   * default keeps 20 s at 10 ms; each record is sizeof(TelemetryRecord), under 0.6 kB on a 64-bit host.
   */
  std::size_t telemetry_capacity = 2048;

  /** Checks every field. @throws InvalidArgument naming the first bad field. */
  void validate() const;
  /**
   * The config as the wheel loop uses it: validated, every track width filled in, the wheel
   * loops' output limits within ±battery_voltage, max_wheel_speed_reading resolved (> 0).
   * @throws InvalidArgument naming the field.
   */
  FollowerConfig normalized() const;
};

/** One tick of sensor readings. */
struct FollowerReadings {
  double left_distance = 0.0;   ///< m, cumulative left wheel travel, forward positive
  double right_distance = 0.0;  ///< m, cumulative right wheel travel
  /** rad, IMU heading (counter-clockwise, any range); nullopt: heading from the wheels. */
  std::optional<double> heading = std::nullopt;
  /** m/s, measured left wheel speed (a smart motor's velocity); nullopt: from the encoders. */
  std::optional<double> left_velocity = std::nullopt;
  std::optional<double> right_velocity = std::nullopt;  ///< m/s, see left_velocity
};

/**
 * Drives a differential robot along a trajectory, one tick at a time.
 *
 * Per tick (update): the odometry integrates the readings (rejecting non-finite or jumping
 * ones, which are flagged in the record's odometry.faults and held), the pure pursuit turns the
 * pose into wheel speed and acceleration targets (a wheel-speed reading that is not finite or
 * faster than max_wheel_speed_reading is replaced by the encoders' and flagged in
 * wheel_velocity_rejected), each wheel's Pid tracks its speed on top of
 * the motor feedforward, and the voltages are clamped to the battery. A voltage is never NaN or
 * infinite: a non-finite result is replaced by 0 V and flagged. The motion ends with the
 * pursuit's state machine (done with an ExitReason), or on a fault: off the path by more than
 * max_deviation, or more than max_rejected_readings bad readings in a row (sensor_lost). Once
 * done, the voltages are 0.
 *
 * The path and trajectory are held by value and every buffer is sized at construction: update()
 * is noexcept, never allocates, and its cost does not grow with the path's length.
 * @code
 * tread::Follower follower(path, trajectory, config);
 * while (!follower.done()) {                        // every 10 ms
 *   const tread::TelemetryRecord& tick = follower.update(
 *       {.left_distance = left_m, .right_distance = right_m, .heading = imu_rad}, 0.01);
 *   set_motor_voltages(tick.left_voltage, tick.right_voltage);
 * }
 * @endcode
 */
class Follower {
 public:
  /**
   * @param path the geometry.
   * @param trajectory its time parameterization (Trajectory::generate(path, ...)).
   * @param config validated here.
   * @param initial_pose the robot's pose when the motion starts; nullopt: the trajectory's start.
   * @param initial_readings the readings at that pose (the encoder and IMU references).
   * @throws InvalidArgument naming the field, for a bad config or readings, or a trajectory that
   *         does not belong to the path.
   */
  Follower(Path path, Trajectory trajectory, const FollowerConfig& config,
           std::optional<Pose2> initial_pose = std::nullopt,
           const FollowerReadings& initial_readings = {});
  /**
   * Follows a trajectory alone: its path is path_from_trajectory(trajectory).
   * @throws InvalidArgument as above, or for a trajectory that changes direction.
   */
  Follower(Trajectory trajectory, const FollowerConfig& config,
           std::optional<Pose2> initial_pose = std::nullopt,
           const FollowerReadings& initial_readings = {});
  /** Generates the trajectory from constraints. @throws InvalidArgument as Trajectory::generate. */
  Follower(Path path, const Constraints& constraints, const FollowerConfig& config,
           std::optional<Pose2> initial_pose = std::nullopt,
           const FollowerReadings& initial_readings = {});

  /**
   * One tick.
   * @param readings this tick's sensor readings.
   * @param dt seconds since the last tick, kMinDt to kMaxDt (tread/tick.hpp); else the tick is
   *        rejected (odometry invalid_dt, pursuit input_rejected) and the last voltages are held.
   * @return the tick's record (also appended to telemetry()).
   */
  const TelemetryRecord& update(const FollowerReadings& readings, double dt) noexcept;

  /**
   * Corrects the pose estimate (a vision or field-element fix), keeping the encoder references.
   * @return false (nothing changes) if pose is not finite.
   */
  bool set_pose(const Pose2& pose) noexcept;

  /** Stops the motion now with a fault (voltages 0 from the next tick). */
  void stop(PursuitFault fault) noexcept { pursuit_.stop(fault); }

  bool done() const noexcept { return pursuit_.done(); }
  PursuitState state() const noexcept { return pursuit_.state(); }
  ExitReason exit_reason() const noexcept { return pursuit_.exit_reason(); }
  PursuitFault fault() const noexcept { return pursuit_.fault(); }
  /** The last tick's record. */
  const TelemetryRecord& last() const noexcept { return last_; }
  /** The records of the last telemetry_capacity ticks. */
  const TelemetryBuffer& telemetry() const noexcept { return telemetry_; }
  const PurePursuit& pursuit() const noexcept { return pursuit_; }
  const EncoderOdometry& odometry() const noexcept { return odometry_; }
  const FollowerConfig& config() const noexcept { return config_; }
  const Path& path() const noexcept { return pursuit_.path(); }
  const Trajectory& trajectory() const noexcept { return pursuit_.trajectory(); }

 private:
  FollowerConfig config_;
  PurePursuit pursuit_;
  EncoderOdometry odometry_;
  WheelDrive wheels_;
  TelemetryBuffer telemetry_;
  TelemetryRecord last_;
  WheelSensing sensing_;  // each wheel's measured speed
};

}  // namespace tread
