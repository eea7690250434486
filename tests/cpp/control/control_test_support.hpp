#pragma once
// Helpers shared by the control-layer tests: the message of a construction-time error, and a
// saturating first-order plant to close loops around.
#include <algorithm>
#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "error_message.hpp"

namespace tread::control_testing {

using tread::testing::message_of;

/**
 * dy/dt = (gain * u - y) / time_constant with the input clamped to |u| <= max_input,
 * integrated exactly over each step (u held constant during the step).
 */
struct SaturatingPlant {
  double gain = 1.0;
  double time_constant = 1.0;
  double max_input = 1.0;
  double y = 0.0;

  double step(double u, double dt) {
    const double applied = std::clamp(u, -max_input, max_input);
    const double target = gain * applied;
    y = target + (y - target) * std::exp(-dt / time_constant);
    return y;
  }
};

/**
 * A drivetrain moving to a distance: the wheel speed v follows the clamped input with a first-order
 * lag, dv/dt = (u - v) / lag, and the position integrates it, dy/dt = v. Needs no steady input
 * at the setpoint, unlike SaturatingPlant.
 */
struct IntegratingPlant {
  double lag = 0.2;
  double max_input = 1.0;
  double v = 0.0;
  double y = 0.0;

  double step(double u, double dt) {
    v += (std::clamp(u, -max_input, max_input) - v) * dt / lag;
    y += v * dt;
    return y;
  }
};

/** Step-response figures of a closed loop. */
struct StepResponse {
  double overshoot = 0.0;      ///< (max y - r) / r, 0 when y never passes r
  double settling_time = 0.0;  ///< last time |y - r| > band * r, seconds
};

/** Runs a loop of `ticks` steps of length dt and measures it against a setpoint step to r. */
template <class Controller, class Plant>
StepResponse step_response(Controller& controller, Plant plant, double r, double dt,
                           int ticks, double band = 0.02) {
  StepResponse out;
  double max_y = plant.y;
  for (int k = 0; k < ticks; ++k) {
    const double u = controller.update(r, plant.y, dt);
    plant.step(u, dt);
    max_y = std::max(max_y, plant.y);
    if (std::abs(plant.y - r) > band * std::abs(r)) out.settling_time = (k + 1) * dt;
  }
  out.overshoot = std::max(0.0, (max_y - r) / r);
  return out;
}

}  // namespace tread::control_testing
