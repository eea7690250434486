#include "tread/profile/scurve_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "allocation_counter.hpp"
#include "profile_test_support.hpp"

using tread::ProfileState;
using tread::SCurveConstraints;
using tread::SCurveProfile;
using tread::SCurveState;
using tread::profile_testing::message_of;

namespace {
SCurveProfile make(double v_max, double a_max, double j_max, ProfileState start, ProfileState goal) {
  return SCurveProfile({.max_velocity = v_max, .max_acceleration = a_max, .max_jerk = j_max}, start,
                       goal);
}
ProfileState at(double position, double velocity = 0.0, double acceleration = 0.0) {
  return {position, velocity, acceleration};
}
double jerk_of(const SCurveProfile& p, std::size_t i) { return p.segment(i).jerk; }
}  // namespace

TEST(SCurveProfile, RestToRestWithoutReachingLimitsTakesFourJerkPieces) {
  // +J for tau, -J for 2 tau, +J for tau covers 2 J tau^3, so T = 4 (d / (2 J))^(1/3).
  const double J = 2.0, d = 0.5;
  const auto profile = make(10.0, 10.0, J, at(0.0), at(d));
  const double tau = std::cbrt(d / (2.0 * J));
  EXPECT_NEAR(profile.duration(), 4.0 * tau, 1e-12);
  ASSERT_EQ(profile.segment_count(), 3u);
  EXPECT_NEAR(profile.segment(1).duration, 2.0 * tau, 1e-12);
  const SCurveState mid = profile.sample(2.0 * tau);
  EXPECT_NEAR(mid.position, d / 2, 1e-12);
  EXPECT_NEAR(mid.velocity, J * tau * tau, 1e-12);
}

TEST(SCurveProfile, RestToRestWithAccelerationPlateausMatchesHandSolution) {
  // A = 1, J = 2: ramps of 0.5 s; a 1 s plateau peaks at 1.5 m/s after 2 s and covers 1.5 m.
  // The symmetric move is 3 m in 4 s.
  const auto profile = make(10.0, 1.0, 2.0, at(0.0), at(3.0));
  EXPECT_NEAR(profile.duration(), 4.0, 1e-12);
  const SCurveState peak = profile.sample(2.0);
  EXPECT_NEAR(peak.velocity, 1.5, 1e-12);
  EXPECT_NEAR(peak.position, 1.5, 1e-12);
  EXPECT_NEAR(profile.sample(1.0).acceleration, 1.0, 1e-15);
  EXPECT_EQ(profile.sample(1.0).jerk, 0.0);
}

TEST(SCurveProfile, FullSevenPieceProfileCruisesAtTheVelocityLimit) {
  // As above but capped at 1.5 m/s: 6 m = 3 m of ramps + 2 s of cruise, 6 s in total.
  const auto profile = make(1.5, 1.0, 2.0, at(0.0), at(6.0));
  EXPECT_NEAR(profile.duration(), 6.0, 1e-12);
  ASSERT_EQ(profile.segment_count(), 7u);
  const double expected[7] = {0.5, 1.0, 0.5, 2.0, 0.5, 1.0, 0.5};
  const double jerks[7] = {2.0, 0.0, -2.0, 0.0, -2.0, 0.0, 2.0};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_NEAR(profile.segment(i).duration, expected[i], 1e-12) << i;
    EXPECT_EQ(jerk_of(profile, i), jerks[i]) << i;
  }
  EXPECT_EQ(profile.sample(3.0).velocity, 1.5);
}

TEST(SCurveProfile, VelocityLimitWithoutAccelerationPlateau) {
  // J = 1, V = 1, A large: ramp +J 1 s, -J 1 s reaches 1 m/s over 1 m; cruise; mirror.
  const auto profile = make(1.0, 5.0, 1.0, at(0.0), at(5.0));
  EXPECT_NEAR(profile.duration(), 4.0 + 3.0, 1e-12);
  EXPECT_NEAR(profile.sample(3.5).velocity, 1.0, 1e-12);
}

TEST(SCurveProfile, GoalBehindStartIsTheMirrorImage) {
  const auto forward = make(1.5, 1.0, 2.0, at(1.0, 0.2, -0.3), at(5.0, 0.4, 0.5));
  const auto backward = make(1.5, 1.0, 2.0, at(1.0, -0.2, 0.3), at(-3.0, -0.4, -0.5));
  EXPECT_NEAR(forward.duration(), backward.duration(), 1e-12);
  for (double t = 0.0; t <= forward.duration(); t += 0.01) {
    const SCurveState f = forward.sample(t);
    const SCurveState b = backward.sample(t);
    EXPECT_NEAR(f.position - 1.0, 1.0 - b.position, 1e-9);
    EXPECT_NEAR(f.velocity, -b.velocity, 1e-9);
    EXPECT_NEAR(f.acceleration, -b.acceleration, 1e-9);
  }
}

TEST(SCurveProfile, StartBeyondTheVelocityLimitBrakesFirst) {
  // 1.5 m/s with a 1 m/s limit and J = 1: jerk -1 for 1 s brings v back to exactly 1 m/s
  // (with a = -1); the rest is an ordinary profile.
  const auto profile = make(1.0, 10.0, 1.0, at(0.0, 1.5, 0.0), at(20.0));
  EXPECT_NEAR(profile.brake_duration(), 1.0, 1e-12);
  const SCurveState braked = profile.sample(1.0);
  EXPECT_NEAR(braked.velocity, 1.0, 1e-12);
  EXPECT_NEAR(braked.acceleration, -1.0, 1e-12);
  for (double t = 1.0; t <= profile.duration(); t += 0.01) {
    EXPECT_LE(std::abs(profile.sample(t).velocity), 1.0 + 1e-9) << t;
  }
}

TEST(SCurveProfile, StartThatWouldInevitablyOvershootTheVelocityLimitBrakes) {
  // v = 0.9 of 1 m/s with a = 1 and J = 1 would reach 1.4 m/s before a could be ramped away.
  const auto profile = make(1.0, 2.0, 1.0, at(0.0, 0.9, 1.0), at(10.0));
  EXPECT_GT(profile.brake_duration(), 0.0);
  EXPECT_EQ(profile.segment(0).jerk, -1.0);
}

TEST(SCurveProfile, StartBeyondTheAccelerationLimitRampsBackToIt) {
  // a = 3 with a 1 m/s^2 limit and J = 4: 0.5 s of jerk -4 to get to 1 m/s^2.
  const auto profile = make(10.0, 1.0, 4.0, at(0.0, 0.0, 3.0), at(5.0));
  EXPECT_NEAR(profile.brake_duration(), 0.5, 1e-12);
  EXPECT_NEAR(profile.sample(0.5).acceleration, 1.0, 1e-12);
  for (double t = 0.5; t <= profile.duration(); t += 0.01) {
    EXPECT_LE(std::abs(profile.sample(t).acceleration), 1.0 + 1e-12) << t;
  }
}

TEST(SCurveProfile, MovingGoalIsReachedWithItsVelocityAndAcceleration) {
  const ProfileState goal{2.0, 0.7, -0.4};
  const auto profile = make(1.0, 2.0, 5.0, at(0.0, -0.3, 0.5), goal);
  const SCurveState end = profile.sample(profile.duration());
  EXPECT_NEAR(end.position, goal.position, 1e-10);
  EXPECT_NEAR(end.velocity, goal.velocity, 1e-10);
  EXPECT_NEAR(end.acceleration, goal.acceleration, 1e-10);
}

TEST(SCurveProfile, IdenticalStartAndGoalTakesNoTime) {
  const auto profile = make(1.0, 1.0, 1.0, at(0.3, 1.0, 0.0), at(0.3, 1.0, 0.0));
  EXPECT_EQ(profile.duration(), 0.0);
  EXPECT_EQ(profile.segment_count(), 0u);
  EXPECT_EQ(profile.sample(5.0), (SCurveState{0.3, 1.0, 0.0, 0.0}));
}

TEST(SCurveProfile, SampleClampsOutsideTheProfile) {
  const auto profile = make(1.5, 1.0, 2.0, at(0.0), at(6.0));
  EXPECT_EQ(profile.sample(-1.0), profile.sample(0.0));
  EXPECT_EQ(profile.sample(std::nan("")), profile.sample(0.0));
  EXPECT_EQ(profile.sample(0.0), (SCurveState{0.0, 0.0, 0.0, 2.0}));
  const SCurveState after = profile.sample(100.0);
  EXPECT_EQ(after, profile.sample(std::numeric_limits<double>::infinity()));
  EXPECT_NEAR(after.position, 6.0, 1e-12);
  EXPECT_EQ(after.jerk, 0.0);
}

TEST(SCurveProfile, BuildingAndSamplingAllocateNothing) {
  tread::testing::AllocationCounter counter;
  const auto profile = make(1.2, 2.0, 7.0, at(0.0, 1.5, 3.0), at(-2.0, 0.1, 0.2));
  double sum = 0.0;
  for (int i = 0; i <= 100; ++i) sum += profile.sample(0.05 * i).position;
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_EQ(counter.count(), 0u);
}

namespace {
struct RandomProblem {
  double v_max, a_max, j_max;
  ProfileState start, goal;
  bool start_inside;  // within the limits and not bound to leave them
};

RandomProblem random_problem(std::mt19937_64& rng, bool allow_outside) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  auto pick = [&](double limit, double spread) {
    const double u = unit(rng);
    if (u < 0.15) return 0.0;
    if (u < 0.22) return limit;
    if (u < 0.29) return -limit;
    return spread * limit * (2.0 * unit(rng) - 1.0);
  };
  for (;;) {
    RandomProblem p{};
    p.v_max = log_uniform(0.05, 10.0);
    p.a_max = log_uniform(0.05, 30.0);
    p.j_max = log_uniform(0.1, 1000.0);
    const double spread = allow_outside ? 1.4 : 1.0;
    p.start = {-5.0 + 10.0 * unit(rng), pick(p.v_max, spread), pick(p.a_max, spread)};
    p.goal = {unit(rng) < 0.05 ? p.start.position : -5.0 + 10.0 * unit(rng), pick(p.v_max, 1.0),
              pick(p.a_max, 1.0)};
    const double settled =
        p.goal.velocity - p.goal.acceleration * std::abs(p.goal.acceleration) / (2.0 * p.j_max);
    if (std::abs(settled) > p.v_max) continue;
    const double drift = p.start.acceleration * std::abs(p.start.acceleration) / (2.0 * p.j_max);
    p.start_inside = std::abs(p.start.velocity) <= p.v_max &&
                     std::abs(p.start.acceleration) <= p.a_max &&
                     std::abs(p.start.velocity + drift) <= p.v_max;
    if (!allow_outside && !p.start_inside) continue;
    return p;
  }
}

std::string describe(const RandomProblem& p) {
  auto f = [](double x) { return tread::format_number(x); };
  return "limits (" + f(p.v_max) + ", " + f(p.a_max) + ", " + f(p.j_max) + ") start (" +
         f(p.start.position) + ", " + f(p.start.velocity) + ", " + f(p.start.acceleration) +
         ") goal (" + f(p.goal.position) + ", " + f(p.goal.velocity) + ", " +
         f(p.goal.acceleration) + ")";
}

void expect_sound(const RandomProblem& problem, int n) {
  SCOPED_TRACE(describe(problem));
  const SCurveProfile profile =
      make(problem.v_max, problem.a_max, problem.j_max, problem.start, problem.goal);
  const double total = profile.duration();
  ASSERT_TRUE(std::isfinite(total) && total >= 0.0) << n;

  // Pieces: positive durations, contiguous increasing start times, jerk in {-J, 0, +J},
  // continuous position, velocity and acceleration across every boundary.
  double t = 0.0;
  for (std::size_t i = 0; i < profile.segment_count(); ++i) {
    const auto& seg = profile.segment(i);
    ASSERT_GT(seg.duration, 0.0) << n;
    ASSERT_NEAR(seg.start_time, t, 1e-12 * (1.0 + t)) << n;
    ASSERT_TRUE(seg.jerk == 0.0 || std::abs(seg.jerk) == problem.j_max) << n;
    if (i > 0) {
      const auto& prev = profile.segment(i - 1);
      const double tau = prev.duration, j = prev.jerk;
      const ProfileState& s = prev.start;
      const double p = s.position + tau * (s.velocity + tau * (0.5 * s.acceleration + tau * j / 6));
      const double v = s.velocity + tau * (s.acceleration + 0.5 * j * tau);
      const double scale = 1.0 + std::abs(p);
      ASSERT_NEAR(seg.start.position, p, 1e-9 * scale) << n;
      ASSERT_NEAR(seg.start.velocity, v, 1e-9 * (1.0 + std::abs(v))) << n;
    }
    t += seg.duration;
  }
  ASSERT_NEAR(t, total, 1e-12 * (1.0 + total)) << n;

  // End state.
  const SCurveState end = profile.sample(total);
  ASSERT_NEAR(end.position, problem.goal.position, 1e-8) << n;
  ASSERT_NEAR(end.velocity, problem.goal.velocity, 1e-8) << n;
  ASSERT_NEAR(end.acceleration, problem.goal.acceleration, 1e-8) << n;

  // Samples: no NaN, limits respected (after the brake for a start outside them), time
  // monotone (position is the integral of velocity).
  const double v_bound = problem.v_max * (1.0 + 1e-9);
  const double a_bound = problem.a_max * (1.0 + 1e-9);
  constexpr int kSteps = 200;
  SCurveState previous = profile.sample(0.0);
  bool inside = problem.start_inside;
  for (int k = 1; k <= kSteps; ++k) {
    const double time = total * k / kSteps;
    const SCurveState s = profile.sample(time);
    ASSERT_TRUE(std::isfinite(s.position) && std::isfinite(s.velocity) &&
                std::isfinite(s.acceleration) && std::isfinite(s.jerk)) << n;
    if (time >= profile.brake_duration() && std::abs(s.velocity) <= v_bound) inside = true;
    if (inside) {
      ASSERT_LE(std::abs(s.velocity), v_bound) << n << " t=" << time;
    }
    if (time >= profile.brake_duration()) {
      ASSERT_LE(std::abs(s.acceleration), a_bound) << n << " t=" << time;
    }
    const double dt = total / kSteps;
    const double integral = 0.5 * (s.velocity + previous.velocity) * dt;
    ASSERT_NEAR(s.position - previous.position, integral,
                problem.j_max * dt * dt * dt + std::abs(s.acceleration - previous.acceleration) *
                dt * dt + 1e-9 * (1.0 + std::abs(s.position))) << n;
    previous = s;
  }
}
}  // namespace

TEST(SCurveProfile, RandomProfilesFromInsideTheLimitsStayInsideAndReachTheGoal) {
  std::mt19937_64 rng(20240611);
  for (int n = 0; n < 10000; ++n) expect_sound(random_problem(rng, false), n);
}

TEST(SCurveProfile, RandomProfilesFromOutsideTheLimitsBrakeBackAndReachTheGoal) {
  std::mt19937_64 rng(4711);
  int outside = 0;
  for (int n = 0; n < 10000; ++n) {
    const RandomProblem problem = random_problem(rng, true);
    outside += problem.start_inside ? 0 : 1;
    expect_sound(problem, n);
  }
  EXPECT_GT(outside, 2000);
}

TEST(SCurveProfile, RejectsBadLimitsWithTheUniformMessage) {
  EXPECT_EQ(message_of([] { make(0.0, 1.0, 1.0, at(0.0), at(1.0)); }),
            "max_velocity must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(message_of([] { make(std::nan(""), 1.0, 1.0, at(0.0), at(1.0)); }),
            "max_velocity must be finite and in [1e-06, 1e+06], got nan");
  EXPECT_EQ(message_of([] { make(1.0, -1.0, 1.0, at(0.0), at(1.0)); }),
            "max_acceleration must be finite and in [1e-06, 1e+06], got -1");
  EXPECT_EQ(message_of([] { make(1.0, 1.0, 0.0, at(0.0), at(1.0)); }),
            "max_jerk must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(message_of([] {
              make(1.0, 1.0, std::numeric_limits<double>::infinity(), at(0.0), at(1.0));
            }),
            "max_jerk must be finite and in [1e-06, 1e+06], got inf");
  EXPECT_EQ(message_of([] {
              SCurveConstraints{.max_velocity = 1.0, .max_acceleration = 1.0, .max_jerk = -3.0}
                  .validate();
            }),
            "max_jerk must be finite and in [1e-06, 1e+06], got -3");
}

TEST(SCurveProfile, RejectsNonFiniteStartWithTheUniformMessage) {
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message_of([&] { make(1.0, 1.0, 1.0, at(nan), at(1.0)); }),
            "start.position must be finite and in [-1e+06, 1e+06], got nan");
  EXPECT_EQ(message_of([&] { make(1.0, 1.0, 1.0, at(0.0, inf), at(1.0)); }),
            "start.velocity must be finite and in [-1e+06, 1e+06], got inf");
  EXPECT_EQ(message_of([&] { make(1.0, 1.0, 1.0, at(0.0, 0.0, -inf), at(1.0)); }),
            "start.acceleration must be finite and in [-1e+06, 1e+06], got -inf");
}

TEST(SCurveProfile, RejectsGoalOutsideTheLimitsWithTheUniformMessage) {
  EXPECT_EQ(message_of([] { make(1.0, 1.0, 1.0, at(0.0), at(std::nan(""))); }),
            "goal.position must be finite and in [-1e+06, 1e+06], got nan");
  EXPECT_EQ(message_of([] { make(1.0, 1.0, 1.0, at(0.0), at(1.0, 1.5)); }),
            "goal.velocity must be finite and in [-1, 1], got 1.5");
  EXPECT_EQ(message_of([] { make(1.0, 4.0, 1.0, at(0.0), at(1.0, 0.0, -5.0)); }),
            "goal.acceleration must be finite and in [-4, 4], got -5");
  // Arriving at 1 m/s while decelerating at 1 m/s^2 (J = 1) means it was at 1.5 m/s before.
  EXPECT_EQ(message_of([] { make(1.0, 1.0, 1.0, at(0.0), at(1.0, 1.0, -1.0)); }),
            "goal.velocity - goal.acceleration * |goal.acceleration| / (2 max_jerk) must be in "
            "[-max_velocity, max_velocity] = [-1, 1], got 1.5");
}
