#include "tread/chassis/driver_control.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "allocation_counter.hpp"
#include "error_message.hpp"

using tread::CurveShape;
using tread::DriveCommand;
using tread::DriverControl;
using tread::DriverControlParams;
using tread::DriverInputFault;
using tread::InputCurve;
using tread::testing::message_of;

namespace {
const double kNan = std::nan("");
constexpr double kInf = std::numeric_limits<double>::infinity();

// Oracles, written from the published formulas and not from the code under test.

/** LemLib's ExpoDriveCurve in its own units (joystick counts of 127), from its Desmos formula. */
double lemlib_expo_counts(double input, double deadband, double min_output, double curve) {
  if (std::abs(input) <= deadband) return 0.0;
  const double sign = input > 0 ? 1.0 : -1.0;
  const double g = std::abs(input) - deadband;
  const double g_full = 127.0 - deadband;
  const double i = std::pow(curve, g - 127.0) * g;
  const double i_full = std::pow(curve, g_full - 127.0) * g_full;
  return sign * ((127.0 - min_output) * i / i_full + min_output);
}

/** WPILib's curvature drive inverse kinematics (normalized sides, desaturated by the larger). */
std::pair<double, double> wpilib_curvature(double x, double z, bool turn_in_place) {
  double left = turn_in_place ? x - z : x - std::abs(x) * z;
  double right = turn_in_place ? x + z : x + std::abs(x) * z;
  const double larger = std::max(std::abs(left), std::abs(right));
  if (larger > 1.0) {
    left /= larger;
    right /= larger;
  }
  return {left, right};
}

bool finite_and_bounded(const DriveCommand& c) {
  return std::isfinite(c.left) && std::isfinite(c.right) && std::abs(c.left) <= 1.0 &&
         std::abs(c.right) <= 1.0;
}

DriverControl with_both(const InputCurve& curve) { return DriverControl({.throttle = curve, .turn = curve}); }
}  // namespace

// ---- Curves -----------------------------------------------------------------------------------

TEST(InputCurve, DeadbandGivesZeroInsideAndIsContinuousAtItsEdge) {
  const DriverControl driver = with_both(InputCurve::linear(0.1));
  EXPECT_EQ(driver.shape_throttle(0.0), 0.0);
  EXPECT_EQ(driver.shape_throttle(0.1), 0.0);
  EXPECT_EQ(driver.shape_throttle(-0.1), 0.0);
  // Just past the edge the output is just above 0 (rescaled), not a jump to 0.1.
  EXPECT_NEAR(driver.shape_throttle(0.1 + 1e-9), 1e-9 / 0.9, 1e-15);
  EXPECT_NEAR(driver.shape_throttle(0.55), 0.5, 1e-15);
  EXPECT_NEAR(driver.shape_throttle(-0.55), -0.5, 1e-15);
}

TEST(InputCurve, FullStickGivesFullOutputForEveryShape) {
  for (const InputCurve& curve : {InputCurve::linear(0.2, 0.1), InputCurve::power(3.0, 0.05, 0.2),
                                  InputCurve::exponential(11.0, 0.02, 0.08), InputCurve::lemlib(3, 10, 1.019)}) {
    const DriverControl driver = with_both(curve);
    EXPECT_EQ(driver.shape_throttle(1.0), 1.0);
    EXPECT_EQ(driver.shape_throttle(-1.0), -1.0);
  }
}

TEST(InputCurve, PowerCurveRaisesTheRescaledStick) {
  const DriverControl squared = with_both(InputCurve::power(2.0));
  EXPECT_DOUBLE_EQ(squared.shape_throttle(0.5), 0.25);
  EXPECT_DOUBLE_EQ(squared.shape_throttle(-0.5), -0.25);
  const DriverControl cubed = with_both(InputCurve::power(3.0, 0.2));
  EXPECT_DOUBLE_EQ(cubed.shape_throttle(0.6), 0.125);  // r = 0.5
}

TEST(InputCurve, MinOutputIsTheFirstOutputPastTheDeadband) {
  const DriverControl driver = with_both(InputCurve::linear(0.1, 0.2));
  EXPECT_EQ(driver.shape_throttle(0.1), 0.0);
  EXPECT_NEAR(driver.shape_throttle(0.1 + 1e-12), 0.2, 1e-11);
  EXPECT_NEAR(driver.shape_throttle(-0.55), -(0.2 + 0.8 * 0.5), 1e-15);
}

TEST(InputCurve, LemlibCurveMatchesLemlibAtEveryJoystickCount) {
  // LemLib's documented example numbers, and a steeper and a flat curve.
  for (const auto& [deadband, min_output, gain] :
       {std::tuple{3.0, 10.0, 1.019}, std::tuple{0.0, 0.0, 1.05}, std::tuple{5.0, 0.0, 1.0}}) {
    const DriverControl driver = with_both(InputCurve::lemlib(deadband, min_output, gain));
    for (int counts = -127; counts <= 127; ++counts) {
      const double expected = lemlib_expo_counts(counts, deadband, min_output, gain) / 127.0;
      EXPECT_NEAR(driver.shape_throttle(counts / 127.0), expected, 1e-12) << "counts " << counts;
    }
  }
}

TEST(InputCurve, ExponentialGainOneIsLinear) {
  const DriverControl expo = with_both(InputCurve::exponential(1.0, 0.05));
  const DriverControl line = with_both(InputCurve::linear(0.05));
  for (double u = -1.0; u <= 1.0; u += 0.01) EXPECT_DOUBLE_EQ(expo.shape_throttle(u), line.shape_throttle(u));
}

TEST(InputCurve, RandomCurvesAreOddMonotoneAndBounded) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> fraction(0.0, 0.3);
  std::uniform_real_distribution<double> exponent(1.0, 5.0);
  std::uniform_real_distribution<double> gain(1.0, 200.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double deadband = fraction(rng);
    const double min_output = fraction(rng);
    const InputCurve curves[] = {InputCurve::linear(deadband, min_output),
                                 InputCurve::power(exponent(rng), deadband, min_output),
                                 InputCurve::exponential(gain(rng), deadband, min_output)};
    for (const InputCurve& curve : curves) {
      const DriverControl driver = with_both(curve);
      double previous = 0.0;
      for (int i = 0; i <= 1000; ++i) {
        const double u = i / 1000.0;
        const double out = driver.shape_throttle(u);
        ASSERT_TRUE(std::isfinite(out));
        ASSERT_GE(out, previous) << "u " << u;
        ASSERT_LE(out, 1.0);
        ASSERT_EQ(driver.shape_throttle(-u), -out);
        previous = out;
      }
    }
  }
}

// ---- Drives -------------------------------------------------------------------------------------

TEST(DriverControl, TankDrivesEachSideFromItsStick) {
  const DriverControl driver;
  EXPECT_EQ(driver.tank(0.3, -0.7), (DriveCommand{0.3, -0.7, DriverInputFault::none}));
  const DriverControl squared = with_both(InputCurve::power(2.0));
  EXPECT_EQ(squared.tank(0.5, -1.0), (DriveCommand{0.25, -1.0, DriverInputFault::none}));
}

TEST(DriverControl, ArcadeTurnsCounterClockwiseForAPositiveTurn) {
  const DriverControl driver;
  const DriveCommand left_turn = driver.arcade(0.0, 0.5);
  EXPECT_EQ(left_turn.left, -0.5);
  EXPECT_EQ(left_turn.right, 0.5);
  const DriveCommand arc = driver.arcade(0.4, 0.2);
  EXPECT_DOUBLE_EQ(arc.left, 0.2);
  EXPECT_DOUBLE_EQ(arc.right, 0.6);
}

TEST(DriverControl, ArcadeDesaturationKeepsTheRatioOfTheSides) {
  const DriverControl driver;
  const DriveCommand c = driver.arcade(1.0, 0.5);  // 0.5 and 1.5 before desaturation
  EXPECT_DOUBLE_EQ(c.right, 1.0);
  EXPECT_DOUBLE_EQ(c.left, 1.0 / 3.0);
  const DriveCommand spin = driver.arcade(-1.0, -1.0);  // 0 and -2
  EXPECT_EQ(spin.left, 0.0);
  EXPECT_EQ(spin.right, -1.0);
}

TEST(DriverControl, CurvatureDoesNotTurnInPlaceUnlessQuickTurn) {
  const DriverControl driver;
  EXPECT_EQ(driver.curvature(0.0, 1.0), (DriveCommand{0.0, 0.0, DriverInputFault::none}));
  const DriveCommand quick = driver.curvature(0.0, 1.0, true);
  EXPECT_EQ(quick.left, -1.0);
  EXPECT_EQ(quick.right, 1.0);
}

TEST(DriverControl, CurvatureTurnSetsTheArcWhateverTheThrottle) {
  // With sides l, r the arc's curvature is proportional to (r - l) / (r + l): the same for every
  // throttle at one turn input (until desaturation, which keeps it too).
  const DriverControl driver;
  for (double turn : {-0.9, -0.3, 0.2, 0.7}) {
    const double expected = turn;  // (r - l) / (r + l) = |x| z / x for x > 0
    for (double throttle : {0.1, 0.4, 0.8, 1.0}) {
      const DriveCommand c = driver.curvature(throttle, turn);
      EXPECT_NEAR((c.right - c.left) / (c.right + c.left), expected, 1e-12);
    }
  }
}

TEST(DriverControl, CurvatureMatchesWpilibFormulasOnRandomInputs) {
  const DriverControl driver;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> axis(-1.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    const double x = axis(rng);
    const double z = axis(rng);
    const bool quick = i % 2 == 0;
    const auto [left, right] = wpilib_curvature(x, z, quick);
    const DriveCommand c = driver.curvature(x, z, quick);
    ASSERT_NEAR(c.left, left, 1e-15);
    ASSERT_NEAR(c.right, right, 1e-15);
  }
}

TEST(DriverControl, CurvesApplyBeforeMixing) {
  const DriverControl driver({.throttle = InputCurve::power(2.0), .turn = InputCurve::linear(0.5)});
  const DriveCommand c = driver.arcade(0.5, 0.5);  // throttle 0.25, turn 0 (in the deadband)
  EXPECT_DOUBLE_EQ(c.left, 0.25);
  EXPECT_DOUBLE_EQ(c.right, 0.25);
  EXPECT_DOUBLE_EQ(driver.shape_turn(0.75), 0.5);
}

// ---- Bad input ----------------------------------------------------------------------------------

TEST(DriverControl, NonFiniteInputIsReadAsZeroAndFlagged) {
  const DriverControl driver;
  const DriveCommand c = driver.arcade(kNan, 0.5);
  EXPECT_EQ(c.left, -0.5);
  EXPECT_EQ(c.right, 0.5);
  EXPECT_EQ(c.faults, DriverInputFault::non_finite);
  EXPECT_FALSE(c.ok());
  const DriveCommand t = driver.tank(kInf, -kInf);
  EXPECT_EQ(t, (DriveCommand{0.0, 0.0, DriverInputFault::non_finite}));
}

TEST(DriverControl, OutOfRangeInputIsClampedAndFlagged) {
  const DriverControl driver;
  const DriveCommand c = driver.tank(1.5, -3.0);
  EXPECT_EQ(c, (DriveCommand{1.0, -1.0, DriverInputFault::out_of_range}));
  const DriveCommand both = driver.curvature(kNan, 2.0, true);
  EXPECT_EQ(both.left, -1.0);
  EXPECT_EQ(both.right, 1.0);
  EXPECT_TRUE(tread::has_fault(both.faults, DriverInputFault::non_finite));
  EXPECT_TRUE(tread::has_fault(both.faults, DriverInputFault::out_of_range));
  EXPECT_TRUE(driver.tank(1.0, -1.0).ok());
}

TEST(DriverControl, GarbageInputNeverGivesNanOrMoreThanFull) {
  const double garbage[] = {kNan, kInf, -kInf, 1e308, -1e308, 1.0000001, -1.0, 0.0, -0.0,
                            4.9e-324, 0.5, std::numeric_limits<double>::max()};
  const DriverControl drivers[] = {DriverControl(), with_both(InputCurve::lemlib(3, 10, 1.019)),
                                   with_both(InputCurve::power(4.0, 0.9, 0.99))};
  for (const DriverControl& driver : drivers) {
    for (double a : garbage) {
      for (double b : garbage) {
        ASSERT_TRUE(finite_and_bounded(driver.tank(a, b)));
        ASSERT_TRUE(finite_and_bounded(driver.arcade(a, b)));
        ASSERT_TRUE(finite_and_bounded(driver.curvature(a, b)));
        ASSERT_TRUE(finite_and_bounded(driver.curvature(a, b, true)));
      }
    }
  }
}

TEST(DriverControl, CallsAllocateNothing) {
  const DriverControl driver = with_both(InputCurve::lemlib(3, 10, 1.019));
  double sum = 0.0;
  tread::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    const double u = i / 50.0 - 1.0;
    sum += driver.tank(u, -u).left + driver.arcade(u, 0.3).right + driver.curvature(u, 0.4, i % 2).left;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

// ---- Configuration errors -----------------------------------------------------------------------

TEST(DriverControl, RejectsBadCurvesNamingTheField) {
  auto make = [](DriverControlParams params) { return [params] { DriverControl driver(params); }; };
  EXPECT_EQ(message_of(make({.throttle = InputCurve::linear(1.0)})),
            "throttle.deadband must be finite and in [0, 1), got 1");
  EXPECT_EQ(message_of(make({.throttle = InputCurve::linear(-0.1)})),
            "throttle.deadband must be finite and in [0, 1), got -0.1");
  EXPECT_EQ(message_of(make({.turn = InputCurve::linear(0.0, kNan)})),
            "turn.min_output must be finite and in [0, 1), got nan");
  EXPECT_EQ(message_of(make({.turn = InputCurve::power(0.5)})),
            "turn.exponent must be finite and >= 1, got 0.5");
  EXPECT_EQ(message_of(make({.throttle = InputCurve::exponential(kInf)})),
            "throttle.gain must be finite and >= 1, got inf");
  InputCurve unknown;
  unknown.shape = static_cast<CurveShape>(9);
  EXPECT_EQ(message_of(make({.turn = unknown})), "turn.shape must be linear, power or exponential, got 9");
}

TEST(InputCurve, LemlibRejectsBadNumbersNamingLemlibsParameter) {
  EXPECT_EQ(message_of([] { (void)InputCurve::lemlib(127, 0, 1.0); }),
            "deadband must be finite and in [0, 127) (joystick counts), got 127");
  EXPECT_EQ(message_of([] { (void)InputCurve::lemlib(0, -1, 1.0); }),
            "min_output must be finite and in [0, 127) (joystick counts), got -1");
  EXPECT_EQ(message_of([] { (void)InputCurve::lemlib(0, 0, 0.99); }),
            "curve must be finite and >= 1 (with curve^127 finite), got 0.99");
  EXPECT_EQ(message_of([] { (void)InputCurve::lemlib(0, 0, 1e10); }),
            "curve must be finite and >= 1 (with curve^127 finite), got 1e+10");
}
