// Closest-point and circle-intersection queries on Path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/path/path.hpp"
#include "test_paths.hpp"

using tread::ClosestPoint;
using tread::Path;
using tread::PathSamples;
using tread::Vec2;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A polyline through points, with s the cumulative chord length and heading of each segment.
Path polyline(const std::vector<Vec2>& points) {
  PathSamples p;
  double s = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) s += tread::distance(points[i], points[i - 1]);
    const Vec2 d = i + 1 < points.size() ? points[i + 1] - points[i] : points[i] - points[i - 1];
    p.s.push_back(s);
    p.x.push_back(points[i].x);
    p.y.push_back(points[i].y);
    p.heading.push_back(std::atan2(d.y, d.x));
    p.curvature.push_back(0.0);
    p.dcurvature.push_back(0.0);
  }
  return Path::from_samples(p);
}

Path straight(double length, std::size_t n) {
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < n; ++i) {
    points.push_back({length * static_cast<double>(i) / static_cast<double>(n - 1), 0.0});
  }
  return polyline(points);
}

using tread::testing::arc_path;

// Out along y = 0 to x = 5, a tight turn, and back along y = 0.4 (a hairpin).
Path hairpin() {
  std::vector<Vec2> points;
  for (int i = 0; i <= 50; ++i) points.push_back({0.1 * i, 0.0});
  for (int k = 1; k < 20; ++k) {
    const double phi = tread::kPi * k / 20.0;
    points.push_back({5.0 + 0.2 * std::sin(phi), 0.2 - 0.2 * std::cos(phi)});
  }
  for (int i = 50; i >= 0; --i) points.push_back({0.1 * i, 0.4});
  return polyline(points);
}

}  // namespace

TEST(PathClosest, ProjectsOntoTheSegmentNotOnlyTheStoredSamples) {
  const Path line = straight(4.0, 2);  // only the two end samples are stored
  const ClosestPoint left = line.closest({1.3, 0.25});
  EXPECT_DOUBLE_EQ(left.sample.x, 1.3);
  EXPECT_DOUBLE_EQ(left.sample.y, 0.0);
  EXPECT_DOUBLE_EQ(left.sample.s, 1.3);
  EXPECT_DOUBLE_EQ(left.distance, 0.25);
  EXPECT_DOUBLE_EQ(left.cross_track_error, 0.25);
  EXPECT_EQ(left.index, 0u);
  const ClosestPoint right = line.closest({2.5, -0.75});
  EXPECT_DOUBLE_EQ(right.sample.s, 2.5);
  EXPECT_DOUBLE_EQ(right.cross_track_error, -0.75);
}

TEST(PathClosest, BeyondTheEndsReportsTheEndPointAndTheLateralOffset) {
  const Path line = straight(4.0, 41);
  const ClosestPoint behind = line.closest({-1.0, 0.5});
  EXPECT_EQ(behind.sample, line.sample(0));
  EXPECT_DOUBLE_EQ(behind.distance, std::hypot(1.0, 0.5));
  EXPECT_DOUBLE_EQ(behind.cross_track_error, 0.5);
  const ClosestPoint ahead = line.closest({6.0, -0.3});
  EXPECT_EQ(ahead.sample, line.sample(40));
  EXPECT_EQ(ahead.index, 39u);
  EXPECT_DOUBLE_EQ(ahead.cross_track_error, -0.3);
}

TEST(PathClosest, OnACircleTheNearestPointIsRadial) {
  const double r = 2.0;
  const Path path = arc_path(r, tread::kPi, 2001);
  for (const double phi : {0.3, 1.0, 2.2}) {
    for (const double radius : {1.2, 2.9}) {
      const Vec2 query{radius * std::sin(phi), r - radius * std::cos(phi)};
      const ClosestPoint c = path.closest(query);
      // The perpendicular foot on a chord spanning dphi is off the radial line by up to
      // |radius - r| dphi / 2 along the chord; the chord sagitta r dphi^2 / 8 is ~6e-7 m.
      const double dphi = tread::kPi / 2000.0;
      EXPECT_NEAR(c.sample.s, r * phi, std::abs(radius - r) * dphi / 2 + 1e-9);
      EXPECT_NEAR(c.distance, std::abs(radius - r), 1e-6);
      // Inside a left turn is the left side.
      EXPECT_EQ(c.cross_track_error > 0.0, radius < r);
      EXPECT_DOUBLE_EQ(std::abs(c.cross_track_error), c.distance);
    }
  }
}

TEST(PathClosest, MatchesABruteForceScanOnRandomPoints) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coordinate(-1.0, 6.0);
  const Path path = hairpin();
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 q{coordinate(rng), coordinate(rng) * 0.3};
    const ClosestPoint c = path.closest(q);
    // Brute force: 200 points on every segment.
    double best = kInf;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Vec2 a = path.sample(i).point();
      const Vec2 b = path.sample(i + 1).point();
      for (int k = 0; k <= 200; ++k) best = std::min(best, tread::distance(tread::lerp(a, b, k / 200.0), q));
    }
    EXPECT_LE(c.distance, best + 1e-12);
    EXPECT_GE(c.distance, best - 1e-3);
    EXPECT_NEAR(tread::distance(c.sample.point(), q), c.distance, 1e-12);
    EXPECT_DOUBLE_EQ(std::abs(c.cross_track_error) <= c.distance + 1e-15, true);
  }
}

TEST(PathClosestForward, StaysOnTheForwardBranchInsideTheWindow) {
  const Path path = hairpin();
  const Vec2 robot{1.0, 0.3};  // 0.3 m from the outbound leg, 0.1 m from the return leg
  EXPECT_NEAR(path.closest(robot).sample.y, 0.4, 1e-12);
  const ClosestPoint windowed = path.closest_forward(robot, 0, 1.5, 0.5);
  EXPECT_NEAR(windowed.sample.y, 0.0, 1e-12);
  EXPECT_NEAR(windowed.sample.x, 1.0, 1e-12);
  EXPECT_NEAR(windowed.distance, 0.3, 1e-12);
  EXPECT_NEAR(windowed.cross_track_error, 0.3, 1e-12);
}

TEST(PathClosestForward, NeverLooksBehindTheStartOrPastTheWindow) {
  const Path path = straight(10.0, 1001);  // 1 cm spacing
  // The robot is near s = 2 but the search starts at s = 5: the window start is the answer.
  const ClosestPoint behind = path.closest_forward({2.0, 0.1}, 500, 1.0, kInf);
  EXPECT_NEAR(behind.sample.s, 5.0, 1e-12);
  // The robot is near s = 9 but the window ends at s = 6 (rounded up to a whole segment).
  const ClosestPoint beyond = path.closest_forward({9.0, 0.1}, 500, 1.0, kInf);
  EXPECT_GE(beyond.sample.s, 6.0 - 1e-12);
  EXPECT_LE(beyond.sample.s, 6.01 + 1e-12);
  // A NaN or negative window searches one segment.
  EXPECT_NEAR(path.closest_forward({9.0, 0.1}, 500, std::nan(""), kInf).sample.s, 5.01, 1e-12);
  EXPECT_NEAR(path.closest_forward({9.0, 0.1}, 500, -3.0, kInf).sample.s, 5.01, 1e-12);
  // start_index past the end is clamped to the last segment.
  EXPECT_EQ(path.closest_forward({9.0, 0.1}, 5000, 1.0, kInf).index, 999u);
}

TEST(PathClosestForward, FallsBackToTheGlobalSearchWhenFarOff) {
  const Path path = hairpin();
  const Vec2 robot{1.0, 0.3};
  // The windowed best (0.3 m) is farther than recovery_distance (0.2 m): global answer.
  const ClosestPoint recovered = path.closest_forward(robot, 0, 1.5, 0.2);
  EXPECT_EQ(recovered.index, path.closest(robot).index);
  EXPECT_NEAR(recovered.sample.y, 0.4, 1e-12);
  // Pushed far away from a straight path: the window at the start is 5 m off, the global
  // search finds the nearest point near s = 8.
  const Path line = straight(10.0, 1001);
  const ClosestPoint far = line.closest_forward({8.0, 1.0}, 0, 0.5, 1.5);
  EXPECT_NEAR(far.sample.s, 8.0, 1e-12);
  EXPECT_NEAR(far.distance, 1.0, 1e-12);
}

TEST(PathClosestForward, AllocatesNothing) {
  const Path path = hairpin();
  tread::testing::AllocationCounter counter;
  double total = 0.0;
  for (int k = 0; k < 100; ++k) {
    total += path.closest_forward({0.05 * k, 0.1}, static_cast<std::size_t>(k / 2), 1.0, 0.5).distance;
    total += path.circle_intersection({0.05 * k, 0.1}, 0.5, 0.05 * k, 0.05 * k + 1.0).value_or(tread::PathSample{}).x;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(total));
}

TEST(PathCircleIntersection, FindsTheCrossingAheadOnALine) {
  const Path line = straight(10.0, 11);  // 1 m segments: the crossing is inside a segment
  const auto ahead = line.circle_intersection({2.0, 0.5}, 1.0, 2.0);
  ASSERT_TRUE(ahead.has_value());
  EXPECT_NEAR(ahead->x, 2.0 + std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(ahead->y, 0.0, 1e-15);
  EXPECT_NEAR(ahead->s, 2.0 + std::sqrt(0.75), 1e-12);
  // Both crossings of a centred circle lie ahead of s = 0: the first one (x = 4) wins.
  EXPECT_NEAR(line.circle_intersection({5.0, 0.0}, 1.0, 0.0)->x, 4.0, 1e-12);
  // Ahead of s = 4.5 only x = 6 remains.
  EXPECT_NEAR(line.circle_intersection({5.0, 0.0}, 1.0, 4.5)->x, 6.0, 1e-12);
}

TEST(PathCircleIntersection, ReturnsNothingWithoutACrossingAhead) {
  const Path line = straight(10.0, 101);
  EXPECT_FALSE(line.circle_intersection({5.0, 2.0}, 1.0, 0.0).has_value());    // too far off
  EXPECT_FALSE(line.circle_intersection({9.5, 0.0}, 1.0, 9.0).has_value());    // end inside circle
  EXPECT_FALSE(line.circle_intersection({5.0, 0.0}, 1.0, 6.5).has_value());    // both behind
  EXPECT_FALSE(line.circle_intersection({5.0, 0.0}, 0.0, 0.0).has_value());    // radius 0
  EXPECT_FALSE(line.circle_intersection({5.0, 0.0}, std::nan(""), 0.0).has_value());
  EXPECT_FALSE(line.circle_intersection({std::nan(""), 0.0}, 1.0, 0.0).has_value());
}

TEST(PathCircleIntersection, BoundedSearchStopsAtMaxS) {
  const Path line = straight(10.0, 101);
  EXPECT_NEAR(line.circle_intersection({5.0, 0.0}, 1.0, 4.5, 6.0)->x, 6.0, 1e-12);
  EXPECT_FALSE(line.circle_intersection({5.0, 0.0}, 1.0, 4.5, 5.9).has_value());
  EXPECT_FALSE(line.circle_intersection({5.0, 0.0}, 1.0, 4.5, 4.0).has_value());
}

TEST(PathCircleIntersection, OnACircleMatchesTheChordLength) {
  const double r = 2.0;
  const Path path = arc_path(r, tread::kPi, 4001);
  for (const double lookahead : {0.3, 1.0, 3.0}) {
    const auto hit = path.circle_intersection({0.0, 0.0}, lookahead, 0.0);
    ASSERT_TRUE(hit.has_value());
    const double phi = 2.0 * std::asin(lookahead / (2.0 * r));
    EXPECT_NEAR(std::hypot(hit->x, hit->y), lookahead, 1e-12);  // exactly on the circle
    EXPECT_NEAR(hit->s, r * phi, 1e-5);                          // on the path within the sagitta
    EXPECT_NEAR(hit->heading, phi, 1e-3);
  }
}
