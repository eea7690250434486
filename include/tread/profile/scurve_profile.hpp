#pragma once
/** @file Time-optimal jerk-limited 1-D profile ("S-curve") between arbitrary states. */
#include <array>
#include <cstddef>
#include <optional>

#include "tread/profile/profile_state.hpp"

namespace tread {

/** Limits of an S-curve; the same bound applies both ways (min = -max). */
struct SCurveConstraints {
  double max_velocity = 1.0;      ///< m/s, in [1e-6, 1e6]
  double max_acceleration = 1.0;  ///< m/s^2, in [1e-6, 1e6]
  double max_jerk = 1.0;          ///< m/s^3, in [1e-6, 1e6]

  /**
   * Throws unless all three limits are in [1e-6, 1e6] (include/tread/ranges.hpp).
   * @throws InvalidArgument "max_jerk must be finite and in [1e-06, 1e+06], got 0" (or the other names).
   */
  void validate() const;
  constexpr bool operator==(const SCurveConstraints&) const = default;
};

/** One constant-jerk piece of an S-curve. */
struct SCurveSegment {
  double start_time = 0.0;  ///< s since the profile's start
  double duration = 0.0;    ///< s, > 0
  double jerk = 0.0;        ///< m/s^3 throughout the piece
  ProfileState start;       ///< state at start_time
  constexpr bool operator==(const SCurveSegment&) const = default;
};

/**
 * The fastest motion from a start state (position, velocity, acceleration) to a goal state
 * with |v| <= max_velocity, |a| <= max_acceleration and |jerk| <= max_jerk. The jerk is
 * piecewise constant at -max_jerk, 0 or +max_jerk: at most seven pieces (accelerate, hold the
 * acceleration limit, ease off, cruise at the velocity limit, and the mirror image to the goal),
 * any of which may vanish, plus at most two braking pieces first when the start is outside the
 * limits or cannot avoid leaving them (docs/derivations/scurve.md).
 *
 * The start may be anything finite: a start beyond the velocity or acceleration limit, or one
 * whose acceleration will carry it past the velocity limit before it can be ramped to zero, is
 * first brought back with the largest jerk (a brake pre-profile, as Ruckig does). The goal must
 * lie within the limits and be reachable without leaving them.
 *
 * Durations agree with Ruckig's to 1e-6 s on the reference and random test problems; the rare
 * exceptions (Ruckig not shortest, or ending off target within its tolerance) are listed in
 * docs/derivations/scurve.md, section 6.
 * Construction allocates nothing (a fixed array of at most kMaxSegments pieces).
 * @code
 * tread::SCurveProfile profile({.max_velocity = 2.0, .max_acceleration = 4.0, .max_jerk = 20.0},
 *                              {.position = 0.0, .velocity = 0.0, .acceleration = 0.0},
 *                              {.position = 3.0, .velocity = 0.5, .acceleration = 0.0});
 * tread::SCurveState s = profile.sample(0.5 * profile.duration());
 * std::optional<double> at_one_meter = profile.time_left_until(1.0);  // s from the start
 * @endcode
 */
class SCurveProfile {
 public:
  /** Two braking pieces plus the seven of the main profile. */
  static constexpr std::size_t kMaxSegments = 9;

  /**
   * Plans the profile.
   * @param constraints the limits, validated here.
   * @param start position (m), velocity (m/s), acceleration (m/s^2) at t = 0; position in [-1e6, 1e6], velocity and acceleration in [-1e6, 1e6].
   * @param goal position (in [-1e6, 1e6]), velocity and acceleration at t = duration(); |velocity| <=
   *        max_velocity, |acceleration| <= max_acceleration, and the velocity the goal had when
   *        its acceleration was last zero, velocity - acceleration * |acceleration| /
   *        (2 max_jerk), within [-max_velocity, max_velocity].
   * @throws InvalidArgument for a limit that is not finite and > 0, a non-finite start value,
   *         or a goal outside the limits, e.g. "goal.acceleration must be finite and in [-4, 4],
   *         got 5"; also, in principle, "SCurveProfile found no feasible profile ..." when
   *         rounding defeats even the loose tolerances (not seen in 40,000 extreme problems).
   */
  SCurveProfile(const SCurveConstraints& constraints, const ProfileState& start,
                const ProfileState& goal);

  /** Total time from start to goal, seconds (brake included). */
  double duration() const noexcept { return duration_; }

  /** Time spent braking back into the limits before the main profile, seconds (often 0). */
  double brake_duration() const noexcept { return brake_duration_; }

  /**
   * The state t seconds after the start; t is clamped to [0, duration()] (NaN reads as 0).
   * At and after the end this is the end state with jerk 0; it equals the goal to 1e-8.
   * @param t seconds since the start.
   */
  SCurveState sample(double t) const noexcept;

  /**
   * Seconds from the profile's start until it first reaches position (WPILib's TimeLeftUntil:
   * the profile is planned from the current state, so its start is "now"). 0 when the start is
   * there; duration() at the latest when position is the goal. A position within 1e-12 (relative
   * to 1 + |position|) counts as reached, so a turn-around exactly there is found.
   * @param position meters.
   * @return seconds in [0, duration()], or std::nullopt when the profile never gets there (or
   *         position is not finite).
   */
  std::optional<double> time_left_until(double position) const noexcept;

  /** Number of pieces with a positive duration (0 when the start already is the goal). */
  std::size_t segment_count() const noexcept { return segment_count_; }

  /** The i-th piece, i < segment_count(). */
  const SCurveSegment& segment(std::size_t i) const noexcept { return segments_[i]; }

  const SCurveConstraints& constraints() const noexcept { return constraints_; }
  const ProfileState& start() const noexcept { return start_; }
  const ProfileState& goal() const noexcept { return goal_; }

 private:
  SCurveConstraints constraints_;
  ProfileState start_;
  ProfileState goal_;
  std::array<SCurveSegment, kMaxSegments> segments_{};
  std::size_t segment_count_ = 0;
  ProfileState end_{};
  double duration_ = 0.0;
  double brake_duration_ = 0.0;
};

}  // namespace tread
