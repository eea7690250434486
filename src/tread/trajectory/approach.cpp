#include "tread/trajectory/approach.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/path/params.hpp"
#include "tread/trajectory/plan_to_pose.hpp"

namespace tread {
namespace {

constexpr double kRightAngle = kPi / 2 + 1e-12;

void append(PathSamples& out, const PathSample& p, double s) {
  out.s.push_back(s);
  out.x.push_back(p.x);
  out.y.push_back(p.y);
  out.heading.push_back(p.heading);
  out.curvature.push_back(p.curvature);
  out.dcurvature.push_back(p.dcurvature);
}

// The approach curve's samples, then the path's from join on (arc lengths continued).
Path joined(const Path& approach, const Path& path, double join) {
  PathSamples out;
  for (std::size_t i = 0; i < approach.size(); ++i) append(out, approach.sample(i), approach.sample(i).s);
  const double offset = approach.length() - join;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathSample p = path.sample(i);
    if (p.s > join + 1e-9) append(out, p, p.s + offset);
  }
  return Path::from_samples(std::move(out), {0.0, approach.length()}, path.reversed(), kPathCurvatureTolerance);
}

// The zones of the original path, moved to the joined path's arc lengths (parts before the join dropped).
std::vector<VelocityZone> moved_zones(const std::vector<VelocityZone>& zones, double join, double offset) {
  std::vector<VelocityZone> out;
  for (const VelocityZone& z : zones) {
    if (z.end_distance <= join) continue;
    out.push_back({std::max(z.start_distance, join) + offset, z.end_distance + offset, z.max_velocity});
  }
  return out;
}

bool cusp_free(double travel, const Pose2& robot_travel, const PathSample& join) {
  const double phi = std::atan2(join.y - robot_travel.y, join.x - robot_travel.x);
  return std::abs(angle_difference(travel, phi)) <= kRightAngle &&
         std::abs(angle_difference(join.heading, phi)) <= kRightAngle;
}

void validate(const Pose2& robot, double velocity, const ApproachOptions& o) {
  require_finite("robot.x", robot.x);
  require_finite("robot.y", robot.y);
  require_finite("robot.heading", robot.heading);
  require_finite("velocity", velocity);
  o.validate();
}

}  // namespace

void ApproachOptions::validate() const {
  require_in_range("max_approach_distance", max_approach_distance, 1e-3, 100.0);
  require_in_range("join_distance", join_distance, 1e-3, 100.0);
  if (!(tangent_scale >= 0.1 && tangent_scale < kCuspFreeTangentScale)) {
    throw_invalid("tangent_scale", "in [0.1, 15/7) (below 15/7 the approach cannot cusp)", tangent_scale);
  }
}

ApproachPlan plan_approach(const Path& path, const Pose2& robot, double velocity, const Constraints& constraints,
                           const ApproachOptions& options) {
  validate(robot, velocity, options);
  constraints.validate();
  const bool reversed = path.reversed() || constraints.reversed;
  const ClosestPoint closest = path.closest(robot.translation());
  if (closest.distance > options.max_approach_distance) {
    throw_invalid_message("robot is " + format_number(closest.distance) + " m from the path, beyond "
                          "max_approach_distance " + format_number(options.max_approach_distance) + " m");
  }
  if ((velocity < 0.0) != reversed && velocity != 0.0) {
    throw_invalid("velocity", reversed ? "<= 0 on a reversed path (stop first)" : ">= 0 on a forward path (stop first)",
                  velocity);
  }
  const double travel = reversed ? wrap_angle(robot.heading + kPi) : robot.heading;
  const Pose2 start = Pose2::make(robot.x, robot.y, travel);
  const double ahead = std::max(options.join_distance, 2.0 * closest.distance);
  for (int k = 1; k <= 4; ++k) {
    const double join = std::min(closest.sample.s + k * ahead, path.length());
    const PathSample at = path.sample_at_distance(join);
    if (!cusp_free(travel, start, at)) {
      if (join >= path.length()) break;
      continue;
    }
    QuinticParams params;
    params.tangent_scales = {options.tangent_scale, options.tangent_scale};
    params.reversed = reversed;
    const Path approach = Path::quintic({start, at.pose()}, params);
    Path route = joined(approach, path, join);
    Constraints c = constraints;
    c.reversed = reversed;
    c.start_velocity = std::min(std::abs(velocity), c.max_velocity);
    c.velocity_zones = moved_zones(constraints.velocity_zones, join, approach.length() - join);
    Trajectory trajectory = Trajectory::generate(route, c);
    return {std::move(route), std::move(trajectory), join, approach.length()};
  }
  throw_invalid_message("no join point ahead on the path with both the robot's heading and the path's within 90 deg "
                        "of the way there: turn toward the path first (plan_to_pose)");
}

}  // namespace tread
