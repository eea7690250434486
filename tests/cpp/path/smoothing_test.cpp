// Point injection and gradient-descent smoothing (the seed paper's builder).
#include "tread/path/smoothing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "error_message.hpp"

using tread::Path;
using tread::SmoothingParams;
using tread::Vec2;

namespace {

using tread::testing::message_of;

// Vertices on a circle of radius r centred at (0, r), every step_degrees over sweep_degrees.
std::vector<Vec2> arc_polyline(double r, double step_degrees, double sweep_degrees) {
  std::vector<Vec2> points;
  const int n = static_cast<int>(std::lround(sweep_degrees / step_degrees));
  for (int i = 0; i <= n; ++i) {
    const double phi = tread::deg_to_rad(step_degrees * i);
    points.push_back({r * std::sin(phi), r - r * std::cos(phi)});
  }
  return points;
}

double peak_curvature(const Path& path) {
  double peak = 0.0;
  for (const double k : path.curvature()) peak = std::max(peak, std::abs(k));
  return peak;
}

const std::vector<Vec2> kCorner = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}};

}  // namespace

TEST(PointInjection, KeepsEveryVertexAndSpacesPointsEvenly) {
  std::vector<std::size_t> vertices;
  const auto points = tread::inject_points({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.25}}, 0.3, &vertices);
  // 1 m in ceil(1 / 0.3) = 4 pieces of 0.25 m, then 0.25 m in 1 piece.
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(vertices, (std::vector<std::size_t>{0, 4, 5}));
  EXPECT_EQ(points[4], (Vec2{1.0, 0.0}));
  EXPECT_EQ(points[5], (Vec2{1.0, 0.25}));
  for (std::size_t i = 1; i < 5; ++i) EXPECT_NEAR(points[i].x - points[i - 1].x, 0.25, 1e-15);
}

TEST(Smoothing, StraightPolylineStaysStraightWithZeroCurvature) {
  const auto result = tread::smooth_polyline({{0.0, 0.0}, {1.0, 0.0}, {3.0, 0.0}});
  EXPECT_TRUE(result.converged);
  EXPECT_NEAR(result.path.length(), 3.0, 1e-12);
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    EXPECT_EQ(result.path.y()[i], 0.0);
    EXPECT_EQ(result.path.curvature()[i], 0.0);
    EXPECT_EQ(result.path.heading()[i], 0.0);
  }
}

TEST(Smoothing, CircularArcHasCurvatureOneOverRAwayFromItsEnds) {
  const double r = 2.0;
  for (const double step_degrees : {1.0, 0.5}) {
    const Path path = Path::smoothed(arc_polyline(r, step_degrees, 180.0));
    const double length = path.length();
    std::size_t checked = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (path.s()[i] < 0.2 * length || path.s()[i] > 0.8 * length) continue;
      EXPECT_NEAR(path.curvature()[i] * r, 1.0, 0.01) << "s = " << path.s()[i];
      ++checked;
    }
    EXPECT_GT(checked, 50u);
  }
}

TEST(Smoothing, StrongSmoothingRemovesMostCornerRippleOfACoarseArc) {
  // Vertices every 2 degrees (7 cm chords) injected every 2 cm: unsmoothed, the curvature is 0 on
  // the chords and spikes at the vertices; strongly smoothed, it stays within the shrink bias
  // (β/α)(Δs/R)² ≈ 2 % plus a small ripple (docs/paths.md, eq. S5).
  const double r = 2.0;
  const auto polyline = arc_polyline(r, 2.0, 180.0);
  const Path raw = Path::smoothed(polyline, {.spacing = 0.02, .weight_smooth = 0.0, .max_iterations = 1});
  const Path path = Path::smoothed(polyline, {.spacing = 0.02, .weight_data = 0.005, .weight_smooth = 0.98});
  auto worst_deviation = [&](const Path& p) {
    double worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.s()[i] < 0.2 * p.length() || p.s()[i] > 0.8 * p.length()) continue;
      worst = std::max(worst, std::abs(p.curvature()[i] * r - 1.0));
    }
    return worst;
  };
  EXPECT_GT(worst_deviation(raw), 0.9);
  EXPECT_LT(worst_deviation(path), 0.03);
}

TEST(Smoothing, LowersPeakCurvatureAndKeepsBothEndpoints) {
  const SmoothingParams params{.spacing = 0.05};
  const Path raw = Path::smoothed(kCorner, {.spacing = 0.05, .weight_smooth = 0.0, .max_iterations = 1});
  const auto result = tread::smooth_polyline(kCorner, params);
  EXPECT_TRUE(result.converged);
  EXPECT_GT(result.iterations, 1u);
  EXPECT_LE(result.final_change, params.tolerance);
  // The injected corner has 28 1/m (a 5 cm chord turning 90 degrees); the defaults halve it and
  // stronger smoothing (larger β / α, a longer smoothing length) lowers it further.
  EXPECT_LT(peak_curvature(result.path), 0.6 * peak_curvature(raw));
  const Path strong = Path::smoothed(kCorner, {.spacing = 0.05, .weight_data = 0.02, .weight_smooth = 0.9});
  EXPECT_LT(peak_curvature(strong), 0.5 * peak_curvature(result.path));
  EXPECT_EQ(strong.sample(0).point(), kCorner.front());
  EXPECT_EQ(strong.sample(strong.size() - 1).point(), kCorner.back());
  EXPECT_EQ(result.path.sample(0).point(), kCorner.front());
  EXPECT_EQ(result.path.sample(result.path.size() - 1).point(), kCorner.back());
  ASSERT_EQ(result.path.knot_s().size(), 3u);
  EXPECT_DOUBLE_EQ(result.path.knot_s().back(), result.path.length());
  // The corner turns left: positive curvature there.
  EXPECT_GT(result.path.sample_at_distance(result.path.knot_s()[1]).curvature, 0.0);
}

TEST(Smoothing, ConvergedPointsSatisfyTheEquilibriumEquation) {
  const SmoothingParams params{.spacing = 0.05, .weight_data = 0.2, .weight_smooth = 0.5, .tolerance = 1e-12};
  const auto data = tread::inject_points(kCorner, params.spacing);
  const auto result = tread::smooth_polyline(kCorner, params);
  ASSERT_TRUE(result.converged);
  const Path& p = result.path;
  ASSERT_EQ(p.size(), data.size());
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    // α (x_i - y_i) + β (y_{i-1} + y_{i+1} - 2 y_i) = 0 (docs/paths.md, eq. S2).
    const Vec2 y{p.x()[i], p.y()[i]};
    const Vec2 lap = Vec2{p.x()[i - 1], p.y()[i - 1]} + Vec2{p.x()[i + 1], p.y()[i + 1]} - y * 2.0;
    const Vec2 residual = (data[i] - y) * params.weight_data + lap * params.weight_smooth;
    EXPECT_LT(residual.norm(), 1e-10);
  }
}

TEST(Smoothing, ReportsTheIterationCap) {
  const auto result = tread::smooth_polyline(kCorner, {.max_iterations = 3});
  EXPECT_EQ(result.iterations, 3u);
  EXPECT_FALSE(result.converged);
  EXPECT_GT(result.final_change, 1e-8);
}

TEST(Smoothing, ConvergesNearTheStabilityLimit) {
  // α + 2β = 1.98: still successive over-relaxation with factor < 2.
  const auto result = tread::smooth_polyline(kCorner, {.weight_data = 0.02, .weight_smooth = 0.98});
  EXPECT_TRUE(result.converged);
}

TEST(Smoothing, RejectsBadInputWithItsMessage) {
  EXPECT_EQ(message_of([] { Path::smoothed({{0.0, 0.0}}); }), "number of waypoints must be at least 2, got 1");
  EXPECT_EQ(message_of([] { Path::smoothed({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}}); }),
            "distance to the previous waypoint must be >= 1e-06 m, got 0 (waypoint 2)");
  EXPECT_EQ(message_of([] { Path::smoothed({{0.0, 0.0}, {NAN, 0.0}}); }), "x must be finite and in [-1e+06, 1e+06], got nan (waypoint 1)");
  EXPECT_EQ(message_of([] { Path::smoothed(kCorner, {.spacing = 0.0}); }), "spacing must be finite and > 0, got 0");
  EXPECT_EQ(message_of([] { Path::smoothed(kCorner, {.weight_data = 0.0}); }),
            "weight_data must be finite and > 0, got 0");
  EXPECT_EQ(message_of([] { Path::smoothed(kCorner, {.weight_data = NAN}); }),
            "weight_data must be finite and > 0, got nan");
  EXPECT_EQ(message_of([] { Path::smoothed(kCorner, {.weight_smooth = -0.1}); }),
            "weight_smooth must be finite and >= 0, got -0.1");
  EXPECT_EQ(message_of([] { Path::smoothed(kCorner, {.weight_data = 0.5, .weight_smooth = 0.75}); }),
            "weight_data + 2 weight_smooth must be < 2 for the smoothing to converge, got 2");
  EXPECT_EQ(message_of([] { Path::smoothed(kCorner, {.tolerance = -1.0}); }), "tolerance must be finite and > 0, got -1");
  EXPECT_EQ(message_of([] { Path::smoothed(kCorner, {.max_iterations = 0}); }), "max_iterations must be in [1, 1000000], got 0");
}
