#pragma once
/**
 * @file
 * The Motion interface of the routine layer: one motion (a turn, a swing, a straight drive, a
 * path follow, a move to a pose) is planned when it starts, from the measured pose and speed, and
 * then ticked by the Chassis until it reports done with a MotionExit. What every motion shares
 * lives here: the drive it plans within (MotionContext), the measured state it sees
 * (MotionState), its wheel command (MotionCommand), its exit conditions (MotionExits) and the
 * direction choice of the turns (docs/routines.md, "Motions").
 */
#include <cstdint>
#include <limits>
#include <optional>

#include "tread/control/exit_conditions.hpp"
#include "tread/control/pid_gains.hpp"
#include "tread/geometry/pose2.hpp"
#include "tread/profile/scurve_profile.hpp"
#include "tread/pursuit/pure_pursuit.hpp"

namespace tread {

/** Why a motion finished. */
enum class MotionExit : std::uint8_t {
  none,       ///< not finished
  settled,    ///< the error stayed within settle_error for settle_time after the profile ended
  stopped,    ///< the robot stayed slower than stop_speed for stop_time after the profile ended
  timeout,    ///< the timeout passed
  chained,    ///< early exit at min_speed within early_exit_range: the next motion takes the speed over
  cancelled,  ///< Chassis::cancel() or a new start() ended it
  fault,      ///< the sensors were lost or the plan could not be made (see Chassis::last())
};

/** What a motion's travel (Chassis::progress().travel) measures. */
enum class TravelUnit : std::uint8_t {
  meters,   ///< the distance driven along the motion (drives, follows, moves to a point or pose)
  radians,  ///< the heading turned (turns and swings, as LemLib's waitUntil)
};

/** Which way a turn or swing goes round. */
enum class TurnDirection : std::uint8_t {
  shortest,           ///< the smaller angle (at most half a turn)
  clockwise,          ///< heading decreasing (at most a whole turn, never a whole turn for 0)
  counter_clockwise,  ///< heading increasing
};

/**
 * The drive a motion plans within and the gains of its outer loops, given by the Chassis when the
 * motion starts (from ChassisConfig; every field is validated there).
 */
struct MotionContext {
  double track_width = 0.3;              ///< m
  double max_wheel_speed = 1.0;          ///< m/s, the profiles' wheel speed limit
  double max_wheel_acceleration = 4.0;   ///< m/s²
  double max_wheel_jerk = 40.0;          ///< m/s³
  /**
   * m/s², the wheel acceleration limit of the trajectories a motion plans (move_to_point,
   * move_to_pose): ChassisConfig::plan_wheel_acceleration(), what the motors can give at the top
   * wheel speed with voltage to spare, so a curvature jump never asks for a step in wheel speed.
   */
  double plan_wheel_acceleration = 4.0;
  PidGains heading_pid = {.kp = 12.0};    ///< rad/s of turn per rad of heading error
  PidGains distance_pid = {.kp = 6.0};   ///< m/s per m of distance error
  /**
   * s: how old the sensor readings are when the tick sees them. The feedback compares the reading
   * with the plan as it was this long ago, so a lagging sensor does not make the loop push ahead.
   */
  double sensor_latency = 0.0;
  /**
   * m/s: a tracked path's wheel targets are scaled together to this (the arc kept), as
   * TrackingLoop does with pursuit.max_wheel_speed; inf: no cap.
   */
  double wheel_speed_cap = std::numeric_limits<double>::infinity();
  /**
   * The pursuit settings of the motions that plan a path and track it (move_to_point,
   * move_to_pose): ChassisConfig::drive.pursuit with its track width filled in.
   */
  PurePursuitConfig pursuit = {.track_width = 0.3};
};

/**
 * The measured state of the robot: the pose from the Chassis's pose source, the speeds from its
 * wheel sensing (a differentiated IMU heading is too noisy to plan from).
 */
struct MotionState {
  Pose2 pose;                     ///< m, m, rad
  double velocity = 0.0;          ///< m/s, forward: the mean of the wheel speeds
  double angular_velocity = 0.0;  ///< rad/s, counter-clockwise: (right - left) / track_width
  double left_velocity = 0.0;     ///< m/s, measured left wheel speed
  double right_velocity = 0.0;    ///< m/s
};

/** One tick's inputs of a motion. */
struct MotionInput {
  MotionState state;  ///< the measured state this tick
  /**
   * s since the motion started, this tick included: dt on its first tick (the plan starts at the
   * readings start() was given, one tick before).
   */
  double time = 0.0;
  double dt = 0.0;    ///< s since the last tick, within tick.hpp's range
};

/** What a motion asks of the wheel loops for one tick (the Chassis adds feedforward and PID). */
struct MotionCommand {
  double left_velocity = 0.0;       ///< m/s, left wheel target
  double right_velocity = 0.0;      ///< m/s
  double left_acceleration = 0.0;   ///< m/s², left wheel target acceleration (feedforward)
  double right_acceleration = 0.0;  ///< m/s²
  /** m or rad: what is left to go (for waits and telemetry); NaN where it has no meaning. */
  double remaining = 0.0;
  MotionExit exit = MotionExit::none;  ///< none while running; the tick's command still applies on the exit tick
};

/**
 * The exit conditions every motion shares, in the motion's own units (rad for turns, m for
 * drives). Validated when the motion is built.
 */
struct MotionExitOptions {
  double settle_error = 0.0;   ///< |error| that counts as arrived (rad or m), in [0, 1e6]
  double settle_time = 0.1;    ///< s the error must stay within, in [0, 1e6]
  double stop_speed = 0.0;     ///< |speed| (rad/s or m/s) that counts as stopped, in [0, 1e6]
  double stop_time = 0.3;      ///< s it must stay under, in [0, 1e6]
  /** s from the start; nullopt: the profile's duration + 1 s. In [1e-6, 1e6]. */
  std::optional<double> timeout = std::nullopt;
  /**
   * Chaining (rad/s or m/s, in [0, 1e6]): the profile ends at this speed instead of at rest, and
   * the motion exits (MotionExit::chained) within early_exit_range of the target or when its
   * profile ends, so the next motion starts from the measured speed and the chain never stops.
   */
  double min_speed = 0.0;
  double early_exit_range = 0.0;  ///< rad or m, in [0, 1e6]; with min_speed > 0 only

  /** @throws InvalidArgument naming the field, e.g. "settle_time must be finite and in [0, 1e+06], got -1". */
  void validate() const;
  /** True when the motion chains (min_speed > 0). */
  bool chains() const noexcept { return min_speed > 0.0; }
};

/**
 * The exit conditions of a profiled motion's options (TurnOptions, DriveOptions): the fields they
 * share with MotionExitOptions, copied by name.
 */
template <class Options>
MotionExitOptions exit_options_of(const Options& options) noexcept {
  return {.settle_error = options.settle_error,
          .settle_time = options.settle_time,
          .stop_speed = options.stop_speed,
          .stop_time = options.stop_time,
          .timeout = options.timeout,
          .min_speed = options.min_speed,
          .early_exit_range = options.early_exit_range};
}

/**
 * Checks what every profiled motion's options share: max_speed (in [1e-6, 1e6] or inf), the exit
 * conditions, and min_speed <= max_speed. @throws InvalidArgument naming the field.
 */
void validate_profiled_options(double max_speed, const MotionExitOptions& exits);

/**
 * The S-curve a profiled motion (turn, swing, drive_distance) follows: from 0 at start_speed to
 * target within limits, ending at rest or, when chaining, at min_speed (capped at the top speed)
 * in the target's direction. @throws InvalidArgument as SCurveProfile does (start() catches it).
 */
SCurveProfile profiled_move(double target, double start_speed, double min_speed, const SCurveConstraints& limits);

namespace detail {
/** -1, 0 or 1: the sign of x. */
inline double sign(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
/** options after options.validate() (for a constructor's member initialiser). */
template <class Options>
const Options& validated(const Options& options) {
  options.validate();
  return options;
}
}  // namespace detail

/**
 * A motion's exit check: the error and velocity conditions counted once its profile has ended
 * (ExitConditions with ErrorExit and SpeedExit), the timeout from the start, and the early exit
 * of a chain. update() is noexcept and allocates nothing.
 */
class MotionExits {
 public:
  /** @param options validated here. @throws InvalidArgument naming the field. */
  explicit MotionExits(const MotionExitOptions& options);
  /** Starts over, with the timeout now known (profile_duration + 1 s when options gave none). */
  void reset(double profile_duration) noexcept;
  /**
   * One tick. @param error what is left to the target (rad or m, signed along the motion).
   * @param speed the measured speed (rad/s or m/s). @param profile_done the plan has ended.
   * @param time s since the start. @param dt s.
   */
  MotionExit update(double error, double speed, bool profile_done, double time, double dt) noexcept;
  const MotionExitOptions& options() const noexcept { return options_; }
  double timeout() const noexcept { return timeout_; }  ///< s, as resolved by reset()

 private:
  MotionExitOptions options_;
  ExitConditions conditions_;
  double timeout_ = std::numeric_limits<double>::infinity();
};

/**
 * One motion of a routine. The Chassis calls start() once, from the measured state, then update()
 * each tick until a command's exit is not none (then never again). Both are noexcept and allocate
 * nothing: a motion validates its target and options when it is built (throwing InvalidArgument
 * there), and a plan that cannot be made at start ends the motion with MotionExit::fault.
 * A motion commands wheel speeds and accelerations; the Chassis's wheel loops add the motor
 * feedforward and the PID and clamp the voltages.
 */
class Motion {
 public:
  virtual ~Motion() = default;
  /**
   * Plans the motion from where the robot is and how fast it moves.
   * @param state the measured state. @param context the drive's limits and gains.
   * @return false when no plan could be made (the Chassis then ends it with MotionExit::fault).
   */
  virtual bool start(const MotionState& state, const MotionContext& context) noexcept = 0;
  /** One tick. */
  virtual MotionCommand update(const MotionInput& input) noexcept = 0;
  /** s: when the motion's plan ends (its profile's duration), once started. */
  virtual double planned_duration() const noexcept = 0;
  /** What the Chassis measures as this motion's travel: meters driven unless it turns in place or swings. */
  virtual TravelUnit travel_unit() const noexcept { return TravelUnit::meters; }

 protected:
  Motion() = default;
  Motion(const Motion&) = default;
  Motion& operator=(const Motion&) = default;
};

}  // namespace tread
