#pragma once
// Routes that come back near themselves (a hairpin, a figure-eight whose legs cross, an
// out-and-back on one line, a VEX-skills-like route through a tile twice) and an oracle that
// checks, from the robot's positions alone, that a pursuit never moved its progress past path
// the robot had not driven. The oracle does not use PathCursor or Path::closest: it measures
// plain distances from the robot's positions to the path's samples.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "tread/geometry/pose2.hpp"
#include "tread/geometry/vec2.hpp"
#include "tread/path/path.hpp"

namespace tread::pursuit_test {

/**
 * Builds exact samples of a route made of straight lines and circular arcs, like a turtle:
 * straight(length) and turn(radius, angle) (angle > 0 turns left), every `spacing` meters.
 */
class RouteBuilder {
 public:
  explicit RouteBuilder(Pose2 start, double spacing = 0.005) : pose_(start), spacing_(spacing) {
    push(0.0);
  }
  RouteBuilder& straight(double length) {
    const auto n = static_cast<std::size_t>(std::ceil(length / spacing_));
    const Pose2 from = pose_;
    const double s0 = s_;
    for (std::size_t i = 1; i <= n; ++i) {
      const double d = length * static_cast<double>(i) / static_cast<double>(n);
      pose_ = Pose2::make(from.x + d * std::cos(from.heading), from.y + d * std::sin(from.heading),
                          from.heading);
      s_ = s0 + d;
      push(0.0);
    }
    return *this;
  }
  RouteBuilder& turn(double radius, double angle) {
    const double length = radius * std::abs(angle);
    const auto n = static_cast<std::size_t>(std::ceil(length / spacing_));
    const Pose2 from = pose_;
    const double s0 = s_;
    const double side = angle > 0.0 ? 1.0 : -1.0;
    // Center of the turn, on the side it turns to.
    const Vec2 center{from.x - side * radius * std::sin(from.heading),
                      from.y + side * radius * std::cos(from.heading)};
    for (std::size_t i = 1; i <= n; ++i) {
      const double phi = angle * static_cast<double>(i) / static_cast<double>(n);
      const double h = from.heading + phi;
      pose_ = Pose2::make(center.x + side * radius * std::sin(h),
                          center.y - side * radius * std::cos(h), h);
      s_ = s0 + radius * std::abs(phi);
      // The sample at the end of the arc belongs to what follows; the interior ones to the arc.
      push(side / radius);
    }
    return *this;
  }
  Path path() const { return Path::from_samples(samples_); }

 private:
  void push(double curvature) {
    samples_.s.push_back(s_);
    samples_.x.push_back(pose_.x);
    samples_.y.push_back(pose_.y);
    // Unwrapped heading, continuous along the route.
    samples_.heading.push_back(samples_.heading.empty()
                                   ? pose_.heading
                                   : samples_.heading.back() +
                                         std::remainder(pose_.heading - samples_.heading.back(),
                                                        2.0 * 3.14159265358979323846));
    samples_.curvature.push_back(curvature);
    samples_.dcurvature.push_back(0.0);
  }
  Pose2 pose_;
  double spacing_;
  double s_ = 0.0;
  PathSamples samples_;
};

constexpr double kPi = 3.14159265358979323846;

/** 3 m out along +x, a left U-turn of radius 0.25 m, 3 m back (the legs are 2 radius apart). */
inline Path hairpin(double radius = 0.25) {
  return RouteBuilder({0, 0, 0}).straight(3.0).turn(radius, kPi).straight(3.0).path();
}

/**
 * A figure-eight of two 270° loops of radius r joined by two diagonals that cross at the origin
 * at right angles: the route passes the origin at s = 0 (start), after the first loop, and
 * (nearly) at the end.
 */
inline Path figure_eight(double r = 0.8) {
  return RouteBuilder({0, 0, kPi / 4})
      .straight(r)
      .turn(r, 1.5 * kPi)
      .straight(2.0 * r)
      .turn(r, -1.5 * kPi)
      .straight(0.6 * r)
      .path();
}

/**
 * 3 m out along +x, a keyhole turn (right 60°, left 300°, right 60°, radius 0.3 m) that comes
 * back to (3, 0) facing -x, and 2.8 m back on the same line: the return leg lies on the out leg.
 */
inline Path out_and_back() {
  return RouteBuilder({0, 0, 0})
      .straight(3.0)
      .turn(0.3, -kPi / 3)
      .turn(0.3, 5.0 * kPi / 3)
      .turn(0.3, -kPi / 3)
      .straight(2.8)
      .path();
}

/**
 * A VEX-skills-like route on the 3.66 m field (quintic through poses, as a team would plan it):
 * up through the tile at about (1.5, 1.5), round the top, and back across the same tile at right
 * angles to the first pass.
 */
inline Path skills_route() {
  return Path::quintic({{0.3, 0.3, 0.0},
                        {1.5, 0.9, kPi / 2},
                        {1.5, 2.4, kPi / 2},
                        {0.6, 2.8, kPi},
                        {0.5, 1.6, -kPi / 2},
                        {2.4, 1.5, 0.0},
                        {3.2, 2.6, kPi / 2}});
}

/** The robot's positions and the pursuit's progress (closest-point arc length), tick by tick. */
struct RouteLog {
  std::vector<Vec2> robot;
  std::vector<double> progress;
  void add(Vec2 position, double closest_s) {
    robot.push_back(position);
    progress.push_back(closest_s);
  }
};

/**
 * The oracle. For every tick k, the driven frontier: the largest s such that every sample of
 * the path up to s came within pass_distance of some robot position at a tick <= k. Returns an
 * empty string when the progress never ran more than slack ahead of the frontier, else the first
 * tick where it did. (The progress may be ahead of the frontier by the robot's distance to its
 * closest point: slack covers that.)
 */
inline std::string first_skip(const Path& path, const RouteLog& log, double pass_distance,
                              double slack) {
  const auto xs = path.x();
  const auto ys = path.y();
  const auto ss = path.s();
  const std::size_t n = path.size();
  std::vector<std::size_t> first_near(n, std::numeric_limits<std::size_t>::max());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < log.robot.size(); ++k) {
      if (std::hypot(log.robot[k].x - xs[i], log.robot[k].y - ys[i]) <= pass_distance) {
        first_near[i] = k;
        break;
      }
    }
  }
  // frontier(k): s of the last sample of the longest prefix passed near by tick k.
  std::size_t prefix = 0;  // samples [0, prefix) passed near by tick k
  for (std::size_t k = 0; k < log.progress.size(); ++k) {
    while (prefix < n && first_near[prefix] <= k) ++prefix;
    const double frontier = prefix == 0 ? -std::numeric_limits<double>::infinity() : ss[prefix - 1];
    if (log.progress[k] > frontier + slack) {
      return "tick " + std::to_string(k) + ": progress " + std::to_string(log.progress[k]) +
             " m but the robot had passed near the path only up to " + std::to_string(frontier) +
             " m";
    }
  }
  return {};
}

/** The robot's largest distance from the path's nearest sample over the run, m. */
inline double largest_excursion(const Path& path, const RouteLog& log) {
  const auto xs = path.x();
  const auto ys = path.y();
  double largest = 0.0;
  for (const Vec2& p : log.robot) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < path.size(); ++i) nearest = std::min(nearest, std::hypot(p.x - xs[i], p.y - ys[i]));
    largest = std::max(largest, nearest);
  }
  return largest;
}

/** The arc length of the first sample the robot never came within pass_distance of (-1: none). */
inline double first_unvisited(const Path& path, const RouteLog& log, double pass_distance) {
  const auto xs = path.x();
  const auto ys = path.y();
  for (std::size_t i = 0; i < path.size(); ++i) {
    bool near = false;
    for (const Vec2& p : log.robot) {
      if (std::hypot(p.x - xs[i], p.y - ys[i]) <= pass_distance) {
        near = true;
        break;
      }
    }
    if (!near) return path.s()[i];
  }
  return -1.0;
}

}  // namespace tread::pursuit_test
