#include "tread/geometry/angle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using tread::kPi;
using tread::wrap_angle;

TEST(WrapAngle, KeepsValuesAlreadyInRange) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(1.0), 1.0);
  EXPECT_DOUBLE_EQ(wrap_angle(-1.0), -1.0);
}

TEST(WrapAngle, MapsMinusPiToPlusPi) {
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(3.0 * kPi), kPi);
}

TEST(WrapAngle, WrapsLargeAngles) {
  EXPECT_NEAR(wrap_angle(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(20.0 * kPi + 0.25), 0.25, 1e-12);
}

TEST(WrapAngle, RandomAnglesLandInHalfOpenIntervalAndKeepDirection) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-100.0, 100.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = any(rng);
    const double w = wrap_angle(a);
    ASSERT_GT(w, -kPi);
    ASSERT_LE(w, kPi);
    ASSERT_NEAR(std::cos(w), std::cos(a), 1e-12);
    ASSERT_NEAR(std::sin(w), std::sin(a), 1e-12);
  }
}

TEST(WrapAngle, NanStaysNan) { EXPECT_TRUE(std::isnan(wrap_angle(std::nan("")))); }

TEST(AngleDifference, TakesTheShortWayAround) {
  EXPECT_NEAR(tread::angle_difference(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(tread::angle_difference(-kPi + 0.1, kPi - 0.1), 0.2, 1e-12);
}

TEST(UnitConversions, AreExact) {
  EXPECT_DOUBLE_EQ(tread::in_to_m(1.0), 0.0254);
  EXPECT_DOUBLE_EQ(tread::deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(tread::rad_to_deg(kPi / 2), 90.0);
  EXPECT_DOUBLE_EQ(tread::m_to_in(0.0254), 1.0);
}
