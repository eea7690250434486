#pragma once
/**
 * @file
 * WheelDrive: the wheel stage shared by Follower and TrackingLoop: each wheel's velocity Pid on
 * top of the motor feedforward, and the battery clamp (never a NaN to a motor).
 */
#include "tread/control/feedforward.hpp"
#include "tread/control/pid.hpp"

namespace tread {

/** One tick of a WheelDrive. */
struct WheelDriveOutput {
  WheelVoltages feedforward;  ///< V, the motor model's voltages for the targets
  PidTerms left_pid;          ///< the left loop's terms (output includes the feedforward)
  PidTerms right_pid;         ///< the right loop's terms
  double left_voltage = 0.0;  ///< V, clamped to ±battery_voltage, never NaN
  double right_voltage = 0.0; ///< V
  bool voltage_limited = false;  ///< a voltage was clamped, or was not finite (then 0 V)
};

/**
 * Per-wheel PIDF: V = Pid(target, measured; feedforward = model(target, target acceleration)),
 * clamped to the battery. update() is noexcept and allocates nothing.
 * @code
 * tread::WheelDrive wheels(feedforward_config, {.kp = 2.0}, {.output_min = -12, .output_max = 12}, 12.0);
 * tread::WheelDriveOutput volts = wheels.update(1.0, 1.2, 0.0, 0.0, left_speed, right_speed, 0.01);
 * @endcode
 */
class WheelDrive {
 public:
  /**
   * @param feedforward the motor model (validated). @param gains, config each wheel's Pid (validated).
   * @param battery_voltage V, finite and > 0 (the caller validates it).
   */
  WheelDrive(const DifferentialFeedforwardConfig& feedforward, const PidGains& gains, const PidConfig& config,
             double battery_voltage);

  /** One tick: targets (m/s), target accelerations (m/s²), measured speeds (m/s), dt (s). */
  WheelDriveOutput update(double left_target, double right_target, double left_acceleration,
                          double right_acceleration, double left_measured, double right_measured,
                          double dt) noexcept;
  /** Stopped: both loops reset, 0 V. */
  WheelDriveOutput stop() noexcept;

 private:
  DifferentialFeedforward feedforward_;
  Pid left_pid_;
  Pid right_pid_;
  double battery_voltage_;
};

}  // namespace tread
