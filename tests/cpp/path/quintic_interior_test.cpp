// The quintic builder's interior conventions: tread's C2 default and WPILib's zero second derivatives.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "error_message.hpp"
#include "tread/path/quintic_hermite.hpp"

using tread::Pose2;
using tread::QuinticHermiteSpline;
using tread::QuinticInterior;
using tread::QuinticParams;
using tread::Vec2;

namespace {

using tread::testing::message_of;

const std::vector<Pose2> kPoses = {{0.0, 0.0, 0.0}, {2.0, 1.0, 0.5}, {4.0, 0.0, -0.3}, {5.0, 2.0, 1.5}};

QuinticParams wpilib(std::vector<double> lengths = {}) {
  QuinticParams params;
  params.interior = QuinticInterior::kWpilib;
  params.tangent_lengths = std::move(lengths);
  return params;
}

// One WPILib quintic segment from its two control vectors (position, first and second derivative
// in u), written out with the Hermite basis: the oracle, independent of the builder's coefficients.
Vec2 wpilib_segment(Vec2 p0, Vec2 v0, Vec2 p1, Vec2 v1, double u) {
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  const double h0 = 1 - 10 * u3 + 15 * u4 - 6 * u5;
  const double h1 = u - 6 * u3 + 8 * u4 - 3 * u5;
  const double h5 = 10 * u3 - 15 * u4 + 6 * u5;
  const double h4 = -4 * u3 + 7 * u4 - 3 * u5;
  return p0 * h0 + v0 * h1 + v1 * h4 + p1 * h5;
}

Vec2 heading_of(const Pose2& pose) { return {std::cos(pose.heading), std::sin(pose.heading)}; }

TEST(QuinticInterior, WpilibHasZeroSecondDerivativeAtEveryInteriorWaypoint) {
  const QuinticHermiteSpline spline = QuinticHermiteSpline::through(kPoses, wpilib());
  for (std::size_t k = 1; k + 1 < kPoses.size(); ++k) {
    const Vec2 left = spline.evaluate(k - 1, 1.0).d2;
    const Vec2 right = spline.evaluate(k, 0.0).d2;
    EXPECT_NEAR(left.x, 0.0, 1e-12);
    EXPECT_NEAR(left.y, 0.0, 1e-12);
    EXPECT_NEAR(right.x, 0.0, 1e-12);
    EXPECT_NEAR(right.y, 0.0, 1e-12);
  }
  // tread's default chooses non-zero ones there (curvature-continuous).
  const QuinticHermiteSpline c2 = QuinticHermiteSpline::through(kPoses);
  EXPECT_GT(std::hypot(c2.knot_second_derivative(1).x, c2.knot_second_derivative(1).y), 1e-3);
}

TEST(QuinticInterior, WpilibFromWaypointsUsesOnePointTwoChordsPerSegment) {
  // WPILib's SplineHelper: |dr/du| = 1.2 x the segment's chord at both of its ends.
  const QuinticHermiteSpline spline = QuinticHermiteSpline::through(kPoses, wpilib());
  for (std::size_t k = 0; k + 1 < kPoses.size(); ++k) {
    const Vec2 p0 = kPoses[k].translation(), p1 = kPoses[k + 1].translation();
    const double chord = std::hypot(p1.x - p0.x, p1.y - p0.y);
    for (double u : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
      const Vec2 expected = wpilib_segment(p0, heading_of(kPoses[k]) * (1.2 * chord), p1,
                                           heading_of(kPoses[k + 1]) * (1.2 * chord), u);
      const Vec2 got = spline.evaluate(k, u).position;
      EXPECT_NEAR(got.x, expected.x, 1e-12) << k << " " << u;
      EXPECT_NEAR(got.y, expected.y, 1e-12) << k << " " << u;
    }
  }
}

TEST(QuinticInterior, TangentLengthsAreTheSameDerivativeOnBothSides) {
  const std::vector<double> lengths = {2.5, 3.0, 1.2, 4.0};
  const QuinticHermiteSpline spline = QuinticHermiteSpline::through(kPoses, wpilib(lengths));
  for (std::size_t k = 0; k + 1 < kPoses.size(); ++k) {
    for (double u : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const Vec2 expected =
          wpilib_segment(kPoses[k].translation(), heading_of(kPoses[k]) * lengths[k], kPoses[k + 1].translation(),
                         heading_of(kPoses[k + 1]) * lengths[k + 1], u);
      EXPECT_NEAR(spline.evaluate(k, u).position.x, expected.x, 1e-12);
      EXPECT_NEAR(spline.evaluate(k, u).position.y, expected.y, 1e-12);
    }
  }
  const Vec2 out = spline.evaluate(1, 0.0).d1;
  const Vec2 in = spline.evaluate(0, 1.0).d1;
  EXPECT_NEAR(std::hypot(out.x, out.y), 3.0, 1e-12);
  EXPECT_NEAR(std::hypot(in.x, in.y), 3.0, 1e-12);
}

TEST(QuinticInterior, TwoPosesAreTheSameSplineEitherWay) {
  const std::vector<Pose2> two = {{0.0, 0.0, 0.2}, {3.0, 1.0, -0.4}};
  const QuinticHermiteSpline a = QuinticHermiteSpline::through(two);
  const QuinticHermiteSpline b = QuinticHermiteSpline::through(two, wpilib());
  for (double u : {0.0, 0.3, 0.6, 1.0}) {
    EXPECT_NEAR(a.evaluate(0, u).position.x, b.evaluate(0, u).position.x, 1e-15);
    EXPECT_NEAR(a.evaluate(0, u).position.y, b.evaluate(0, u).position.y, 1e-15);
  }
}

TEST(QuinticInterior, TangentLengthErrorsNameTheRule) {
  QuinticParams c2;
  c2.tangent_lengths = {1.0, 1.0, 1.0, 1.0};
  EXPECT_EQ(message_of([&] { QuinticHermiteSpline::through(kPoses, c2); }),
            "tangent_lengths needs interior wpilib (the c2 interior solve takes tangent_scales)");
  QuinticParams both = wpilib({1.0, 1.0, 1.0, 1.0});
  both.tangent_scales = {1.0, 1.0, 1.0, 1.0};
  EXPECT_EQ(message_of([&] { QuinticHermiteSpline::through(kPoses, both); }),
            "give tangent_scales or tangent_lengths, not both");
  EXPECT_EQ(message_of([&] { QuinticHermiteSpline::through(kPoses, wpilib({1.0, 1.0})); }),
            "tangent_lengths must be empty or have one entry per waypoint (4), got 2");
  const std::string negative = message_of([&] { QuinticHermiteSpline::through(kPoses, wpilib({1.0, -2.0, 1.0, 1.0})); });
  EXPECT_NE(negative.find("tangent_length"), std::string::npos) << negative;
  EXPECT_NE(negative.find("-2"), std::string::npos) << negative;
}

}  // namespace
