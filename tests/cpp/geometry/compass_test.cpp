// Compass-degree helpers (LemLib, EZ-Template, the V5 IMU) against tread's headings.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tread/geometry/angle.hpp"
#include "tread/geometry/pose2.hpp"

using tread::compass_deg_to_rad;
using tread::kPi;
using tread::rad_to_compass_deg;

namespace {
/** Shortest signed difference of two compass readings, degrees. */
double compass_gap(double a, double b) { return std::remainder(a - b, 360.0); }
}  // namespace

TEST(CompassHeading, NamedAnglesConvertExactly) {
  EXPECT_EQ(compass_deg_to_rad(0.0), kPi / 2);     // facing +y
  EXPECT_EQ(compass_deg_to_rad(90.0), 0.0);        // facing +x
  EXPECT_EQ(compass_deg_to_rad(180.0), -kPi / 2);  // facing -y
  EXPECT_EQ(compass_deg_to_rad(270.0), kPi);       // facing -x, at the closed end of (-π, π]
  EXPECT_EQ(compass_deg_to_rad(360.0), kPi / 2);
  EXPECT_EQ(compass_deg_to_rad(-90.0), kPi);
  EXPECT_EQ(compass_deg_to_rad(450.0), 0.0);
  EXPECT_EQ(compass_deg_to_rad(-720.0 + 180.0), -kPi / 2);
  EXPECT_DOUBLE_EQ(compass_deg_to_rad(45.0), kPi / 4);
}

TEST(CompassHeading, NamedHeadingsConvertBackExactly) {
  EXPECT_EQ(rad_to_compass_deg(kPi / 2), 0.0);
  EXPECT_EQ(rad_to_compass_deg(0.0), 90.0);
  EXPECT_EQ(rad_to_compass_deg(-kPi / 2), 180.0);
  EXPECT_EQ(rad_to_compass_deg(kPi), 270.0);
  EXPECT_EQ(rad_to_compass_deg(-kPi), 270.0);
  EXPECT_FALSE(std::signbit(rad_to_compass_deg(kPi / 2)));
}

TEST(CompassHeading, PointsTheSameWayAsTheCompassReading) {
  // Oracle: a compass reading c points along (sin c, cos c); a tread heading h along (cos h, sin h).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> compass(-1000.0, 1000.0);
  for (int i = 0; i < 10000; ++i) {
    const double c = compass(rng);
    const double h = compass_deg_to_rad(c);
    ASSERT_GT(h, -kPi);
    ASSERT_LE(h, kPi);
    const double c_rad = c * kPi / 180.0;
    ASSERT_NEAR(std::cos(h), std::sin(c_rad), 1e-12);
    ASSERT_NEAR(std::sin(h), std::cos(c_rad), 1e-12);
  }
}

TEST(CompassHeading, RoundTripsBothWays) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> compass(0.0, 360.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int i = 0; i < 10000; ++i) {
    const double c = compass(rng);
    const double back = rad_to_compass_deg(compass_deg_to_rad(c));
    ASSERT_GE(back, 0.0);
    ASSERT_LT(back, 360.0);
    ASSERT_NEAR(compass_gap(back, c), 0.0, 1e-12);
    const double h = heading(rng);
    ASSERT_NEAR(tread::angle_difference(compass_deg_to_rad(rad_to_compass_deg(h)), h), 0.0, 1e-14);
  }
}

TEST(CompassHeading, NonFiniteGivesNan) {
  EXPECT_TRUE(std::isnan(compass_deg_to_rad(std::nan(""))));
  EXPECT_TRUE(std::isnan(compass_deg_to_rad(INFINITY)));
  EXPECT_TRUE(std::isnan(rad_to_compass_deg(std::nan(""))));
  EXPECT_TRUE(std::isnan(rad_to_compass_deg(-INFINITY)));
}

TEST(CompassPose, ConvertsInchesAndCompassDegrees) {
  const tread::Pose2 start = tread::pose_from_compass(-60.0, -36.0, 90.0);
  EXPECT_DOUBLE_EQ(start.x, -1.524);
  EXPECT_DOUBLE_EQ(start.y, -0.9144);
  EXPECT_EQ(start.heading, 0.0);
  const tread::Pose2 facing_up = tread::pose_from_compass(10.0, 20.0, 0.0);
  EXPECT_EQ(facing_up.heading, kPi / 2);
  const tread::CompassPose back = tread::to_compass_pose(start);
  EXPECT_DOUBLE_EQ(back.x, -60.0);
  EXPECT_DOUBLE_EQ(back.y, -36.0);
  EXPECT_EQ(back.heading, 90.0);
  EXPECT_EQ(tread::to_compass_pose({0.0, 0.0, kPi}).heading, 270.0);
}
