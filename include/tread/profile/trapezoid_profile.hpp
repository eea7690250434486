#pragma once
/** @file Time-optimal velocity- and acceleration-limited 1-D profile (trapezoid or triangle). */
#include <array>
#include <cstddef>
#include <optional>

#include "tread/profile/profile_state.hpp"

namespace tread {

/** Limits of a trapezoid profile. Validated when a TrapezoidProfile is built. */
struct TrapezoidConstraints {
  double max_velocity = 1.0;      ///< m/s, in [1e-6, 1e6]; the profile keeps |v| <= this
  double max_acceleration = 1.0;  ///< m/s^2, in [1e-6, 1e6]; the profile keeps |a| <= this

  /**
   * Throws unless both limits are in [1e-6, 1e6] (include/tread/ranges.hpp).
   * @throws InvalidArgument "max_velocity must be finite and in [1e-06, 1e+06], got -1" (or max_acceleration).
   */
  void validate() const;
  constexpr bool operator==(const TrapezoidConstraints&) const = default;
};

/**
 * The fastest motion from a start (position, velocity) to a goal (position, velocity) with
 * |velocity| <= max_velocity and |acceleration| <= max_acceleration: at most three phases,
 * full acceleration one way, an optional cruise at +-max_velocity, full acceleration the other
 * way (docs/derivations/trapezoid.md).
 *
 * Every finite start and goal is allowed: a goal behind the start, a start moving away from the
 * goal, and a start too fast to stop in time (the profile overshoots and comes back) are all
 * handled, the same way in either direction (the profile of the mirrored problem is the mirrored
 * profile). A start faster than max_velocity is first braked back to the limit at
 * max_acceleration (a brake phase, as Ruckig and SCurveProfile do); a goal faster than
 * max_velocity is clamped to +-max_velocity, and goal_velocity_clamped() says so. Where WPILib's
 * TrapezoidProfile returns a continuous profile the two agree; where it cannot (a start too fast
 * to stop before the goal) this profile stays continuous and time-optimal.
 *
 * The object is an immutable plan: build once, then sample. It allocates nothing.
 * @code
 * tread::TrapezoidProfile profile({.max_velocity = 1.5, .max_acceleration = 3.0},
 *                                 {.position = 0.0, .velocity = 0.0},
 *                                 {.position = 2.0, .velocity = 0.0});
 * double total = profile.duration();                 // s
 * tread::ProfileState mid = profile.sample(total / 2);  // position ~1.0 m
 * double halfway = *profile.time_left_until(1.0);      // s from the start to 1.0 m: total / 2
 * @endcode
 */
class TrapezoidProfile {
 public:
  /**
   * Plans the profile.
   * @param constraints the limits, validated here.
   * @param start position (m, in [-1e6, 1e6]) and velocity (m/s, finite) at t = 0; a velocity
   *        beyond max_velocity is braked back into the limit first.
   * @param goal position (m, in [-1e6, 1e6]) and velocity (m/s, finite) at t = duration(); a
   *        velocity beyond max_velocity is clamped to it (goal() returns the clamped goal).
   * @throws InvalidArgument when a limit is outside [1e-6, 1e6], a position outside [-1e6, 1e6]
   *         or a boundary value is not finite, e.g. "start.velocity must be finite, got nan".
   */
  TrapezoidProfile(const TrapezoidConstraints& constraints, const ProfileBoundary& start,
                   const ProfileBoundary& goal);

  /** Total time from start to goal, seconds, brake included (0 when start == goal). */
  double duration() const noexcept { return duration_; }

  /**
   * The state t seconds after the start. t is clamped to [0, duration()] (NaN reads as 0):
   * before the start this is the start state with the acceleration of the first phase that
   * lasts, at and after the end it is exactly the goal with acceleration 0.
   * @param t seconds since the start.
   */
  ProfileState sample(double t) const noexcept;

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

  /** Durations of the three phases (accelerate, cruise, decelerate), seconds, each >= 0. */
  const std::array<double, 3>& phase_durations() const noexcept { return phase_durations_; }

  /** Time spent braking a start beyond max_velocity back into the limit, seconds (often 0). */
  double brake_duration() const noexcept { return brake_duration_; }

  /** True when the requested goal velocity was beyond max_velocity and goal() is clamped. */
  bool goal_velocity_clamped() const noexcept { return goal_velocity_clamped_; }

  const TrapezoidConstraints& constraints() const noexcept { return constraints_; }
  const ProfileBoundary& start() const noexcept { return start_; }
  /** The goal the profile reaches: the requested one, its velocity clamped to the limit. */
  const ProfileBoundary& goal() const noexcept { return goal_; }

 private:
  /** Phases in time order: brake, accelerate, cruise, decelerate. */
  static constexpr std::size_t kPhases = 4;

  TrapezoidConstraints constraints_;
  ProfileBoundary start_;
  ProfileBoundary goal_;
  bool goal_velocity_clamped_ = false;
  double brake_duration_ = 0.0;
  std::array<double, 3> phase_durations_{};
  std::array<double, kPhases> durations_{};          // s, brake first
  std::array<double, kPhases> accelerations_{};      // m/s^2 during each phase
  std::array<double, kPhases> start_times_{};        // s
  std::array<ProfileState, kPhases> phase_starts_{};  // state at the start of each phase
  double duration_ = 0.0;
};

}  // namespace tread
