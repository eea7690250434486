// Plans a path, a trajectory and a profile through tread's installed headers, samples them,
// and checks the results a user would rely on; exits non-zero when one is wrong.
#include <cmath>
#include <cstdio>
#include <string_view>

#include "tread/path/path.hpp"
#include "tread/profile/trapezoid_profile.hpp"
#include "tread/trajectory/trajectory.hpp"
#include "tread/version.hpp"

int main() {
  const tread::Path path = tread::Path::quintic({{0.0, 0.0, 0.0}, {1.5, 0.8, 0.6}, {3.0, 1.0, 0.0}});
  const tread::Trajectory trajectory =
      tread::Trajectory::generate(path, {.max_velocity = 1.5, .max_acceleration = 2.5});
  const tread::TrajectoryState end = trajectory.sample(trajectory.duration());
  const tread::TrapezoidProfile profile({.max_velocity = 1.0, .max_acceleration = 2.0},
                                        {.position = 0.0, .velocity = 0.0},
                                        {.position = 3.0, .velocity = 0.0});
  std::printf("tread %s: trajectory %.4f m in %.4f s, ends at (%.4f, %.4f); profile %.4f s\n",
              tread::kVersion, trajectory.length(), trajectory.duration(), end.pose.x, end.pose.y,
              profile.duration());
  const bool ok = std::abs(end.pose.x - 3.0) < 1e-9 && std::abs(end.pose.y - 1.0) < 1e-9 &&
                  trajectory.duration() > trajectory.length() / 1.5 &&
                  std::abs(profile.duration() - 3.5) < 1e-12 && !std::string_view(tread::kVersion).empty();
  return ok ? 0 : 1;
}
