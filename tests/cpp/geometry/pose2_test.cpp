#include "tread/geometry/pose2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tread/geometry/angle.hpp"

using tread::Pose2;
using tread::Twist2;
using tread::Vec2;

namespace {

void expect_pose_near(const Pose2& a, const Pose2& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(tread::angle_difference(a.heading, b.heading), 0.0, tol);
}

// Identity, tiny (1e-9) and seeded random twists: the inputs of the round-trip properties.
std::vector<Twist2> property_twists() {
  std::vector<Twist2> twists{{0, 0, 0}, {1e-9, 0, 0}, {0, 1e-9, 0}, {0, 0, 1e-9},
                             {1e-9, -1e-9, 1e-9}, {1.0, 0.0, 1e-9}, {2.0, 0.5, -1e-7}};
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  std::uniform_real_distribution<double> th(-3.1, 3.1);
  for (int i = 0; i < 2000; ++i) twists.push_back({d(rng), d(rng), th(rng)});
  return twists;
}

}  // namespace

TEST(Pose2, ComposeWithIdentityIsUnchanged) {
  const Pose2 p{1.0, -2.0, 0.7};
  expect_pose_near(p.compose(Pose2{}), p, 1e-15);
  expect_pose_near(Pose2{}.compose(p), p, 1e-15);
}

TEST(Pose2, ComposeMovesInTheFirstPosesFrame) {
  const Pose2 robot{1.0, 2.0, tread::kPi / 2};
  const Pose2 sensor{0.5, 0.0, 0.0};
  expect_pose_near(robot.compose(sensor), Pose2{1.0, 2.5, tread::kPi / 2}, 1e-15);
}

TEST(Pose2, InverseComposesToIdentity) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> d(-5.0, 5.0);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 p = Pose2::make(d(rng), d(rng), d(rng));
    expect_pose_near(p.compose(p.inverse()), Pose2{}, 1e-12);
    expect_pose_near(p.inverse().compose(p), Pose2{}, 1e-12);
  }
}

TEST(Pose2, RelativeToUndoesCompose) {
  const Pose2 base{3.0, -1.0, -2.0};
  const Pose2 local{0.4, 0.2, 1.0};
  expect_pose_near(base.compose(local).relative_to(base), local, 1e-14);
}

TEST(Pose2, TransformPointRoundTrips) {
  const Pose2 p{1.0, 2.0, 0.3};
  const Vec2 local{0.7, -0.2};
  const Vec2 back = p.inverse_transform_point(p.transform_point(local));
  EXPECT_NEAR(back.x, local.x, 1e-15);
  EXPECT_NEAR(back.y, local.y, 1e-15);
}

TEST(Pose2, MakeWrapsHeading) { EXPECT_NEAR(Pose2::make(0, 0, 3 * tread::kPi / 2).heading, -tread::kPi / 2, 1e-15); }

TEST(Se2Exp, StraightTwistMovesForward) {
  expect_pose_near(tread::exp(Twist2{2.0, 0.0, 0.0}), Pose2{2.0, 0.0, 0.0}, 1e-15);
}

TEST(Se2Exp, QuarterCircleLandsOnTheCircle) {
  // Arc of radius 1 turning left through π/2: from (0,0) heading 0 to (1,1) heading π/2.
  expect_pose_near(tread::exp(Twist2{tread::kPi / 2, 0.0, tread::kPi / 2}),
                   Pose2{1.0, 1.0, tread::kPi / 2}, 1e-15);
}

TEST(Se2Exp, BothBranchesMatchAnExtendedPrecisionReference) {
  // Either side of the switch between the series and the closed form, against sinθ/θ and
  // (1-cosθ)/θ evaluated in long double by a long series (closed form for the large angle).
  for (double theta : {1e-12, 1e-8, 0.5e-4, 0.99e-4, 1.01e-4, 1e-3, 0.1}) {
    const Pose2 p = tread::exp(Twist2{1.0, 0.3, theta});
    const long double t = theta;
    long double s = 0.0L;
    long double c = 0.0L;
    if (theta < 0.01) {
      long double term_s = 1.0L;  // (-1)^k t^(2k) / (2k+1)!
      long double term_c = t / 2.0L;  // (-1)^k t^(2k+1) / (2k+2)!
      for (int k = 0; k < 8; ++k) {
        s += term_s;
        c += term_c;
        term_s *= -t * t / ((2.0L * k + 2.0L) * (2.0L * k + 3.0L));
        term_c *= -t * t / ((2.0L * k + 3.0L) * (2.0L * k + 4.0L));
      }
    } else {
      s = std::sin(t) / t;
      c = (1.0L - std::cos(t)) / t;
    }
    EXPECT_NEAR(p.x, static_cast<double>(s * 1.0L - c * 0.3L), 4e-16) << theta;
    EXPECT_NEAR(p.y, static_cast<double>(c * 1.0L + s * 0.3L), 4e-16) << theta;
  }
}

TEST(Se2Exp, TinyRotationIsExactToDoublePrecision) {
  // For θ = 1e-9 the arc ends at (sin θ / θ, (1 - cos θ)/θ) = (1 - θ²/6, θ/2) for unit length.
  const Pose2 p = tread::exp(Twist2{1.0, 0.0, 1e-9});
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  EXPECT_NEAR(p.y, 0.5e-9, 1e-24);
}

TEST(Se2LogExp, RoundTripOverIdentityTinyAndRandomTwists) {
  for (const Twist2& t : property_twists()) {
    const Twist2 back = tread::log(tread::exp(t));
    const double scale = 1.0 + std::abs(t.dx) + std::abs(t.dy);
    ASSERT_NEAR(back.dx, t.dx, 1e-12 * scale) << t.dx << " " << t.dy << " " << t.dtheta;
    ASSERT_NEAR(back.dy, t.dy, 1e-12 * scale);
    ASSERT_NEAR(back.dtheta, t.dtheta, 1e-15);
  }
}

TEST(Se2LogExp, ExpOfLogReturnsThePose) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-4.0, 4.0);
  std::uniform_real_distribution<double> th(-3.1, 3.1);
  for (int i = 0; i < 2000; ++i) {
    const Pose2 start = Pose2::make(d(rng), d(rng), th(rng));
    const Pose2 end = Pose2::make(d(rng), d(rng), th(rng));
    expect_pose_near(start.exp(start.log(end)), end, 1e-11);
  }
}
