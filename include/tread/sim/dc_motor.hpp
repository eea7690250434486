#pragma once
/**
 * @file
 * The DC motor model of the simulator: figures a vendor publishes (stall torque, free speed, stall
 * and free current, nominal voltage) turned into a resistance, a velocity constant and a torque
 * constant, with presets for the VEX V5 smart motor and common FRC motors, and an optional stator
 * current clamp. Equations: docs/derivations/drivetrain_sim.md, eq. 1-6.
 */
#include <optional>
#include <string_view>

#include "tread/geometry/angle.hpp"

namespace tread {

/** Revolutions per minute to radians per second. */
constexpr double rpm_to_rad_per_s(double rpm) noexcept { return rpm * 2.0 * kPi / 60.0; }
/** Radians per second to revolutions per minute. */
constexpr double rad_per_s_to_rpm(double rad_per_s) noexcept { return rad_per_s * 60.0 / (2.0 * kPi); }

/**
 * The gear cartridge inside a VEX V5 smart motor (11 W). The same motor with internal gearing:
 * red 36:1 (100 rpm), green 18:1 (200 rpm), blue 6:1 (600 rpm).
 */
enum class V5Cartridge {
  red,    ///< 36:1, 100 rpm, 1800 encoder ticks per output revolution
  green,  ///< 18:1, 200 rpm, 900 encoder ticks per output revolution
  blue,   ///< 6:1, 600 rpm, 300 encoder ticks per output revolution
};

/** Output revolutions per minute of a V5 motor with this cartridge at full voltage, no load. */
double v5_cartridge_rpm(V5Cartridge cartridge) noexcept;
/** Encoder ticks per output-shaft revolution the V5 motor reports with this cartridge. */
double v5_encoder_ticks_per_revolution(V5Cartridge cartridge) noexcept;

/**
 * What a motor's data sheet gives, at its output shaft. Validated when a DcMotor (or a
 * DrivetrainSim) is built from it.
 *
 * The model is the linear brushed DC motor (drivetrain_sim.md, eq. 1-6): the current is the
 * voltage minus the back-EMF over the winding resistance, the torque is proportional to the
 * current, and the free current is spent on internal friction, so at the nominal voltage with no
 * load the motor settles exactly at free_speed drawing free_current, and at zero speed it gives
 * stall_torque drawing stall_current (or the current limit, whichever is smaller).
 * @code
 * tread::MotorParams falcon = tread::MotorParams::falcon500();
 * falcon.current_limit = 40.0;  // amps, stator current clamp
 * tread::DcMotor motor(falcon);
 * double torque = motor.torque(12.0, 0.0);  // N·m at stall, limited to kt * 40 A
 * @endcode
 */
struct MotorParams {
  double stall_torque = 1.0;      ///< N·m at zero speed and nominal voltage, without the current limit; in [1e-4, 1e4]
  double stall_current = 10.0;    ///< A at zero speed and nominal voltage, without the limit; in [0.001, 1e5]
  double free_speed = 100.0;      ///< rad/s with no load at nominal voltage; in [1, 1e5]
  double free_current = 0.0;      ///< A with no load at nominal voltage; >= 0 and < stall_current
  double nominal_voltage = 12.0;  ///< V at which the figures above were measured; in [1, 1000]
  /** Stator current clamp, A (in [0.001, 1e5]); nullopt for none. |current| never exceeds it. */
  std::optional<double> current_limit;

  /**
   * The VEX V5 smart motor (11 W) with the given cartridge, at its output shaft.
   *
   * Published by VEX: 11 W peak power, 2.1 N·m stall torque with the red (100 rpm) cartridge,
   * 100/200/600 rpm free speed, stall current limited by the motor's firmware to 2.5 A; the
   * model's nominal voltage is 12 V. No free current is published: it is 0. Because the 2.1 N·m
   * is reached under the 2.5 A clamp, the preset is the linear motor whose free speed and peak
   * power (stall_torque * free_speed / 4 = 11 W) match the published figures and whose torque
   * constant is 2.1 N·m / 2.5 A, with current_limit = 2.5 A: it then gives 2.1 N·m from stall up
   * to half the free speed and 11 W at half the free speed (drivetrain_sim.md, eq. 7-9).
   * Other cartridges are the same motor geared 18:1 or 6:1 instead of 36:1.
   */
  static MotorParams vex_v5(V5Cartridge cartridge = V5Cartridge::green) noexcept;
  /** CIM: 2.42 N·m, 133 A stall; 5310 rpm, 2.7 A free; 12 V (WPILib DCMotor table). */
  static MotorParams cim() noexcept;
  /** REV NEO: 2.6 N·m, 105 A stall; 5676 rpm, 1.8 A free; 12 V (WPILib DCMotor table). */
  static MotorParams neo() noexcept;
  /** Falcon 500 (trapezoidal commutation): 4.69 N·m, 257 A; 6380 rpm, 1.5 A; 12 V (WPILib). */
  static MotorParams falcon500() noexcept;
  /** Kraken X60 (trapezoidal commutation): 7.09 N·m, 366 A; 6000 rpm, 2 A; 12 V (WPILib). */
  static MotorParams kraken_x60() noexcept;
};

/**
 * Throws unless params describe a physical motor. Field names in messages are prefixed with
 * field_prefix (e.g. "motor." gives "motor.stall_torque must be finite and > 0, got 0").
 * @throws InvalidArgument naming the first bad field.
 */
void validate_motor_params(const MotorParams& params, std::string_view field_prefix = {});

/**
 * A DC motor: the constants derived from MotorParams and its current and torque at a voltage and
 * speed. Stateless (the electrical time constant is neglected), so every call is independent,
 * noexcept and allocation-free.
 * @code
 * tread::DcMotor cim(tread::MotorParams::cim());
 * double amps = cim.current(12.0, tread::rpm_to_rad_per_s(2000.0));
 * double newton_meters = cim.torque(12.0, tread::rpm_to_rad_per_s(2000.0));
 * @endcode
 */
class DcMotor {
 public:
  /** @throws InvalidArgument if params are not valid (see validate_motor_params). */
  explicit DcMotor(const MotorParams& params);

  /** The figures this motor was built from. */
  const MotorParams& params() const noexcept { return params_; }
  /** Winding resistance R = V_n / I_s, ohms (eq. 1). */
  double resistance() const noexcept { return resistance_; }
  /** Torque constant kt = τ_s / I_s, N·m/A (eq. 2). */
  double torque_constant() const noexcept { return torque_constant_; }
  /** Velocity constant kv = ω_f / (V_n - R I_f), rad/s per volt (eq. 3). */
  double velocity_constant() const noexcept { return velocity_constant_; }
  /** Internal friction torque kt I_f, N·m, opposing the rotation (eq. 4). */
  double friction_torque() const noexcept { return friction_torque_; }
  /** The current limit, A; +infinity when there is none. */
  double current_limit() const noexcept { return current_limit_; }

  /**
   * Stator current, A, at a terminal voltage and shaft speed (eq. 5), clamped to the current
   * limit. Negative when the motor brakes or is back-driven.
   * @param voltage volts (any finite value; the caller clamps to its battery).
   * @param speed shaft speed, rad/s.
   */
  double current(double voltage, double speed) const noexcept;

  /**
   * Shaft torque, N·m (eq. 6): kt times the clamped current, minus the internal friction
   * torque opposing the rotation (none at exactly zero speed).
   */
  double torque(double voltage, double speed) const noexcept;

 private:
  MotorParams params_;
  double resistance_;
  double torque_constant_;
  double velocity_constant_;
  double friction_torque_;
  double current_limit_;
};

}  // namespace tread
