#include "tread/odometry/tracking_wheel_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "odometry_trajectories.hpp"
#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/odometry/encoder_odometry.hpp"
#include "error_message.hpp"

using tread::OdometryFault;
using tread::Pose2;
using tread::TrackingWheelConfig;
using tread::TrackingWheelOdometry;
using tread::TrackingWheelReading;
using tread::testing::BodyMotion;
using tread::testing::heading_error;
using tread::testing::parallel_wheel;
using tread::testing::perpendicular_wheel;
using tread::testing::position_error;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using tread::testing::message_of;

// The three layouts under test, all with offsets that are not zero and not symmetric.
TrackingWheelConfig two_parallel_and_perpendicular() {
  return {.parallel_offset = 0.13, .second_parallel_offset = -0.07, .perpendicular_offset = -0.06,
          .max_wheel_step = kInf, .max_heading_step = kInf};
}
TrackingWheelConfig one_parallel_imu_and_perpendicular() {
  return {.parallel_offset = 0.035, .perpendicular_offset = 0.09, .max_wheel_step = kInf,
          .max_heading_step = kInf};
}
TrackingWheelConfig one_parallel_imu_only() {
  return {.parallel_offset = -0.04, .max_wheel_step = kInf, .max_heading_step = kInf};
}

// Arbitrary readings at t = 0, so the odometry must difference rather than read totals.
constexpr double kParallelAtStart = 1.7;
constexpr double kSecondAtStart = -0.4;
constexpr double kPerpendicularAtStart = 0.25;
constexpr double kImuAtStart = 2.9;  // the IMU's zero is nowhere near the field's

// Exact sensor readings of motion m at time t for config c (eq. 1-2, 10).
TrackingWheelReading reading_at(const BodyMotion& m, const TrackingWheelConfig& c, double t,
                                bool with_imu) {
  TrackingWheelReading r;
  r.parallel = parallel_wheel(m, c.parallel_offset, t, kParallelAtStart);
  if (c.second_parallel_offset) {
    r.second_parallel = parallel_wheel(m, *c.second_parallel_offset, t, kSecondAtStart);
  }
  if (c.perpendicular_offset) {
    r.perpendicular = perpendicular_wheel(m, *c.perpendicular_offset, t, kPerpendicularAtStart);
  }
  if (with_imu) r.heading = tread::wrap_angle(kImuAtStart + static_cast<double>(m.rotation(t)));
  return r;
}

struct RunErrors {
  double max_position = 0.0;  // m, over every tick
  double max_heading = 0.0;   // rad, over every tick
  double final_position = 0.0;
};

// Drives odometry along m for n ticks of dt and compares with the exact pose at every tick.
RunErrors drive(const BodyMotion& m, const TrackingWheelConfig& c, double dt, int n, bool with_imu) {
  TrackingWheelOdometry odometry(c, m.start, reading_at(m, c, 0.0, with_imu));
  const std::vector<Pose2> exact = tread::testing::exact_poses(m, dt, n);
  RunErrors e;
  for (int k = 1; k <= n; ++k) {
    const auto out = odometry.update(reading_at(m, c, k * dt, with_imu), dt);
    EXPECT_TRUE(out.accepted());
    const auto i = static_cast<std::size_t>(k);
    e.max_position = std::max(e.max_position, position_error(out.pose, exact[i]));
    e.max_heading = std::max(e.max_heading, heading_error(out.pose, exact[i]));
  }
  e.final_position = position_error(odometry.pose(), exact.back());
  return e;
}

}  // namespace

// --- configuration -------------------------------------------------------------------------

TEST(TrackingWheelConfig, RejectsEachBadFieldWithItsMessage) {
  auto build = [](TrackingWheelConfig c) { return [c] { TrackingWheelOdometry odometry(c); }; };
  TrackingWheelConfig c;
  c.parallel_offset = kNan;
  EXPECT_EQ(message_of(build(c)), "parallel_offset must be finite and in [-10, 10], got nan");
  c = {.parallel_offset = 0.1, .second_parallel_offset = 0.1};
  EXPECT_EQ(message_of(build(c)), "second_parallel_offset must be at least 0.01 m from parallel_offset (0.1), got 0.1");
  c = {.parallel_offset = 0.1, .second_parallel_offset = kInf};
  EXPECT_EQ(message_of(build(c)), "second_parallel_offset must be finite and in [-10, 10], got inf");
  c = {.perpendicular_offset = -kInf};
  EXPECT_EQ(message_of(build(c)), "perpendicular_offset must be finite and in [-10, 10], got -inf");
  c = {.max_wheel_step = 0.0};
  EXPECT_EQ(message_of(build(c)), "max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got 0");
  c = {.max_heading_step = kNan};
  EXPECT_EQ(message_of(build(c)), "max_heading_step must be in [1e-06, 6.283185307179586] or inf (no check), got nan");
  c = {.velocity_time_constant = -0.5};
  EXPECT_EQ(message_of(build(c)), "velocity_time_constant must be finite and in [0, 1e+06], got -0.5");
  c = {.acceleration_time_constant = kInf};
  EXPECT_EQ(message_of(build(c)), "acceleration_time_constant must be finite and in [0, 1e+06], got inf");
}

TEST(TrackingWheelConfig, RejectsNonFiniteStartPoseAndReadings) {
  const TrackingWheelConfig c = two_parallel_and_perpendicular();
  EXPECT_EQ(message_of([&] { TrackingWheelOdometry o(c, Pose2{kNan, 0, 0}); }),
            "pose.x must be finite, got nan");
  EXPECT_EQ(message_of([&] { TrackingWheelOdometry o(c, Pose2{0, 0, kInf}); }),
            "pose.heading must be finite, got inf");
  EXPECT_EQ(message_of([&] { TrackingWheelOdometry o(c, {}, {.parallel = kNan}); }),
            "reading.parallel must be finite, got nan");
  EXPECT_EQ(message_of([&] { TrackingWheelOdometry o(c, {}, {.second_parallel = kInf}); }),
            "reading.second_parallel must be finite, got inf");
  EXPECT_EQ(message_of([&] { TrackingWheelOdometry o(c, {}, {.perpendicular = kNan}); }),
            "reading.perpendicular must be finite, got nan");
  EXPECT_EQ(message_of([&] { TrackingWheelOdometry o(c, {}, {.heading = kNan}); }),
            "reading.heading must be finite, got nan");
}

TEST(TrackingWheelConfig, IgnoresReadingsOfWheelsItDoesNotHave) {
  TrackingWheelOdometry odometry(one_parallel_imu_only(), {},
                                 {.second_parallel = kNan, .perpendicular = kNan, .heading = 0.0});
  const auto out = odometry.update({.parallel = 0.01, .second_parallel = kNan,
                                    .perpendicular = kInf, .heading = 0.0}, 0.01);
  EXPECT_TRUE(out.accepted());
  EXPECT_NEAR(out.pose.x, 0.01, 1e-15);
}

// --- exact motions -------------------------------------------------------------------------

TEST(TrackingWheelOdometry, TwoParallelWheelsTraceAnExactCircleWithSideSlip) {
  // Constant twist with a sideways component: the perpendicular wheel must account for it.
  const BodyMotion m = tread::testing::constant_twist(Pose2{1.0, -0.5, 2.0}, 0.9, 0.12, 1.3);
  const RunErrors e = drive(m, two_parallel_and_perpendicular(), 0.01, 800, false);
  EXPECT_LT(e.max_position, 1e-11);
  EXPECT_LT(e.max_heading, 1e-12);
}

TEST(TrackingWheelOdometry, OneParallelWheelAndImuTraceAnExactCircleWithSideSlip) {
  const BodyMotion m = tread::testing::constant_twist(Pose2{-2.0, 0.5, -1.0}, 0.7, -0.08, -0.9);
  const RunErrors e = drive(m, one_parallel_imu_and_perpendicular(), 0.01, 800, true);
  EXPECT_LT(e.max_position, 1e-11);
  EXPECT_LT(e.max_heading, 1e-12);
}

TEST(TrackingWheelOdometry, WithoutPerpendicularWheelANonSlippingCircleIsExact) {
  const BodyMotion m = tread::testing::constant_twist(Pose2{0.0, 0.0, 0.3}, 1.1, 0.0, 2.2);
  const RunErrors e = drive(m, one_parallel_imu_only(), 0.01, 600, true);
  EXPECT_LT(e.max_position, 1e-11);
  TrackingWheelConfig two = two_parallel_and_perpendicular();
  two.perpendicular_offset.reset();
  EXPECT_LT(drive(m, two, 0.01, 600, false).max_position, 1e-11);
}

TEST(TrackingWheelOdometry, WithoutPerpendicularWheelSideSlipIsNotSeen) {
  // The documented assumption: with no perpendicular wheel, sideways motion is lost.
  const BodyMotion m = tread::testing::constant_twist(Pose2{}, 0.0, 0.2, 0.0);
  const RunErrors e = drive(m, one_parallel_imu_only(), 0.01, 100, true);
  EXPECT_NEAR(e.final_position, 0.2, 1e-12);
}

TEST(TrackingWheelOdometry, LargeTurnsPerTickAreStillExactOnCircles) {
  // 0.5 rad per tick: an Euler or midpoint update would be far off; the arc update is not.
  const BodyMotion m = tread::testing::constant_twist(Pose2{0.2, 0.1, 0.0}, 2.0, 0.3, 5.0);
  const RunErrors e = drive(m, two_parallel_and_perpendicular(), 0.1, 40, false);
  EXPECT_LT(e.max_position, 1e-11);
}

TEST(TrackingWheelOdometry, SmoothSCurveStaysWithinATenthOfAMillimeterOfTheExactPose) {
  // 10 s, 9 m of S-curve with changing speed, turn rate up to 1.9 rad/s and side slip.
  const BodyMotion m = tread::testing::smooth_s_curve(Pose2{0.5, 0.25, 0.4});
  const RunErrors a = drive(m, two_parallel_and_perpendicular(), 0.01, 1000, false);
  const RunErrors b = drive(m, one_parallel_imu_and_perpendicular(), 0.01, 1000, true);
  // Heading comes from the wheels or IMU exactly; position only loses the change of the twist
  // within each tick (odometry.md, eq. 14): 1.06e-4 m at the end, for both layouts.
  EXPECT_LT(a.max_heading, 1e-11);
  EXPECT_LT(b.max_heading, 1e-11);
  EXPECT_LT(a.max_position, 1.2e-4);
  EXPECT_LT(b.max_position, 1.2e-4);
}

TEST(TrackingWheelOdometry, SmoothSCurveErrorIsSecondOrderInTheTick) {
  const BodyMotion m = tread::testing::smooth_s_curve(Pose2{0.0, 0.0, -0.2});
  const auto c = two_parallel_and_perpendicular();
  const double coarse = drive(m, c, 0.02, 500, false).final_position;
  const double fine = drive(m, c, 0.01, 1000, false).final_position;
  EXPECT_GT(coarse, 1e-9);  // the error is real, so the ratio means something
  EXPECT_NEAR(coarse / fine, 4.0, 0.5);
}

TEST(TrackingWheelOdometry, SCurveOfTwoArcsIsExactWhenTheJoinFallsOnATick) {
  // Left arc for 1.5 s, then right arc: the twist is constant within every tick.
  const TrackingWheelConfig c = two_parallel_and_perpendicular();
  const double dt = 0.01;
  const Pose2 start{0.0, 0.0, 0.0};
  const BodyMotion left = tread::testing::constant_twist(start, 1.0, 0.0, 1.2);
  const std::vector<Pose2> first = tread::testing::exact_poses(left, dt, 150);
  const BodyMotion right = tread::testing::constant_twist(first.back(), 1.0, 0.0, -1.2);
  const std::vector<Pose2> second = tread::testing::exact_poses(right, dt, 150);

  TrackingWheelOdometry odometry(c, start, reading_at(left, c, 0.0, false));
  double max_error = 0.0;
  for (int k = 1; k <= 300; ++k) {
    TrackingWheelReading r;
    const Pose2* exact = nullptr;
    if (k <= 150) {
      r = reading_at(left, c, k * dt, false);
      exact = &first[static_cast<std::size_t>(k)];
    } else {
      // Cumulative wheel readings continue from where the first arc left them.
      const TrackingWheelReading join = reading_at(left, c, 1.5, false);
      const TrackingWheelReading zero = reading_at(right, c, 0.0, false);
      const TrackingWheelReading now = reading_at(right, c, (k - 150) * dt, false);
      r.parallel = join.parallel + now.parallel - zero.parallel;
      r.second_parallel = join.second_parallel + now.second_parallel - zero.second_parallel;
      r.perpendicular = join.perpendicular + now.perpendicular - zero.perpendicular;
      exact = &second[static_cast<std::size_t>(k - 150)];
    }
    max_error = std::max(max_error, position_error(odometry.update(r, dt).pose, *exact));
  }
  EXPECT_LT(max_error, 1e-11);
  EXPECT_NEAR(odometry.pose().heading, 0.0, 1e-12);  // the S ends facing the way it started
}

TEST(TrackingWheelOdometry, ArcUpdateEqualsTheChordAndAverageHeadingForm) {
  // odometry.md eq. 8: rotating the chord 2 sin(Δθ/2)·(Δx/Δθ, Δy/Δθ) by the average heading gives
  // the same pose as the SE(2) exponential. Checked on random single steps.
  const TrackingWheelConfig c = two_parallel_and_perpendicular();
  const double o1 = c.parallel_offset, o2 = *c.second_parallel_offset, f = *c.perpendicular_offset;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> travel(-0.05, 0.05);
  for (int i = 0; i < 500; ++i) {
    TrackingWheelOdometry odometry(c, Pose2{0.3, -0.2, 1.0});
    const TrackingWheelReading r{travel(rng), travel(rng), travel(rng), std::nullopt};
    const Pose2 p = odometry.update(r, 0.01).pose;
    const double dtheta = (r.second_parallel - r.parallel) / (o1 - o2);
    const double dx = 0.5 * (r.parallel + o1 * dtheta + r.second_parallel + o2 * dtheta);
    const double dy = r.perpendicular - f * dtheta;
    const double chord = 2.0 * std::sin(0.5 * dtheta) / dtheta;
    const double average = 1.0 + 0.5 * dtheta;
    const double lx = chord * dx, ly = chord * dy;
    ASSERT_NEAR(p.x, 0.3 + lx * std::cos(average) - ly * std::sin(average), 1e-15);
    ASSERT_NEAR(p.y, -0.2 + lx * std::sin(average) + ly * std::cos(average), 1e-15);
  }
}

TEST(TrackingWheelOdometry, MatchesEncoderOdometryForASymmetricPair) {
  // Drive encoders at ±w/2 are a pair of parallel tracking wheels with no perpendicular wheel.
  const double w = 0.31;
  TrackingWheelOdometry wheels({.parallel_offset = w / 2, .second_parallel_offset = -w / 2});
  tread::EncoderOdometry encoders({.track_width = w});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> travel(-0.02, 0.03);
  double left = 0.0, right = 0.0;
  for (int k = 0; k < 2000; ++k) {
    left += travel(rng);
    right += travel(rng);
    const auto a = wheels.update({.parallel = left, .second_parallel = right}, 0.01);
    const auto b = encoders.update(left, right, 0.01);
    ASSERT_NEAR(a.pose.x, b.pose.x, 1e-12);
    ASSERT_NEAR(a.pose.y, b.pose.y, 1e-12);
    ASSERT_NEAR(tread::angle_difference(a.pose.heading, b.pose.heading), 0.0, 1e-12);
  }
}

// --- heading source and faults --------------------------------------------------------------

TEST(TrackingWheelOdometry, SingleParallelWheelWithoutImuReportsMissingHeading) {
  TrackingWheelOdometry odometry(one_parallel_imu_and_perpendicular(), {}, {.heading = 0.0});
  const auto out = odometry.update({.parallel = 0.01}, 0.01);
  EXPECT_EQ(out.faults, OdometryFault::missing_heading);
  EXPECT_EQ(out.pose, Pose2{});
  // The next tick with a heading integrates from the last good reading.
  const auto next = odometry.update({.parallel = 0.02, .heading = 0.0}, 0.01);
  EXPECT_TRUE(next.accepted());
  EXPECT_NEAR(next.pose.x, 0.02, 1e-15);
}

TEST(TrackingWheelOdometry, FirstImuReadingBecomesTheReferenceWhenNoneWasGiven) {
  TrackingWheelOdometry odometry(one_parallel_imu_only(), Pose2{0.0, 0.0, 1.0});
  EXPECT_TRUE(odometry.update({.parallel = 0.0, .heading = -2.5}, 0.01).accepted());
  EXPECT_NEAR(odometry.pose().heading, 1.0, 1e-15);  // the reference tick turns by zero
  odometry.update({.parallel = 0.0, .heading = -2.2}, 0.01);
  EXPECT_NEAR(odometry.pose().heading, 1.3, 1e-12);
}

TEST(TrackingWheelOdometry, ImuHeadingOverridesTheWheelPair) {
  TrackingWheelOdometry odometry(two_parallel_and_perpendicular(), {}, {.heading = 0.5});
  // The wheels say "straight", the IMU says 0.2 rad of turn: the IMU wins.
  const auto out = odometry.update({.parallel = 0.1, .second_parallel = 0.1, .heading = 0.7}, 0.01);
  EXPECT_NEAR(out.pose.heading, 0.2, 1e-15);
}

TEST(TrackingWheelOdometry, RejectsNonFiniteAndJumpingWheelsAndHoldsThePose) {
  TrackingWheelConfig c = two_parallel_and_perpendicular();
  c.max_wheel_step = 0.05;
  TrackingWheelOdometry odometry(c);
  odometry.update({.parallel = 0.01, .second_parallel = 0.01}, 0.01);
  const Pose2 held = odometry.pose();
  auto out = odometry.update({.parallel = 0.02, .second_parallel = 0.02, .perpendicular = kNan}, 0.01);
  EXPECT_EQ(out.faults, OdometryFault::non_finite);
  EXPECT_EQ(out.pose, held);
  out = odometry.update({.parallel = 0.02, .second_parallel = 0.02, .perpendicular = 3.0}, 0.01);
  EXPECT_EQ(out.faults, OdometryFault::jump);
  EXPECT_EQ(out.pose, held);
  EXPECT_EQ(out.consecutive_rejections, 2U);
  out = odometry.update({.parallel = 0.04, .second_parallel = 0.04}, 0.01);
  EXPECT_TRUE(out.accepted());
  EXPECT_NEAR(out.pose.x, 0.04, 1e-15);
}

TEST(TrackingWheelOdometry, ResetRebasesReadingsAndSetPoseKeepsThem) {
  TrackingWheelOdometry odometry(one_parallel_imu_and_perpendicular(), {}, {.heading = 0.0});
  odometry.update({.parallel = 0.5, .perpendicular = 0.0, .heading = 0.0}, 0.01);
  EXPECT_TRUE(odometry.set_pose(Pose2{2.0, 1.0, tread::kPi / 2}));
  odometry.update({.parallel = 0.6, .heading = 0.0}, 0.01);
  EXPECT_NEAR(odometry.pose().x, 2.0, 1e-15);
  EXPECT_NEAR(odometry.pose().y, 1.1, 1e-15);
  EXPECT_NEAR(odometry.pose().heading, tread::kPi / 2, 1e-15);
  // Encoders re-zeroed: reset with the new readings, then continue from them.
  EXPECT_TRUE(odometry.reset(Pose2{}, {.parallel = 0.0, .heading = 1.0}));
  odometry.update({.parallel = 0.1, .heading = 1.0}, 0.01);
  EXPECT_NEAR(odometry.pose().x, 0.1, 1e-15);
  EXPECT_FALSE(odometry.reset(Pose2{}, {.parallel = kNan}));
  EXPECT_FALSE(odometry.set_pose(Pose2{0.0, kInf, 0.0}));
  EXPECT_NEAR(odometry.pose().x, 0.1, 1e-15);
}

TEST(TrackingWheelOdometry, UpdateIsNoexceptAndAllocatesNothing) {
  TrackingWheelOdometry odometry(two_parallel_and_perpendicular());
  static_assert(noexcept(odometry.update(TrackingWheelReading{}, 0.01)));
  tread::testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    odometry.update({.parallel = 0.01 * k, .second_parallel = 0.012 * k, .perpendicular = 0.001 * k,
                     .heading = (k % 2 == 0) ? std::optional<double>(0.01 * k) : std::nullopt},
                    0.01);
    odometry.update({.parallel = kNan}, 0.01);
    odometry.update({.parallel = 0.01 * k}, -1.0);
  }
  EXPECT_EQ(counter.count(), 0U);
}
