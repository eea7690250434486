// The @code examples of the control and kinematics headers, compiled and checked against the
// numbers their comments promise.
#include <gtest/gtest.h>

#include <algorithm>

#include "tread/control/exit_conditions.hpp"
#include "tread/control/feedforward.hpp"
#include "tread/control/gain_schedule.hpp"
#include "tread/control/pid.hpp"
#include "tread/control/slew_rate_limiter.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/kinematics/differential_kinematics.hpp"

TEST(DocExamples, PidHeadingLoop) {
  tread::Pid heading_pid({.kp = 2.0, .kd = 0.1},
                         {.output_min = -12.0, .output_max = 12.0,
                          .continuous_period = 2 * tread::kPi});
  const double volts = heading_pid.update(3.0, -3.0, 0.01);  // 6 rad apart the long way
  EXPECT_NEAR(volts, 2.0 * (6.0 - 2 * tread::kPi), 1e-12);   // turns the short way
  EXPECT_EQ(heading_pid.terms().i, 0.0);
}

TEST(DocExamples, PidSeries) {
  auto pid = tread::Pid::series({.k = 2.0, .ti = 0.5, .td = 0.05});
  EXPECT_DOUBLE_EQ(pid.gains().kp, 2.0);
  EXPECT_DOUBLE_EQ(pid.gains().ki, 4.0);
  EXPECT_DOUBLE_EQ(pid.gains().kd, 0.1);
}

TEST(DocExamples, GainSchedule) {
  tread::GainSchedule schedule({{0.0, {.kp = 4.0, .kd = 0.2}}, {2.0, {.kp = 1.5, .kd = 0.1}}});
  tread::PidGains at_one = schedule.gains_at(1.0);
  EXPECT_DOUBLE_EQ(at_one.kp, 2.75);
  EXPECT_DOUBLE_EQ(at_one.kd, 0.15);
}

TEST(DocExamples, MotorFeedforward) {
  tread::MotorFeedforward drive{0.5, 2.3, 0.4};
  EXPECT_DOUBLE_EQ(drive.calculate(1.2, 0.5), 3.46);
}

TEST(DocExamples, DifferentialFeedforward) {
  tread::DifferentialFeedforward ff({.ks = 0.6, .kv_linear = 2.4, .ka_linear = 0.5,
                                     .kv_angular = 0.9, .ka_angular = 0.2, .track_width = 0.3});
  tread::WheelVoltages volts = ff.calculate(1.0, 0.5);
  EXPECT_DOUBLE_EQ(volts.left, 2.4 - 0.45 + 0.6);
  EXPECT_DOUBLE_EQ(volts.right, 2.4 + 0.45 + 0.6);
}

TEST(DocExamples, SlewRateLimiter) {
  tread::SlewRateLimiter ramp{24.0};
  EXPECT_DOUBLE_EQ(ramp.update(12.0, 0.01), 0.24);
}

TEST(DocExamples, ExitConditions) {
  tread::ExitConditions exit{tread::ErrorExit{0.01, 0.1}, tread::SpeedExit{0.02, 0.25},
                             tread::TimeoutExit{3.0}};
  double position = 0.0;
  int ticks = 0;
  while (exit.update(1.0 - position, 0.5, 0.01) == tread::ExitReason::none) {
    position = std::min(1.0, position + 0.005);
    ++ticks;
  }
  EXPECT_EQ(exit.reason(), tread::ExitReason::error_within_tolerance);
  EXPECT_EQ(ticks, 198 + 10);  // within 1 cm after 198 ticks, then held for 0.1 s
}

TEST(DocExamples, DifferentialKinematics) {
  tread::DifferentialKinematics drive{0.3};
  tread::WheelSpeeds wheels = drive.to_wheel_speeds(1.0, 2.0);
  EXPECT_DOUBLE_EQ(wheels.left, 0.7);
  EXPECT_DOUBLE_EQ(wheels.right, 1.3);
  wheels = tread::DifferentialKinematics::desaturate(wheels, 1.2);
  EXPECT_NEAR(wheels.left, 0.646, 5e-4);
  EXPECT_EQ(wheels.right, 1.2);
}
