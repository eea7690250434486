#include "tread/kinematics/differential_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "tread/error.hpp"

using tread::ChassisSpeeds;
using tread::DifferentialKinematics;
using tread::WheelSpeeds;

namespace {
const double kNan = std::nan("");
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string message_of(double track_width) {
  try {
    DifferentialKinematics k(track_width);
  } catch (const tread::InvalidArgument& e) {
    return e.what();
  }
  return "no exception";
}
}  // namespace

TEST(DifferentialKinematics, StraightDrivingGivesEqualWheels) {
  DifferentialKinematics k{0.3};
  EXPECT_EQ(k.to_wheel_speeds(1.5, 0.0), (WheelSpeeds{1.5, 1.5}));
}

TEST(DifferentialKinematics, TurningInPlaceGivesOppositeWheels) {
  DifferentialKinematics k{0.4};
  const WheelSpeeds w = k.to_wheel_speeds(0.0, 2.0);  // CCW: right forward
  EXPECT_DOUBLE_EQ(w.left, -0.4);
  EXPECT_DOUBLE_EQ(w.right, 0.4);
}

TEST(DifferentialKinematics, ArcMatchesTheCircleGeometry) {
  // On a circle of radius R the wheels run on radii R -+ w/2 at the same angular rate.
  DifferentialKinematics k{0.3};
  const double radius = 1.2, omega = 0.8;
  const WheelSpeeds w = k.to_wheel_speeds(radius * omega, omega);
  EXPECT_DOUBLE_EQ(w.left, (radius - 0.15) * omega);
  EXPECT_DOUBLE_EQ(w.right, (radius + 0.15) * omega);
}

TEST(DifferentialKinematics, ChassisAndWheelSpeedsRoundTrip) {
  DifferentialKinematics k{0.35};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-5.0, 5.0);
  for (int i = 0; i < 1000; ++i) {
    const ChassisSpeeds c{value(rng), value(rng)};
    const ChassisSpeeds back = k.to_chassis_speeds(k.to_wheel_speeds(c));
    ASSERT_NEAR(back.v, c.v, 1e-12);
    ASSERT_NEAR(back.omega, c.omega, 1e-12);
  }
  EXPECT_EQ(k.to_chassis_speeds(1.0, 1.7), k.to_chassis_speeds(WheelSpeeds{1.0, 1.7}));
}

TEST(DifferentialKinematics, RejectsBadTrackWidthWithItsMessage) {
  EXPECT_EQ(message_of(0.0), "track_width must be finite and in [0.01, 10], got 0");
  EXPECT_EQ(message_of(-0.3), "track_width must be finite and in [0.01, 10], got -0.3");
  EXPECT_EQ(message_of(kNan), "track_width must be finite and in [0.01, 10], got nan");
  EXPECT_EQ(message_of(kInf), "track_width must be finite and in [0.01, 10], got inf");
}

TEST(Desaturate, LeavesReachableSpeedsAlone) {
  const WheelSpeeds w{0.5, -1.0};
  EXPECT_EQ(DifferentialKinematics::desaturate(w, 1.0), w);
  EXPECT_EQ(DifferentialKinematics::desaturate_angular_priority(w, 1.0), w);
  EXPECT_EQ(DifferentialKinematics::desaturate(w, kInf), w);
}

TEST(Desaturate, ScalesBothWheelsAndKeepsTheCurvature) {
  DifferentialKinematics k{0.3};
  const ChassisSpeeds wanted{2.0, 3.0};
  const WheelSpeeds w = DifferentialKinematics::desaturate(k.to_wheel_speeds(wanted), 1.5);
  EXPECT_EQ(w.right, 1.5);  // the faster wheel lands exactly on the limit
  const ChassisSpeeds got = k.to_chassis_speeds(w);
  EXPECT_NEAR(got.omega / got.v, wanted.omega / wanted.v, 1e-12);
}

TEST(Desaturate, AngularPriorityKeepsTheTurnAndCutsTheForwardSpeed) {
  DifferentialKinematics k{0.4};
  const ChassisSpeeds wanted{2.0, 3.0};  // turn part 0.6 m/s per wheel
  const WheelSpeeds w =
      DifferentialKinematics::desaturate_angular_priority(k.to_wheel_speeds(wanted), 1.5);
  const ChassisSpeeds got = k.to_chassis_speeds(w);
  EXPECT_NEAR(got.omega, 3.0, 1e-12);
  EXPECT_NEAR(got.v, 1.5 - 0.6, 1e-12);
  EXPECT_NEAR(w.right, 1.5, 1e-12);
}

TEST(Desaturate, AngularPriorityCutsTheTurnOnlyWhenItAloneIsTooFast) {
  const WheelSpeeds w = DifferentialKinematics::desaturate_angular_priority({-3.0, 2.0}, 1.0);
  EXPECT_EQ(w, (WheelSpeeds{-1.0, 1.0}));  // a turn in place at full speed
}

TEST(Desaturate, RandomSweepRespectsTheLimit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  std::uniform_real_distribution<double> limit(0.1, 5.0);
  for (int i = 0; i < 2000; ++i) {
    const WheelSpeeds w{value(rng), value(rng)};
    const double max = limit(rng);
    for (const WheelSpeeds& out : {DifferentialKinematics::desaturate(w, max),
                                   DifferentialKinematics::desaturate_angular_priority(w, max)}) {
      ASSERT_LE(std::abs(out.left), max * (1 + 1e-15));
      ASSERT_LE(std::abs(out.right), max * (1 + 1e-15));
    }
    const WheelSpeeds scaled = DifferentialKinematics::desaturate(w, max);
    ASSERT_NEAR(scaled.left * w.right, scaled.right * w.left, 1e-9);  // same ratio
  }
}

TEST(Desaturate, NonFiniteInputGivesStoppedWheels) {
  for (auto f : {&DifferentialKinematics::desaturate,
                 &DifferentialKinematics::desaturate_angular_priority}) {
    EXPECT_EQ(f({kNan, 1.0}, 1.0), WheelSpeeds{});
    EXPECT_EQ(f({1.0, kInf}, 1.0), WheelSpeeds{});
    EXPECT_EQ(f({1.0, 1.0}, kNan), WheelSpeeds{});
    EXPECT_EQ(f({1.0, 1.0}, 0.0), WheelSpeeds{});
    EXPECT_EQ(f({1.0, 1.0}, -1.0), WheelSpeeds{});
  }
}
