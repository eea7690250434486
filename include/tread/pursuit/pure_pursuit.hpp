#pragma once
/**
 * @file
 * PurePursuit: a path tracker for differential drives that steers along the arc to a lookahead
 * point (fixed or adaptive), takes its speed from a Trajectory, slows for sharp corners instead
 * of cutting them, and brings the robot to rest on the goal with a settling state machine that
 * says when and why the motion finished. docs/pursuit.md derives it and reports its accuracy.
 */
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

#include "tread/control/exit_conditions.hpp"
#include "tread/control/slew_rate_limiter.hpp"
#include "tread/geometry/pose2.hpp"
#include "tread/kinematics/differential_kinematics.hpp"
#include "tread/path/path.hpp"
#include "tread/pursuit/lookahead.hpp"
#include "tread/pursuit/path_cursor.hpp"
#include "tread/pursuit/trajectory_path.hpp"
#include "tread/trajectory/constraints.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread {

/** How the curvature command is formed (docs/pursuit.md, "Steering laws"). */
enum class SteeringLaw {
  /**
   * Classic pure pursuit (the seed paper): κ = 2 y / L² toward the lookahead point. Lags on
   * curves and cuts corners by an amount that grows with L.
   */
  pure,
  /**
   * Pure pursuit as a correction on top of the planned curvature:
   * κ = κ_path + κ(robot → P) - κ(path pose at the closest point → P), with P the lookahead
   * point. On the path with no error the two pursuit terms cancel and the robot drives exactly
   * the planned curvature; off it, the difference is pure pursuit's response to the error (eq. 3).
   * The default.
   */
  feedforward,
};

/** Where the speed command comes from (docs/pursuit.md, "Timing"). */
enum class PursuitTiming {
  /**
   * The trajectory's speed at the closest point: its state at time_at_distance(closest s) +
   * time_lead. The robot drives the planned speed for where it is, so a robot held back or
   * pushed is never asked to catch up; the price is that every delay (a start behind the path,
   * a slow start) adds to the finish time.
   */
  spatial,
  /**
   * The trajectory's speed at the elapsed time + time_lead, plus along_track_gain times the
   * along-track error (how far the robot is behind the planned arc length): the robot keeps to
   * the schedule and finishes on time. The catch-up never exceeds the plan's limits (eq. 6b): the
   * command stays within the plan's peak speed, its peak wheel speed on this curvature and its
   * speed at the robot's place, and its rise over the plan's speed is limited to the plan's
   * largest (wheel) acceleration; a robot held back (more than settle_distance behind) speeds up
   * from its measured speed at that rate. A robot more than 0.25 s behind its schedule (held or
   * pushed back) re-times it: the schedule, and its timeout, move back (by at most the plan's
   * duration in all) instead of being raced. The default.
   */
  temporal,
};

/** Phase of a pursuit. */
enum class PursuitState {
  following,  ///< driving the trajectory
  settling,   ///< the trajectory is over: closing the last distance (and heading) to the goal
  done,       ///< finished; see exit_reason. Commands are zero.
  fault,      ///< stopped on a fault; see PursuitFault (exit_reason is ExitReason::fault). Commands are zero.
};

/** Why a pursuit stopped on a fault. */
enum class PursuitFault : std::uint8_t {
  none,           ///< no fault
  off_path,       ///< |cross-track error| exceeded max_deviation
  invalid_input,  ///< more than max_rejected_ticks ticks in a row had a non-finite pose or a dt
                  ///< outside [kMinDt, kMaxDt]
  sensor_lost,    ///< (Follower) odometry rejected more than max_rejected_ticks readings in a row
};

/**
 * Settings of a PurePursuit, validated when it is built. Only track_width is required.
 * @code
 * tread::PurePursuitConfig config{
 *     .track_width = 0.6,
 *     .lookahead = {.distance = 0.15, .speed_gain = 0.15, .error_gain = 1.0},
 *     .max_wheel_speed = 3.0,
 *     .settle_heading = true};
 * @endcode
 */
struct PurePursuitConfig {
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();

  /** Distance between the left and right wheel contact lines, m, finite and > 0. */
  double track_width = 0.0;
  /**
   * Lookahead distance: fixed (gains 0) or adaptive. The default grows from 0.15 m at rest to
   * 0.6 m at 3 m/s (docs/pursuit.md, "Tuning").
   */
  LookaheadConfig lookahead = {.distance = 0.15, .speed_gain = 0.15, .error_gain = 0.0,
                               .min_distance = 0.05, .max_distance = 1.0};
  SteeringLaw steering = SteeringLaw::feedforward;
  PursuitTiming timing = PursuitTiming::temporal;
  /**
   * The drive's response lag, s, finite and >= 0: the trajectory is sampled time_lead + dt/2
   * later than the robot's position (spatial) or the clock (temporal), and the planned curvature
   * that much ahead (speed × lead), so that the wheels reach the plan's speed when the robot
   * reaches the plan's place. dt/2 is always added: a command holds for the whole tick.
   * 0 suits wheel loops with an accurate acceleration feedforward (kA); set it to the wheel speed
   * loop's time constant otherwise (docs/pursuit.md, "Lag").
   */
  double time_lead = 0.0;
  /**
   * Temporal timing only: extra speed per meter behind schedule, 1/s, finite and >= 0, never more
   * than sqrt(2 settle_deceleration × error) (so a robot far behind does not race).
   */
  double along_track_gain = 6.0;

  /** Meters of path searched per tick ahead of the progress (the closest point), finite and > 0. */
  double search_window = 0.5;
  /**
   * When the forward window has no point this near (m, > 0; inf: never), the robot was pushed
   * off the path: the recovery window is searched too (docs/pursuit.md, "Progress").
   */
  double recovery_distance = 0.3;
  /**
   * Meters of path searched either side of the progress on a recovery tick, finite and > 0. The
   * progress moves only over path the robot could have driven (eq. 8), never to another leg.
   */
  double recovery_window = 1.0;
  /**
   * The robot farther than this from its progress point (where it should be on the route, never
   * another leg of it) stops the motion with PursuitFault::off_path, m, > 0 (inf: never).
   */
  double max_deviation = 1.0;
  /** Ticks in a row with a rejected input before PursuitFault::invalid_input, >= 1. */
  std::uint32_t max_rejected_ticks = 10;

  /** Largest wheel speed commanded, m/s, > 0 (inf: none). Both wheels are scaled, the arc kept. */
  double max_wheel_speed = kNoLimit;
  /** Largest |ω| commanded, rad/s, > 0 (inf: none): the speed is cut so that |v κ| fits. */
  double max_angular_velocity = kNoLimit;
  /** Largest |v² κ| commanded, m/s², > 0 (inf: none): the speed is cut so that it fits. */
  double max_lateral_acceleration = kNoLimit;
  /** Rate limit on the speed command, m/s², > 0 (inf: none). */
  double max_velocity_rate = kNoLimit;

  /**
   * Goal reached when the distance to it along the final tangent is within this, with the
   * lateral offset within lateral_tolerance and the speed (measured and commanded) at most
   * settle_gain × position_tolerance, for settle_time; m, finite and > 0.
   */
  double position_tolerance = 0.005;
  /**
   * Largest lateral offset from the goal (perpendicular to the final tangent) that counts as
   * arrived, m, finite and > 0. A drive cannot remove a lateral offset standing still: a robot
   * that stops beside the goal finishes with ExitReason::speed_below_threshold instead.
   */
  double lateral_tolerance = 0.02;
  /**
   * Settling starts when the plan is over and the robot is within this much path of the goal, m,
   * finite and > 0; a robot farther behind keeps following the path (temporal timing: at the
   * catch-up speed) until it is.
   */
  double settle_distance = 0.1;
  /** Settling: speed per meter to the goal along the final tangent, 1/s, finite and > 0. */
  double settle_gain = 8.0;
  /** Settling: deceleration of the approach (speed <= sqrt(2 a d)), m/s², finite and > 0. */
  double settle_deceleration = 2.0;
  /** Settling: largest speed, m/s, finite and > 0. */
  double max_settle_speed = 0.5;
  /** Also turn in place to the goal heading after the position settled. */
  bool settle_heading = false;
  /** Heading reached when within this, rad, finite and > 0. */
  double heading_tolerance = 0.01;
  /** Settling: angular velocity per radian of heading error, 1/s, finite and > 0. */
  double heading_gain = 6.0;
  /** Settling: largest |ω| turning to the goal heading, rad/s, finite and > 0. */
  double max_settle_angular_velocity = 3.0;
  /** How long a tolerance must hold, s, finite and >= 0. */
  double settle_time = 0.05;
  /** Settling: a robot slower than this (m/s, finite, >= 0) for stop_time (s, finite, >= 0) is done. */
  double stop_speed = 0.005;
  double stop_time = 0.5;  ///< s, see stop_speed
  /**
   * Time allowed after the trajectory's duration before ExitReason::timeout, s, finite and > 0;
   * with temporal timing, after the re-timed end (eq. 6b: at most the duration later).
   */
  double settle_timeout = 2.0;

  /**
   * Checks every field.
   * @param prefix put before each field name, e.g. "pursuit." gives
   *        "pursuit.track_width must be finite and > 0, got 0".
   * @throws InvalidArgument naming the first bad field.
   */
  void validate(std::string_view prefix = "") const;
};

/** Everything a PurePursuit tick decided, for the wheel controllers and for telemetry. */
struct PursuitOutput {
  double time = 0.0;          ///< s since the first accepted tick (which is at time 0)
  double v = 0.0;             ///< forward velocity command, m/s (negative when reversed)
  double omega = 0.0;         ///< angular velocity command, rad/s, counter-clockwise
  double acceleration = 0.0;  ///< forward acceleration feedforward, m/s²
  double angular_acceleration = 0.0;  ///< rad/s²
  double left_velocity = 0.0;         ///< left wheel target, m/s
  double right_velocity = 0.0;        ///< right wheel target, m/s
  double left_acceleration = 0.0;     ///< left wheel acceleration feedforward, m/s²
  double right_acceleration = 0.0;    ///< right wheel acceleration feedforward, m/s²
  double curvature = 0.0;             ///< commanded curvature ω / v in the robot frame, 1/m
  double reference_curvature = 0.0;   ///< planned curvature fed forward (robot frame), 1/m
  double reference_time = 0.0;        ///< trajectory time sampled for the speed, s
  double reference_velocity = 0.0;    ///< the trajectory's velocity there (signed), m/s
  PathSample closest;                 ///< closest point of the path
  std::size_t closest_index = 0;      ///< its segment index
  Vec2 lookahead_point;               ///< m
  double lookahead_s = 0.0;           ///< arc length of the lookahead point, m
  double lookahead_distance = 0.0;    ///< lookahead radius used, m
  LookaheadSource lookahead_source = LookaheadSource::intersection;
  /** Lateral offset from the path, m, positive left of the direction of travel. */
  double cross_track_error = 0.0;
  /** Planned arc length at this time minus the closest point's, m (positive: behind schedule). */
  double along_track_error = 0.0;
  /** Path heading (as the robot should face) minus the robot's heading, rad. */
  double heading_error = 0.0;
  double distance_to_goal = 0.0;      ///< straight-line distance to the goal, m
  std::size_t visited_segments = 0;   ///< segments the closest-point search projected on this tick
  bool recovery_search = false;         ///< off the path: the bounded recovery window was searched
  bool limited = false;               ///< a speed limit or the rate limit cut the speed this tick
  bool input_rejected = false;        ///< the pose or dt was not usable; the last command is held
  PursuitState state = PursuitState::following;
  bool done = false;                  ///< state is done or fault
  ExitReason exit_reason = ExitReason::none;  ///< why it is done (none while running, fault on a fault)
  PursuitFault fault = PursuitFault::none;
};

/**
 * Adaptive pure pursuit on a Path with the speeds of a Trajectory (docs/pursuit.md).
 *
 * Each tick: the closest point (windowed forward search, PathCursor), the lookahead distance
 * (LookaheadConfig), the lookahead point (circle-path intersection, never moving backwards,
 * extended along the final tangent past the end), the curvature (SteeringLaw), the speed from
 * the trajectory (PursuitTiming), speed limits that slow sharp corners rather than cut them, a
 * rate limit, and wheel targets through DifferentialKinematics. When the trajectory is over the
 * state machine settles the robot on the goal and reports done with an ExitReason.
 *
 * A reversed path (Path::reversed()) is driven backwards: the robot faces away from the
 * direction of travel and the commands are negative.
 *
 * Holds the path and trajectory by value; update() is noexcept, allocates nothing, and its cost
 * does not grow with the path's length (output().visited_segments measures it).
 * @code
 * tread::Path path = tread::Path::quintic({{0, 0, 0}, {3, 2, 0}});
 * tread::Trajectory plan = tread::Trajectory::generate(path, {.max_velocity = 2, .max_acceleration = 2});
 * tread::PurePursuit pursuit(path, plan, {.track_width = 0.3});
 * while (!pursuit.done()) {
 *   tread::PursuitOutput out = pursuit.update(odometry.pose(), 0.01);
 *   drive(out.left_velocity, out.right_velocity);
 * }
 * @endcode
 */
class PurePursuit {
 public:
  /**
   * @param path the geometry to follow.
   * @param trajectory its time parameterization (Trajectory::generate(path, ...)).
   * @param config validated here.
   * @throws InvalidArgument for a bad config field, or a trajectory whose length or start pose
   *         differs from the path's ("trajectory.length() must equal path.length() (2.5), got 3").
   */
  PurePursuit(Path path, Trajectory trajectory, const PurePursuitConfig& config);
  /** Generates the trajectory from constraints. @throws InvalidArgument as Trajectory::generate. */
  PurePursuit(Path path, const Constraints& constraints, const PurePursuitConfig& config);
  /** Follows a trajectory alone (its path: path_from_trajectory). */
  PurePursuit(Trajectory trajectory, const PurePursuitConfig& config);

  /**
   * One tick.
   * @param pose robot pose estimate (m, m, rad).
   * @param dt seconds since the last tick, kMinDt (1e-6) to kMaxDt (1) (tread/tick.hpp).
   * @param measured_speed the robot's measured forward speed, m/s, for the stop exit; without
   *        it the commanded speed is used.
   * @return the commands; a pose that is not finite (or beyond kMaxReading) or a dt outside
   *         [kMinDt, kMaxDt] holds the last command, does not advance the motion's clock, and
   *         sets input_rejected (a fault after max_rejected_ticks in a row).
   */
  PursuitOutput update(const Pose2& pose, double dt,
                       std::optional<double> measured_speed = std::nullopt) noexcept;

  /** Starts over: following from the start of the path, clock 0. */
  void reset() noexcept;

  /** Stops the motion with a fault (used by Follower for sensor faults): exit_reason fault. */
  void stop(PursuitFault fault) noexcept;

  const PursuitOutput& output() const noexcept { return output_; }
  bool done() const noexcept { return output_.done; }
  PursuitState state() const noexcept { return output_.state; }
  ExitReason exit_reason() const noexcept { return output_.exit_reason; }
  PursuitFault fault() const noexcept { return output_.fault; }
  /** The robot pose at the end of the trajectory (heading as the robot faces). */
  const Pose2& goal() const noexcept { return goal_; }
  const Path& path() const noexcept { return path_; }
  const Trajectory& trajectory() const noexcept { return trajectory_; }
  const PurePursuitConfig& config() const noexcept { return config_; }

 private:
  void finish(ExitReason reason) noexcept;
  /** What the temporal timing's catch-up is computed from (eq. 6, 6b). */
  struct CatchUpInput {
    double planned_speed = 0.0;      // m/s, the schedule's speed (virtual frame)
    double along_track_error = 0.0;  // m, positive behind schedule
    double curvature = 0.0;          // 1/m, the path's at the robot (0 off the path)
    double place_speed = 0.0;        // m/s, the plan's speed where the robot is
  };
  /** The temporal timing's speed, its catch-up within the plan's limits (eq. 6, 6b). */
  double catch_up_speed(const CatchUpInput& in, double& planned_acceleration, std::optional<double> measured_speed,
                        double dt) const noexcept;
  void settle(const Pose2& virtual_pose, double dt, double speed_for_exit) noexcept;

  Path path_;
  Trajectory trajectory_;
  PurePursuitConfig config_;
  DifferentialKinematics kinematics_;
  PathCursor cursor_;
  SlewRateLimiter speed_limiter_;
  ErrorExit position_exit_;
  ErrorExit heading_exit_;
  SpeedExit stop_exit_;
  Pose2 goal_;
  Vec2 end_tangent_;      // unit direction of travel at the end
  double sign_ = 1.0;     // -1 when reversed
  double start_speed_ = 0.0;
  double end_speed_ = 0.0;
  double plan_peak_speed_ = 0.0;          // the plan's largest |v|, m/s
  double plan_peak_wheel_speed_ = 0.0;    // its largest |wheel speed|, m/s
  double plan_acceleration_ = 0.0;        // its largest |tangential acceleration|, m/s²
  double plan_wheel_acceleration_ = 0.0;  // its largest |wheel acceleration|, m/s²
  double time_ = 0.0;
  double delay_ = 0.0;  // s the temporal schedule was moved back by re-timing (eq. 6b)
  // Where the last lookups of each per-tick query landed, so the next starts there (O(1) per tick
  // instead of a binary search over the whole plan).
  std::size_t clock_hint_ = 0;
  std::size_t reference_hint_ = 0;
  std::size_t position_hint_ = 0;
  std::size_t distance_hint_ = 0;
  std::size_t ahead_hint_ = 0;
  double last_speed_ = 0.0;  // virtual-frame speed command of the last tick, m/s
  std::uint32_t rejected_ = 0;
  bool started_ = false;  // the first accepted tick happened (it is at time 0)
  bool position_settled_ = false;
  PursuitOutput output_;
};

}  // namespace tread
