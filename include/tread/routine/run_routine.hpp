#pragma once
/**
 * @file
 * run_routine: a RoutineRunner on tread's simulator, the one loop a desktop run needs (read the
 * simulated sensors, tick the runner, step the simulator with the voltages), for tests, examples,
 * `tread sim` and Python's tread.run_routine.
 */
#include "tread/chassis/chassis.hpp"
#include "tread/routine/routine_runner.hpp"
#include "tread/sim/drivetrain_sim.hpp"

namespace tread {

/** How a run_routine ended. */
struct RoutineRunResult {
  bool done = false;  ///< the routine finished (false: the timeout came first)
  double time = 0.0;  ///< s of simulated time ticked
  std::size_t ticks = 0;
};

/**
 * Runs runner on chassis driving sim, dt s per tick, until the routine is done or timeout s have
 * passed: each tick reads the sensors the simulator gave at the end of the last one (encoders,
 * IMU heading, wheel speeds; the first from sim.step(0, 0, 0)), calls runner.tick and holds the
 * voltages for dt. The runner is started if it has not been.
 * @throws InvalidArgument "dt must be ..." outside tick.hpp's range, "timeout must be finite and > 0".
 */
RoutineRunResult run_routine(RoutineRunner& runner, Chassis& chassis, DrivetrainSim& sim, double dt = 0.01,
                             double timeout = 30.0);

}  // namespace tread
