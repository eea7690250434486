#include "tread/profile/trapezoid_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tread/error.hpp"
#include "tread/profile/detail/first_time_at.hpp"
#include "tread/ranges.hpp"

namespace tread {

void TrapezoidConstraints::validate() const {
  // Ranges, not signs: a denormal limit passes "> 0" and gives an infinite duration.
  require_range("max_velocity", max_velocity, range::kLimit);
  require_range("max_acceleration", max_acceleration, range::kLimit);
}

namespace {

/** The main profile (no brake) in the frame eq. 4 mirrors it into; durations in seconds. */
struct MainPlan {
  double direction = 1.0;  // +1: the first phase accelerates in +
  double accelerate = 0.0;
  double cruise = 0.0;
  double decelerate = 0.0;
};

/**
 * Eq. 1-3 (docs/derivations/trapezoid.md) from (p0, v0) to (pf, vf), |v0|, |vf| <= V. A move
 * that is the direct ramp to within rounding is planned as the ramp (eq. 5), so that a
 * profile re-planned from its own samples keeps the plan it started with.
 */
MainPlan plan_main(double p0, double v0, double pf, double vf, double V, double A) noexcept {
  const double distance = pf - p0;
  const double direct = std::abs(vf - v0) * (v0 + vf) / (2.0 * A);  // eq. 1
  const double gap = distance - direct;
  // Eq. 5: the rounding in distance and direct is a few ulp of the positions and of the
  // ramps' lengths; 64 ulp of their sum bounds it with room for a re-planned start's rounding.
  const double scale = std::abs(p0) + std::abs(pf) + (v0 * v0 + vf * vf) / (2.0 * A);
  constexpr double kUlp = std::numeric_limits<double>::epsilon();
  MainPlan plan;
  if (std::abs(gap) <= 64.0 * kUlp * scale) {
    // The ramp is the first phase in the direction of the velocity change, so that the mirror
    // image of the problem gives the mirror image of the plan.
    plan.direction = vf >= v0 ? 1.0 : -1.0;
    plan.accelerate = std::abs(vf - v0) / A;
    return plan;
  }
  // Eq. 4: a bump above the direct ramp when the move is longer, a dip below it when shorter;
  // mirrored so that it always bumps.
  plan.direction = gap > 0.0 ? 1.0 : -1.0;
  const double u0 = plan.direction * v0;
  const double uf = plan.direction * vf;
  const double d = plan.direction * distance;
  // Eq. 2 as an excess over the higher end: u^2 = max(u0, uf)^2 + A |gap| has one root above
  // max(u0, uf) even when both ends are negative (the other root, -u, is not a peak).
  const double higher = std::max(u0, uf);
  double peak = std::max(std::sqrt(higher * higher + A * std::abs(gap)), higher);
  if (peak > V) {  // eq. 3
    peak = V;
    const double ramps = (2.0 * V * V - u0 * u0 - uf * uf) / (2.0 * A);
    plan.cruise = std::max((d - ramps) / V, 0.0);
  }
  plan.accelerate = std::max((peak - u0) / A, 0.0);
  plan.decelerate = std::max((peak - uf) / A, 0.0);
  return plan;
}

}  // namespace

TrapezoidProfile::TrapezoidProfile(const TrapezoidConstraints& constraints,
                                   const ProfileBoundary& start, const ProfileBoundary& goal)
    : constraints_(constraints), start_(start), goal_(goal) {
  constraints.validate();
  const double v_max = constraints.max_velocity;
  const double a_max = constraints.max_acceleration;
  // Ranges, not only finiteness: a 1e300 m/s start braked at 1e-6 m/s^2 needs an infinite distance.
  constexpr Range kState{-range::kLimit.max, range::kLimit.max};
  require_range("start.position", start.position, range::kCoordinate);
  require_range("start.velocity", start.velocity, kState);
  require_range("goal.position", goal.position, range::kCoordinate);
  require_range("goal.velocity", goal.velocity, kState);
  if (std::abs(goal.velocity) > v_max) {
    goal_.velocity = std::copysign(v_max, goal.velocity);
    goal_velocity_clamped_ = true;
  }

  // Eq. 6: a start beyond the velocity limit brakes back to it at full acceleration first.
  double brake_acceleration = 0.0;
  if (std::abs(start.velocity) > v_max) {
    brake_acceleration = -std::copysign(a_max, start.velocity);
    brake_duration_ = (std::abs(start.velocity) - v_max) / a_max;
  }
  const double braked_velocity = std::clamp(start.velocity, -v_max, v_max);
  const double braked_position =
      start.position + 0.5 * (start.velocity + braked_velocity) * brake_duration_;

  const MainPlan plan = plan_main(braked_position, braked_velocity, goal_.position,
                                  goal_.velocity, v_max, a_max);
  phase_durations_ = {plan.accelerate, plan.cruise, plan.decelerate};
  durations_ = {brake_duration_, plan.accelerate, plan.cruise, plan.decelerate};
  accelerations_ = {brake_acceleration, plan.direction * a_max, 0.0, -plan.direction * a_max};

  double t = 0.0;
  ProfileState state{start.position, start.velocity, 0.0};
  for (std::size_t i = 0; i < kPhases; ++i) {
    const double a = accelerations_[i];
    const double tau = durations_[i];
    start_times_[i] = t;
    phase_starts_[i] = {state.position, state.velocity, a};
    state.position += (state.velocity + 0.5 * a * tau) * tau;
    state.velocity += a * tau;
    t += tau;
  }
  duration_ = t;
}

ProfileState TrapezoidProfile::sample(double t) const noexcept {
  if (!(t > 0.0)) t = 0.0;
  if (t >= duration_) return {goal_.position, goal_.velocity, 0.0};
  if (t >= start_times_[3]) {
    // The last phase is evaluated back from the goal so the end state is exact.
    const double left = duration_ - t;
    const double a = accelerations_[3];
    return {goal_.position - (goal_.velocity - 0.5 * a * left) * left,
            goal_.velocity - a * left, a};
  }
  // The first phase that lasts and has not ended (at t = 0 that is the first that lasts).
  std::size_t i = 0;
  while (i < 2 && (durations_[i] <= 0.0 || t >= start_times_[i] + durations_[i])) ++i;
  const ProfileState& s = phase_starts_[i];
  const double tau = t - start_times_[i];
  return {s.position + (s.velocity + 0.5 * s.acceleration * tau) * tau,
          s.velocity + s.acceleration * tau, s.acceleration};
}

std::optional<double> TrapezoidProfile::time_left_until(double position) const noexcept {
  if (!std::isfinite(position)) return std::nullopt;
  std::array<detail::MotionPiece, kPhases> pieces{};
  std::size_t count = 0;
  for (std::size_t i = 0; i < kPhases; ++i) {
    if (!(durations_[i] > 0.0)) continue;
    // Each piece starts where sample() puts it (the last phase is sampled back from the goal).
    const ProfileState s = i == 3 ? sample(start_times_[3]) : phase_starts_[i];
    pieces[count++] = {start_times_[i], durations_[i], s.position, s.velocity, accelerations_[i],
                       0.0};
  }
  if (count == 0) pieces[count++] = {0.0, 0.0, goal_.position, goal_.velocity, 0.0, 0.0};
  return detail::first_time_at(position, pieces.data(), count);
}

}  // namespace tread
