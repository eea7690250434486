// LtvUnicycle, Ramsete and ReferenceTracker: analytic cases (the comparison with WPILib's own
// implementation is tests/python/test_pursuit_wpilib.py).
#include "tread/pursuit/chassis_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "error_message.hpp"

using namespace tread;

namespace {

Path s_curve() { return Path::quintic({{0, 0, 0}, {3, 2, 0}}); }
Trajectory plan_for(const Path& path) {
  return Trajectory::generate(path, {.max_velocity = 2.0, .max_acceleration = 2.0});
}

}  // namespace

TEST(LqrGain, SolvesADecoupledScalarRiccatiEquationExactly) {
  // x integrates its input (a = 1, b = dt); y is stable and uncontrolled; θ is driven alone.
  // For x: s = q + s − s² b² / (r + b² s), so b² s² − q b² s − q r = 0, and k = b s / (r + b² s).
  const double dt = 0.02, qx = 4.0, rv = 0.5;
  const auto g = lqr_gain_3x2({1, 0, 0, 0, 0.5, 0, 0, 0, 1}, {dt, 0, 0, 0, 0, dt}, {qx, 1.0, qx}, {rv, rv});
  const double b2 = dt * dt;
  const double s = (qx * b2 + std::sqrt(qx * qx * b2 * b2 + 4 * b2 * qx * rv)) / (2 * b2);
  const double k = dt * s / (rv + b2 * s);
  EXPECT_NEAR(g[0], k, 1e-12 * k);
  EXPECT_NEAR(g[5], k, 1e-12 * k);
  EXPECT_NEAR(g[1], 0.0, 1e-12);
  EXPECT_NEAR(g[3], 0.0, 1e-12);
}

TEST(LtvUnicycle, CommandsTheReferenceWithNoErrorAndSteersTowardALateralError) {
  const LtvUnicycle ltv({.dt = 0.01});
  const ChassisSpeeds on = ltv.calculate({1, 2, 0.3}, {1, 2, 0.3}, 1.5, 0.4);
  EXPECT_DOUBLE_EQ(on.v, 1.5);
  EXPECT_DOUBLE_EQ(on.omega, 0.4);
  const ChassisSpeeds left = ltv.calculate({0, 0, 0}, {0, 0.1, 0}, 1.5, 0.0);
  EXPECT_GT(left.omega, 0.0);  // the reference is to the left: turn left
  EXPECT_NEAR(left.v, 1.5, 1e-12);
  const ChassisSpeeds behind = ltv.calculate({0, 0, 0}, {0.1, 0, 0}, 1.5, 0.0);
  EXPECT_GT(behind.v, 1.5);
}

TEST(LtvUnicycle, TablesGainsFromMinusToPlusMaxVelocityInCentimetrePerSecondSteps) {
  const LtvUnicycle ltv({.dt = 0.02, .max_velocity = 2.0});
  const auto& speeds = ltv.table_speeds();
  // -2, -1.99, ... accumulated as a sum; the last entry is below 2 (the table is half-open).
  ASSERT_EQ(speeds.size(), 400u);
  EXPECT_EQ(speeds.front(), -2.0);
  EXPECT_NEAR(speeds.back(), 1.99, 1e-9);
  for (std::size_t i = 1; i < speeds.size(); ++i) EXPECT_NEAR(speeds[i] - speeds[i - 1], 0.01, 1e-12);
  // Between entries the gain is interpolated linearly; beyond the table the end entry is used.
  const auto a = ltv.gain(speeds[250]);
  const auto b = ltv.gain(speeds[251]);
  const auto mid = ltv.gain(0.5 * (speeds[250] + speeds[251]));
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(mid[j], 0.5 * (a[j] + b[j]), 1e-12);
  EXPECT_EQ(ltv.gain(50.0), ltv.gain(speeds.back()));
  EXPECT_EQ(ltv.gain(-50.0), ltv.gain(speeds.front()));
  EXPECT_EQ(ltv.gain(std::nan("")), ltv.gain(speeds.front()));
}

TEST(LtvUnicycle, RejectsBadSettingsNamingTheField) {
  EXPECT_EQ(tread::testing::message_of([] { LtvUnicycle({.max_velocity = 0.0}); }),
            "max_velocity must be finite and in (0, 15), got 0");
  EXPECT_EQ(tread::testing::message_of([] { LtvUnicycle({.max_error_heading = -1.0}); }),
            "max_error_heading must be finite and > 0, got -1");
}

TEST(Ramsete, MatchesItsEquationsOnAnalyticCases) {
  const Ramsete ramsete({.b = 2.0, .zeta = 0.7});
  const ChassisSpeeds on = ramsete.calculate({1, 2, 0.3}, {1, 2, 0.3}, 1.5, 0.4);
  EXPECT_DOUBLE_EQ(on.v, 1.5);
  EXPECT_DOUBLE_EQ(on.omega, 0.4);
  // Pure lateral error e_y: ω = ω_ref + b v_ref e_y (sinc(0) = 1), v = v_ref.
  const ChassisSpeeds lateral = ramsete.calculate({0, 0, 0}, {0, 0.1, 0}, 1.5, 0.0);
  EXPECT_NEAR(lateral.v, 1.5, 1e-15);
  EXPECT_NEAR(lateral.omega, 2.0 * 1.5 * 0.1, 1e-15);
  EXPECT_EQ(tread::testing::message_of([] { Ramsete({.zeta = 0.0}); }), "zeta must be finite and in (0, 1), got 0");
}

TEST(ReferenceTracker, SamplesThePoseNowAndTheFeedforwardTimeLeadLater) {
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  ReferenceTracker tracker(path, plan, Ramsete(), {.time_lead = 0.1});
  const TrajectoryState now = plan.sample(0.5);
  const TrajectoryState later = plan.sample(0.6);
  const ChassisCommand c = tracker.update({.pose = now.pose, .time = 0.5, .dt = 0.01});
  EXPECT_EQ(tracker.reference().pose, now.pose);
  EXPECT_DOUBLE_EQ(tracker.reference().velocity, later.velocity);
  EXPECT_NEAR(c.v, later.velocity, 1e-12);  // no pose error: the feedforward alone
  EXPECT_NEAR(c.omega, later.angular_velocity, 1e-12);
  EXPECT_DOUBLE_EQ(*c.acceleration, later.acceleration);
  EXPECT_FALSE(c.done);
  EXPECT_TRUE(tracker.update({.pose = now.pose, .time = plan.duration(), .dt = 0.01}).done);
}

TEST(ReferenceTracker, AngularAccelerationFeedforwardIsTheRateOfThePlannedAngularVelocity) {
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  ReferenceTracker tracker(path, plan, Ramsete());
  for (double t : {0.3, 0.7, 1.7}) {  // away from the acceleration's steps (t = 1 s)
    const double h = 1e-5;
    const double rate = (plan.sample(t + h).angular_velocity - plan.sample(t - h).angular_velocity) / (2 * h);
    const ChassisCommand c = tracker.update({.pose = plan.sample(t).pose, .time = t, .dt = 0.01});
    EXPECT_NEAR(*c.angular_acceleration, rate, 2e-3 * std::max(1.0, std::abs(rate))) << t;
  }
}

TEST(ReferenceTracker, RejectsAMismatchedTrajectoryAndBadSettings) {
  const Path path = s_curve();
  const Trajectory other = plan_for(Path::quintic({{0, 0, 0}, {1, 0, 0}}));
  EXPECT_EQ(tread::testing::message_of([&] { ReferenceTracker(path, other, Ramsete()); }).rfind("trajectory.length()", 0), 0u);
  EXPECT_EQ(tread::testing::message_of([&] { ReferenceTracker(path, plan_for(path), Ramsete(), {.time_lead = -1}); }),
            "time_lead must be finite and >= 0, got -1");
}
