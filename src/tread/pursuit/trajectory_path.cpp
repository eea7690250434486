#include "tread/pursuit/trajectory_path.hpp"

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/geometry/angle.hpp"

namespace tread {

Path path_from_trajectory(const Trajectory& trajectory, double spacing) {
  require_positive("spacing", spacing);
  const double length = trajectory.length();
  require_positive("trajectory.length()", length);
  // Bounded memory: at most kMaxPathSamples samples (a 1e-12 m spacing would ask for terabytes).
  constexpr std::size_t kMax = range::kMaxPathSamples;
  const double count = std::ceil(length / spacing) + 1.0;
  if (!(count <= static_cast<double>(kMax))) {
    throw_invalid("spacing", "at least length / " + std::to_string(kMax) + " = " +
                                 format_number(length / static_cast<double>(kMax)) + " m",
                  spacing);
  }
  const auto n = static_cast<std::size_t>(count);
  PathSamples p;
  for (auto* v : {&p.s, &p.x, &p.y, &p.heading, &p.curvature, &p.dcurvature}) v->resize(n);
  // Direction of travel: a reversed trajectory moves against the robot's heading.
  int backwards = 0;
  int forwards = 0;
  double turn_at = -1.0;
  std::vector<double> robot_heading(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = i + 1 == n ? length : length * static_cast<double>(i) / static_cast<double>(n - 1);
    const TrajectoryState st = trajectory.sample(trajectory.time_at_distance(s));
    p.s[i] = s;
    p.x[i] = st.pose.x;
    p.y[i] = st.pose.y;
    robot_heading[i] = st.pose.heading;
    p.curvature[i] = st.curvature;
    if (i > 0) {
      const Vec2 step{p.x[i] - p.x[i - 1], p.y[i] - p.y[i - 1]};
      const Vec2 facing{std::cos(robot_heading[i]), std::sin(robot_heading[i])};
      const double along = step.dot(facing);
      if (along < 0.0) ++backwards;
      if (along > 0.0) ++forwards;
      if (backwards > 0 && forwards > 0 && turn_at < 0.0) turn_at = s;
    }
  }
  if (turn_at >= 0.0) {
    throw_invalid_message("trajectory must keep one direction of travel (it changes at s = " +
                          format_number(turn_at) + " m); follow each part separately");
  }
  const bool reversed = backwards > 0;
  for (std::size_t i = 0; i < n; ++i) {
    p.heading[i] = reversed ? wrap_angle(robot_heading[i] + kPi) : robot_heading[i];
    // TrajectoryState::curvature is in the robot's frame; the path's is along travel.
    if (reversed) p.curvature[i] = -p.curvature[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? i : i + 1;
    p.dcurvature[i] = (p.curvature[b] - p.curvature[a]) / (p.s[b] - p.s[a]);
  }
  return Path::from_samples(std::move(p), {}, reversed);
}

}  // namespace tread
