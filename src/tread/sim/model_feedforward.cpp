#include "tread/sim/model_feedforward.hpp"

#include "tread/sim/dc_motor.hpp"

namespace tread {

DifferentialFeedforwardConfig model_feedforward(const DrivetrainParams& p) {
  validate_drivetrain_params(p);
  const DcMotor motor(p.motor);
  const double n = static_cast<double>(p.motors_per_side);
  const double g_over_r = p.gear_ratio / p.wheel_radius;
  const double force_per_amp = n * motor.torque_constant() * g_over_r;
  const double volts_per_newton = motor.resistance() / force_per_amp;
  const double coulomb_force =
      n * motor.friction_torque() * g_over_r + p.rolling_resistance * 0.5 * p.mass * kStandardGravity;
  const double wheel_mass = p.wheel_inertia / (p.wheel_radius * p.wheel_radius);
  const double half_track = 0.5 * p.track_width;
  const double mass = p.mass + 2.0 * wheel_mass;
  const double inertia = p.moment_of_inertia + 2.0 * wheel_mass * half_track * half_track;

  DifferentialFeedforwardConfig c;
  c.ks = volts_per_newton * coulomb_force;
  c.kv_linear = g_over_r / motor.velocity_constant() + volts_per_newton * p.viscous_friction;
  c.ka_linear = volts_per_newton * 0.5 * mass;
  c.kv_angular = c.kv_linear * half_track;
  c.ka_angular = volts_per_newton * inertia / p.track_width;
  c.track_width = p.track_width;
  return c;
}

double model_max_wheel_speed(const DrivetrainParams& p) {
  const DifferentialFeedforwardConfig c = model_feedforward(p);
  return (p.battery_voltage - c.ks) / c.kv_linear;
}

}  // namespace tread
