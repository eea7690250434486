#include "tread/control/feedforward.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "control_test_support.hpp"

using tread::DifferentialFeedforward;
using tread::MotorFeedforward;
using tread::control_testing::message_of;

namespace {
const double kNan = std::nan("");
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST(MotorFeedforward, IsStaticPlusVelocityPlusAccelerationTerms) {
  MotorFeedforward ff{0.5, 2.3, 0.4};
  EXPECT_DOUBLE_EQ(ff.calculate(1.2, 0.5), 0.5 + 2.3 * 1.2 + 0.4 * 0.5);
  EXPECT_DOUBLE_EQ(ff.calculate(-1.2, 0.5), -0.5 - 2.3 * 1.2 + 0.4 * 0.5);
  EXPECT_DOUBLE_EQ(ff.calculate(2.0), 0.5 + 4.6);
}

TEST(MotorFeedforward, AtRestStaticFrictionFollowsTheAcceleration) {
  MotorFeedforward ff{0.5, 2.0, 0.4};
  EXPECT_DOUBLE_EQ(ff.calculate(0.0, 1.0), 0.5 + 0.4);
  EXPECT_DOUBLE_EQ(ff.calculate(0.0, -1.0), -0.5 - 0.4);
  EXPECT_EQ(ff.calculate(0.0, 0.0), 0.0);
}

TEST(MotorFeedforward, VelocityDeadbandTreatsSlowSpeedsAsRest) {
  MotorFeedforward ff{0.5, 2.0, 0.0, 0.01};
  EXPECT_DOUBLE_EQ(ff.calculate(0.005, -1.0), -0.5 + 0.01);  // at rest, accelerating backward
  EXPECT_DOUBLE_EQ(ff.calculate(0.01, 0.0), 0.02);           // the deadband is inclusive
  EXPECT_DOUBLE_EQ(ff.calculate(0.02, -1.0), 0.5 + 0.04);    // moving: sign of v
}

TEST(MotorFeedforward, NonFiniteInputGivesZeroVolts) {
  MotorFeedforward ff{0.5, 2.0, 0.4};
  EXPECT_EQ(ff.calculate(kNan, 1.0), 0.0);
  EXPECT_EQ(ff.calculate(1.0, kInf), 0.0);
}

TEST(MotorFeedforward, MaxVelocityAndAccelerationInvertTheModel) {
  MotorFeedforward ff{0.5, 2.0, 0.4};
  const double v = ff.max_velocity(12.0, 1.5);
  EXPECT_NEAR(ff.calculate(v, 1.5), 12.0, 1e-12);
  const double a = ff.max_acceleration(12.0, 3.0);
  EXPECT_NEAR(ff.calculate(3.0, a), 12.0, 1e-12);
  EXPECT_EQ(ff.max_velocity(0.3, 0.0), 0.0);           // cannot even break static friction
  EXPECT_LT(ff.max_acceleration(12.0, 10.0), 0.0);     // cannot hold 10 m/s
  EXPECT_EQ(MotorFeedforward(0.5, 0.0, 0.4).max_velocity(12.0, 1.0), kInf);
  EXPECT_EQ(MotorFeedforward(0.5, 2.0, 0.0).max_acceleration(12.0, 1.0), kInf);
  EXPECT_EQ(ff.max_velocity(kNan, 1.0), 0.0);
}

TEST(MotorFeedforward, RejectsBadGainsWithTheirMessages) {
  EXPECT_EQ(message_of([] { MotorFeedforward ff(-0.1, 1.0, 1.0); }),
            "ks must be finite and in [0, 1e+06], got -0.1");
  EXPECT_EQ(message_of([] { MotorFeedforward ff(0.0, kNan, 1.0); }),
            "kv must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(message_of([] { MotorFeedforward ff(0.0, 1.0, kInf); }),
            "ka must be finite and in [0, 1e+06], got inf");
  EXPECT_EQ(message_of([] { MotorFeedforward ff(0.0, 1.0, 1.0, -1.0); }),
            "velocity_deadband must be finite and in [0, 1e+06], got -1");
}

TEST(DifferentialFeedforward, DrivingStraightGivesBothSidesTheLinearVoltage) {
  DifferentialFeedforward ff({.ks = 0.6, .kv_linear = 2.4, .ka_linear = 0.5, .kv_angular = 0.9,
                              .ka_angular = 0.2, .track_width = 0.3});
  const auto volts = ff.calculate(1.0, 0.0, 2.0, 0.0);
  const MotorFeedforward side{0.6, 2.4, 0.5};
  EXPECT_DOUBLE_EQ(volts.left, side.calculate(1.0, 2.0));
  EXPECT_DOUBLE_EQ(volts.right, volts.left);
}

TEST(DifferentialFeedforward, SpinningInPlaceGivesOppositeAngularVoltages) {
  DifferentialFeedforward ff({.ks = 0.6, .kv_linear = 2.4, .ka_linear = 0.5, .kv_angular = 0.9,
                              .ka_angular = 0.2, .track_width = 0.3});
  const auto volts = ff.calculate(0.0, 2.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(volts.right, 0.9 * 2.0 + 0.2 * 1.0 + 0.6);
  EXPECT_DOUBLE_EQ(volts.left, -volts.right);
}

TEST(DifferentialFeedforward, StaticFrictionFollowsEachSidesOwnDirection) {
  // Turning tightly left while creeping forward: the left side runs backward.
  DifferentialFeedforward ff({.ks = 1.0, .kv_linear = 0.0, .kv_angular = 0.0, .track_width = 0.4});
  const auto volts = ff.calculate(0.1, 2.0);  // left side -0.3 m/s, right +0.5 m/s
  EXPECT_EQ(volts.left, -1.0);
  EXPECT_EQ(volts.right, 1.0);
}

TEST(DifferentialFeedforward, WheelFormMatchesChassisForm) {
  DifferentialFeedforward ff({.ks = 0.6, .kv_linear = 2.4, .ka_linear = 0.5, .kv_angular = 0.9,
                              .ka_angular = 0.2, .track_width = 0.3});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  for (int k = 0; k < 200; ++k) {
    const double v = value(rng), omega = value(rng), a = value(rng), alpha = value(rng);
    const auto chassis = ff.calculate(v, omega, a, alpha);
    const auto wheels = ff.calculate_wheels(v - 0.15 * omega, v + 0.15 * omega, a - 0.15 * alpha,
                                            a + 0.15 * alpha);
    ASSERT_NEAR(chassis.left, wheels.left, 1e-12);
    ASSERT_NEAR(chassis.right, wheels.right, 1e-12);
  }
}

TEST(DifferentialFeedforward, FromWheelMakesEachSideTheWheelModel) {
  const MotorFeedforward side{0.5, 2.0, 0.3};
  const auto ff = DifferentialFeedforward::from_wheel(side, 0.4);
  const auto volts = ff.calculate_wheels(0.8, 1.4, 0.2, -0.5);
  EXPECT_NEAR(volts.left, side.calculate(0.8, 0.2), 1e-12);
  EXPECT_NEAR(volts.right, side.calculate(1.4, -0.5), 1e-12);
}

TEST(DifferentialFeedforward, NonFiniteInputGivesZeroVolts) {
  DifferentialFeedforward ff({.kv_linear = 2.0, .kv_angular = 1.0, .track_width = 0.3});
  EXPECT_EQ(ff.calculate(kNan, 0.0), tread::WheelVoltages{});
  EXPECT_EQ(ff.calculate(1.0, 0.0, 0.0, kInf), tread::WheelVoltages{});
}

TEST(DifferentialFeedforward, RejectsBadConfigWithTheirMessages) {
  using C = tread::DifferentialFeedforwardConfig;
  auto make = [](C c) { return [c] { DifferentialFeedforward ff(c); }; };
  EXPECT_EQ(message_of(make(C{.ks = -1.0, .track_width = 0.3})), "ks must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(message_of(make(C{.kv_linear = kNan, .track_width = 0.3})),
            "kv_linear must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(message_of(make(C{.ka_linear = -2.0, .track_width = 0.3})),
            "ka_linear must be finite and in [0, 1e+06], got -2");
  EXPECT_EQ(message_of(make(C{.kv_angular = kInf, .track_width = 0.3})),
            "kv_angular must be finite and in [0, 1e+06], got inf");
  EXPECT_EQ(message_of(make(C{.ka_angular = -0.1, .track_width = 0.3})),
            "ka_angular must be finite and in [0, 1e+06], got -0.1");
  EXPECT_EQ(message_of(make(C{})), "track_width must be finite and in [0.01, 10], got 0");
  EXPECT_EQ(message_of(make(C{.track_width = 0.3, .velocity_deadband = kNan})),
            "velocity_deadband must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(message_of([] { DifferentialFeedforward::from_wheel({0.0, 1.0, 0.0}, -0.3); }),
            "track_width must be finite and in [0.01, 10], got -0.3");
}
