// Velocity and acceleration estimates of the odometry classes (odometry.md, eq. 11-13).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "odometry_trajectories.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/odometry/encoder_odometry.hpp"
#include "tread/odometry/tracking_wheel_odometry.hpp"

using tread::EncoderOdometry;
using tread::EncoderOdometryConfig;
using tread::Pose2;
using tread::TrackingWheelOdometry;
using tread::Vec2;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

EncoderOdometryConfig unfiltered(double track_width = 0.3) {
  return {.track_width = track_width, .max_wheel_step = kInf, .max_heading_step = kInf,
          .velocity_time_constant = 0.0, .acceleration_time_constant = 0.0};
}

// Center of the circle through three points.
Vec2 circumcenter(Vec2 a, Vec2 b, Vec2 c) {
  const double d = 2.0 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
  const double a2 = a.squared_norm(), b2 = b.squared_norm(), c2 = c.squared_norm();
  return {(a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d,
          (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d};
}

}  // namespace

TEST(OdometryMotion, SteadyCircleReadsConstantVelocityAndCentripetalAcceleration) {
  // Tracking wheels with side slip: the body velocity (vx, vy, ω) is constant, the field velocity
  // is tangent to the circle and the acceleration points at its center with |v|²/R.
  const double vx = 1.0, vy = 0.2, omega = 1.5, dt = 0.01;
  const auto m = tread::testing::constant_twist(Pose2{0.3, -0.4, 0.8}, vx, vy, omega);
  const tread::TrackingWheelConfig c{.parallel_offset = 0.1, .second_parallel_offset = -0.12,
                                     .perpendicular_offset = 0.04, .max_wheel_step = kInf,
                                     .max_heading_step = kInf};  // default filters
  TrackingWheelOdometry odometry(c, m.start);
  const int n = 300;  // 3 s: the 0.02 s and 0.05 s filters have settled far below 1e-12
  for (int k = 1; k <= n; ++k) {
    const double t = k * dt;
    odometry.update({.parallel = tread::testing::parallel_wheel(m, c.parallel_offset, t),
                     .second_parallel = tread::testing::parallel_wheel(m, *c.second_parallel_offset, t),
                     .perpendicular = tread::testing::perpendicular_wheel(m, *c.perpendicular_offset, t)},
                    dt);
  }
  const auto& out = odometry.output();
  EXPECT_NEAR(out.velocity_robot.x, vx, 1e-12);
  EXPECT_NEAR(out.velocity_robot.y, vy, 1e-12);
  EXPECT_NEAR(out.angular_velocity, omega, 1e-12);
  EXPECT_NEAR(out.angular_acceleration, 0.0, 1e-10);

  const std::vector<Pose2> exact = tread::testing::exact_poses(m, dt, n);
  const Vec2 center = circumcenter(exact[0].translation(), exact[100].translation(),
                                   exact[200].translation());
  const Vec2 to_center = center - out.pose.translation();
  const double speed = std::hypot(vx, vy);
  const double radius = speed / omega;
  EXPECT_NEAR(to_center.norm(), radius, 1e-9);
  EXPECT_NEAR(out.velocity_field.norm(), speed, 1e-12);
  EXPECT_NEAR(out.velocity_field.dot(to_center), 0.0, 1e-9);
  const Vec2 expected_accel = to_center * (speed * speed / radius / to_center.norm());
  EXPECT_NEAR(out.acceleration_field.x, expected_accel.x, 1e-8);
  EXPECT_NEAR(out.acceleration_field.y, expected_accel.y, 1e-8);
  // The robot-frame values are the same vectors in robot axes.
  const Vec2 a_robot = out.acceleration_field.rotated(-out.pose.heading);
  EXPECT_NEAR(out.acceleration_robot.x, a_robot.x, 1e-12);
  EXPECT_NEAR(out.acceleration_robot.y, a_robot.y, 1e-12);
}

TEST(OdometryMotion, UnfilteredConstantAccelerationReadsTheMidTickSpeedAndTheExactAcceleration) {
  const double v0 = 0.2, a = 1.5, dt = 0.01, heading = -2.0;
  EncoderOdometry odometry(unfiltered(), Pose2{0.0, 0.0, heading});
  for (int k = 1; k <= 100; ++k) {
    const double t = k * dt;
    const double s = v0 * t + 0.5 * a * t * t;
    const auto out = odometry.update(s, s, dt);
    // The step's average speed is the speed half a tick ago.
    ASSERT_NEAR(out.velocity_robot.x, v0 + a * (t - 0.5 * dt), 1e-12);
    ASSERT_NEAR(out.velocity_robot.y, 0.0, 1e-15);
    ASSERT_NEAR(out.velocity_field.x, out.velocity_robot.x * std::cos(heading), 1e-12);
    ASSERT_NEAR(out.velocity_field.y, out.velocity_robot.x * std::sin(heading), 1e-12);
    if (k >= 2) {
      ASSERT_NEAR(out.acceleration_robot.x, a, 1e-9);
      ASSERT_NEAR(out.acceleration_field.x, a * std::cos(heading), 1e-9);
      ASSERT_NEAR(out.acceleration_field.y, a * std::sin(heading), 1e-9);
    }
  }
}

TEST(OdometryMotion, UnfilteredSpinUpReadsTheAngularAcceleration) {
  const double alpha = 4.0, dt = 0.01, w = 0.3;
  EncoderOdometry odometry(unfiltered(w));
  for (int k = 1; k <= 50; ++k) {
    const double t = k * dt;
    const double theta = 0.5 * alpha * t * t;
    const auto out = odometry.update(-theta * w / 2, theta * w / 2, dt);
    ASSERT_NEAR(out.angular_velocity, alpha * (t - 0.5 * dt), 1e-11);
    if (k >= 2) {
      ASSERT_NEAR(out.angular_acceleration, alpha, 1e-8);
    }
    ASSERT_NEAR(out.velocity_robot.norm(), 0.0, 1e-15);
  }
}

TEST(OdometryMotion, FilteredVelocityFollowsTheFirstOrderStepResponse) {
  // At rest, then 0.5 m/s from t = 0: v(t_k) = 0.5 (1 - exp(-t_k / tau)) exactly.
  const double tau = 0.08, dt = 0.01, v = 0.5;
  EncoderOdometryConfig c = unfiltered();
  c.velocity_time_constant = tau;
  EncoderOdometry odometry(c);
  for (int k = 1; k <= 60; ++k) {
    const double t = k * dt;
    const auto out = odometry.update(v * t, v * t, dt);
    ASSERT_NEAR(out.velocity_robot.x, v * (1.0 - std::exp(-t / tau)), 1e-12);
  }
}

TEST(OdometryMotion, FilteredAccelerationDecaysToZeroAtConstantSpeed) {
  EncoderOdometry odometry({.track_width = 0.3});  // default filters
  for (int k = 1; k <= 300; ++k) odometry.update(0.006 * k, 0.006 * k, 0.01);
  EXPECT_NEAR(odometry.output().velocity_robot.x, 0.6, 1e-12);
  EXPECT_NEAR(odometry.output().acceleration_robot.x, 0.0, 1e-10);
}

TEST(OdometryMotion, VelocityAfterRejectedTicksSpansTheirTime) {
  EncoderOdometry odometry(unfiltered());
  const double v = 0.8, dt = 0.01;
  for (int k = 1; k <= 10; ++k) {
    const double s = v * k * dt;
    const bool glitch = (k == 5 || k == 6);
    const auto out = odometry.update(glitch ? std::nan("") : s, s, dt);
    // Held while rejected, and still v afterwards: 3 ticks of travel over 3 ticks of time.
    ASSERT_NEAR(out.velocity_robot.x, v, 1e-12) << k;
    if (k >= 3) {
      ASSERT_NEAR(out.acceleration_robot.x, 0.0, 1e-9) << k;
    }
  }
}

TEST(OdometryMotion, SmoothSCurveVelocityTracksTheMidTickBodyVelocity) {
  const auto m = tread::testing::smooth_s_curve(Pose2{0.0, 0.0, 0.5});
  const tread::TrackingWheelConfig c{.parallel_offset = 0.0, .perpendicular_offset = -0.05,
                                     .max_wheel_step = kInf, .max_heading_step = kInf,
                                     .velocity_time_constant = 0.0,
                                     .acceleration_time_constant = 0.0};
  const double dt = 0.01;
  TrackingWheelOdometry odometry(c, m.start, {.heading = 0.0});
  for (int k = 1; k <= 800; ++k) {
    const double t = k * dt;
    const auto out = odometry.update(
        {.parallel = tread::testing::parallel_wheel(m, 0.0, t),
         .perpendicular = tread::testing::perpendicular_wheel(m, -0.05, t),
         .heading = static_cast<double>(m.rotation(t))},
        dt);
    const long double mid = t - 0.5 * dt;
    // The step's mean velocity is the mid-tick velocity to O(dt²).
    ASSERT_NEAR(out.velocity_robot.x, static_cast<double>(m.vx(mid)), 1e-4) << k;
    ASSERT_NEAR(out.velocity_robot.y, static_cast<double>(m.vy(mid)), 1e-4) << k;
  }
}

TEST(OdometryMotion, SetPoseTurnsFieldVelocityButNotRobotVelocity) {
  EncoderOdometry odometry(unfiltered());
  for (int k = 1; k <= 5; ++k) odometry.update(0.01 * k, 0.01 * k, 0.01);
  ASSERT_TRUE(odometry.set_pose(Pose2{0.0, 0.0, tread::kPi / 2}));
  const auto& out = odometry.output();
  EXPECT_NEAR(out.velocity_robot.x, 1.0, 1e-12);
  EXPECT_NEAR(out.velocity_field.x, 0.0, 1e-12);
  EXPECT_NEAR(out.velocity_field.y, 1.0, 1e-12);
}

TEST(OdometryMotion, ResetStartsAtRest) {
  EncoderOdometry odometry(unfiltered());
  for (int k = 1; k <= 5; ++k) odometry.update(0.01 * k, 0.02 * k, 0.01);
  ASSERT_TRUE(odometry.reset(Pose2{1.0, 1.0, 1.0}));
  tread::OdometryOutput at_rest;
  at_rest.pose = Pose2{1.0, 1.0, 1.0};
  EXPECT_EQ(odometry.output(), at_rest);
}
