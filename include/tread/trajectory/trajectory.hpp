#pragma once
/**
 * @file
 * Trajectory: a Path with a time parameterization that is time-optimal for the velocity and
 * acceleration limits of a Constraints and exact (every limit holds at every instant, not only at
 * stored states). docs/derivations/time_parameterization.md derives it.
 */
#include <cstddef>
#include <span>
#include <vector>

#include "tread/geometry/pose2.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/constraints.hpp"

namespace tread {

/**
 * The state of a trajectory at one time.
 *
 * Signs follow WPILib's convention for differential drives: velocity and acceleration are along
 * the robot's forward axis, so they are negative when the robot drives backwards; heading is the
 * robot's heading (the path tangent + π when reversed); curvature is dheading/ds in the robot's
 * frame, so angular_velocity == velocity * curvature always holds.
 */
struct TrajectoryState {
  double t = 0.0;                   ///< time since the start, seconds
  double s = 0.0;                   ///< arc length travelled along the path, meters (always increasing)
  Pose2 pose;                       ///< robot pose: x, y (m), heading (rad, in (-π, π])
  double velocity = 0.0;            ///< forward velocity, m/s (negative when reversed)
  double angular_velocity = 0.0;    ///< rad/s, counter-clockwise positive
  double acceleration = 0.0;        ///< d velocity / dt, m/s²
  double jerk = 0.0;                ///< d acceleration / dt, m/s³ (0 without max_jerk)
  double curvature = 0.0;           ///< robot-frame curvature, 1/m
  double left_velocity = 0.0;       ///< left wheel velocity, m/s (== velocity if track_width is 0)
  double right_velocity = 0.0;      ///< right wheel velocity, m/s
  double left_acceleration = 0.0;   ///< left wheel acceleration, m/s²
  double right_acceleration = 0.0;  ///< right wheel acceleration, m/s²

  constexpr bool operator==(const TrajectoryState&) const = default;
};

/** One timed sample of a recorded or optimized trajectory (Trajectory::from_samples). */
struct TimedSample {
  double t = 0.0;         ///< seconds
  Pose2 pose;             ///< robot pose: x, y (m), heading (rad; the robot's, also when backing up)
  double velocity = 0.0;  ///< forward velocity, m/s (negative when the robot drives backwards)

  constexpr bool operator==(const TimedSample&) const = default;
};

/**
 * An immutable time-parameterized path.
 *
 * Between stored states the motion is a closed-form polynomial in time (constant acceleration per
 * arc-length segment; constant jerk per piece with max_jerk), so sample(t) is exact at any t.
 * @code
 * tread::Path path = tread::Path::quintic({{0, 0, 0}, {3, 2, 0}});
 * tread::Trajectory trajectory = tread::Trajectory::generate(
 *     path, {.max_velocity = 3.0, .max_acceleration = 2.5, .max_centripetal_acceleration = 2.0,
 *            .track_width = 0.6, .max_wheel_speed = 3.0});
 * tread::TrajectoryState state = trajectory.sample(0.5);
 * @endcode
 */
class Trajectory {
 public:
  /**
   * Time-parameterizes path under constraints.
   * @throws InvalidArgument for an invalid field (see Constraints::validate) or an infeasible
   *         request: a start or end velocity above a limit or unreachable within the path's length;
   *         the message names the constraint, the distance along the path and the waypoint segment.
   */
  static Trajectory generate(const Path& path, const Constraints& constraints);

  /**
   * Motion chaining: the trajectories one after another. Each part must start where the previous
   * one ends (position within 1e-6 m, heading within 1e-6 rad) with the same velocity (sign
   * included, within 1e-9 m/s), so the robot never stops at a joint unless both velocities are 0.
   * Generate the next part with start_velocity equal to the previous end_velocity.
   * @throws InvalidArgument if parts is empty or a joint does not match.
   */
  static Trajectory join(std::span<const Trajectory> parts);

  /**
   * A trajectory that passes through timed samples exactly (another planner's output, such as
   * Choreo's): sample(t_i) gives sample i's position, heading and velocity. Between samples the
   * robot moves along the chord with the cubic s(τ) that matches both samples' arc length and
   * speed. Where the velocity changes sign between two samples the robot stops at the linearly
   * interpolated zero crossing (an inserted state with velocity 0), so every part drives one
   * way; the parts are joined there. Consecutive samples at the same position hold the robot
   * still (a turn in place is not kept: the heading follows the path).
   * @param samples at least 2, finite, t strictly increasing; they must move the robot.
   * @param track_width m, finite and >= 0: sets left/right wheel speeds of the states.
   * @throws InvalidArgument naming the sample index and the rule broken.
   */
  static Trajectory from_samples(std::span<const TimedSample> samples, double track_width = 0.0);
  /** join({*this, next}). */
  Trajectory then(const Trajectory& next) const;

  /** Total time, seconds. */
  double duration() const noexcept { return duration_; }
  /** Total arc length, meters. */
  double length() const noexcept { return length_; }
  /**
   * The time the same path takes without max_jerk (the jerk-free optimum), seconds; equals
   * duration() when max_jerk is not set.
   */
  double jerk_free_duration() const noexcept { return jerk_free_duration_; }
  /** Number of stored pieces of motion (polynomial pieces in time). */
  std::size_t size() const noexcept;

  /** The state at time t, seconds; t is clamped to [0, duration] (NaN gives the start). */
  TrajectoryState sample(double t) const noexcept;
  /**
   * As sample(t), but the piece holding t is searched outward from hint (a piece index, updated
   * to the one found): O(1) when t moves a little between calls, as it does per tick.
   */
  TrajectoryState sample(double t, std::size_t& hint) const noexcept;
  /**
   * States at many times (any order).
   * @param times seconds. @param out one state per time (out.size() must equal times.size()).
   */
  void sample_many(std::span<const double> times, std::span<TrajectoryState> out) const noexcept;
  /**
   * The first time the robot has travelled arc length s, seconds; s is clamped to [0, length]
   * (NaN gives 0).
   */
  double time_at_distance(double s) const noexcept;
  /** As time_at_distance(s), searching outward from hint (a piece index, updated): O(1) per tick. */
  double time_at_distance(double s, std::size_t& hint) const noexcept;

  /** The start state (sample(0)). */
  TrajectoryState start_state() const noexcept { return sample(0.0); }
  /** The end state (sample(duration)). */
  TrajectoryState end_state() const noexcept { return sample(duration_); }

  /** One polynomial piece of the motion along s: s(τ) = s + v τ + a τ²/2 + j τ³/6. */
  struct Segment {
    double t = 0.0;                ///< start time within the part, s
    double s = 0.0;                ///< arc length at the start, m
    double v = 0.0;                ///< speed at the start, m/s (>= 0)
    double a = 0.0;                ///< tangential acceleration at the start, m/s²
    double j = 0.0;                ///< jerk over the piece, m/s³
    std::size_t grid = 0;          ///< index of the geometry point at or before s
  };
  /** A geometry point: the path sampled where the time parameterization placed a node. */
  struct GridPoint {
    double s = 0.0;          ///< m
    double x = 0.0;          ///< m
    double y = 0.0;          ///< m
    double heading = 0.0;     ///< path tangent, rad
    double curvature = 0.0;   ///< path curvature, 1/m
    double dheading = 0.0;    ///< dheading/ds of the path's interpolation here, 1/m
    double dcurvature = 0.0;  ///< dκ/ds of the path's interpolation here, 1/m²
  };

 private:
  struct Part {
    double t_offset = 0.0;
    double s_offset = 0.0;
    double duration = 0.0;
    double length = 0.0;
    bool reversed = false;
    double half_track = 0.0;
    std::vector<GridPoint> grid;
    std::vector<Segment> segments;  // segments.back() is a terminal entry at t = duration
  };
  Trajectory() = default;
  TrajectoryState sample_part(const Part& part, double t, std::size_t& hint) const noexcept;

  std::vector<Part> parts_;
  double duration_ = 0.0;
  double length_ = 0.0;
  double jerk_free_duration_ = 0.0;

  friend struct TrajectoryBuilder;
};

}  // namespace tread
