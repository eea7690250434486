// Cubic Bezier chains and the arc-length machinery they share with the quintic builder.
#include "tread/path/bezier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/path/arc_length.hpp"
#include "error_message.hpp"

using tread::BezierWaypoint;
using tread::CubicBezierChain;
using tread::Path;
using tread::Vec2;

namespace {

using tread::testing::message_of;

// Bernstein form, written independently of De Casteljau.
Vec2 bernstein(const std::array<Vec2, 4>& p, double u) {
  const double v = 1.0 - u;
  return p[0] * (v * v * v) + p[1] * (3 * v * v * u) + p[2] * (3 * v * u * u) + p[3] * (u * u * u);
}

// The parabola y = x² for x in [0, 1] as a cubic Bezier (degree-elevated quadratic).
const std::vector<Vec2> kParabola = {{0.0, 0.0}, {1.0 / 3, 0.0}, {2.0 / 3, 1.0 / 3}, {1.0, 1.0}};
// ∫_0^1 sqrt(1 + 4x²) dx in closed form.
const double kParabolaLength = std::sqrt(5.0) / 2.0 + std::asinh(2.0) / 4.0;

// A quarter circle of radius 1 from (1, 0) to (0, 1), the usual 4/3 tan(π/8) approximation.
const double kK = 4.0 / 3.0 * std::tan(tread::kPi / 8.0);
const std::vector<Vec2> kQuarter = {{1.0, 0.0}, {1.0, kK}, {kK, 1.0}, {0.0, 1.0}};

}  // namespace

TEST(GaussLegendre, IntegratesTheParabolaArcLengthToMachinePrecision) {
  const double length =
      tread::integrate_gauss_legendre([](double x) { return std::sqrt(1.0 + 4.0 * x * x); }, 0.0, 1.0);
  EXPECT_NEAR(length, kParabolaLength, 1e-15 * kParabolaLength);
  // A hard integrand (a square-root singularity at the end) still converges adaptively.
  const double quarter = tread::integrate_gauss_legendre([](double u) { return std::sqrt(1.0 - u * u); }, 0.0, 1.0);
  EXPECT_NEAR(quarter, tread::kPi / 4.0, 1e-10);
}

TEST(GaussLegendre, AnIntegrandWhoseToleranceCannotBeMetCostsABoundedAmount) {
  // Reproducer of a fuzz finding (fuzz/corpus/path_builders, the path_builders timeout of this
  // release): on a step where the tolerance could not be met the rule halved every interval to
  // depth 30, 2^30 of them. Here a staircase of denormal values (no halving resolves it to 1e-13)
  // and a non-finite value end within the budget.
  long calls = 0;
  const double stairs = tread::integrate_gauss_legendre(
      [&calls](double u) {
        ++calls;
        return 4.9e-324 * static_cast<double>(1 + static_cast<long>(u * 1e9) % 3);
      },
      0.0, 1.0);
  EXPECT_TRUE(std::isfinite(stairs));
  EXPECT_LE(calls, 8 + 16 * tread::detail::kAdaptiveBudget);
  calls = 0;
  const double spike = tread::integrate_gauss_legendre(
      [&calls](double u) {
        ++calls;
        return u > 0.5 ? std::numeric_limits<double>::infinity() : 1.0;
      },
      0.0, 1.0);
  EXPECT_FALSE(std::isfinite(spike));
  EXPECT_LE(calls, 8 + 16 * tread::detail::kAdaptiveBudget);
}

TEST(CubicBezier, ParabolaArcLengthMatchesItsClosedForm) {
  const Path path = Path::bezier(kParabola);
  EXPECT_NEAR(path.length(), kParabolaLength, 1e-14 * kParabolaLength);  // docs/paths.md
  EXPECT_NEAR(tread::arc_length(CubicBezierChain::from_points(kParabola), 0), kParabolaLength,
              1e-14 * kParabolaLength);
  // Every sample is on y = x² with curvature 2 / (1 + 4x²)^(3/2).
  for (std::size_t i = 0; i < path.size(); i += 7) {
    const double x = path.x()[i];
    EXPECT_NEAR(path.y()[i], x * x, 1e-12);
    EXPECT_NEAR(path.curvature()[i], 2.0 / std::pow(1.0 + 4.0 * x * x, 1.5), 1e-9);
    EXPECT_NEAR(path.heading()[i], std::atan(2.0 * x), 1e-12);
    // dκ/ds = dκ/dx / sqrt(1 + 4x²) = -24x / (1 + 4x²)^3.
    EXPECT_NEAR(path.dcurvature()[i], -24.0 * x / std::pow(1.0 + 4.0 * x * x, 3.0), 1e-8);
    // The arc length of each sample is exact: compare with the closed form up to x.
    const double s = x * std::sqrt(1 + 4 * x * x) / 2 + std::asinh(2 * x) / 4;
    EXPECT_NEAR(path.s()[i], s, 1e-12);
  }
}

TEST(CubicBezier, QuarterCircleApproximationHasItsKnownRadialError) {
  const Path path = Path::bezier(kQuarter, {.spacing = 0.001});
  double worst = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    worst = std::max(worst, std::abs(std::hypot(path.x()[i], path.y()[i]) - 1.0));
  }
  // The classical bound for this approximation: max radial error 2.7253e-4.
  EXPECT_NEAR(worst, 2.7253e-4, 1e-7);
  EXPECT_NEAR(path.length(), tread::kPi / 2.0, 3e-4);
  // High-accuracy reference: composite Simpson on |B'(u)| with 2e5 intervals.
  const CubicBezierChain chain = CubicBezierChain::from_points(kQuarter);
  const int n = 200000;
  double simpson = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    simpson += w * chain.evaluate(0, static_cast<double>(i) / n).d1.norm();
  }
  simpson /= 3.0 * n;
  EXPECT_NEAR(path.length(), simpson, 1e-9 * simpson);
}

TEST(CubicBezier, DeCasteljauMatchesTheBernsteinForm) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::uniform_real_distribution<double> parameter(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<Vec2> points = {{0.0, 0.0}, {coordinate(rng), coordinate(rng)},
                                      {coordinate(rng), coordinate(rng)}, {5.0, coordinate(rng)}};
    CubicBezierChain chain = [&] {
      try {
        return CubicBezierChain::from_points(points);
      } catch (const tread::InvalidArgument&) {  // a random cusp: draw again
        return CubicBezierChain::from_points(kParabola);
      }
    }();
    const auto& p = chain.segment(0);
    const double u = parameter(rng);
    const double h = 1e-6;
    EXPECT_NEAR(tread::distance(chain.evaluate(0, u).position, bernstein(p, u)), 0.0, 1e-12);
    const Vec2 numeric = (bernstein(p, u + h) - bernstein(p, u - h)) / (2 * h);
    EXPECT_NEAR(tread::distance(chain.evaluate(0, u).d1, numeric), 0.0, 1e-6);
  }
}

TEST(CubicBezier, StraightControlPolygonGivesAStraightPath) {
  const Path path = Path::bezier(std::vector<Vec2>{{0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}, {4.0, 4.0}});
  EXPECT_NEAR(path.length(), std::hypot(4.0, 4.0), 1e-12);
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_NEAR(path.y()[i], path.x()[i], 1e-12);
    EXPECT_NEAR(path.curvature()[i], 0.0, 1e-12);
    EXPECT_NEAR(path.heading()[i], tread::kPi / 4, 1e-12);
  }
}

TEST(CubicBezier, WaypointsAndFlatListGiveTheSamePath) {
  // PathPlanner frc3015-2022-4BallAutopt3.path (meters).
  const std::vector<BezierWaypoint> waypoints = {
      {{1.4, 1.4}, std::nullopt, Vec2{1.68797649133641, 1.6905979147723629}},
      {{2.4815633710877028, 2.549965253128807}, Vec2{2.1865120955721467, 2.272269934996519},
       Vec2{3.3245903272508657, 3.343402388341196}},
      {{5.242995971394568, 2.950743777317588}, Vec2{4.318642488890796, 3.1460387966713013}, std::nullopt}};
  std::vector<Vec2> flat = {waypoints[0].anchor};
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    flat.push_back(*waypoints[k - 1].next_control);
    flat.push_back(*waypoints[k].prev_control);
    flat.push_back(waypoints[k].anchor);
  }
  const Path a = Path::bezier(waypoints);
  const Path b = Path::bezier(flat);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.sample(i), b.sample(i));
  // It passes through every anchor, at the recorded knot arc lengths.
  ASSERT_EQ(a.knot_s().size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto at = a.sample_at_distance(a.knot_s()[k]);
    EXPECT_NEAR(at.x, waypoints[k].anchor.x, 1e-5);
    EXPECT_NEAR(at.y, waypoints[k].anchor.y, 1e-5);
  }
  EXPECT_EQ(a.sample(0).point(), waypoints[0].anchor);
  EXPECT_NEAR(tread::distance(a.sample(a.size() - 1).point(), waypoints[2].anchor), 0.0, 1e-12);
}

TEST(CubicBezier, RejectsBadInputWithTheAnchorIndex) {
  EXPECT_EQ(message_of([] { Path::bezier(std::vector<Vec2>{{0.0, 0.0}}); }),
            "number of waypoints must be at least 2, got 1");
  EXPECT_EQ(message_of([] { Path::bezier(std::vector<Vec2>{{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}, {4.0, 0.0}}); }),
            "number of control points must be 3n + 1 with n >= 1 (4, 7, 10, ...), got 5");
  EXPECT_EQ(message_of([] { Path::bezier(std::vector<Vec2>{{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}, {4.0, NAN}, {5.0, 0.0}, {6.0, 0.0}}); }),
            "y must be finite and in [-1e+06, 1e+06], got nan (waypoint 1)");
  EXPECT_EQ(message_of([] { Path::bezier(std::vector<Vec2>{{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {0.0, 0.0}}); }),
            "distance to the previous waypoint must be >= 1e-06 m, got 0 (waypoint 1)");
  EXPECT_EQ(message_of([] { Path::bezier(kParabola, {.spacing = NAN}); }), "spacing must be finite and > 0, got nan");
  EXPECT_EQ(message_of([] {
              Path::bezier(std::vector<BezierWaypoint>{{{0.0, 0.0}, std::nullopt, std::nullopt}, {{1.0, 0.0}, Vec2{0.5, 0.0}, std::nullopt}});
            }),
            "next_control must be given except on the last waypoint, got none (waypoint 0)");
  EXPECT_EQ(message_of([] {
              Path::bezier(std::vector<BezierWaypoint>{{{0.0, 0.0}, std::nullopt, Vec2{0.5, 0.0}}, {{1.0, INFINITY}, Vec2{0.5, 0.0}, std::nullopt}});
            }),
            "anchor.y must be finite and in [-1e+06, 1e+06], got inf (waypoint 1)");
  // A control the chain does not use (the first prev, the last next) is still checked when given
  // (fuzz finding: it was accepted silently).
  EXPECT_EQ(message_of([] {
              Path::bezier(std::vector<BezierWaypoint>{{{0.0, 0.0}, Vec2{INFINITY, 0.0}, Vec2{0.5, 0.0}}, {{1.0, 0.0}, Vec2{0.5, 0.0}, std::nullopt}});
            }),
            "prev_control.x must be finite and in [-1e+06, 1e+06], got inf (waypoint 0)");
  EXPECT_EQ(message_of([] {
              Path::bezier(std::vector<BezierWaypoint>{{{0.0, 0.0}, std::nullopt, Vec2{0.5, 0.0}}, {{1.0, 0.0}, Vec2{0.5, 0.0}, Vec2{NAN, 0.0}}});
            }),
            "next_control.x must be finite and in [-1e+06, 1e+06], got nan (waypoint 1)");
  // A reversal: both controls of the middle anchor at the same point (PathPlanner isReversal).
  EXPECT_EQ(message_of([] {
              Path::bezier(std::vector<Vec2>{{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}, {2.0, 0.0}, {1.0, 0.5}, {0.0, 0.5}});
            }),
            "heading change at an anchor must be <= 170 degrees (split a reversal into two paths), got 180 (waypoint 1)");
}

TEST(CubicBezier, RejectsASegmentWithACusp) {
  // x: -1, 1, -1, 1 and y: 0, 1, 1, 0 make dr/du vanish at u = 0.5.
  const std::string message =
      message_of([] { Path::bezier(std::vector<Vec2>{{-1.0, 0.0}, {1.0, 1.0}, {-1.0, 1.0}, {1.0, 0.0}}); });
  EXPECT_TRUE(message.starts_with("spline speed |dr/du| must be >= 1e-3 x segment length; the segment "
                                  "from this waypoint has a cusp near u = 0.5, got "))
      << message;
  EXPECT_TRUE(message.ends_with("(waypoint 0)")) << message;
}

TEST(CubicBezier, AcceptsAControlPointOnItsAnchor) {
  // |dr/du| = 0 at u = 0, but the curve is regular: its tangent there points at P2.
  const Path path = Path::bezier(std::vector<Vec2>{{0.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}, {2.0, 1.0}});
  EXPECT_EQ(path.sample(0).point(), (Vec2{0.0, 0.0}));
  EXPECT_NEAR(path.heading()[0], tread::kPi / 4, 1e-5);
  for (std::size_t i = 0; i < path.size(); ++i) ASSERT_TRUE(std::isfinite(path.curvature()[i]));
  // Arc length still exact: compare with a composite Simpson reference.
  const CubicBezierChain chain = CubicBezierChain::from_points({{0.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}, {2.0, 1.0}});
  const int n = 200000;
  double simpson = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    simpson += w * chain.evaluate(0, static_cast<double>(i) / n).d1.norm();
  }
  EXPECT_NEAR(path.length(), simpson / (3.0 * n), 1e-9);
}

TEST(CubicBezier, StalledEndsAreOneShortStepWithBoundedCurvature) {
  // A control point on the anchor at a segment's end: there |r'| ~ t and r' x r'' ~ t², so the
  // curvature grows like s^(-1/2) and no step meets the curvature goal. The last 1e-4 of the
  // segment is one step, its curvature taken at the far side (and a zero slope), so the path
  // stays small and its curvature finite. (Before: 40 halvings per step, then equal arc lengths.)
  const std::vector<std::vector<Vec2>> cases = {
      {{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.0}, {2.0, 0.0}},
      {{0.0, 0.0}, {0.0, 0.0}, {1.0, 0.001}, {1.0, 0.001}},
      {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {1.0, 1.0}, {1.0, 1.0}, {2.0, 2.0}, {3.0, 1.0}},
      {{0.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}, {2.0, 0.0}}};
  for (const auto& points : cases) {
    const Path path = Path::bezier(points);
    EXPECT_LT(path.size(), 400u);
    for (std::size_t i = 0; i < path.size(); ++i) {
      EXPECT_LT(std::abs(path.curvature()[i]), 50.0) << i;
      EXPECT_TRUE(std::isfinite(path.dcurvature()[i])) << i;
    }
    // The samples are still on the curve's arc length: the chords never exceed the steps.
    for (std::size_t i = 1; i < path.size(); ++i) {
      const double chord = std::hypot(path.x()[i] - path.x()[i - 1], path.y()[i] - path.y()[i - 1]);
      EXPECT_LE(chord, path.s()[i] - path.s()[i - 1] + 1e-12);
    }
  }
}

TEST(CubicBezier, AKinkOrCurvatureJumpAtAJointStaysWithinAMicrometre) {
  // A straight segment, then a curved one leaving at 45 degrees: both the heading and the
  // curvature jump at the joint. Just past the joint the path already has the second segment's
  // state (the jump is held by a 1 um step), not a blend smeared over a whole adaptive step.
  const std::vector<Vec2> points = {{0.0, 0.0}, {1.0 / 3, 0.0}, {2.0 / 3, 0.0}, {1.0, 0.0},
                                    {1.2, 0.2}, {1.4, 0.5}, {1.5, 1.0}};
  const Path path = Path::bezier(points);
  const CubicBezierChain chain = CubicBezierChain::from_points(points);
  const double joint = path.knot_s()[1];
  EXPECT_NEAR(path.sample_at_distance(joint - 1e-3).heading, 0.0, 1e-12);
  for (const double after : {2e-6, 1e-3, 2e-2}) {
    // The curve's own state at that arc length past the joint (u from the arc length, by bisection).
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (tread::arc_length(chain, 1, 0.0, mid) < after ? lo : hi) = mid;
    }
    const auto g = tread::curve_geometry(chain.evaluate(1, 0.5 * (lo + hi)));
    const tread::PathSample p = path.sample_at_distance(joint + after);
    EXPECT_NEAR(tread::angle_difference(p.heading, g.heading), 0.0, 2e-5) << after;
    EXPECT_NEAR(p.curvature, g.curvature, 1e-4) << after;
  }
}

TEST(CubicBezier, KeepsAKinkAsAHeadingJumpAtTheAnchor) {
  // A 90-degree corner between two straight segments (a path.jerryio polyline).
  const Path path = Path::bezier(
      std::vector<Vec2>{{0.0, 0.0}, {1.0 / 3, 0.0}, {2.0 / 3, 0.0}, {1.0, 0.0}, {1.0, 1.0 / 3}, {1.0, 2.0 / 3}, {1.0, 1.0}});
  EXPECT_NEAR(path.length(), 2.0, 1e-12);
  EXPECT_NEAR(path.sample_at_distance(0.5).heading, 0.0, 1e-12);
  EXPECT_NEAR(path.sample_at_distance(1.5).heading, tread::kPi / 2, 1e-12);
}
