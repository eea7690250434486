#include "tread/sim/dc_motor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {
namespace {

// VEX V5 smart motor (11 W), published figures:
//  - "Maximum power is 11W continuous and maximum torque is 2.1 Nm"; "Stall current is limited
//    to 2.5A"; internal cartridges 6:1, 18:1 and 36:1 (kb.vex.com, "Understanding V5 Smart
//    Motor (11W) Performance", article 360044325872).
//  - 100 / 200 / 600 rpm with the 36:1 / 18:1 / 6:1 cartridge; encoder 1800 / 900 / 300 ticks
//    per output revolution (kb.vex.com, "V5 Motor Overview", article 360035591332).
// The model's nominal voltage is 12 V (the motor regulates its supply below the battery's
// minimum voltage, so its figures do not depend on the 12.8 V battery's charge).
constexpr double kV5PeakPowerW = 11.0;
constexpr double kV5RedStallTorqueNm = 2.1;  // under the 2.5 A firmware clamp
constexpr double kV5CurrentLimitA = 2.5;
constexpr double kV5NominalVoltageV = 12.0;
constexpr double kV5RedRpm = 100.0;

// 36:1 divided by the cartridge's reduction: how much faster (and weaker) than red it is.
double v5_speed_factor(V5Cartridge cartridge) noexcept {
  switch (cartridge) {
    case V5Cartridge::red: return 1.0;
    case V5Cartridge::green: return 2.0;
    case V5Cartridge::blue: return 6.0;
  }
  return 2.0;
}

// FRC motors: stall torque (N·m), stall current (A), free current (A), free speed (rpm) at
// 12 V, as tabulated in WPILib's DCMotor factories (wpimath, DCMotor.getCIM / getNEO /
// getFalcon500 / getKrakenX60; checked against robotpy-wpimath 2026.2.2, see
// tests/python/test_sim_motor.py), which take them from the vendors' published curves.
MotorParams frc_motor(double stall_torque, double stall_current, double free_current,
                      double free_rpm) noexcept {
  MotorParams p;
  p.stall_torque = stall_torque;
  p.stall_current = stall_current;
  p.free_current = free_current;
  p.free_speed = rpm_to_rad_per_s(free_rpm);
  p.nominal_voltage = 12.0;
  return p;
}

std::string field(std::string_view prefix, std::string_view name) {
  std::string out(prefix);
  out.append(name);
  return out;
}

}  // namespace

double v5_cartridge_rpm(V5Cartridge cartridge) noexcept {
  return kV5RedRpm * v5_speed_factor(cartridge);
}

double v5_encoder_ticks_per_revolution(V5Cartridge cartridge) noexcept {
  return 1800.0 / v5_speed_factor(cartridge);
}

MotorParams MotorParams::vex_v5(V5Cartridge cartridge) noexcept {
  // drivetrain_sim.md eq. 7-9: the linear motor with free speed ω_f and peak power
  // P = τ_s ω_f / 4 has τ_s = 4 P / ω_f; its torque constant is the published stall torque over
  // the published current limit, and the unclamped stall current is τ_s / kt.
  const double factor = v5_speed_factor(cartridge);
  const double free_speed = rpm_to_rad_per_s(kV5RedRpm * factor);
  const double torque_constant = kV5RedStallTorqueNm / factor / kV5CurrentLimitA;
  MotorParams p;
  p.free_speed = free_speed;
  p.stall_torque = 4.0 * kV5PeakPowerW / free_speed;
  p.stall_current = p.stall_torque / torque_constant;
  p.free_current = 0.0;
  p.nominal_voltage = kV5NominalVoltageV;
  p.current_limit = kV5CurrentLimitA;
  return p;
}

MotorParams MotorParams::cim() noexcept { return frc_motor(2.42, 133.0, 2.7, 5310.0); }
MotorParams MotorParams::neo() noexcept { return frc_motor(2.6, 105.0, 1.8, 5676.0); }
MotorParams MotorParams::falcon500() noexcept { return frc_motor(4.69, 257.0, 1.5, 6380.0); }
MotorParams MotorParams::kraken_x60() noexcept { return frc_motor(7.09, 366.0, 2.0, 6000.0); }

void validate_motor_params(const MotorParams& p, std::string_view prefix) {
  // Ranges, not signs: a 5e-324 free speed passes "> 0" and gives an infinite torque (ranges.hpp).
  require_range(field(prefix, "stall_torque"), p.stall_torque, range::kMotorTorque);
  require_range(field(prefix, "stall_current"), p.stall_current, range::kMotorCurrent);
  require_range(field(prefix, "free_speed"), p.free_speed, range::kMotorSpeed);
  require_range(field(prefix, "nominal_voltage"), p.nominal_voltage, range::kVoltage);
  if (!(std::isfinite(p.free_current) && p.free_current >= 0.0 &&
        p.free_current < p.stall_current)) {
    throw_invalid(field(prefix, "free_current"),
                  "finite, >= 0 and < stall_current (" + format_number(p.stall_current) + ")",
                  p.free_current);
  }
  if (p.current_limit) require_range(field(prefix, "current_limit"), *p.current_limit, range::kMotorCurrent);
}

DcMotor::DcMotor(const MotorParams& params) : params_(params) {
  validate_motor_params(params_);
  resistance_ = params_.nominal_voltage / params_.stall_current;  // eq. 1
  torque_constant_ = params_.stall_torque / params_.stall_current;  // eq. 2
  velocity_constant_ =
      params_.free_speed / (params_.nominal_voltage - resistance_ * params_.free_current);  // eq. 3
  friction_torque_ = torque_constant_ * params_.free_current;  // eq. 4
  current_limit_ = params_.current_limit.value_or(std::numeric_limits<double>::infinity());
}

double DcMotor::current(double voltage, double speed) const noexcept {
  const double unclamped = (voltage - speed / velocity_constant_) / resistance_;  // eq. 5
  return std::clamp(unclamped, -current_limit_, current_limit_);
}

double DcMotor::torque(double voltage, double speed) const noexcept {
  const double friction = speed > 0.0 ? friction_torque_ : (speed < 0.0 ? -friction_torque_ : 0.0);
  return torque_constant_ * current(voltage, speed) - friction;  // eq. 6
}

}  // namespace tread
