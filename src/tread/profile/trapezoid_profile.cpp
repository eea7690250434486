#include "tread/profile/trapezoid_profile.hpp"

#include <algorithm>
#include <cmath>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {

void TrapezoidConstraints::validate() const {
  // Ranges, not signs: a denormal limit passes "> 0" and gives an infinite duration.
  require_range("max_velocity", max_velocity, range::kLimit);
  require_range("max_acceleration", max_acceleration, range::kLimit);
}

TrapezoidProfile::TrapezoidProfile(const TrapezoidConstraints& constraints,
                                   const ProfileBoundary& start, const ProfileBoundary& goal)
    : constraints_(constraints), start_(start), goal_(goal) {
  constraints.validate();
  const double v_max = constraints.max_velocity;
  const double a_max = constraints.max_acceleration;
  require_range("start.position", start.position, range::kCoordinate);
  require_in_range("start.velocity", start.velocity, -v_max, v_max);
  require_range("goal.position", goal.position, range::kCoordinate);
  require_in_range("goal.velocity", goal.velocity, -v_max, v_max);

  // docs/derivations/trapezoid.md: eq. 1 is the displacement of the direct ramp v0 -> vf at
  // full acceleration; a longer move needs a bump above that ramp (direction +1), a shorter one
  // a dip below it (direction -1, which is where overshoot-and-return lives).
  const double distance = goal.position - start.position;
  const double dv = goal.velocity - start.velocity;
  const double direct = std::abs(dv) * (start.velocity + goal.velocity) / (2.0 * a_max);
  const double direction = distance >= direct ? 1.0 : -1.0;

  // Mirror so that the first phase accelerates in +: u0, uf, d are the mirrored data.
  const double u0 = direction * start.velocity;
  const double uf = direction * goal.velocity;
  const double d = direction * distance;

  // Eq. 2: the peak of the triangle that covers d; eq. 3: clip it to the velocity limit.
  const double peak_squared = a_max * d + 0.5 * (u0 * u0 + uf * uf);
  double peak = std::sqrt(std::max(peak_squared, 0.0));
  peak = std::max(peak, std::max(u0, uf));  // guards rounding: the peak is never below either end
  double cruise_time = 0.0;
  if (peak > v_max) {
    peak = v_max;
    const double ramps = (2.0 * v_max * v_max - u0 * u0 - uf * uf) / (2.0 * a_max);
    cruise_time = std::max((d - ramps) / v_max, 0.0);
  }
  phase_durations_ = {std::max((peak - u0) / a_max, 0.0), cruise_time,
                      std::max((peak - uf) / a_max, 0.0)};
  phase_accelerations_ = {direction * a_max, 0.0, -direction * a_max};

  double t = 0.0;
  ProfileState state{start.position, start.velocity, phase_accelerations_[0]};
  for (std::size_t i = 0; i < 3; ++i) {
    const double a = phase_accelerations_[i];
    const double tau = phase_durations_[i];
    phase_start_times_[i] = t;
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
  if (t >= phase_start_times_[2]) {
    // The last phase is evaluated back from the goal so the end state is exact.
    const double left = duration_ - t;
    const double a = phase_accelerations_[2];
    return {goal_.position - (goal_.velocity - 0.5 * a * left) * left,
            goal_.velocity - a * left, a};
  }
  const std::size_t i = t >= phase_start_times_[1] ? 1 : 0;
  const ProfileState& s = phase_starts_[i];
  const double tau = t - phase_start_times_[i];
  return {s.position + (s.velocity + 0.5 * s.acceleration * tau) * tau,
          s.velocity + s.acceleration * tau, s.acceleration};
}

}  // namespace tread
