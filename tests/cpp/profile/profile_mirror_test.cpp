// Both profiles are exact in every direction: the profile of the mirrored problem (every
// position and velocity negated) is the mirrored profile (issue 9, part 9).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tread/profile/scurve_profile.hpp"
#include "tread/profile/trapezoid_profile.hpp"

using tread::ProfileBoundary;
using tread::ProfileState;
using tread::SCurveProfile;
using tread::TrapezoidProfile;

namespace {

/** A velocity that is often exactly 0, at a limit, or (for a start) beyond it. */
double pick_velocity(std::mt19937_64& rng, double limit, double beyond) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u = unit(rng);
  if (u < 0.1) return 0.0;
  if (u < 0.15) return limit;
  if (u < 0.2) return -limit;
  return beyond * limit * (2.0 * unit(rng) - 1.0);
}

}  // namespace

TEST(ProfileMirror, TrapezoidOfTheMirroredProblemIsTheMirroredProfile) {
  std::mt19937_64 rng(1909);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int ramps = 0;
  for (int n = 0; n < 20000; ++n) {
    const double v_max = 0.1 + 4.0 * unit(rng);
    const double a_max = 0.1 + 8.0 * unit(rng);
    const double p0 = -5.0 + 10.0 * unit(rng);
    const double v0 = pick_velocity(rng, v_max, 1.5);
    const double vf = pick_velocity(rng, v_max, 1.0);
    double pf = -5.0 + 10.0 * unit(rng);
    if (n % 4 == 0 && std::abs(v0) <= v_max) {
      // The exact tie of eq. 5: the goal is where the direct ramp ends.
      pf = p0 + std::abs(vf - v0) * (v0 + vf) / (2.0 * a_max);
      ++ramps;
    }
    const TrapezoidProfile forward({v_max, a_max}, {p0, v0}, {pf, vf});
    const TrapezoidProfile mirrored({v_max, a_max}, {-p0, -v0}, {-pf, -vf});
    const double total = forward.duration();
    ASSERT_NEAR(mirrored.duration(), total, 1e-12 * (1.0 + total)) << n;
    if (n % 4 == 0 && std::abs(v0) <= v_max) {
      ASSERT_NEAR(total, std::abs(vf - v0) / a_max, 1e-9) << n << ": a ramp, not a detour";
    }
    const double scale = 1.0 + std::abs(p0) + std::abs(pf) + v_max * total;
    for (int k = 0; k <= 50; ++k) {
      const double t = total * k / 50.0;
      const ProfileState f = forward.sample(t);
      const ProfileState m = mirrored.sample(t);
      ASSERT_NEAR(m.position, -f.position, 1e-12 * scale) << n << " t=" << t;
      ASSERT_NEAR(m.velocity, -f.velocity, 1e-12 * (1.0 + v_max)) << n << " t=" << t;
    }
  }
  EXPECT_GT(ramps, 3000);
}

TEST(ProfileMirror, SCurveOfTheMirroredProblemIsTheMirroredProfile) {
  std::mt19937_64 rng(2718);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  int compared = 0;
  while (compared < 5000) {
    const double v_max = log_uniform(0.05, 10.0);
    const double a_max = log_uniform(0.05, 30.0);
    const double j_max = log_uniform(0.1, 1000.0);
    const ProfileState start{-5.0 + 10.0 * unit(rng), pick_velocity(rng, v_max, 1.4),
                             pick_velocity(rng, a_max, 1.4)};
    const ProfileState goal{-5.0 + 10.0 * unit(rng), pick_velocity(rng, v_max, 1.0),
                            pick_velocity(rng, a_max, 1.0)};
    const double settled = goal.velocity - goal.acceleration * std::abs(goal.acceleration) /
                                               (2.0 * j_max);
    if (std::abs(settled) > v_max) continue;
    ++compared;
    const tread::SCurveConstraints limits{v_max, a_max, j_max};
    const SCurveProfile forward(limits, start, goal);
    const SCurveProfile mirrored(limits, {-start.position, -start.velocity, -start.acceleration},
                                 {-goal.position, -goal.velocity, -goal.acceleration});
    const double total = forward.duration();
    ASSERT_NEAR(mirrored.duration(), total, 1e-9 * (1.0 + total)) << compared;
    ASSERT_EQ(mirrored.segment_count(), forward.segment_count()) << compared;
    for (std::size_t i = 0; i < forward.segment_count(); ++i) {
      ASSERT_EQ(mirrored.segment(i).jerk, -forward.segment(i).jerk) << compared << " piece " << i;
    }
    const double scale = 1.0 + std::abs(start.position) + std::abs(goal.position);
    for (int k = 0; k <= 50; ++k) {
      const double t = total * k / 50.0;
      const tread::SCurveState f = forward.sample(t);
      const tread::SCurveState m = mirrored.sample(t);
      ASSERT_NEAR(m.position, -f.position, 1e-9 * scale) << compared << " t=" << t;
      ASSERT_NEAR(m.velocity, -f.velocity, 1e-9 * (1.0 + v_max)) << compared << " t=" << t;
      ASSERT_NEAR(m.acceleration, -f.acceleration, 1e-9 * (1.0 + a_max)) << compared;
    }
  }
}
