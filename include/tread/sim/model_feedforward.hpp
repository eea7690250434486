#pragma once
/**
 * @file
 * The feedforward gains a perfect characterization (SysId-style) would find on a simulated
 * drivetrain, computed in closed form from its physical parameters. Used to give every
 * controller in the simulator the same, correct wheel-level feedforward.
 */
#include "tread/control/feedforward.hpp"
#include "tread/sim/drivetrain_sim.hpp"

namespace tread {

/**
 * Exact feedforward of DrivetrainSim's no-slip model (docs/derivations/drivetrain_sim.md,
 * "Model feedforward"): with fpa = n·kt·G/r newtons per amp per side and R the motor resistance,
 *
 *     ks         = R·F_coulomb / fpa               (volts)
 *     kv_linear  = (G/r)/kv_motor + R·b/fpa        (volts per m/s; b = viscous friction)
 *     ka_linear  = R·M / (2·fpa)                   (volts per m/s²; M includes wheel inertia)
 *     kv_angular = kv_linear · w/2                 (volts per rad/s)
 *     ka_angular = R·J / (w·fpa)                   (volts per rad/s²; J includes wheel inertia)
 *
 * Current limits and wheel slip are not modeled by these gains (they are non-linear).
 * @throws InvalidArgument if params are not valid (see validate_drivetrain_params).
 */
DifferentialFeedforwardConfig model_feedforward(const DrivetrainParams& params);

/**
 * The highest steady wheel speed the battery can hold against the model's friction, m/s:
 * (battery_voltage - ks) / kv_linear.
 */
double model_max_wheel_speed(const DrivetrainParams& params);

}  // namespace tread
