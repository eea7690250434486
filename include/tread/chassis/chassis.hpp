#pragma once
/**
 * @file
 * Chassis: the robot's persistent state across the motions of a routine (the pose estimate, the
 * wheel velocity loops with their feedforward and battery clamp, telemetry) and the one per-tick
 * call in which the current motion advances (docs/routines.md, "The chassis").
 */
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "tread/chassis/pose_source.hpp"
#include "tread/control/pid.hpp"
#include "tread/detail/ring_buffer.hpp"
#include "tread/follow/follower.hpp"
#include "tread/follow/wheel_drive.hpp"
#include "tread/motion/drive_distance.hpp"
#include "tread/motion/follow.hpp"
#include "tread/motion/follow_path.hpp"
#include "tread/motion/motion.hpp"
#include "tread/motion/move_to.hpp"
#include "tread/motion/turn.hpp"

namespace tread {

/**
 * Settings of a Chassis, validated when it is built; messages name the field with its path
 * ("drive.track_width must be ...", "max_wheel_jerk must be ...").
 * @code
 * tread::ChassisConfig config{
 *     .drive = {.track_width = 0.30, .feedforward = feedforward, .wheel_pid = {.kp = 1.0}},
 *     .max_wheel_speed = 1.4, .max_wheel_acceleration = 5.0, .max_wheel_jerk = 60.0};
 * @endcode
 */
struct ChassisConfig {
  /**
   * The wheel loop, as a Follower's: track width, encoder odometry, motor feedforward, each
   * wheel's velocity Pid, battery voltage, wheel-speed sensing, max_rejected_readings (then the
   * motion ends with MotionExit::fault) and telemetry_capacity. Its pursuit field is not used.
   */
  FollowerConfig drive = {};
  /** m/s, the wheel speed the motions' profiles stay within, in [1e-6, 1e6]; leave headroom for feedback. */
  double max_wheel_speed = 1.0;
  double max_wheel_acceleration = 4.0;  ///< m/s², in [1e-6, 1e6]
  double max_wheel_jerk = 40.0;         ///< m/s³, in [1e-6, 1e6]
  /** The turn loop of every motion: rad/s of turn per rad of heading error (kp), ... */
  PidGains heading_pid = {.kp = 12.0};
  /** The distance loop of drive_distance: m/s per m of distance error. */
  PidGains distance_pid = {.kp = 6.0};
  /** s, in [0, 10]: how old the readings are (the IMU's and encoders' latency); see MotionContext. */
  double sensor_latency = 0.0;

  /** @throws InvalidArgument naming the first bad field. */
  void validate() const;
  /** What a motion plans within (the config validated). @throws InvalidArgument naming the field. */
  MotionContext context() const;
  /**
   * The wheel acceleration limit of the trajectories the chassis plans (move_to_point,
   * move_to_pose), m/s², from the drive's motor model (docs/routines.md, eq. A1): the largest A
   * such that the feedforward's voltage for any pair of wheel speeds within max_wheel_speed and
   * wheel accelerations within A stays within (1 - kPlanVoltageHeadroom) of the battery,
   *     A = ((1 - h) V - ks - max_wheel_speed · max(kv_linear, 2 kv_angular / w))
   *         / max(ka_linear, 2 ka_angular / w),
   * and never above max_wheel_acceleration. A feedforward without acceleration gains (ka 0), or
   * a max_wheel_speed the motors cannot hold with that headroom, gives max_wheel_acceleration.
   * @throws InvalidArgument naming the field.
   */
  double plan_wheel_acceleration() const;
};

/** The fraction of the battery voltage a chassis plan leaves to the feedback loops (eq. A1). */
inline constexpr double kPlanVoltageHeadroom = 0.1;

/** Everything one Chassis tick read, estimated and commanded. */
struct ChassisRecord {
  double time = 0.0;            ///< s, the sum of the accepted ticks' dt since the chassis was built
  double dt = 0.0;              ///< s, as given
  double left_distance = 0.0;   ///< m, the reading as given
  double right_distance = 0.0;  ///< m
  double imu_heading = 0.0;     ///< rad, as given; NaN when the tick had none
  OdometryOutput estimate;      ///< the pose source's estimate and the reading's faults
  double left_measured_velocity = 0.0;   ///< m/s, the wheel speed the left loop used
  double right_measured_velocity = 0.0;  ///< m/s
  bool wheel_velocity_rejected = false;  ///< a wheel-speed reading was implausible: the encoders' was used
  /** The number of the motion this tick ran (1 for the first started), 0 when none ran. */
  std::uint32_t motion = 0;
  double motion_time = 0.0;  ///< s since that motion started
  /** m driven along that motion, or rad turned for a turn or swing (MotionProgress::travel). */
  double motion_travel = 0.0;
  MotionCommand command;     ///< its wheel targets, what was left to go, and its exit (none while running)
  double left_feedforward = 0.0;   ///< V
  double right_feedforward = 0.0;  ///< V
  PidTerms left_pid;               ///< the left velocity loop's terms (output includes the feedforward)
  PidTerms right_pid;
  double left_voltage = 0.0;   ///< V, the command sent: finite, within the battery voltage
  double right_voltage = 0.0;  ///< V
  bool voltage_limited = false;  ///< a voltage was clamped, or not finite (then 0 V)
  /** The pose source rejected more than drive.max_rejected_readings readings in a row. */
  bool sensor_lost = false;
  /** dt was outside tick.hpp's range: nothing advanced and the last voltages were held. */
  bool dt_rejected = false;
};

/**
 * How far the running (or the last) motion has got: what a routine's waits compare with
 * (wait_until distance, time or fraction; docs/routines.md, "Routines").
 */
struct MotionProgress {
  std::uint32_t motion = 0;  ///< its number (Chassis::motion_count()); 0 before any motion
  bool running = false;      ///< it is still running
  double time = 0.0;         ///< s since it started (the sum of its ticks' dt)
  /**
   * m driven along it: the magnitude of the pose estimate's net forward displacement (each
   * tick's displacement along the mean heading, summed, so noise at rest does not add up);
   * for a turn or swing (unit radians) the magnitude of the net heading turned, rad.
   */
  double travel = 0.0;
  TravelUnit unit = TravelUnit::meters;  ///< what travel measures (Motion::travel_unit)
  /** time / its planned duration (1 once started when the plan has no duration); may exceed 1. */
  double fraction = 0.0;
};

/**
 * The robot across a routine: a pose source, the wheel loops and the current motion.
 *
 * start(motion) plans the motion at once from the last tick's estimate (pose, speed) and returns;
 * each tick(readings, dt) then updates the pose estimate and the wheel speeds, advances the
 * motion, and turns its wheel targets into voltages (feedforward + Pid per wheel, clamped to the
 * battery, never NaN). When a motion ends, its exit is kept (last_exit()). After a chained exit
 * the wheel loops hold that motion's last wheel-speed targets (no acceleration) until the next
 * start(), which plans from the measured speed, for at most kChainHoldTime; so a chain started
 * from another task a sleep later never stops between its motions. Otherwise, idle, the
 * voltages are 0.
 *
 * No threads and no clock: tick() is noexcept and allocates nothing (telemetry goes to a ring
 * sized at construction); start() allocates the motion once. On PROS, tick in one task and start
 * and wait in another under a mutex (docs/routines.md).
 * @code
 * tread::Chassis chassis(config, start_pose, read_sensors());
 * chassis.turn_to_heading(tread::deg_to_rad(90));
 * while (chassis.is_in_motion()) {                     // every 10 ms
 *   const tread::ChassisRecord& tick = chassis.tick(read_sensors(), 0.01);
 *   set_motor_voltages(tick.left_voltage, tick.right_voltage);
 * }
 * chassis.drive_distance(0.6, {.min_speed = 0.5, .early_exit_range = 0.05});  // chains into ...
 * @endcode
 */
class Chassis {
 public:
  /**
   * s: how long the wheels keep a chained exit's last wheel-speed targets while no motion has
   * started; then 0 V, as after any other exit.
   */
  static constexpr double kChainHoldTime = 0.5;

  /**
   * With encoder odometry (config.drive.odometry) as the pose source.
   * @param initial_pose where the robot starts. @param initial_readings the readings there.
   * @throws InvalidArgument naming the field.
   */
  explicit Chassis(const ChassisConfig& config, const Pose2& initial_pose = {},
                   const ChassisReadings& initial_readings = {});
  /**
   * With a pose source of your own (a fused estimator), already at the start pose.
   * @throws InvalidArgument naming the field, or "pose_source must not be null".
   */
  Chassis(const ChassisConfig& config, std::unique_ptr<PoseSource> pose_source,
          const ChassisReadings& initial_readings = {});

  /**
   * One tick: readings -> pose estimate -> the current motion -> wheel loops -> voltages.
   * @param dt s since the last tick, within [kMinDt, kMaxDt] (tick.hpp); else the tick is
   *        rejected (dt_rejected) and the last voltages are held.
   * @return the tick's record (also appended to telemetry()).
   */
  const ChassisRecord& tick(const ChassisReadings& readings, double dt) noexcept;

  /**
   * Starts a motion now, from the last tick's estimate; a running motion ends as
   * MotionExit::cancelled. A motion whose plan cannot be made ends at once with MotionExit::fault.
   * @throws InvalidArgument "motion must not be null".
   */
  void start(std::unique_ptr<Motion> motion);
  /** Starts a motion held by value (moved into the chassis). */
  template <std::derived_from<Motion> M>
  void start(M motion) {
    start(std::unique_ptr<Motion>(std::make_unique<M>(std::move(motion))));
  }
  /** start(tread::turn_to_heading(heading, options)): heading rad. @throws InvalidArgument. */
  void turn_to_heading(double heading, const TurnOptions& options = {});
  /** start(tread::turn_to_point(point, options)): point m. */
  void turn_to_point(Vec2 point, const TurnOptions& options = {});
  /** start(tread::swing_to_heading(heading, side, options)). */
  void swing_to_heading(double heading, SwingSide side, const TurnOptions& options = {});
  /** start(tread::drive_distance(distance, options)): distance m, negative backwards. */
  void drive_distance(double distance, const DriveOptions& options = {});
  /**
   * Follows trajectory along path with adaptive pure pursuit (config.drive.pursuit).
   * @throws InvalidArgument as PurePursuit.
   */
  void follow(Path path, Trajectory trajectory, const FollowOptions& options = {});
  /** Follows a trajectory alone (its path: path_from_trajectory). */
  void follow(Trajectory trajectory, const FollowOptions& options = {});
  /** Follows with a tracker of your choice (a ReferenceTracker with LTV or Ramsete, or a PursuitTracker). */
  void follow(FollowMotion::Tracker tracker, const FollowOptions& options = {});
  /**
   * start(tread::follow_path(path, constraints, options)): planned when it starts from the
   * measured pose and speed; a robot off the path drives onto it first (plan_approach, within
   * options.approach.max_approach_distance). @throws InvalidArgument naming the field.
   */
  void follow(Path path, const Constraints& constraints, const FollowPathOptions& options = {});

  /**
   * start(tread::move_to_point({x, y}, options)): planned from the measured pose and speed to the
   * point (m), the end heading free. @throws InvalidArgument naming the field.
   */
  void move_to_point(double x, double y, const MoveOptions& options = {});
  /**
   * start(tread::move_to_pose({x, y, heading}, options)): m, m, rad; planned, or LemLib's
   * boomerang with options.lead. @throws InvalidArgument naming the field.
   */
  void move_to_pose(double x, double y, double heading, const MoveOptions& options = {});

  /** Ends the running motion (MotionExit::cancelled); the wheels get 0 V from the next tick. */
  void cancel() noexcept;
  /** A motion is running. */
  bool is_in_motion() const noexcept { return active_; }
  /** How the last finished motion ended (none before any has finished, or while one runs). */
  MotionExit last_exit() const noexcept { return last_exit_; }
  /** Motions started so far (the running or last one is number motion_count()). */
  std::uint32_t motion_count() const noexcept { return motion_count_; }
  /** The pursuit settings follow() uses: config.drive.pursuit with the track width filled in. */
  const PurePursuitConfig& pursuit_config() const noexcept { return config_.drive.pursuit; }
  /** The running or last motion, or nullptr before any. */
  const Motion* motion() const noexcept { return motion_.get(); }
  /**
   * The running or last motion's time, travel and fraction of its plan (noexcept, no
   * allocation): what wait_until(distance | time | fraction) waits on.
   */
  MotionProgress progress() const noexcept;

  /** Moves the pose estimate (a field fix); false (nothing changes) if not finite. */
  bool set_pose(const Pose2& pose) noexcept;
  /**
   * Fuses an absolute pose measurement (a GPS or vision reading) into the pose source, as
   * PoseSource::add_measurement: timestamp s on the chassis clock (last().time, minus the
   * sensor's latency), std_devs m, m, rad. The next motion plans from the corrected estimate.
   * @return nullopt when the pose source fuses no measurements (encoder odometry), else
   *         MeasurementFault::none or why it was rejected (nothing changed). noexcept, no allocation.
   */
  std::optional<MeasurementFault> add_pose_measurement(const Pose2& pose, double timestamp,
                                                       const PoseStdDevs& std_devs) noexcept;
  /** The pose estimate. */
  const Pose2& pose() const noexcept { return pose_source_->output().pose; }
  const PoseSource& pose_source() const noexcept { return *pose_source_; }
  /** The last tick's record. */
  const ChassisRecord& last() const noexcept { return last_; }
  /** The records of the last drive.telemetry_capacity ticks, oldest first. */
  const detail::RingBuffer<ChassisRecord>& telemetry() const noexcept { return telemetry_; }
  const ChassisConfig& config() const noexcept { return config_; }
  const MotionContext& context() const noexcept { return context_; }

 private:
  void finish(MotionExit exit) noexcept;
  MotionState measured() const noexcept;
  void accumulate_travel(const Pose2& pose) noexcept;

  ChassisConfig config_;
  MotionContext context_;
  std::unique_ptr<PoseSource> pose_source_;
  WheelDrive wheels_;
  WheelSensing sensing_;
  detail::RingBuffer<ChassisRecord> telemetry_;
  ChassisRecord last_;
  std::unique_ptr<Motion> motion_;
  bool active_ = false;
  MotionExit last_exit_ = MotionExit::none;
  std::uint32_t motion_count_ = 0;
  double time_ = 0.0;
  double motion_time_ = 0.0;
  // After a chained exit: the wheel-speed targets held (m/s) and for how long so far (s).
  double hold_left_ = 0.0;
  double hold_right_ = 0.0;
  double hold_time_ = kChainHoldTime;
  // The running motion's travel: net forward displacement (m) and net heading turned (rad)
  // since it started, and the pose they were last accumulated from.
  double forward_travel_ = 0.0;
  double heading_travel_ = 0.0;
  Pose2 travel_pose_;
};

}  // namespace tread
