#include "tread/routine/run_routine.hpp"

#include "tread/error.hpp"
#include "tread/tick.hpp"

namespace tread {

RoutineRunResult run_routine(RoutineRunner& runner, Chassis& chassis, DrivetrainSim& sim, double dt, double timeout) {
  require_in_range("dt", dt, kMinDt, kMaxDt);
  require_positive("timeout", timeout);
  RoutineRunResult result;
  SensorReadings sensors = sim.step(0.0, 0.0, 0.0).sensors;
  if (!runner.started()) runner.start(chassis);
  while (!runner.done() && result.time < timeout - 1e-9) {
    const ChassisRecord& tick =
        runner.tick(chassis,
                    {.left_distance = sensors.left_distance,
                     .right_distance = sensors.right_distance,
                     .heading = sensors.heading,
                     .left_velocity = sensors.left_velocity,
                     .right_velocity = sensors.right_velocity},
                    dt);
    sensors = sim.step(tick.left_voltage, tick.right_voltage, dt).sensors;
    result.time += dt;
    ++result.ticks;
  }
  result.done = runner.done();
  return result;
}

}  // namespace tread
