#include "tread/follow/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tread/error.hpp"
#include "tread/follow/tracking_loop.hpp"
#include "tread/tick.hpp"
#include "tread/ranges.hpp"

namespace tread {
namespace {

FollowerReadings to_readings(const SensorReadings& s, const ClosedLoopOptions& options) {
  FollowerReadings r;
  r.left_distance = s.left_distance;
  r.right_distance = s.right_distance;
  if (options.use_imu) r.heading = s.heading;
  if (options.use_wheel_velocity) {
    r.left_velocity = s.left_velocity;
    r.right_velocity = s.right_velocity;
  }
  return r;
}

}  // namespace

bool settled_after_done(const DrivetrainState& state, double wheel_radius, double dt, const ClosedLoopOptions& options,
                        double& done_for) noexcept {
  done_for += dt;
  const double wheel_speed = wheel_radius * std::max(std::abs(state.left_wheel_angular_velocity),
                                                     std::abs(state.right_wheel_angular_velocity));
  return wheel_speed <= options.rest_speed || done_for >= options.settle_after_done;
}

std::size_t closed_loop_ticks(double dt, double max_time, const ClosedLoopOptions& options) {
  // Every tick of a dt outside tick.hpp's range would be rejected; a tiny one would also ask for
  // an absurd number of ticks.
  if (!valid_dt(dt)) throw_invalid("dt", "within [1e-6, 1] s (kMinDt, kMaxDt)", dt);
  require_positive("max_time", max_time);
  require_range("settle_after_done", options.settle_after_done, range::kTime);
  require_range("rest_speed", options.rest_speed, range::kSpeed);
  // Bounded work and memory: max_time / dt is at most kMaxClosedLoopTicks ticks (a 1e300 s
  // max_time would make it infinite, and the cast to an integer undefined).
  constexpr std::size_t kMax = range::kMaxClosedLoopTicks;
  const double tick_count = std::ceil(max_time / dt - 1e-9);
  if (!(tick_count <= static_cast<double>(kMax))) {
    throw_invalid("dt", "at least max_time / " + std::to_string(kMax) + " = " +
                            format_number(max_time / static_cast<double>(kMax)) + " s (at most " +
                            std::to_string(kMax) + " ticks)",
                  dt);
  }
  return static_cast<std::size_t>(tick_count);
}

std::vector<ClosedLoopSample> run_closed_loop(Follower& follower, DrivetrainSim& sim, double dt,
                                              double max_time, const ClosedLoopOptions& options) {
  const std::size_t ticks = closed_loop_ticks(dt, max_time, options);
  std::vector<ClosedLoopSample> out;
  out.reserve(ticks);
  // The truth's closest point, searched forward from where the follower is (so a run continued
  // in chunks, as tread.simulate does, does not start the search over).
  TruePathError truth_error(follower.path(), follower.last().pursuit.closest_index);
  const double radius = sim.params().wheel_radius;
  SensorReadings sensors = sim.step(0.0, 0.0, 0.0).sensors;
  double done_for = 0.0;
  for (std::size_t k = 0; k < ticks; ++k) {
    ClosedLoopSample sample;
    sample.telemetry = follower.update(to_readings(sensors, options), dt);
    const SimStepResult step =
        sim.step(sample.telemetry.left_voltage, sample.telemetry.right_voltage, dt);
    sensors = step.sensors;
    sample.truth = step.state;
    sample.true_cross_track_error = truth_error.update(step.state.pose.translation());
    out.push_back(sample);
    if (follower.done() && settled_after_done(step.state, radius, dt, options, done_for)) break;
  }
  return out;
}

}  // namespace tread
