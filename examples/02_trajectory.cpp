// 02_trajectory: time-optimal speed along a path under the robot's limits, and 1-D profiles.
// Twin of 02_trajectory.py; both print the same figures.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tread/path/path.hpp"
#include "tread/profile/scurve_profile.hpp"
#include "tread/profile/trapezoid_profile.hpp"
#include "tread/trajectory/trajectory.hpp"

int main() {
  const tread::Path path = tread::Path::quintic({{0.0, 0.0, 0.0}, {1.5, 0.8, 0.6}, {3.0, 1.0, 0.0}});

  // The limits of a VEX V5 drive (SI units). Every limit holds at every instant, not only at
  // stored points: centripetal v²|κ| bounds the speed in turns, and the wheel limit keeps the
  // outer wheel under its top speed (|v (1 ± κ w/2)| <= max_wheel_speed).
  const tread::Constraints limits{.max_velocity = 1.5,
                                  .max_acceleration = 2.5,
                                  .max_centripetal_acceleration = 2.0,
                                  .track_width = 0.30,
                                  .max_wheel_speed = 1.6};
  const tread::Trajectory trajectory = tread::Trajectory::generate(path, limits);
  std::printf("trajectory: %.4f m in %.4f s\n", trajectory.length(), trajectory.duration());

  // sample(t) is exact at any t and clamps outside [0, duration].
  for (double fraction : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const tread::TrajectoryState state = trajectory.sample(fraction * trajectory.duration());
    std::printf("  t %.3f s: s %.3f m, (%.3f, %.3f), v %.3f m/s, omega %+.3f rad/s, wheels %.3f / %.3f m/s\n",
                state.t, state.s, state.pose.x, state.pose.y, state.velocity, state.angular_velocity,
                state.left_velocity, state.right_velocity);
  }
  double peak_wheel = 0.0;
  double peak_lateral = 0.0;
  const int ticks = static_cast<int>(trajectory.duration() / 0.01);
  for (int tick = 0; tick <= ticks; ++tick) {  // what a 10 ms loop would see
    const tread::TrajectoryState state = trajectory.sample(0.01 * tick);
    peak_wheel = std::max({peak_wheel, std::abs(state.left_velocity), std::abs(state.right_velocity)});
    peak_lateral = std::max(peak_lateral, state.velocity * state.velocity * std::abs(state.curvature));
  }
  std::printf("peak wheel speed %.4f m/s (limit 1.6), peak lateral acceleration %.4f m/s^2 (limit 2)\n",
              peak_wheel, peak_lateral);

  // A 1-D move of 1 m, e.g. a lift or a straight drive: trapezoid (velocity and acceleration
  // limited) and S-curve (also jerk limited, smoother on the mechanism).
  const tread::TrapezoidProfile trapezoid({.max_velocity = 1.5, .max_acceleration = 2.5},
                                          {.position = 0.0, .velocity = 0.0},
                                          {.position = 1.0, .velocity = 0.0});
  const auto& phases = trapezoid.phase_durations();
  std::printf("trapezoid: %.4f s (accelerate %.4f, cruise %.4f, decelerate %.4f)\n", trapezoid.duration(),
              phases[0], phases[1], phases[2]);
  // The time from the start until the profile first reaches a position (nullopt if never).
  std::printf("trapezoid reaches 0.5 m at %.4f s\n", trapezoid.time_left_until(0.5).value_or(-1.0));

  const tread::SCurveProfile scurve({.max_velocity = 1.5, .max_acceleration = 2.5, .max_jerk = 15.0},
                                    {.position = 0.0, .velocity = 0.0, .acceleration = 0.0},
                                    {.position = 1.0, .velocity = 0.0, .acceleration = 0.0});
  const tread::SCurveState half = scurve.sample(0.5 * scurve.duration());
  std::printf("s-curve: %.4f s in %zu pieces; at half time position %.4f m, velocity %.4f m/s\n",
              scurve.duration(), scurve.segment_count(), half.position, half.velocity);
  return 0;
}
