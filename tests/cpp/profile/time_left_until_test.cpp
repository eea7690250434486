// time_left_until(position) of both profiles: hand-solved cases, then a seeded sweep against an
// oracle that only samples the profile (issue 9, part 9).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "tread/profile/scurve_profile.hpp"
#include "tread/profile/trapezoid_profile.hpp"

using tread::ProfileState;
using tread::SCurveProfile;
using tread::TrapezoidProfile;

TEST(TimeLeftUntil, TrapezoidRestToRestMatchesTheHandSolution) {
  // 0 -> 3 m at 1 m/s, 2 m/s^2: 0.5 s ramp (0.25 m), 2.5 s cruise, 0.5 s ramp.
  const TrapezoidProfile profile({1.0, 2.0}, {0.0, 0.0}, {3.0, 0.0});
  EXPECT_EQ(profile.time_left_until(0.0), 0.0);
  EXPECT_NEAR(*profile.time_left_until(0.0625), 0.25, 1e-15);
  EXPECT_NEAR(*profile.time_left_until(0.25), 0.5, 1e-15);
  EXPECT_NEAR(*profile.time_left_until(1.75), 2.0, 1e-15);
  EXPECT_NEAR(*profile.time_left_until(3.0 - 0.0625), 3.5 - 0.25, 1e-14);
  EXPECT_EQ(profile.time_left_until(3.0), 3.5);
  EXPECT_EQ(profile.time_left_until(3.0 + 1e-9), std::nullopt);
  EXPECT_EQ(profile.time_left_until(-1e-9), std::nullopt);
  EXPECT_EQ(profile.time_left_until(std::nan("")), std::nullopt);
  EXPECT_EQ(profile.time_left_until(std::numeric_limits<double>::infinity()), std::nullopt);
}

TEST(TimeLeftUntil, TrapezoidOvershootIsFoundOnTheWayOutAndAtTheTurnAround) {
  // 2 m/s toward a goal 0.1 m ahead at 1 m/s^2: through 0.1 m at 2 - sqrt(3.8) s, turns round
  // at 2 m (t = 2 s), and comes back to 0.1 m at the end.
  const TrapezoidProfile profile({3.0, 1.0}, {0.0, 2.0}, {0.1, 0.0});
  EXPECT_NEAR(*profile.time_left_until(0.1), 2.0 - std::sqrt(3.8), 1e-15);
  EXPECT_NEAR(*profile.time_left_until(1.0), 2.0 - std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(*profile.time_left_until(2.0), 2.0, 1e-12);  // touched, not crossed
  EXPECT_EQ(profile.time_left_until(2.0 + 1e-9), std::nullopt);
  EXPECT_EQ(profile.time_left_until(-0.5), std::nullopt);
}

TEST(TimeLeftUntil, ProfileThatDoesNotMoveIsThereAtOnceAndNowhereElse) {
  const TrapezoidProfile trapezoid({1.0, 1.0}, {2.0, 0.0}, {2.0, 0.0});
  EXPECT_EQ(trapezoid.time_left_until(2.0), 0.0);
  EXPECT_EQ(trapezoid.time_left_until(2.5), std::nullopt);
  const SCurveProfile scurve({1.0, 1.0, 1.0}, {2.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
  EXPECT_EQ(scurve.time_left_until(2.0), 0.0);
  EXPECT_EQ(scurve.time_left_until(1.5), std::nullopt);
}

TEST(TimeLeftUntil, SCurveRestToRestHalfwayIsHalfTheDuration) {
  // A rest-to-rest S-curve is point-symmetric about its midpoint in time and position.
  const SCurveProfile profile({2.0, 4.0, 20.0}, {0.0, 0.0, 0.0}, {3.0, 0.0, 0.0});
  EXPECT_NEAR(*profile.time_left_until(1.5), 0.5 * profile.duration(), 1e-12);
  EXPECT_NEAR(*profile.time_left_until(3.0), profile.duration(), 1e-12);
  EXPECT_EQ(profile.time_left_until(0.0), 0.0);
  EXPECT_EQ(profile.time_left_until(3.1), std::nullopt);
}

namespace {

/**
 * The oracle: sample the profile every dt; the first sample on the far side of the target
 * (or within tolerance of it) bounds the first time from above, the one before from below.
 * Returns nullopt when no sample gets there.
 */
template <typename Profile>
std::optional<std::pair<double, double>> sampled_bracket(const Profile& profile, double target,
                                                         double dt, double tolerance) {
  const double side = profile.sample(0.0).position - target;
  if (std::abs(side) <= tolerance) return std::pair{0.0, 0.0};
  double before = 0.0;
  const int steps = static_cast<int>(std::ceil(profile.duration() / dt));
  for (int k = 1; k <= steps; ++k) {
    const double t = std::min(k * dt, profile.duration());
    const double offset = profile.sample(t).position - target;
    if (std::abs(offset) <= tolerance || (offset < 0.0) != (side < 0.0)) {
      return std::pair{before, t};
    }
    before = t;
  }
  return std::nullopt;
}

template <typename Profile>
void expect_matches_oracle(const Profile& profile, double target, int n) {
  const double dt = std::max(profile.duration(), 1e-3) / 2000.0;
  const std::optional<double> got = profile.time_left_until(target);
  const auto bracket = sampled_bracket(profile, target, dt, 1e-12 * (1.0 + std::abs(target)));
  if (bracket) {
    // Every sampled crossing is found, no later than the first sample past it and no earlier
    // than the sample before it, and the profile is at the target there.
    ASSERT_TRUE(got.has_value()) << n << " target " << target;
    ASSERT_GE(*got, bracket->first - 1e-12) << n;
    ASSERT_LE(*got, bracket->second + 1e-12) << n;
  }
  if (got) {
    ASSERT_GE(*got, 0.0);
    ASSERT_LE(*got, profile.duration());
    // The profile is at the target then (a time the sampling missed is a touch between two
    // samples, which this also checks).
    ASSERT_NEAR(profile.sample(*got).position, target, 1e-9 * (1.0 + std::abs(target))) << n;
  }
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace

TEST(TimeLeftUntil, RandomTrapezoidsAgreeWithTheSampledOracle) {
  std::mt19937_64 rng(31337);
  for (int n = 0; n < 1000; ++n) {
    const double v_max = uniform(rng, 0.1, 4.0), a_max = uniform(rng, 0.1, 8.0);
    const TrapezoidProfile profile({v_max, a_max}, {uniform(rng, -5, 5), uniform(rng, -1.3, 1.3) * v_max},
                                   {uniform(rng, -5, 5), uniform(rng, -1.0, 1.0) * v_max});
    double lo = profile.sample(0.0).position, hi = lo;
    for (int k = 0; k <= 100; ++k) {
      const double p = profile.sample(profile.duration() * k / 100.0).position;
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
    for (int i = 0; i < 8; ++i) {
      expect_matches_oracle(profile, uniform(rng, lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo)), n);
    }
    expect_matches_oracle(profile, profile.goal().position, n);
    expect_matches_oracle(profile, profile.start().position, n);
  }
}

TEST(TimeLeftUntil, RandomSCurvesAgreeWithTheSampledOracle) {
  std::mt19937_64 rng(27182);
  int n = 0;
  while (n < 500) {
    const double v_max = uniform(rng, 0.1, 4.0), a_max = uniform(rng, 0.2, 8.0);
    const double j_max = uniform(rng, 1.0, 100.0);
    const ProfileState goal{uniform(rng, -5, 5), uniform(rng, -1.0, 1.0) * v_max, 0.0};
    const SCurveProfile profile({v_max, a_max, j_max},
                                {uniform(rng, -5, 5), uniform(rng, -1.3, 1.3) * v_max,
                                 uniform(rng, -1.0, 1.0) * a_max},
                                goal);
    ++n;
    double lo = profile.sample(0.0).position, hi = lo;
    for (int k = 0; k <= 100; ++k) {
      const double p = profile.sample(profile.duration() * k / 100.0).position;
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
    for (int i = 0; i < 8; ++i) {
      expect_matches_oracle(profile, uniform(rng, lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo)), n);
    }
    const std::optional<double> at_goal = profile.time_left_until(goal.position);
    ASSERT_TRUE(at_goal.has_value()) << n;
    expect_matches_oracle(profile, goal.position, n);
  }
}
