// Quintic Hermite splines through poses.
#include "tread/path/quintic_hermite.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "error_message.hpp"

using tread::Path;
using tread::Pose2;
using tread::QuinticHermiteSpline;
using tread::Vec2;

namespace {

using tread::testing::message_of;

// The reference tight slalom (tests/data/scenarios.json, "tight_slalom").
const std::vector<Pose2> kTightSlalom = {{0.0, 0.0, 0.0}, {1.0, 0.5, 0.0},  {2.0, -0.5, 0.0},
                                         {3.0, 0.5, 0.0}, {4.0, -0.5, 0.0}, {5.0, 0.5, 0.0},
                                         {6.0, 0.0, 0.0}};
const std::vector<Pose2> kMixed = {{0.0, 0.0, 0.0}, {1.5, 1.0, 1.2}, {0.5, 2.5, 2.8}, {-1.0, 2.0, -2.0}};

double curvature_at(const QuinticHermiteSpline& spline, std::size_t k, double u) {
  return tread::curve_geometry(spline.evaluate(k, u)).curvature;
}

// Independent quintic Hermite segment (basis functions written out), u in [0, 1].
Vec2 hermite_third(Vec2 p0, Vec2 v0, Vec2 a0, Vec2 a1, Vec2 v1, Vec2 p1, double u) {
  // Third derivatives of the six basis functions.
  const double hp0 = -60 + 360 * u - 360 * u * u;
  const double hv0 = -36 + 192 * u - 180 * u * u;
  const double ha0 = -9 + 36 * u - 30 * u * u;
  const double ha1 = 3 - 24 * u + 30 * u * u;
  const double hv1 = -24 + 168 * u - 180 * u * u;
  const double hp1 = 60 - 360 * u + 360 * u * u;
  return p0 * hp0 + v0 * hv0 + a0 * ha0 + a1 * ha1 + v1 * hv1 + p1 * hp1;
}

// ∫|d³r/dt³|² dt over the spline through poses with the given knot second derivatives (in the
// chord-length parameter t), by composite Simpson on each segment.
double jerk_energy(const std::vector<Pose2>& poses, const std::vector<Vec2>& a) {
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    const Vec2 p0 = poses[k].translation(), p1 = poses[k + 1].translation();
    const double h = tread::distance(p0, p1);
    const Vec2 v0 = Vec2{std::cos(poses[k].heading), std::sin(poses[k].heading)} * (1.2 * h);
    const Vec2 v1 = Vec2{std::cos(poses[k + 1].heading), std::sin(poses[k + 1].heading)} * (1.2 * h);
    const int n = 200;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      sum += w * hermite_third(p0, v0, a[k] * (h * h), a[k + 1] * (h * h), v1, p1, u).squared_norm();
    }
    total += sum / (3.0 * n) / std::pow(h, 5);  // dt = h du, d/dt = (1/h) d/du
  }
  return total;
}

}  // namespace

TEST(QuinticHermite, StraightLineHasZeroCurvatureAndExactLength) {
  const Path path = Path::quintic({{0.0, 0.0, 0.0}, {5.0, 0.0, 0.0}});
  EXPECT_NEAR(path.length(), 5.0, 1e-12);
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(path.y()[i], 0.0);
    EXPECT_EQ(path.curvature()[i], 0.0);
    EXPECT_EQ(path.dcurvature()[i], 0.0);
    EXPECT_EQ(path.heading()[i], 0.0);
    if (i > 0) {
      EXPECT_LE(path.s()[i] - path.s()[i - 1], tread::kDefaultPathSpacing + 1e-12);
    }
  }
  // Nothing bends, so only the largest step sets the count: 5 m / 0.1 m, a few more where the
  // parameterization runs fast.
  EXPECT_GE(path.size(), 51u);
  EXPECT_LE(path.size(), 80u);
}

TEST(QuinticHermite, PassesThroughEveryPoseWithItsHeading) {
  for (const auto& poses : {kTightSlalom, kMixed}) {
    const auto spline = QuinticHermiteSpline::through(poses);
    const Path path = spline.to_path();
    ASSERT_EQ(path.knot_s().size(), poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const auto d = k + 1 < poses.size() ? spline.evaluate(k, 0.0) : spline.evaluate(k - 1, 1.0);
      EXPECT_NEAR(d.position.x, poses[k].x, 1e-12);
      EXPECT_NEAR(d.position.y, poses[k].y, 1e-12);
      EXPECT_NEAR(tread::angle_difference(std::atan2(d.d1.y, d.d1.x), poses[k].heading), 0.0, 1e-12);
      // On the sampled path, within the chord error of one 5 mm step.
      const auto at_knot = path.sample_at_distance(path.knot_s()[k]);
      EXPECT_NEAR(at_knot.x, poses[k].x, 1e-4);
      EXPECT_NEAR(at_knot.y, poses[k].y, 1e-4);
      EXPECT_NEAR(tread::angle_difference(at_knot.heading, poses[k].heading), 0.0, 1e-3);
    }
    EXPECT_NEAR(path.x()[0], poses.front().x, 1e-12);
    EXPECT_NEAR(path.y().back(), poses.back().y, 1e-12);
    EXPECT_NEAR(path.x().back(), poses.back().x, 1e-12);
    EXPECT_NEAR(tread::angle_difference(path.heading().back(), poses.back().heading), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(path.knot_s().back(), path.length());
  }
}

TEST(QuinticHermite, TwoPosesUseWpilibTangentsAndFreeEnds) {
  const Pose2 start{0.0, 0.0, 0.3}, end{3.0, 2.0, -0.4};
  const auto spline = QuinticHermiteSpline::through({start, end});
  const double chord = std::hypot(3.0, 2.0);
  const auto d0 = spline.evaluate(0, 0.0);
  const auto d1 = spline.evaluate(0, 1.0);
  EXPECT_NEAR(d0.d1.x, 1.2 * chord * std::cos(0.3), 1e-12);
  EXPECT_NEAR(d0.d1.y, 1.2 * chord * std::sin(0.3), 1e-12);
  EXPECT_NEAR(d1.d1.x, 1.2 * chord * std::cos(-0.4), 1e-12);
  EXPECT_NEAR(d1.d1.y, 1.2 * chord * std::sin(-0.4), 1e-12);
  EXPECT_NEAR(d0.d2.norm(), 0.0, 1e-12);
  EXPECT_NEAR(d1.d2.norm(), 0.0, 1e-12);
}

TEST(QuinticHermite, TangentScalesSetTheFirstDerivativePerWaypoint) {
  const std::vector<Pose2> poses = {{0.0, 0.0, 0.0}, {2.0, 1.0, 0.5}, {4.0, 0.0, 0.0}};
  const auto spline = QuinticHermiteSpline::through(poses, {0.8, 2.0, 1.2});
  const double h0 = std::hypot(2.0, 1.0);
  EXPECT_NEAR(spline.evaluate(0, 0.0).d1.norm(), 0.8 * h0, 1e-12);
  EXPECT_NEAR(spline.evaluate(0, 1.0).d1.norm(), 2.0 * h0, 1e-12);
  EXPECT_NEAR(spline.evaluate(1, 0.0).d1.norm(), 2.0 * h0, 1e-12);  // both chords are equal here
  EXPECT_NEAR(spline.evaluate(1, 1.0).d1.norm(), 1.2 * h0, 1e-12);
  // A longer tangent holds the heading longer, so the path gets longer.
  const double plain = Path::quintic(poses).length();
  EXPECT_GT(Path::quintic(poses, {.tangent_scales = {1.2, 2.0, 1.2}}).length(), plain);
}

TEST(QuinticHermite, CurvatureIsContinuousAtEveryInteriorKnot) {
  for (const auto& poses : {kTightSlalom, kMixed}) {
    const auto spline = QuinticHermiteSpline::through(poses);
    for (std::size_t k = 1; k + 1 < poses.size(); ++k) {
      const double left = curvature_at(spline, k - 1, 1.0);
      const double right = curvature_at(spline, k, 0.0);
      EXPECT_NEAR(left, right, 1e-9 * std::max(1.0, std::abs(left))) << "knot " << k;
      // Just inside each side: the difference shrinks with the offset (no jump).
      EXPECT_NEAR(curvature_at(spline, k - 1, 1.0 - 1e-6), curvature_at(spline, k, 1e-6), 1e-4);
    }
    // On the sampled path, the samples on each side of a knot differ by at most
    // max |dκ/ds| × (their distance): continuity, not a jump.
    const Path path = spline.to_path();
    const auto s = path.s();
    const auto kappa = path.curvature();
    const auto dkappa = path.dcurvature();
    for (std::size_t k = 1; k + 1 < poses.size(); ++k) {
      const auto after = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), path.knot_s()[k]) - s.begin());
      const std::size_t before = after - 1;
      const double bound = std::max(std::abs(dkappa[before]), std::abs(dkappa[after])) * (s[after] - s[before]);
      EXPECT_LE(std::abs(kappa[after] - kappa[before]), 1.5 * bound + 1e-9) << "knot " << k;
    }
  }
}

TEST(QuinticHermite, InteriorSecondDerivativesMinimizeJerkEnergy) {
  const auto spline = QuinticHermiteSpline::through(kMixed);
  std::vector<Vec2> a;
  for (std::size_t k = 0; k < kMixed.size(); ++k) a.push_back(spline.knot_second_derivative(k));
  EXPECT_EQ(a.front(), Vec2{});
  EXPECT_EQ(a.back(), Vec2{});
  // The independent Hermite segment reproduces tread's curve (same knots, same data).
  const double h1 = tread::distance(kMixed[1].translation(), kMixed[2].translation());
  const Vec2 p0 = kMixed[1].translation(), p1 = kMixed[2].translation();
  const Vec2 v0 = Vec2{std::cos(kMixed[1].heading), std::sin(kMixed[1].heading)} * (1.2 * h1);
  const Vec2 v1 = Vec2{std::cos(kMixed[2].heading), std::sin(kMixed[2].heading)} * (1.2 * h1);
  const Vec2 third = hermite_third(p0, v0, a[1] * (h1 * h1), a[2] * (h1 * h1), v1, p1, 0.3);
  EXPECT_NEAR(tread::distance(third, spline.evaluate(1, 0.3).d3), 0.0, 1e-9);
  // Any change of an interior second derivative raises ∫|r'''|².
  const double best = jerk_energy(kMixed, a);
  for (std::size_t k = 1; k + 1 < kMixed.size(); ++k) {
    for (const Vec2 delta : {Vec2{0.05, 0.0}, Vec2{-0.05, 0.0}, Vec2{0.0, 0.05}, Vec2{0.0, -0.05}}) {
      std::vector<Vec2> moved = a;
      moved[k] += delta;
      EXPECT_GT(jerk_energy(kMixed, moved), best);
    }
  }
}

TEST(QuinticHermite, AdaptiveSamplesKeepEveryGoalBetweenThem) {
  // Dense points of the spline itself, at their arc length (adaptive quadrature from the knot),
  // against the Path's interpolation there: position within the tolerance (plus the chord's
  // along-track offset, second order), heading and curvature within the sampling goals.
  for (const double tolerance : {5e-4, 1e-5}) {
    const auto spline = QuinticHermiteSpline::through(kTightSlalom);
    const Path path = spline.to_path(0.1, false, tolerance);
    const auto s = path.s();
    for (std::size_t i = 1; i < path.size(); ++i) {
      const double step = s[i] - s[i - 1];
      EXPECT_GT(step, 0.0);
      EXPECT_LE(step, 0.1 + 1e-12);
      const double chord = std::hypot(path.x()[i] - path.x()[i - 1], path.y()[i] - path.y()[i - 1]);
      const double kappa = std::max(std::abs(path.curvature()[i]), std::abs(path.curvature()[i - 1])) + 0.5;
      EXPECT_LE(chord, step + 1e-12);  // chord <= arc, and arc - chord ~ κ² ds³ / 24
      EXPECT_GE(chord, step - kappa * kappa * step * step * step / 12 - 1e-12);
    }
    double worst_position = 0.0, worst_heading = 0.0, worst_curvature = 0.0;
    for (std::size_t k = 0; k < spline.segment_count(); ++k) {
      for (int j = 1; j < 2000; ++j) {
        const double u = j / 2000.0;
        const double at = path.knot_s()[k] + tread::arc_length(spline, k, 0.0, u);
        const auto d = spline.evaluate(k, u);
        const auto g = tread::curve_geometry(d);
        const tread::PathSample p = path.sample_at_distance(at);
        const auto nearest = path.closest(d.position);
        worst_position = std::max(worst_position, nearest.distance);
        worst_heading = std::max(worst_heading, std::abs(tread::angle_difference(p.heading, g.heading)));
        worst_curvature = std::max(worst_curvature, std::abs(p.curvature - g.curvature) / (1.0 + std::abs(g.curvature)));
      }
    }
    // The goals are checked at each step's middle, so allow a little over them elsewhere.
    EXPECT_LE(worst_position, 1.05 * tolerance) << tolerance;
    EXPECT_LE(worst_heading, 1.5e-5) << tolerance;
    EXPECT_LE(worst_curvature, 1.5 * tread::kPathCurvatureTolerance) << tolerance;
    EXPECT_DOUBLE_EQ(path.curvature_tolerance(), tread::kPathCurvatureTolerance);
  }
  // A tighter tolerance means more samples; the arc length is the spline's.
  const auto spline = QuinticHermiteSpline::through(kMixed);
  const Path coarse = spline.to_path();
  const Path fine = spline.to_path(0.1, false, 1e-6);
  EXPECT_GT(fine.size(), 3 * coarse.size());
  double length = 0.0;
  for (std::size_t k = 0; k < spline.segment_count(); ++k) length += tread::arc_length(spline, k);
  EXPECT_NEAR(coarse.length(), length, 1e-12);
  EXPECT_NEAR(fine.length(), length, 1e-12);
  EXPECT_EQ(message_of([&] { spline.to_path(0.1, false, 0.0); }), "tolerance must be finite and >= 1e-9 m, got 0");
}

TEST(QuinticHermite, AnalyticDcurvatureMatchesFiniteDifferences) {
  const Path path = Path::quintic(kTightSlalom, {.spacing = 0.001});
  const auto s = path.s();
  const auto kappa = path.curvature();
  const auto knots = path.knot_s();
  for (std::size_t i = 1; i + 1 < path.size(); i += 37) {
    // Skip the samples around knots, where dκ/ds legitimately changes slope.
    bool near_knot = false;
    for (const double k : knots) near_knot = near_knot || std::abs(s[i] - k) < 0.003;
    if (near_knot) continue;
    const double numeric = (kappa[i + 1] - kappa[i - 1]) / (s[i + 1] - s[i - 1]);
    EXPECT_NEAR(path.dcurvature()[i], numeric, 1e-3 * std::max(1.0, std::abs(numeric)));
  }
}

TEST(QuinticHermite, RejectsBadInputWithTheWaypointIndex) {
  EXPECT_EQ(message_of([] { Path::quintic({{0.0, 0.0, 0.0}}); }),
            "number of waypoints must be at least 2, got 1");
  EXPECT_EQ(message_of([] { Path::quintic({}); }), "number of waypoints must be at least 2, got 0");
  EXPECT_EQ(message_of([] { Path::quintic({{0.0, 0.0, 0.0}, {1.0, std::nan(""), 0.0}}); }),
            "y must be finite and in [-1e+06, 1e+06], got nan (waypoint 1)");
  EXPECT_EQ(message_of([] { Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.0, INFINITY}}); }),
            "heading must be finite and in [-1e+06, 1e+06], got inf (waypoint 2)");
  EXPECT_EQ(message_of([] { Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 0.0, 0.5}}); }),
            "distance to the previous waypoint must be >= 1e-06 m, got 0 (waypoint 2)");
  EXPECT_EQ(message_of([] { Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, {.spacing = 0.0}); }),
            "spacing must be finite and > 0, got 0");
  EXPECT_EQ(message_of([] { Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, {.spacing = -0.01}); }),
            "spacing must be finite and > 0, got -0.01");
  EXPECT_EQ(message_of([] { Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, {.tangent_scales = {1.0}}); }),
            "tangent_scales must be empty or have one entry per waypoint (2), got 1");
  EXPECT_EQ(message_of([] { Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, {.tangent_scales = {1.0, -2.0}}); }),
            "tangent_scale must be finite and in [1e-06, 1e+06], got -2 (waypoint 1)");
}

TEST(QuinticHermite, RejectsASegmentWithACusp) {
  // Facing back at the second pose: the spline must stop and turn around on the x axis.
  const std::string message = message_of([] { Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, tread::kPi}}); });
  EXPECT_TRUE(message.starts_with(
      "spline speed |dr/du| must be >= 1e-3 x segment length; the segment from this waypoint "
      "has a cusp near u = 0.778, got "))
      << message;
  EXPECT_EQ(message.substr(message.size() - 12), "(waypoint 0)") << message;
  // The same cusp on the third segment names waypoint 2.
  const std::string later = message_of([] {
    Path::quintic({{-2.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {1.0, 0.0, tread::kPi}});
  });
  EXPECT_EQ(later.substr(later.size() - 12), "(waypoint 2)") << later;
}

TEST(QuinticHermite, EverySampleSitsAtItsArcLengthUpToTheFreeEnds) {
  // Zero second derivatives at the free ends make the speed's derivative vanish there: the
  // resampler's u(s) table must still hold every sample at its arc length (chord = arc up to
  // the curvature term κ² Δs³ / 24).
  for (const auto& poses : {std::vector<tread::Pose2>{{0, 0, 0}, {3, 2, 0}},
                            std::vector<tread::Pose2>{{0, 0, 0}, {2, 2, tread::kPi / 2}},
                            std::vector<tread::Pose2>{{0, 0, 0}, {1, 0.5, 0}, {2, -0.5, 0}, {3, 0, 0}}}) {
    const tread::Path path = tread::Path::quintic(poses);
    const auto s = path.s();
    const auto x = path.x();
    const auto y = path.y();
    const auto k = path.curvature();
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const double ds = s[i + 1] - s[i];
      const double chord = std::hypot(x[i + 1] - x[i], y[i + 1] - y[i]);
      const double kappa = std::max(std::abs(k[i]), std::abs(k[i + 1])) + 0.05;
      ASSERT_NEAR(chord, ds, ds * kappa * kappa * ds * ds / 24.0 + 1e-12) << "sample " << i;
    }
  }
}

TEST(QuinticHermite, TwoLaneEvaluationIsTheScalarHornerSumBitForBit) {
  // evaluate(), speed() and speeds() compute x and y (or one coordinate at two parameters) on two
  // lanes; each lane must be exactly the scalar Horner sum of the segment's monomial coefficients.
  const auto spline = QuinticHermiteSpline::through({{0, 0, 0}, {2, 1, 0.5}, {4, -1, -0.7}, {5, 0.5, 1.2}});
  for (std::size_t k = 0; k < spline.segment_count(); ++k) {
    const std::array<Vec2, 6>& c = spline.coefficients(k);
    for (const double u : {0.0, 0.013, 0.25, 0.5, 0.77, 0.9961, 1.0}) {
      // r = c0 + (c1 + (c2 + (c3 + (c4 + c5 u) u) u) u) u, r' = c1 + (2 c2 + (3 c3 + (4 c4 + 5 c5 u) u) u) u.
      const auto horner = [u](double c0, double c1, double c2, double c3, double c4, double c5) {
        return c0 + (c1 + (c2 + (c3 + (c4 + c5 * u) * u) * u) * u) * u;
      };
      const auto slope = [u](double c1, double c2, double c3, double c4, double c5) {
        return c1 + (c2 * 2.0 + (c3 * 3.0 + (c4 * 4.0 + c5 * 5.0 * u) * u) * u) * u;
      };
      const auto d = spline.evaluate(k, u);
      EXPECT_EQ(d.position.x, horner(c[0].x, c[1].x, c[2].x, c[3].x, c[4].x, c[5].x));
      EXPECT_EQ(d.position.y, horner(c[0].y, c[1].y, c[2].y, c[3].y, c[4].y, c[5].y));
      EXPECT_EQ(d.d1.x, slope(c[1].x, c[2].x, c[3].x, c[4].x, c[5].x));
      EXPECT_EQ(d.d1.y, slope(c[1].y, c[2].y, c[3].y, c[4].y, c[5].y));
      const double speed = std::sqrt(d.d1.x * d.d1.x + d.d1.y * d.d1.y);
      EXPECT_EQ(spline.speed(k, u), speed);
      double first = 0.0, second = 0.0;
      spline.speeds(k, u, 1.0 - u, first, second);
      EXPECT_EQ(first, speed);
      EXPECT_EQ(second, spline.speed(k, 1.0 - u));
    }
  }
}
