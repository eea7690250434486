#include "tread/profile/trapezoid_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "profile_test_support.hpp"

using tread::ProfileBoundary;
using tread::ProfileState;
using tread::TrapezoidConstraints;
using tread::TrapezoidProfile;
using tread::profile_testing::message_of;

namespace {
TrapezoidProfile make(double v_max, double a_max, double p0, double v0, double pf, double vf) {
  return TrapezoidProfile({.max_velocity = v_max, .max_acceleration = a_max},
                          {.position = p0, .velocity = v0}, {.position = pf, .velocity = vf});
}
}  // namespace

TEST(TrapezoidProfile, RestToRestTriangleTakesTwiceTheRootOfDistanceOverAcceleration) {
  // Never reaches 10 m/s: accelerate for half the distance, decelerate for the other half.
  const auto profile = make(10.0, 2.0, 0.0, 0.0, 1.0, 0.0);
  EXPECT_NEAR(profile.duration(), 2.0 * std::sqrt(1.0 / 2.0), 1e-15);
  const ProfileState mid = profile.sample(profile.duration() / 2);
  EXPECT_NEAR(mid.position, 0.5, 1e-15);
  EXPECT_NEAR(mid.velocity, std::sqrt(2.0 * 2.0 * 0.5), 1e-15);
  EXPECT_EQ(profile.phase_durations()[1], 0.0);
}

TEST(TrapezoidProfile, RestToRestTrapezoidTakesDistanceOverSpeedPlusSpeedOverAcceleration) {
  const auto profile = make(1.0, 2.0, 0.0, 0.0, 3.0, 0.0);
  EXPECT_NEAR(profile.duration(), 3.0 / 1.0 + 1.0 / 2.0, 1e-15);
  EXPECT_NEAR(profile.phase_durations()[0], 0.5, 1e-15);
  EXPECT_NEAR(profile.phase_durations()[1], 2.5, 1e-15);
  EXPECT_NEAR(profile.phase_durations()[2], 0.5, 1e-15);
  const ProfileState cruising = profile.sample(1.0);
  EXPECT_NEAR(cruising.position, 0.25 + 0.5, 1e-15);
  EXPECT_EQ(cruising.velocity, 1.0);
  EXPECT_EQ(cruising.acceleration, 0.0);
}

TEST(TrapezoidProfile, GoalBehindStartIsTheMirrorImage) {
  const auto forward = make(1.0, 2.0, 1.0, 0.0, 4.0, 0.0);
  const auto backward = make(1.0, 2.0, 1.0, 0.0, -2.0, 0.0);
  EXPECT_DOUBLE_EQ(forward.duration(), backward.duration());
  for (double t = 0.0; t <= forward.duration(); t += 0.01) {
    const ProfileState f = forward.sample(t);
    const ProfileState b = backward.sample(t);
    EXPECT_NEAR(f.position - 1.0, 1.0 - b.position, 1e-12);
    EXPECT_NEAR(f.velocity, -b.velocity, 1e-12);
    EXPECT_NEAR(f.acceleration, -b.acceleration, 1e-12);
  }
}

TEST(TrapezoidProfile, CruiseWithMovingEndsMatchesHandSolution) {
  // 0.5 m/s -> 2 m/s at 1 m/s^2 covers 1.875 m; 2 m/s -> 1 m/s covers 1.5 m; 10 m in total.
  const auto profile = make(2.0, 1.0, 0.0, 0.5, 10.0, 1.0);
  EXPECT_NEAR(profile.phase_durations()[0], 1.5, 1e-14);
  EXPECT_NEAR(profile.phase_durations()[1], (10.0 - 1.875 - 1.5) / 2.0, 1e-14);
  EXPECT_NEAR(profile.phase_durations()[2], 1.0, 1e-14);
}

TEST(TrapezoidProfile, StartTooFastToStopOvershootsAndComesBack) {
  // 2 m/s needs 2 m to stop at 1 m/s^2, but the goal is 0.1 m ahead: brake through zero,
  // come back, and arrive at rest. By hand: the reverse peak is sqrt(2^2 - 0.1) = sqrt(1.9).
  const auto profile = make(3.0, 1.0, 0.0, 2.0, 0.1, 0.0);
  const double peak = std::sqrt(1.9);
  EXPECT_NEAR(profile.duration(), (2.0 + peak) + peak, 1e-14);
  double furthest = -1.0;
  for (double t = 0.0; t <= profile.duration(); t += 1e-3) {
    furthest = std::max(furthest, profile.sample(t).position);
  }
  EXPECT_NEAR(furthest, 2.0, 1e-6);
  EXPECT_EQ(profile.sample(profile.duration()), (ProfileState{0.1, 0.0, 0.0}));
}

TEST(TrapezoidProfile, StartMovingAwayTurnsAround) {
  // -1 m/s away from a goal 1 m ahead: stop (0.5 m behind), then a 1.5 m rest-to-rest triangle.
  const auto profile = make(5.0, 1.0, 0.0, -1.0, 1.0, 0.0);
  EXPECT_NEAR(profile.duration(), 1.0 + 2.0 * std::sqrt(1.5), 1e-14);
  EXPECT_NEAR(profile.sample(1.0).position, -0.5, 1e-14);
}

TEST(TrapezoidProfile, IdenticalStartAndGoalTakesNoTime) {
  const auto profile = make(1.0, 1.0, 2.0, 0.5, 2.0, 0.5);
  EXPECT_EQ(profile.duration(), 0.0);
  EXPECT_EQ(profile.sample(0.0), (ProfileState{2.0, 0.5, 0.0}));
}

TEST(TrapezoidProfile, SampleClampsOutsideTheProfile) {
  const auto profile = make(1.0, 2.0, 0.0, 0.0, 3.0, 0.0);
  EXPECT_EQ(profile.sample(-5.0), profile.sample(0.0));
  EXPECT_EQ(profile.sample(std::nan("")), profile.sample(0.0));
  EXPECT_EQ(profile.sample(0.0), (ProfileState{0.0, 0.0, 2.0}));
  EXPECT_EQ(profile.sample(100.0), (ProfileState{3.0, 0.0, 0.0}));
  EXPECT_EQ(profile.sample(std::numeric_limits<double>::infinity()), profile.sample(100.0));
}

TEST(TrapezoidProfile, BuildingAndSamplingAllocateNothing) {
  tread::testing::AllocationCounter counter;
  const auto profile = make(1.0, 2.0, 0.0, 0.3, 3.0, -0.2);
  double sum = 0.0;
  for (int i = 0; i <= 100; ++i) sum += profile.sample(0.05 * i).position;
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_EQ(counter.count(), 0u);
}

TEST(TrapezoidProfile, RandomProfilesRespectLimitsAndReachTheGoal) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kProfiles = 10000;
  for (int n = 0; n < kProfiles; ++n) {
    const double v_max = 0.1 + 4.0 * unit(rng);
    const double a_max = 0.1 + 8.0 * unit(rng);
    const double p0 = -5.0 + 10.0 * unit(rng);
    const double pf = -5.0 + 10.0 * unit(rng);
    // Include ends exactly at the limit and at rest.
    auto velocity = [&] {
      const double u = unit(rng);
      if (u < 0.1) return 0.0;
      if (u < 0.15) return v_max;
      if (u < 0.2) return -v_max;
      return v_max * (2.0 * unit(rng) - 1.0);
    };
    const double v0 = velocity();
    const double vf = velocity();
    const auto profile = make(v_max, a_max, p0, v0, pf, vf);
    const double total = profile.duration();
    ASSERT_TRUE(std::isfinite(total) && total >= 0.0) << n;
    double sum_of_phases = 0.0;
    for (double d : profile.phase_durations()) {
      ASSERT_GE(d, 0.0);
      sum_of_phases += d;
    }
    ASSERT_NEAR(sum_of_phases, total, 1e-12 * (1.0 + total));

    const ProfileState begin = profile.sample(0.0);
    ASSERT_EQ(begin.position, p0);
    ASSERT_EQ(begin.velocity, v0);
    const ProfileState end = profile.sample(total);
    ASSERT_EQ(end.position, pf);
    ASSERT_EQ(end.velocity, vf);

    // Limits at samples, continuity of position and velocity, and position = integral of v.
    constexpr int kSteps = 64;
    const double dt = total / kSteps;
    ProfileState previous = begin;
    for (int k = 1; k <= kSteps; ++k) {
      const ProfileState s = profile.sample(k * dt);
      ASSERT_TRUE(std::isfinite(s.position) && std::isfinite(s.velocity) &&
                  std::isfinite(s.acceleration));
      ASSERT_LE(std::abs(s.velocity), v_max * (1.0 + 1e-12)) << n;
      ASSERT_LE(std::abs(s.acceleration), a_max * (1.0 + 1e-12)) << n;
      ASSERT_LE(std::abs(s.velocity - previous.velocity), a_max * dt * (1.0 + 1e-9) + 1e-12);
      // Trapezoid rule on v is exact to O(a dt^2) for piecewise-linear v.
      const double integral = 0.5 * (s.velocity + previous.velocity) * dt;
      ASSERT_NEAR(s.position - previous.position, integral, a_max * dt * dt + 1e-12) << n;
      previous = s;
    }
  }
}

TEST(TrapezoidProfile, RejectsBadLimitsWithTheUniformMessage) {
  EXPECT_EQ(message_of([] { make(0.0, 1.0, 0.0, 0.0, 1.0, 0.0); }),
            "max_velocity must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(message_of([] { make(-1.0, 1.0, 0.0, 0.0, 1.0, 0.0); }),
            "max_velocity must be finite and in [1e-06, 1e+06], got -1");
  EXPECT_EQ(message_of([] { make(std::nan(""), 1.0, 0.0, 0.0, 1.0, 0.0); }),
            "max_velocity must be finite and in [1e-06, 1e+06], got nan");
  EXPECT_EQ(message_of([] { make(1.0, std::numeric_limits<double>::infinity(), 0.0, 0.0, 1.0, 0.0); }),
            "max_acceleration must be finite and in [1e-06, 1e+06], got inf");
  EXPECT_EQ(message_of([] { make(1.0, -2.0, 0.0, 0.0, 1.0, 0.0); }),
            "max_acceleration must be finite and in [1e-06, 1e+06], got -2");
  EXPECT_EQ(message_of([] { TrapezoidConstraints{.max_velocity = 1.0, .max_acceleration = 0.0}.validate(); }),
            "max_acceleration must be finite and in [1e-06, 1e+06], got 0");
}

TEST(TrapezoidProfile, RejectsBadBoundariesWithTheUniformMessage) {
  EXPECT_EQ(message_of([] { make(1.0, 1.0, std::nan(""), 0.0, 1.0, 0.0); }),
            "start.position must be finite and in [-1e+06, 1e+06], got nan");
  EXPECT_EQ(message_of([] { make(1.0, 1.0, 0.0, std::nan(""), 1.0, 0.0); }),
            "start.velocity must be finite and in [-1e+06, 1e+06], got nan");
  EXPECT_EQ(message_of([] { make(1.0, 1.0, 0.0, std::numeric_limits<double>::infinity(), 1.0, 0.0); }),
            "start.velocity must be finite and in [-1e+06, 1e+06], got inf");
  EXPECT_EQ(message_of([] { make(1.0, 1.0, 0.0, 0.0, -std::numeric_limits<double>::infinity(), 0.0); }),
            "goal.position must be finite and in [-1e+06, 1e+06], got -inf");
  EXPECT_EQ(message_of([] { make(2.0, 1.0, 0.0, 0.0, 1.0, std::nan("")); }),
            "goal.velocity must be finite and in [-1e+06, 1e+06], got nan");
}

// Issue 9, part 9: translated from the peers' unit tests. (0, 3) -> (1, 1) at 4 m/s^2 is one
// ramp of 0.5 s; its mirror image (0, -3) -> (-1, -1) took 1.5 s (the wrong root of eq. 2).
TEST(TrapezoidProfile, DirectRampWithBothVelocitiesNegativeIsTheMirrorOfThePositiveOne) {
  const auto forward = make(4.0, 4.0, 0.0, 3.0, 1.0, 1.0);
  const auto backward = make(4.0, 4.0, 0.0, -3.0, -1.0, -1.0);
  EXPECT_NEAR(forward.duration(), 0.5, 1e-15);
  EXPECT_NEAR(backward.duration(), 0.5, 1e-15);
  for (double t = 0.0; t <= 0.5; t += 0.01) {
    const ProfileState f = forward.sample(t);
    const ProfileState b = backward.sample(t);
    EXPECT_NEAR(b.position, -f.position, 1e-15) << t;
    EXPECT_NEAR(b.velocity, -f.velocity, 1e-15) << t;
    EXPECT_EQ(b.acceleration, -f.acceleration) << t;
    EXPECT_EQ(b.acceleration, 4.0) << t;
  }
}

namespace {
/** Re-plans from the profile's own sample every tick, as a mechanism's loop does. */
ProfileState replan_every_tick(const ProfileBoundary& start, const ProfileBoundary& goal,
                               double seconds, double tick) {
  ProfileState state{start.position, start.velocity, 0.0};
  const auto ticks = static_cast<int>(std::lround(seconds / tick));
  for (int k = 0; k < ticks; ++k) {
    const TrapezoidProfile profile({.max_velocity = 4.0, .max_acceleration = 4.0},
                                   {state.position, state.velocity}, goal);
    state = profile.sample(tick);
  }
  return state;
}
}  // namespace

TEST(TrapezoidProfile, ReplannedEveryTickAlongADirectRampReachesTheGoalInEitherDirection) {
  // Each re-plan starts on the ramp to within rounding; it must keep the ramp, not alternate
  // with the 1.5 s detour (which ended at (-1.019 m, -0.92 m/s)).
  for (double sign : {1.0, -1.0}) {
    const ProfileState end =
        replan_every_tick({0.0, sign * 3.0}, {sign * 1.0, sign * 1.0}, 0.6, 0.01);
    EXPECT_NEAR(end.position, sign * 1.0, 1e-12) << sign;
    EXPECT_NEAR(end.velocity, sign * 1.0, 1e-12) << sign;
  }
}

TEST(TrapezoidProfile, StartBeyondTheVelocityLimitBrakesAtTheAccelerationLimit) {
  // 3 m/s with a 1 m/s limit at 2 m/s^2: 1 s of braking covers 2 m; then 7.75 m at 1 m/s and
  // 0.5 s to stop (0.25 m): 9.25 s in all.
  const auto profile = make(1.0, 2.0, 0.0, 3.0, 10.0, 0.0);
  EXPECT_NEAR(profile.brake_duration(), 1.0, 1e-15);
  EXPECT_NEAR(profile.duration(), 9.25, 1e-14);
  EXPECT_EQ(profile.sample(0.0), (ProfileState{0.0, 3.0, -2.0}));
  EXPECT_EQ(profile.sample(0.5), (ProfileState{1.25, 2.0, -2.0}));
  EXPECT_NEAR(profile.sample(1.0).position, 2.0, 1e-15);
  EXPECT_EQ(profile.sample(1.0).velocity, 1.0);
  EXPECT_NEAR(profile.phase_durations()[1], 7.75, 1e-14);
  EXPECT_EQ(profile.sample(9.25), (ProfileState{10.0, 0.0, 0.0}));
}

TEST(TrapezoidProfile, StartBeyondTheLimitMovingAwayBrakesStraightIntoTheTurnAround) {
  // -3 m/s with a 1 m/s limit, goal 5 m ahead: the brake (+2 m/s^2) and the turn-around
  // toward the goal are one acceleration, with no pause at -1 m/s.
  const auto profile = make(1.0, 2.0, 0.0, -3.0, 5.0, 0.0);
  EXPECT_NEAR(profile.brake_duration(), 1.0, 1e-15);
  const double tb = profile.brake_duration();
  EXPECT_EQ(profile.sample(tb - 1e-9).acceleration, 2.0);
  EXPECT_EQ(profile.sample(tb + 1e-9).acceleration, 2.0);
  for (double t = tb; t <= profile.duration(); t += 0.01) {
    EXPECT_LE(std::abs(profile.sample(t).velocity), 1.0 + 1e-12) << t;
  }
  EXPECT_EQ(profile.sample(profile.duration()), (ProfileState{5.0, 0.0, 0.0}));
}

TEST(TrapezoidProfile, GoalVelocityBeyondTheLimitIsClampedAndReported) {
  const auto clamped = make(1.0, 2.0, 0.0, 0.0, 5.0, -3.0);
  EXPECT_TRUE(clamped.goal_velocity_clamped());
  EXPECT_EQ(clamped.goal(), (ProfileBoundary{5.0, -1.0}));
  EXPECT_EQ(clamped.sample(clamped.duration()), (ProfileState{5.0, -1.0, 0.0}));
  const auto within = make(1.0, 2.0, 0.0, 0.0, 5.0, -1.0);
  EXPECT_FALSE(within.goal_velocity_clamped());
  EXPECT_EQ(within.duration(), clamped.duration());
}

TEST(TrapezoidProfile, RandomStartsBeyondTheLimitBrakeBackAndReachTheGoal) {
  std::mt19937_64 rng(9009);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 0; n < 5000; ++n) {
    const double v_max = 0.1 + 4.0 * unit(rng);
    const double a_max = 0.1 + 8.0 * unit(rng);
    const double v0 = (unit(rng) < 0.5 ? -1.0 : 1.0) * v_max * (1.0 + 3.0 * unit(rng));
    const double vf = v_max * (2.0 * unit(rng) - 1.0);
    const auto profile = make(v_max, a_max, -5.0 + 10.0 * unit(rng), v0, -5.0 + 10.0 * unit(rng), vf);
    const double brake = profile.brake_duration();
    ASSERT_NEAR(brake, (std::abs(v0) - v_max) / a_max, 1e-12 * (1.0 + brake)) << n;
    ASSERT_EQ(profile.sample(0.0).velocity, v0);
    ASSERT_EQ(profile.sample(0.0).acceleration, -std::copysign(a_max, v0));
    ASSERT_EQ(profile.sample(profile.duration()).velocity, vf);
    for (int k = 0; k <= 100; ++k) {
      const double t = brake + (profile.duration() - brake) * k / 100.0;
      ASSERT_LE(std::abs(profile.sample(t).velocity), v_max * (1.0 + 1e-12)) << n << " " << t;
      ASSERT_LE(std::abs(profile.sample(t).acceleration), a_max) << n;
    }
  }
}
