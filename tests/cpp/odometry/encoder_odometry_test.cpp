#include "tread/odometry/encoder_odometry.hpp"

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
#include "error_message.hpp"

using tread::EncoderOdometry;
using tread::EncoderOdometryConfig;
using tread::OdometryFault;
using tread::Pose2;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using tread::testing::message_of;

EncoderOdometryConfig config(double track_width = 0.3) {
  return {.track_width = track_width, .max_wheel_step = 0.05, .max_heading_step = 0.5};
}

}  // namespace

// --- construction --------------------------------------------------------------------------

TEST(EncoderOdometryConfig, RejectsEachBadFieldWithItsMessage) {
  auto build = [](EncoderOdometryConfig c) { return [c] { EncoderOdometry odometry(c); }; };
  EXPECT_EQ(message_of(build({.track_width = 0.0})), "track_width must be finite and in [0.01, 10], got 0");
  EXPECT_EQ(message_of(build({.track_width = -0.3})), "track_width must be finite and in [0.01, 10], got -0.3");
  EXPECT_EQ(message_of(build({.track_width = kNan})), "track_width must be finite and in [0.01, 10], got nan");
  EXPECT_EQ(message_of(build({.track_width = kInf})), "track_width must be finite and in [0.01, 10], got inf");
  EXPECT_EQ(message_of(build({.track_width = 0.3, .max_wheel_step = -1.0})),
            "max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got -1");
  EXPECT_EQ(message_of(build({.track_width = 0.3, .max_wheel_step = kNan})),
            "max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got nan");
  EXPECT_EQ(message_of(build({.track_width = 0.3, .max_heading_step = 0.0})),
            "max_heading_step must be in [1e-06, 6.283185307179586] or inf (no check), got 0");
  EXPECT_EQ(message_of(build({.track_width = 0.3, .velocity_time_constant = kNan})),
            "velocity_time_constant must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(message_of(build({.track_width = 0.3, .acceleration_time_constant = -0.01})),
            "acceleration_time_constant must be finite and in [0, 1e+06], got -0.01");
}

TEST(EncoderOdometryConfig, InfiniteLimitsDisableTheChecks) {
  EncoderOdometry odometry({.track_width = 0.3, .max_wheel_step = kInf, .max_heading_step = kInf});
  EXPECT_TRUE(odometry.update(1e6, 1e6, 0.01).accepted());
  EXPECT_NEAR(odometry.pose().x, 1e6, 1e-6);
}

TEST(EncoderOdometry, RejectsNonFiniteStartStateWithItsMessage) {
  EXPECT_EQ(message_of([] { EncoderOdometry o(config(), Pose2{kNan, 0, 0}); }),
            "pose.x must be finite, got nan");
  EXPECT_EQ(message_of([] { EncoderOdometry o(config(), Pose2{0, -kInf, 0}); }),
            "pose.y must be finite, got -inf");
  EXPECT_EQ(message_of([] { EncoderOdometry o(config(), Pose2{0, 0, kNan}); }),
            "pose.heading must be finite, got nan");
  EXPECT_EQ(message_of([] { EncoderOdometry o(config(), {}, kInf, 0.0); }),
            "left_distance must be finite, got inf");
  EXPECT_EQ(message_of([] { EncoderOdometry o(config(), {}, 0.0, kNan); }),
            "right_distance must be finite, got nan");
  EXPECT_EQ(message_of([] { EncoderOdometry o(config(), {}, 0.0, 0.0, kNan); }),
            "heading must be finite, got nan");
}

// --- analytic motions ----------------------------------------------------------------------

TEST(EncoderOdometry, EqualWheelTravelDrivesStraightAlongTheHeading) {
  EncoderOdometry odometry(config(), Pose2{1.0, 2.0, tread::kPi / 3}, 5.0, -3.0);
  for (int k = 1; k <= 100; ++k) odometry.update(5.0 + 0.01 * k, -3.0 + 0.01 * k, 0.01);
  EXPECT_NEAR(odometry.pose().x, 1.0 + 1.0 * std::cos(tread::kPi / 3), 1e-13);
  EXPECT_NEAR(odometry.pose().y, 2.0 + 1.0 * std::sin(tread::kPi / 3), 1e-13);
  // Not exact: the cumulative readings round differently, so right - left is not exactly 0.
  EXPECT_NEAR(odometry.pose().heading, tread::kPi / 3, 1e-13);
}

TEST(EncoderOdometry, OppositeWheelTravelTurnsInPlace) {
  const double w = 0.3;
  EncoderOdometry odometry(config(w));
  // Each wheel travels a quarter of the circle of diameter w: a quarter turn.
  const double quarter = tread::kPi * w / 4;
  for (int k = 1; k <= 50; ++k) odometry.update(-quarter * k / 50, quarter * k / 50, 0.01);
  EXPECT_NEAR(odometry.pose().x, 0.0, 1e-15);
  EXPECT_NEAR(odometry.pose().y, 0.0, 1e-15);
  EXPECT_NEAR(odometry.pose().heading, tread::kPi / 2, 1e-14);
}

TEST(EncoderOdometry, ConstantWheelSpeedsTraceTheExactCircle) {
  const double w = 0.3, v = 1.2, omega = 1.7, dt = 0.01;
  const auto m = tread::testing::constant_twist(Pose2{0.5, -1.0, 2.5}, v, 0.0, omega);
  const std::vector<Pose2> exact = tread::testing::exact_poses(m, dt, 1000);
  EncoderOdometry odometry(config(w), m.start);
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * dt;
    const auto out = odometry.update(tread::testing::parallel_wheel(m, w / 2, t),
                                     tread::testing::parallel_wheel(m, -w / 2, t), dt);
    ASSERT_LT(tread::testing::position_error(out.pose, exact[static_cast<std::size_t>(k)]), 1e-11);
    ASSERT_LT(tread::testing::heading_error(out.pose, exact[static_cast<std::size_t>(k)]), 1e-12);
  }
}

// --- IMU heading ---------------------------------------------------------------------------

TEST(EncoderOdometry, ImuHeadingIsRelativeToTheReadingAtConstruction) {
  // The IMU reads 2.0 rad at a pose facing 0.5 rad: a reading of 2.3 means 0.8 rad.
  EncoderOdometry odometry(config(), Pose2{0.0, 0.0, 0.5}, 0.0, 0.0, 2.0);
  odometry.update(0.01, 0.01, 0.01, 2.3);
  EXPECT_NEAR(odometry.pose().heading, 0.8, 1e-15);
}

TEST(EncoderOdometry, ImuWinsOverTheWheelsAndTheWheelsFillInWhenItIsMissing) {
  EncoderOdometry odometry(config(), {}, 0.0, 0.0, 0.0);
  odometry.update(0.01, 0.01, 0.01, 0.1);  // wheels straight, IMU 0.1 rad
  EXPECT_NEAR(odometry.pose().heading, 0.1, 1e-15);
  odometry.update(0.01, 0.04, 0.01);  // no IMU: the wheels turn 0.1 rad more
  EXPECT_NEAR(odometry.pose().heading, 0.2, 1e-14);
  odometry.update(0.01, 0.04, 0.01, 0.15);  // the IMU is back and absolute
  EXPECT_NEAR(odometry.pose().heading, 0.15, 1e-15);
}

TEST(EncoderOdometry, FirstImuReadingBecomesTheReferenceWhenNoneWasGiven) {
  EncoderOdometry odometry(config(0.3), Pose2{0.0, 0.0, 1.0});
  odometry.update(0.0, 0.03, 0.01, -3.0);  // reference tick: the wheels' 0.1 rad counts
  EXPECT_NEAR(odometry.pose().heading, 1.1, 1e-14);
  odometry.update(0.0, 0.03, 0.01, 3.0);  // the IMU wrapped: -3.0 to 3.0 is -0.283 rad
  EXPECT_NEAR(odometry.pose().heading, 1.1 + tread::angle_difference(3.0, -3.0), 1e-14);
}

TEST(EncoderOdometry, HeadingStaysWrappedThroughManyTurns) {
  EncoderOdometry odometry(config(0.3), {}, 0.0, 0.0, 0.0);
  double imu = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    imu += 0.05;  // the IMU counts up without wrapping, as many do
    const auto out = odometry.update(0.0, 0.0, 0.01, imu);
    ASSERT_GT(out.pose.heading, -tread::kPi);
    ASSERT_LE(out.pose.heading, tread::kPi);
    ASSERT_NEAR(tread::angle_difference(out.pose.heading, imu), 0.0, 1e-12);
  }
}

// --- rejection -----------------------------------------------------------------------------

TEST(EncoderOdometry, NonFiniteReadingIsRejectedAndTheNextGoodOneIntegratesFromTheLastGood) {
  EncoderOdometry glitching(config());
  EncoderOdometry clean(config());
  for (int k = 1; k <= 50; ++k) {
    const double left = 0.01 * k, right = 0.012 * k;
    clean.update(left, right, 0.01);
    if (k == 20 || k == 21) {
      const Pose2 before = glitching.pose();
      const auto out = glitching.update(k == 20 ? kNan : left, right, 0.01, k == 21 ? kInf : 0.0);
      EXPECT_EQ(out.faults, OdometryFault::non_finite);
      EXPECT_EQ(out.pose, before);
      continue;
    }
    glitching.update(left, right, 0.01);
  }
  EXPECT_NEAR(glitching.pose().x, clean.pose().x, 1e-12);
  EXPECT_NEAR(glitching.pose().y, clean.pose().y, 1e-12);
  EXPECT_NEAR(glitching.pose().heading, clean.pose().heading, 1e-12);
}

TEST(EncoderOdometry, WheelJumpIsRejectedAndItsLimitGrowsPerRejectedTick) {
  EncoderOdometry odometry(config());  // max_wheel_step 0.05 m
  odometry.update(0.04, 0.04, 0.01);
  auto out = odometry.update(0.04, 5.0, 0.01);  // a corrupted right reading
  EXPECT_EQ(out.faults, OdometryFault::jump);
  EXPECT_NEAR(out.pose.x, 0.04, 1e-15);
  // 0.08 m since the last good reading is above one step but within two: accepted.
  out = odometry.update(0.12, 0.12, 0.01);
  EXPECT_TRUE(out.accepted());
  EXPECT_NEAR(out.pose.x, 0.12, 1e-15);
  // The limit is back to one step.
  EXPECT_EQ(odometry.update(0.18, 0.18, 0.01).faults, OdometryFault::jump);
}

TEST(EncoderOdometry, ImuJumpIsRejected) {
  EncoderOdometry odometry(config(), {}, 0.0, 0.0, 0.0);  // max_heading_step 0.5 rad
  const auto out = odometry.update(0.01, 0.01, 0.01, 1.0);
  EXPECT_EQ(out.faults, OdometryFault::jump);
  EXPECT_EQ(out.pose, Pose2{});
  EXPECT_TRUE(odometry.update(0.01, 0.01, 0.01, 0.3).accepted());
}

TEST(EncoderOdometry, BadDtIsRejectedAndFaultsCombine) {
  EncoderOdometry odometry(config());
  EXPECT_EQ(odometry.update(0.01, 0.01, 0.0).faults, OdometryFault::invalid_dt);
  EXPECT_EQ(odometry.update(0.01, 0.01, -0.01).faults, OdometryFault::invalid_dt);
  const auto out = odometry.update(kNan, 0.01, kNan);
  EXPECT_EQ(out.faults, OdometryFault::invalid_dt | OdometryFault::non_finite);
  EXPECT_TRUE(tread::has_fault(out.faults, OdometryFault::non_finite));
  EXPECT_FALSE(tread::has_fault(out.faults, OdometryFault::jump));
  EXPECT_EQ(out.consecutive_rejections, 3U);
  EXPECT_EQ(out.pose, Pose2{});
  const auto good = odometry.update(0.01, 0.01, 0.01);
  EXPECT_TRUE(good.accepted());
  EXPECT_EQ(good.consecutive_rejections, 0U);
}

TEST(EncoderOdometry, NoNanEverLeavesUpdate) {
  EncoderOdometry odometry(config());
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double bad[] = {kNan, kInf, -kInf, 1e308, -1e308, 0.0};
  double left = 0.0, right = 0.0;
  for (int k = 0; k < 5000; ++k) {
    left += 0.02 * (u(rng) - 0.3);
    right += 0.02 * (u(rng) - 0.3);
    const auto pick = [&](double good) {
      return u(rng) < 0.1 ? bad[static_cast<std::size_t>(u(rng) * 6) % 6] : good;
    };
    const double h = pick(0.1 * k);
    const auto out = odometry.update(pick(left), pick(right), pick(0.01),
                                     u(rng) < 0.5 ? std::optional<double>(h) : std::nullopt);
    for (double value : {out.pose.x, out.pose.y, out.pose.heading, out.velocity_robot.x,
                         out.velocity_field.y, out.angular_velocity, out.acceleration_robot.x,
                         out.acceleration_field.y, out.angular_acceleration}) {
      ASSERT_TRUE(std::isfinite(value)) << k;
    }
  }
}

// --- set_pose and reset --------------------------------------------------------------------

TEST(EncoderOdometry, SetPoseMovesTheEstimateAndImuContinuesFromIt) {
  EncoderOdometry odometry(config(), {}, 0.0, 0.0, 0.4);
  odometry.update(0.02, 0.02, 0.01, 0.4);
  EXPECT_TRUE(odometry.set_pose(Pose2{3.0, 2.0, -1.0}));
  EXPECT_EQ(odometry.pose(), (Pose2{3.0, 2.0, -1.0}));
  odometry.update(0.03, 0.03, 0.01, 0.5);  // 0.1 rad of IMU turn from the new heading
  EXPECT_NEAR(odometry.pose().heading, -0.9, 1e-15);
  EXPECT_FALSE(odometry.set_pose(Pose2{kNan, 0.0, 0.0}));
  EXPECT_NEAR(odometry.pose().heading, -0.9, 1e-15);
}

TEST(EncoderOdometry, ResetKeepsOrRebasesTheReferenceReadings) {
  EncoderOdometry odometry(config(), {}, 0.0, 0.0, 0.0);
  odometry.update(0.04, 0.04, 0.01, 0.0);
  EXPECT_TRUE(odometry.reset(Pose2{1.0, 0.0, 0.0}));  // keeps 0.04 as the reference
  EXPECT_EQ(odometry.output().velocity_robot, (tread::Vec2{0.0, 0.0}));
  odometry.update(0.05, 0.05, 0.01, 0.0);
  EXPECT_NEAR(odometry.pose().x, 1.01, 1e-15);
  // The encoders are re-zeroed and the IMU re-read: rebase on the new readings.
  EXPECT_TRUE(odometry.reset(Pose2{0.0, 0.0, 1.0}, 0.0, 0.0, -2.0));
  odometry.update(0.01, 0.01, 0.01, -1.9);
  EXPECT_NEAR(odometry.pose().heading, 1.1, 1e-15);
  // The 0.01 m arc turning 0.1 rad ends 2 sin(0.05) · (0.01 / 0.1) from where it began.
  EXPECT_NEAR(std::hypot(odometry.pose().x, odometry.pose().y), 0.2 * std::sin(0.05), 1e-15);
  EXPECT_FALSE(odometry.reset(Pose2{}, 0.0, kNan));
  EXPECT_FALSE(odometry.reset(Pose2{0.0, 0.0, kInf}));
  EXPECT_NEAR(odometry.pose().heading, 1.1, 1e-15);
}

TEST(EncoderOdometry, UpdateIsNoexceptAndAllocatesNothing) {
  EncoderOdometry odometry(config());
  static_assert(noexcept(odometry.update(0.0, 0.0, 0.01)));
  static_assert(noexcept(odometry.update(0.0, 0.0, 0.01, 0.0)));
  tread::testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    odometry.update(0.01 * k, 0.011 * k, 0.01, 0.001 * k);
    odometry.update(0.01 * k, 0.011 * k, 0.01);
    odometry.update(kNan, 0.0, 0.01);
    (void)odometry.set_pose(Pose2{0.0, 0.0, 0.1});
  }
  EXPECT_EQ(counter.count(), 0U);
}
