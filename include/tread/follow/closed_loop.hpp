#pragma once
/**
 * @file
 * run_closed_loop: a Follower driving a DrivetrainSim tick by tick in C++, for tests, tuning and
 * benchmarks (a loop in Python is slower by orders of magnitude).
 */
#include <vector>

#include "tread/follow/follower.hpp"
#include "tread/sim/drivetrain_sim.hpp"

namespace tread {

/** Options of run_closed_loop. */
struct ClosedLoopOptions {
  bool use_imu = true;             ///< pass the simulated IMU heading to the follower
  bool use_wheel_velocity = true;  ///< pass the simulated wheel speeds (else differentiate encoders)
  /** After the follower is done, keep simulating (0 V) until the robot is at rest, at most this long, s. */
  double settle_after_done = 1.0;
  /** Wheel surface speed under which the robot counts as at rest, m/s. */
  double rest_speed = 0.01;
};

/** One tick of a closed-loop run: what the follower saw and decided, and the truth. */
struct ClosedLoopSample {
  TelemetryRecord telemetry;         ///< the follower's record of the tick
  DrivetrainState truth;             ///< the simulated robot at the end of the tick
  /** Lateral offset of the true pose from the path, m, left positive. */
  double true_cross_track_error = 0.0;
};

/**
 * Runs follower on sim with period dt until the follower is done and the robot at rest, or
 * max_time has passed. Each tick: the follower reads the simulator's sensors from the end of the
 * previous tick, and the simulator holds the follower's voltages for dt.
 * @param follower built with initial readings matching sim's sensors (or none: zeros).
 * @param sim the robot, usually at the follower's initial pose.
 * @param dt controller period, s, kMinDt to kMaxDt (1e-6 to 1, tread/tick.hpp), and at least
 *        max_time / 500000 (at most range::kMaxClosedLoopTicks = 500,000 ticks, about 350 MB).
 * @param max_time s, finite and > 0.
 * @return one sample per tick.
 * @throws InvalidArgument "dt must be within [1e-6, 1] s (kMinDt, kMaxDt), got 0", "max_time must be finite and > 0, got inf",
 *         "dt must be at least max_time / 500000 = 1e-05 s (at most 500000 ticks), got 1e-05".
 */
std::vector<ClosedLoopSample> run_closed_loop(Follower& follower, DrivetrainSim& sim, double dt,
                                              double max_time, const ClosedLoopOptions& options = {});

/**
 * The number of ticks a closed-loop run of max_time at period dt takes, after checking dt
 * (tick.hpp's range), max_time (finite and > 0), the options and the bound of
 * range::kMaxClosedLoopTicks; shared by run_closed_loop and run_tracking_loop.
 * @throws InvalidArgument as run_closed_loop.
 */
std::size_t closed_loop_ticks(double dt, double max_time, const ClosedLoopOptions& options);

/**
 * Whether a closed-loop run whose controller is done may stop now: counts the time since done in
 * done_for (s) and is true once the wheels are at rest (options.rest_speed, m/s at the wheel's
 * radius, m) or options.settle_after_done has passed; shared by run_closed_loop and
 * run_tracking_loop.
 */
bool settled_after_done(const DrivetrainState& state, double wheel_radius, double dt, const ClosedLoopOptions& options,
                        double& done_for) noexcept;

}  // namespace tread
