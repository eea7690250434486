#pragma once
/** @file Time-optimal velocity- and acceleration-limited 1-D profile (trapezoid or triangle). */
#include <array>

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
 * Every start and goal inside the velocity limit is allowed: a goal behind the start, a start
 * moving away from the goal, and a start too fast to stop in time (the profile overshoots and
 * comes back) are all handled. Where WPILib's TrapezoidProfile returns a continuous profile the
 * two agree; where it cannot (a start too fast to stop before the goal) this profile stays
 * continuous and time-optimal.
 *
 * The object is an immutable plan: build once, then sample. It allocates nothing.
 * @code
 * tread::TrapezoidProfile profile({.max_velocity = 1.5, .max_acceleration = 3.0},
 *                                 {.position = 0.0, .velocity = 0.0},
 *                                 {.position = 2.0, .velocity = 0.0});
 * double total = profile.duration();                 // s
 * tread::ProfileState mid = profile.sample(total / 2);  // position ~1.0 m
 * @endcode
 */
class TrapezoidProfile {
 public:
  /**
   * Plans the profile.
   * @param constraints the limits, validated here.
   * @param start position (m, in [-1e6, 1e6]) and velocity (m/s, |v| <= max_velocity) at t = 0.
   * @param goal position (m, in [-1e6, 1e6]) and velocity (m/s, |v| <= max_velocity) at t = duration().
   * @throws InvalidArgument when a limit is not finite and > 0, a position is not finite, or a
   *         velocity is outside [-max_velocity, max_velocity], e.g.
   *         "start.velocity must be finite and in [-1, 1], got 2".
   */
  TrapezoidProfile(const TrapezoidConstraints& constraints, const ProfileBoundary& start,
                   const ProfileBoundary& goal);

  /** Total time from start to goal, seconds (0 when start == goal). */
  double duration() const noexcept { return duration_; }

  /**
   * The state t seconds after the start. t is clamped to [0, duration()] (NaN reads as 0):
   * before the start this is the start state with the acceleration of the first phase that
   * lasts, at and after the end it is exactly the goal with acceleration 0.
   * @param t seconds since the start.
   */
  ProfileState sample(double t) const noexcept;

  /** Durations of the three phases (accelerate, cruise, decelerate), seconds, each >= 0. */
  const std::array<double, 3>& phase_durations() const noexcept { return phase_durations_; }

  const TrapezoidConstraints& constraints() const noexcept { return constraints_; }
  const ProfileBoundary& start() const noexcept { return start_; }
  const ProfileBoundary& goal() const noexcept { return goal_; }

 private:
  TrapezoidConstraints constraints_;
  ProfileBoundary start_;
  ProfileBoundary goal_;
  std::array<double, 3> phase_durations_{};
  std::array<double, 3> phase_accelerations_{};  // m/s^2 during each phase
  std::array<double, 3> phase_start_times_{};    // s
  std::array<ProfileState, 3> phase_starts_{};   // state at the start of each phase
  double duration_ = 0.0;
};

}  // namespace tread
