#include "tread/sim/dc_motor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "tread/error.hpp"
#include "error_message.hpp"

using tread::DcMotor;
using tread::MotorParams;
using tread::V5Cartridge;

namespace {

using tread::testing::message_of;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST(DcMotor, DerivesResistanceAndConstantsFromTheDataSheet) {
  const MotorParams p = MotorParams::cim();
  const DcMotor motor(p);
  EXPECT_DOUBLE_EQ(motor.resistance(), 12.0 / 133.0);
  EXPECT_DOUBLE_EQ(motor.torque_constant(), 2.42 / 133.0);
  EXPECT_DOUBLE_EQ(motor.velocity_constant(),
                   tread::rpm_to_rad_per_s(5310.0) / (12.0 - 12.0 / 133.0 * 2.7));
  EXPECT_DOUBLE_EQ(motor.friction_torque(), 2.42 / 133.0 * 2.7);
}

TEST(DcMotor, StallGivesStallTorqueAndStallCurrent) {
  for (const MotorParams& p : {MotorParams::cim(), MotorParams::neo(), MotorParams::falcon500(),
                               MotorParams::kraken_x60()}) {
    const DcMotor motor(p);
    EXPECT_NEAR(motor.current(p.nominal_voltage, 0.0), p.stall_current, 1e-12 * p.stall_current);
    EXPECT_NEAR(motor.torque(p.nominal_voltage, 0.0), p.stall_torque, 1e-12 * p.stall_torque);
  }
}

TEST(DcMotor, SettlesAtFreeSpeedDrawingFreeCurrentWithNoLoad) {
  for (const MotorParams& p : {MotorParams::cim(), MotorParams::neo(), MotorParams::falcon500(),
                               MotorParams::kraken_x60()}) {
    const DcMotor motor(p);
    EXPECT_NEAR(motor.current(p.nominal_voltage, p.free_speed), p.free_current, 1e-9);
    EXPECT_NEAR(motor.torque(p.nominal_voltage, p.free_speed), 0.0, 1e-12);
    // Slower than free speed it still accelerates; faster, it brakes.
    EXPECT_GT(motor.torque(p.nominal_voltage, 0.99 * p.free_speed), 0.0);
    EXPECT_LT(motor.torque(p.nominal_voltage, 1.01 * p.free_speed), 0.0);
  }
}

TEST(DcMotor, TorqueFallsLinearlyWithSpeedAndScalesWithVoltage) {
  const DcMotor motor(MotorParams::neo());
  const double w = 0.3 * motor.params().free_speed;
  // Away from zero speed (where the friction torque switches on) the curve is a straight line.
  const double t0 = motor.torque(12.0, w);
  const double t1 = motor.torque(12.0, 2.0 * w);
  const double t2 = motor.torque(12.0, 3.0 * w);
  EXPECT_NEAR(t0 - t1, t1 - t2, 1e-12);
  EXPECT_NEAR(motor.current(6.0, 0.0), 0.5 * motor.current(12.0, 0.0), 1e-12);
}

TEST(DcMotor, ReverseVoltageMirrorsTheCurve) {
  const DcMotor motor(MotorParams::falcon500());
  const double w = 200.0;
  EXPECT_DOUBLE_EQ(motor.torque(-9.0, -w), -motor.torque(9.0, w));
  EXPECT_DOUBLE_EQ(motor.current(-9.0, -w), -motor.current(9.0, w));
}

TEST(DcMotor, CurrentLimitClampsStatorCurrentInBothDirections) {
  MotorParams p = MotorParams::kraken_x60();
  p.current_limit = 40.0;
  const DcMotor motor(p);
  EXPECT_DOUBLE_EQ(motor.current(12.0, 0.0), 40.0);
  EXPECT_DOUBLE_EQ(motor.current(-12.0, 0.0), -40.0);
  // Braking from free speed at -12 V would draw about twice the stall current: clamped too.
  EXPECT_DOUBLE_EQ(motor.current(-12.0, p.free_speed), -40.0);
  EXPECT_DOUBLE_EQ(motor.torque(12.0, 0.0), 40.0 * motor.torque_constant());
  // Near free speed the current is below the limit and the clamp does nothing.
  const DcMotor unlimited(MotorParams::kraken_x60());
  EXPECT_DOUBLE_EQ(motor.current(12.0, 0.95 * p.free_speed),
                   unlimited.current(12.0, 0.95 * p.free_speed));
}

TEST(DcMotorV5, RedCartridgeGivesThePublishedStallTorqueAndCurrent) {
  const DcMotor red(MotorParams::vex_v5(V5Cartridge::red));
  EXPECT_NEAR(red.current(12.0, 0.0), 2.5, 1e-12);
  EXPECT_NEAR(red.torque(12.0, 0.0), 2.1, 1e-12);
}

TEST(DcMotorV5, CartridgesHaveThePublishedFreeSpeeds) {
  EXPECT_DOUBLE_EQ(tread::v5_cartridge_rpm(V5Cartridge::red), 100.0);
  EXPECT_DOUBLE_EQ(tread::v5_cartridge_rpm(V5Cartridge::green), 200.0);
  EXPECT_DOUBLE_EQ(tread::v5_cartridge_rpm(V5Cartridge::blue), 600.0);
  for (V5Cartridge c : {V5Cartridge::red, V5Cartridge::green, V5Cartridge::blue}) {
    const DcMotor motor(MotorParams::vex_v5(c));
    const double free_speed = tread::rpm_to_rad_per_s(tread::v5_cartridge_rpm(c));
    EXPECT_NEAR(motor.params().free_speed, free_speed, 1e-12);
    EXPECT_NEAR(motor.torque(12.0, free_speed), 0.0, 1e-12);
  }
}

TEST(DcMotorV5, EveryCartridgePeaksAtElevenWatts) {
  for (V5Cartridge c : {V5Cartridge::red, V5Cartridge::green, V5Cartridge::blue}) {
    const DcMotor motor(MotorParams::vex_v5(c));
    double peak = 0.0;
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
      const double w = motor.params().free_speed * i / n;
      peak = std::max(peak, motor.torque(12.0, w) * w);
    }
    EXPECT_NEAR(peak, 11.0, 0.01);
  }
}

TEST(DcMotorV5, FasterCartridgesTradeTorqueForSpeed) {
  const DcMotor red(MotorParams::vex_v5(V5Cartridge::red));
  const DcMotor green(MotorParams::vex_v5(V5Cartridge::green));
  const DcMotor blue(MotorParams::vex_v5(V5Cartridge::blue));
  EXPECT_NEAR(green.torque(12.0, 0.0), 2.1 / 2.0, 1e-12);
  EXPECT_NEAR(blue.torque(12.0, 0.0), 2.1 / 6.0, 1e-12);
  // Same motor, different gearing: same current at the same motor-side operating point.
  EXPECT_NEAR(red.current(7.0, 1.0), green.current(7.0, 2.0), 1e-12);
  EXPECT_NEAR(red.current(7.0, 1.0), blue.current(7.0, 6.0), 1e-12);
  EXPECT_DOUBLE_EQ(tread::v5_encoder_ticks_per_revolution(V5Cartridge::red), 1800.0);
  EXPECT_DOUBLE_EQ(tread::v5_encoder_ticks_per_revolution(V5Cartridge::green), 900.0);
  EXPECT_DOUBLE_EQ(tread::v5_encoder_ticks_per_revolution(V5Cartridge::blue), 300.0);
}

TEST(DcMotorV5, TorqueIsFlatUpToHalfFreeSpeedThenFalls) {
  const DcMotor motor(MotorParams::vex_v5(V5Cartridge::green));
  const double wf = motor.params().free_speed;
  EXPECT_NEAR(motor.torque(12.0, 0.25 * wf), 1.05, 1e-12);
  EXPECT_NEAR(motor.torque(12.0, 0.49 * wf), 1.05, 1e-12);
  EXPECT_LT(motor.torque(12.0, 0.6 * wf), 1.0);
}

TEST(MotorParams, RejectsEachBadFieldByName) {
  auto with = [](auto change) {
    MotorParams p = MotorParams::cim();
    change(p);
    return message_of([&] { DcMotor motor(p); });
  };
  EXPECT_EQ(with([](MotorParams& p) { p.stall_torque = 0.0; }),
            "stall_torque must be finite and in [1e-04, 10000], got 0");
  EXPECT_EQ(with([](MotorParams& p) { p.stall_current = -1.0; }),
            "stall_current must be finite and in [0.001, 1e+05], got -1");
  EXPECT_EQ(with([](MotorParams& p) { p.free_speed = kNan; }),
            "free_speed must be finite and in [1, 1e+05], got nan");
  EXPECT_EQ(with([](MotorParams& p) { p.nominal_voltage = kInf; }),
            "nominal_voltage must be finite and in [1, 1000], got inf");
  EXPECT_EQ(with([](MotorParams& p) { p.free_current = -0.5; }),
            "free_current must be finite, >= 0 and < stall_current (133), got -0.5");
  EXPECT_EQ(with([](MotorParams& p) { p.free_current = 133.0; }),
            "free_current must be finite, >= 0 and < stall_current (133), got 133");
  EXPECT_EQ(with([](MotorParams& p) { p.current_limit = 0.0; }),
            "current_limit must be finite and in [0.001, 1e+05], got 0");
  EXPECT_EQ(with([](MotorParams& p) { p.current_limit = kNan; }),
            "current_limit must be finite and in [0.001, 1e+05], got nan");
}

TEST(MotorParams, PrefixNamesTheNestedField) {
  MotorParams p = MotorParams::neo();
  p.stall_torque = -2.0;
  EXPECT_EQ(message_of([&] { tread::validate_motor_params(p, "motor."); }),
            "motor.stall_torque must be finite and in [1e-04, 10000], got -2");
}

TEST(MotorParams, PresetsAreValid) {
  for (V5Cartridge c : {V5Cartridge::red, V5Cartridge::green, V5Cartridge::blue}) {
    EXPECT_NO_THROW(tread::validate_motor_params(MotorParams::vex_v5(c)));
  }
  EXPECT_NO_THROW(tread::validate_motor_params(MotorParams::cim()));
  EXPECT_NO_THROW(tread::validate_motor_params(MotorParams::neo()));
  EXPECT_NO_THROW(tread::validate_motor_params(MotorParams::falcon500()));
  EXPECT_NO_THROW(tread::validate_motor_params(MotorParams::kraken_x60()));
  EXPECT_NO_THROW(tread::validate_motor_params(MotorParams{}));
}
