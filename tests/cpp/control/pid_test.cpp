#include "tread/control/pid.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "control_test_support.hpp"
#include "tread/geometry/angle.hpp"

using tread::AntiWindup;
using tread::DerivativeOn;
using tread::Pid;
using tread::PidConfig;
using tread::PidGains;
using tread::PidInputs;
using tread::SeriesGains;
using tread::control_testing::message_of;
using tread::control_testing::SaturatingPlant;
using tread::control_testing::step_response;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::nan("");
}  // namespace

// ---- The terms, analytically -------------------------------------------------------------

TEST(Pid, ProportionalTermIsKpTimesError) {
  Pid pid({.kp = 2.5}, {.anti_windup = AntiWindup::none});
  EXPECT_DOUBLE_EQ(pid.update(3.0, 1.0, 0.01), 5.0);
  EXPECT_DOUBLE_EQ(pid.terms().p, 5.0);
  EXPECT_DOUBLE_EQ(pid.terms().error, 2.0);
  EXPECT_FALSE(pid.terms().saturated);
}

TEST(Pid, IntegralTermAccumulatesKiTimesErrorTimesDt) {
  Pid pid({.ki = 4.0}, {.anti_windup = AntiWindup::none});
  pid.update(1.0, 0.0, 0.1);   // e = 1
  pid.update(1.0, 0.5, 0.2);   // e = 0.5
  EXPECT_DOUBLE_EQ(pid.terms().i, 4.0 * (1.0 * 0.1 + 0.5 * 0.2));
  EXPECT_DOUBLE_EQ(pid.terms().output, pid.terms().i);
}

TEST(Pid, DerivativeOnErrorIsKdTimesErrorRate) {
  Pid pid({.kd = 0.5}, {.derivative_on = DerivativeOn::error});
  pid.update(0.0, 0.0, 0.01);
  pid.update(0.0, -0.2, 0.01);  // error rose by 0.2 in 10 ms
  EXPECT_NEAR(pid.terms().d, 0.5 * 0.2 / 0.01, 1e-12);
}

TEST(Pid, DerivativeIsZeroOnTheFirstTick) {
  Pid pid({.kd = 10.0}, {.derivative_on = DerivativeOn::error});
  pid.update(5.0, 0.0, 0.01);
  EXPECT_EQ(pid.terms().d, 0.0);
}

TEST(Pid, FeedforwardIsKfTimesSetpointPlusTheExternalInput) {
  Pid pid({.kf = 0.3});
  EXPECT_DOUBLE_EQ(pid.update(2.0, 2.0, 0.01, PidInputs{.feedforward = 0.5}), 0.3 * 2.0 + 0.5);
  EXPECT_DOUBLE_EQ(pid.terms().f, 1.1);
}

TEST(Pid, OutputIsTheSumOfTheTermsWhenNotSaturated) {
  Pid pid({.kp = 1.0, .ki = 0.5, .kd = 0.1, .kf = 0.2}, {.output_min = -100, .output_max = 100});
  for (int k = 0; k < 20; ++k) pid.update(1.0, 0.05 * k, 0.01);
  const auto& t = pid.terms();
  EXPECT_FALSE(t.saturated);
  EXPECT_NEAR(t.output, t.p + t.i + t.d + t.f, 1e-12);
}

// ---- Derivative kick and filter ----------------------------------------------------------

TEST(Pid, DerivativeOnMeasurementGivesNoKickOnASetpointStep) {
  const PidGains gains{.kp = 1.0, .kd = 0.5};
  Pid on_measurement(gains, {.derivative_on = DerivativeOn::measurement});
  Pid on_error(gains, {.derivative_on = DerivativeOn::error});
  for (int k = 0; k < 5; ++k) {  // at rest at the setpoint
    on_measurement.update(0.0, 0.0, 0.01);
    on_error.update(0.0, 0.0, 0.01);
  }
  on_measurement.update(1.0, 0.0, 0.01);  // setpoint step, plant not moved yet
  on_error.update(1.0, 0.0, 0.01);
  EXPECT_EQ(on_measurement.terms().d, 0.0);
  EXPECT_DOUBLE_EQ(on_error.terms().d, 0.5 * 1.0 / 0.01);  // a 50x kick over the P term
  EXPECT_DOUBLE_EQ(on_measurement.terms().p, on_error.terms().p);
}

TEST(Pid, DerivativeOnMeasurementOpposesMeasurementMotion) {
  Pid pid({.kd = 2.0});
  pid.update(0.0, 0.0, 0.1);
  pid.update(0.0, 0.1, 0.1);  // measurement rising at 1 /s
  EXPECT_NEAR(pid.terms().d, -2.0, 1e-12);
}

TEST(Pid, SetpointWeightOnDerivativeScalesTheKick) {
  Pid pid({.kd = 0.5}, {.derivative_on = DerivativeOn::error, .setpoint_weight_d = 0.25});
  pid.update(0.0, 0.0, 0.01);
  pid.update(1.0, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(pid.terms().d, 0.25 * 0.5 * 1.0 / 0.01);
}

TEST(Pid, SetpointWeightOnProportionalActsOnBTimesSetpointMinusMeasurement) {
  Pid pid({.kp = 2.0}, {.setpoint_weight_p = 0.5});
  pid.update(4.0, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(pid.terms().p, 2.0 * (0.5 * 4.0 - 1.0));
  EXPECT_DOUBLE_EQ(pid.terms().error, 3.0);  // the integral still sees the full error
}

TEST(Pid, DerivativeFilterFollowsTheFirstOrderLowPass) {
  const double tf = 0.05;
  const double dt = 0.01;
  Pid pid({.kd = 1.0}, {.derivative_on = DerivativeOn::error, .derivative_filter_time = tf});
  pid.update(0.0, 0.0, dt);
  pid.update(1.0, 0.0, dt);  // error step of 1
  const double first = 1.0 / (tf + dt);  // kd * delta / (Tf + dt)
  EXPECT_NEAR(pid.terms().d, first, 1e-12);
  pid.update(1.0, 0.0, dt);  // no change: the term decays by Tf / (Tf + dt)
  EXPECT_NEAR(pid.terms().d, first * tf / (tf + dt), 1e-12);
  // The unfiltered kick would be 1 / dt = 100; the filter caps it near kd / Tf = 20.
  EXPECT_LT(first, 1.0 / tf);
}

TEST(Pid, DerivativeFilterNIsTdOverN) {
  const PidGains gains{.kp = 2.0, .kd = 0.2};  // Td = 0.1 s
  Pid with_n(gains, {.derivative_on = DerivativeOn::error, .derivative_filter_n = 10.0});
  Pid with_time(gains, {.derivative_on = DerivativeOn::error, .derivative_filter_time = 0.01});
  for (double r : {0.0, 1.0, 1.0, 0.5, 0.7}) {
    EXPECT_DOUBLE_EQ(with_n.update(r, 0.0, 0.01), with_time.update(r, 0.0, 0.01));
  }
}

// ---- Series and parallel forms -----------------------------------------------------------

TEST(PidGains, SeriesConvertsToParallel) {
  const PidGains g = tread::to_parallel(SeriesGains{.k = 2.0, .ti = 0.5, .td = 0.1, .kf = 0.3});
  EXPECT_DOUBLE_EQ(g.kp, 2.0);
  EXPECT_DOUBLE_EQ(g.ki, 4.0);
  EXPECT_DOUBLE_EQ(g.kd, 0.2);
  EXPECT_DOUBLE_EQ(g.kf, 0.3);
}

TEST(PidGains, InfiniteIntegralTimeMeansNoIntegral) {
  EXPECT_EQ(tread::to_parallel(SeriesGains{.k = 2.0}).ki, 0.0);
  EXPECT_EQ(tread::to_series(PidGains{.kp = 2.0}).ti, kInf);
}

TEST(PidGains, ParallelToSeriesRoundTrips) {
  const PidGains g{.kp = 1.5, .ki = 0.75, .kd = 0.3, .kf = 0.1};
  const SeriesGains s = tread::to_series(g);
  EXPECT_DOUBLE_EQ(s.ti, 2.0);
  EXPECT_DOUBLE_EQ(s.td, 0.2);
  const PidGains back = tread::to_parallel(s);
  EXPECT_DOUBLE_EQ(back.kp, g.kp);
  EXPECT_DOUBLE_EQ(back.ki, g.ki);
  EXPECT_DOUBLE_EQ(back.kd, g.kd);
  EXPECT_DOUBLE_EQ(back.kf, g.kf);
}

TEST(PidGains, SeriesAndParallelFormsGiveIdenticalOutputsOnTheSameInputs) {
  const SeriesGains series{.k = 1.6, .ti = 0.8, .td = 0.05, .kf = 0.2};
  const PidConfig config{.output_min = -2.0, .output_max = 2.0,
                         .anti_windup = AntiWindup::back_calculation,
                         .derivative_filter_time = 0.02};
  Pid from_series = Pid::series(series, config);
  Pid from_parallel(tread::to_parallel(series), config);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  std::uniform_real_distribution<double> period(0.005, 0.02);
  for (int k = 0; k < 2000; ++k) {
    const double r = value(rng);
    const double y = value(rng);
    const double dt = period(rng);
    ASSERT_EQ(from_series.update(r, y, dt), from_parallel.update(r, y, dt)) << "tick " << k;
  }
}

TEST(PidGains, SeriesFormNeedsProportionalGainForIOrD) {
  EXPECT_EQ(message_of([] { tread::to_series(PidGains{.ki = 1.0}); }),
            "kp must be > 0 to express ki or kd in series form, got 0");
}

// ---- Output limits and anti-windup on a saturating plant --------------------------------

namespace {
// A PI loop that saturates for a long time on a step: the plant needs u = 1 at the setpoint and
// the actuator tops out at 1.2, so the rise runs on the limit and a naive integral winds up.
const PidGains kWindupGains{.kp = 2.0, .ki = 3.0};
const SaturatingPlant kPlant{.gain = 1.0, .time_constant = 1.0, .max_input = 1.2};

tread::control_testing::StepResponse run_mode(AntiWindup mode) {
  Pid pid(kWindupGains, {.output_min = -1.2, .output_max = 1.2, .anti_windup = mode});
  return step_response(pid, kPlant, 1.0, 0.01, 2000);
}
}  // namespace

TEST(PidAntiWindup, WithoutProtectionTheIntegralWindsUpAndOvershoots) {
  const auto none = run_mode(AntiWindup::none);
  EXPECT_GT(none.overshoot, 0.10);
  RecordProperty("overshoot_none", std::to_string(none.overshoot));
}

TEST(PidAntiWindup, ClampingCutsOvershootAndSettlingTime) {
  const auto none = run_mode(AntiWindup::none);
  const auto clamping = run_mode(AntiWindup::clamping);
  EXPECT_LT(clamping.overshoot, none.overshoot / 5.0);
  EXPECT_LT(clamping.settling_time, none.settling_time * 0.6);
}

TEST(PidAntiWindup, BackCalculationCutsOvershootAndSettlingTime) {
  const auto none = run_mode(AntiWindup::none);
  const auto back = run_mode(AntiWindup::back_calculation);
  EXPECT_LT(back.overshoot, none.overshoot / 3.0);
  EXPECT_LT(back.settling_time, none.settling_time * 0.7);
}

TEST(PidAntiWindup, UnwindCannotHoldTheBiasASaturatingPlantNeeds) {
  // At the setpoint this plant needs u = 1, which only the integral supplies; unwind drops it at
  // every zero crossing, so the loop hunts and settles later than with clamping.
  const auto clamping = run_mode(AntiWindup::clamping);
  const auto unwind = run_mode(AntiWindup::unwind);
  EXPECT_GT(unwind.settling_time, 2.0 * clamping.settling_time);
}

TEST(PidAntiWindup, UnwindSettlesAPointToPointMoveFastest) {
  // The seed's use: driving to a distance, where no bias is needed at the end of the move.
  const tread::control_testing::IntegratingPlant plant{.lag = 0.2, .max_input = 1.0};
  auto run = [&](AntiWindup mode) {
    Pid pid({.kp = 2.0, .ki = 1.0}, {.output_min = -1.0, .output_max = 1.0, .anti_windup = mode,
                                     .unwind_tolerance = 0.005});
    return step_response(pid, plant, 1.0, 0.01, 2000);
  };
  const auto none = run(AntiWindup::none);
  const auto clamping = run(AntiWindup::clamping);
  const auto back = run(AntiWindup::back_calculation);
  const auto unwind = run(AntiWindup::unwind);
  EXPECT_LT(unwind.overshoot, clamping.overshoot);
  EXPECT_LT(clamping.overshoot, none.overshoot);
  EXPECT_LT(back.overshoot, none.overshoot);
  EXPECT_LT(unwind.settling_time, 0.6 * clamping.settling_time);
}

TEST(PidAntiWindup, OutputStaysWithinLimits) {
  for (auto mode : {AntiWindup::none, AntiWindup::clamping, AntiWindup::back_calculation,
                    AntiWindup::unwind}) {
    Pid pid({.kp = 5.0, .ki = 5.0, .kd = 0.5}, {.output_min = -1.0, .output_max = 0.5,
                                               .anti_windup = mode});
    SaturatingPlant plant = kPlant;
    for (int k = 0; k < 500; ++k) {
      const double u = pid.update(k < 250 ? 3.0 : -3.0, plant.y, 0.01);
      ASSERT_GE(u, -1.0);
      ASSERT_LE(u, 0.5);
      plant.step(u, 0.01);
    }
    EXPECT_TRUE(pid.terms().saturated);
  }
}

TEST(PidAntiWindup, ClampingStopsIntegratingIntoTheLimit) {
  Pid pid({.kp = 1.0, .ki = 1.0}, {.output_min = -1.0, .output_max = 1.0,
                                   .anti_windup = AntiWindup::clamping});
  for (int k = 0; k < 100; ++k) pid.update(5.0, 0.0, 0.01);  // P alone saturates
  EXPECT_EQ(pid.terms().i, 0.0);
  EXPECT_TRUE(pid.terms().saturated);
}

TEST(PidAntiWindup, ClampingStillIntegratesOutOfTheLimit) {
  // The feedforward holds the output on the upper limit while the error is negative: integrating
  // that error lowers the output, so clamping must let it through.
  Pid pid({.kp = 1.0, .ki = 1.0, .kf = 5.0}, {.output_min = -1.0, .output_max = 1.0,
                                              .anti_windup = AntiWindup::clamping});
  pid.update(1.0, 1.2, 0.1);
  EXPECT_TRUE(pid.terms().saturated);
  EXPECT_NEAR(pid.terms().i, -0.02, 1e-12);
}

TEST(PidAntiWindup, ClampingHoldsTheIntegralWhileTheErrorPushesIntoTheLimit) {
  Pid pid({.kp = 1.0, .ki = 1.0}, {.output_min = -1.0, .output_max = 1.0,
                                   .anti_windup = AntiWindup::clamping});
  for (int k = 0; k < 50; ++k) pid.update(0.5, 0.0, 0.01);  // not saturated: I grows
  const double before = pid.terms().i;
  ASSERT_NEAR(before, 0.25, 1e-12);
  pid.update(-5.0, 0.0, 0.01);  // saturated low by a negative error: I is held
  EXPECT_EQ(pid.terms().i, before);
}

TEST(PidAntiWindup, BackCalculationPullsTheIntegralToTheLimit) {
  // Tt far below dt (1e-6 s, the smallest accepted): one tick moves the integral exactly so
  // that u equals the limit.
  Pid pid({.kp = 1.0, .ki = 1.0}, {.output_min = -1.0, .output_max = 1.0,
                                   .anti_windup = AntiWindup::back_calculation,
                                   .tracking_time = 1e-6});
  pid.update(3.0, 0.0, 0.01);
  const auto& t = pid.terms();
  EXPECT_DOUBLE_EQ(t.output, 1.0);
  EXPECT_NEAR(t.p + t.i + t.d + t.f, 1.0, 1e-12);  // I = 1 - 3 = -2
}

TEST(PidAntiWindup, BackCalculationDefaultTrackingTimeIsSqrtTiTd) {
  // Ti = kp/ki = 2 s, Td = kd/kp = 0.5 s: Tt = 1 s. One saturated tick of dt = 0.1 s moves the
  // integral by ki*e*dt + (dt/Tt)(u_sat - u).
  const PidGains gains{.kp = 1.0, .ki = 0.5, .kd = 0.5};
  Pid by_default(gains, {.output_min = -1.0, .output_max = 1.0,
                         .anti_windup = AntiWindup::back_calculation});
  Pid explicit_tt(gains, {.output_min = -1.0, .output_max = 1.0,
                          .anti_windup = AntiWindup::back_calculation, .tracking_time = 1.0});
  by_default.update(4.0, 0.0, 0.1);
  explicit_tt.update(4.0, 0.0, 0.1);
  const double ki_term = 0.5 * 4.0 * 0.1;
  const double unlimited = 4.0 + ki_term;  // P + I, D = 0 on the first tick
  EXPECT_NEAR(by_default.terms().i, ki_term + 0.1 * (1.0 - unlimited), 1e-12);
  EXPECT_DOUBLE_EQ(by_default.terms().i, explicit_tt.terms().i);
}

TEST(PidAntiWindup, BackCalculationDefaultTrackingTimeIsTiWithoutDerivative) {
  const PidGains gains{.kp = 1.0, .ki = 0.5};  // Ti = 2 s
  Pid by_default(gains, {.output_min = -1.0, .output_max = 1.0,
                         .anti_windup = AntiWindup::back_calculation});
  Pid explicit_tt(gains, {.output_min = -1.0, .output_max = 1.0,
                          .anti_windup = AntiWindup::back_calculation, .tracking_time = 2.0});
  for (int k = 0; k < 10; ++k) {
    EXPECT_DOUBLE_EQ(by_default.update(4.0, 0.1 * k, 0.1), explicit_tt.update(4.0, 0.1 * k, 0.1));
  }
  EXPECT_DOUBLE_EQ(by_default.terms().i, explicit_tt.terms().i);
}

TEST(PidAntiWindup, UnwindResetsTheIntegralWhenTheErrorChangesSign) {
  Pid pid({.ki = 1.0}, {.anti_windup = AntiWindup::unwind});
  for (int k = 0; k < 10; ++k) pid.update(1.0, 0.0, 0.1);
  ASSERT_NEAR(pid.terms().i, 1.0, 1e-12);
  pid.update(1.0, 1.5, 0.1);  // error -0.5: the old integral is dropped, then -0.05 added
  EXPECT_NEAR(pid.terms().i, -0.05, 1e-12);
}

TEST(PidAntiWindup, UnwindResetsTheIntegralWithinTolerance) {
  Pid pid({.ki = 1.0}, {.anti_windup = AntiWindup::unwind, .unwind_tolerance = 0.25});
  for (int k = 0; k < 10; ++k) pid.update(1.0, 0.0, 0.1);
  pid.update(1.0, 0.75, 0.1);  // |e| = 0.25: at the tolerance, reset (inclusive)
  EXPECT_NEAR(pid.terms().i, 0.25 * 0.1, 1e-12);
  pid.update(1.0, 0.5, 0.1);  // |e| = 0.5 > tolerance: integrates on
  EXPECT_NEAR(pid.terms().i, 0.25 * 0.1 + 0.5 * 0.1, 1e-12);
}

TEST(PidAntiWindup, UnwindAlsoIntegratesConditionally) {
  Pid pid({.kp = 1.0, .ki = 1.0}, {.output_min = -1.0, .output_max = 1.0,
                                   .anti_windup = AntiWindup::unwind});
  for (int k = 0; k < 100; ++k) pid.update(5.0, 0.0, 0.01);
  EXPECT_EQ(pid.terms().i, 0.0);
}

TEST(PidAntiWindup, IntegralZoneResetsAndHoldsTheIntegralOutside) {
  for (auto mode : {AntiWindup::none, AntiWindup::clamping, AntiWindup::back_calculation,
                    AntiWindup::unwind}) {
    Pid pid({.ki = 1.0}, {.anti_windup = mode, .integral_zone = 0.5});
    for (int k = 0; k < 10; ++k) pid.update(0.4, 0.0, 0.1);
    ASSERT_NEAR(pid.terms().i, 0.4, 1e-12);
    pid.update(0.6, 0.0, 0.1);  // outside the zone
    EXPECT_EQ(pid.terms().i, 0.0);
    pid.update(0.5, 0.0, 0.1);  // at the zone's edge: integrates again
    EXPECT_NEAR(pid.terms().i, 0.05, 1e-12);
  }
}

TEST(PidAntiWindup, MaxIntegralCapsTheIntegralTerm) {
  Pid pid({.ki = 1.0}, {.anti_windup = AntiWindup::none, .max_integral = 0.3});
  for (int k = 0; k < 100; ++k) pid.update(1.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.terms().i, 0.3);
  for (int k = 0; k < 100; ++k) pid.update(-1.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.terms().i, -0.3);
}

TEST(Pid, OutputLimitsAreRespectedAndReported) {
  Pid pid({.kp = 10.0}, {.output_min = -2.0, .output_max = 3.0});
  EXPECT_EQ(pid.update(1.0, 0.0, 0.01), 3.0);
  EXPECT_TRUE(pid.terms().saturated);
  EXPECT_EQ(pid.update(-1.0, 0.0, 0.01), -2.0);
  EXPECT_EQ(pid.update(0.1, 0.0, 0.01), 1.0);
  EXPECT_FALSE(pid.terms().saturated);
}

// ---- Continuous input, slew, reset, faults -----------------------------------------------

TEST(Pid, ContinuousInputWrapsTheError) {
  Pid pid({.kp = 1.0}, {.continuous_period = 2 * tread::kPi});
  pid.update(tread::kPi - 0.1, -tread::kPi + 0.1, 0.01);
  EXPECT_NEAR(pid.terms().error, -0.2, 1e-12);  // the short way round, not 2π - 0.2
}

TEST(Pid, ContinuousInputWrapsToAConfiguredPeriod) {
  Pid pid({.kp = 1.0}, {.continuous_period = 360.0});  // degrees
  pid.update(350.0, 10.0, 0.01);
  EXPECT_DOUBLE_EQ(pid.terms().error, -20.0);
  pid.update(180.0, 0.0, 0.01);  // half a period wraps to +period/2
  EXPECT_DOUBLE_EQ(pid.terms().error, 180.0);
}

TEST(Pid, ContinuousDerivativeDoesNotSpikeAcrossTheWrap) {
  Pid pid({.kd = 1.0}, {.continuous_period = 2 * tread::kPi});
  pid.update(0.0, tread::kPi - 0.01, 0.01);
  pid.update(0.0, -tread::kPi + 0.01, 0.01);  // moved 0.02 rad through ±π
  EXPECT_NEAR(pid.terms().d, -0.02 / 0.01, 1e-9);
}

TEST(Pid, SlewLimitBoundsTheOutputChangePerTick) {
  Pid pid({.kp = 10.0}, {.output_min = -12.0, .output_max = 12.0, .max_output_rate = 50.0});
  double previous = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double u = pid.update(k < 50 ? 5.0 : -5.0, 0.0, 0.01);
    ASSERT_LE(std::abs(u - previous), 50.0 * 0.01 + 1e-12);
    previous = u;
  }
  EXPECT_EQ(previous, -12.0);  // it gets there, slowly
}

TEST(Pid, ResetForgetsEverything) {
  Pid pid({.kp = 1.0, .ki = 1.0, .kd = 1.0});
  for (int k = 0; k < 10; ++k) pid.update(1.0, 0.1 * k, 0.01);
  pid.reset();
  EXPECT_EQ(pid.terms(), tread::PidTerms{});
  Pid fresh({.kp = 1.0, .ki = 1.0, .kd = 1.0});
  EXPECT_EQ(pid.update(2.0, 0.5, 0.01), fresh.update(2.0, 0.5, 0.01));
}

TEST(Pid, ResetStartsFromTheLimitedZeroWhenZeroIsOutsideTheLimits) {
  Pid pid({.kp = 1.0}, {.output_min = 1.0, .output_max = 2.0});
  EXPECT_EQ(pid.terms().output, 1.0);
  EXPECT_EQ(pid.update(kNan, 0.0, 0.01), 1.0);
}

TEST(Pid, NonFiniteInputOrBadDtHoldsTheLastOutputAndSetsFault) {
  Pid pid({.kp = 1.0, .ki = 1.0});
  const double good = pid.update(1.0, 0.0, 0.01);
  const double i_before = pid.terms().i;
  for (auto [r, y, dt] : std::vector<std::array<double, 3>>{
           {kNan, 0.0, 0.01}, {1.0, kNan, 0.01}, {1.0, 0.0, kNan}, {kInf, 0.0, 0.01},
           {1.0, -kInf, 0.01}, {1.0, 0.0, 0.0}, {1.0, 0.0, -0.01}, {1.0, 0.0, kInf}}) {
    EXPECT_EQ(pid.update(r, y, dt), good);
    EXPECT_TRUE(pid.terms().fault);
    EXPECT_EQ(pid.terms().i, i_before);
  }
  EXPECT_EQ(pid.update(1.0, 0.0, 0.01, PidInputs{.feedforward = kNan}), good);
  EXPECT_TRUE(pid.terms().fault);
  pid.update(1.0, 0.0, 0.01);
  EXPECT_FALSE(pid.terms().fault);
}

TEST(Pid, OverflowingFiniteInputHoldsInsteadOfReturningInfinity) {
  Pid pid({.kp = 1e6});  // the largest accepted gain: 1e6 x 2e304 overflows
  EXPECT_EQ(pid.update(1e304, -1e304, 0.01), 0.0);
  EXPECT_TRUE(pid.terms().fault);
}

TEST(Pid, NeverReturnsNanOnARandomSweep) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto pick = [&](double scale) {
    const double u = unit(rng);
    if (u < 0.02) return kNan;
    if (u < 0.04) return kInf;
    return scale * (2.0 * unit(rng) - 1.0);
  };
  for (auto mode : {AntiWindup::none, AntiWindup::clamping, AntiWindup::back_calculation,
                    AntiWindup::unwind}) {
    Pid pid({.kp = 3.0, .ki = 2.0, .kd = 0.2, .kf = 0.1},
            {.output_min = -12.0, .output_max = 12.0, .anti_windup = mode,
             .derivative_filter_time = 0.01, .max_output_rate = 1000.0});
    for (int k = 0; k < 5000; ++k) {
      const double u = pid.update(pick(1e6), pick(1e6), pick(0.05));
      ASSERT_TRUE(std::isfinite(u));
      ASSERT_LE(std::abs(u), 12.0);
    }
  }
}

TEST(Pid, UpdateAllocatesNothing) {
  Pid pid(tread::GainSchedule({{0.0, {.kp = 1.0, .ki = 0.5}}, {2.0, {.kp = 2.0, .kd = 0.1}}}),
          {.output_min = -12.0, .output_max = 12.0, .anti_windup = AntiWindup::back_calculation,
           .derivative_filter_n = 10.0, .max_output_rate = 100.0});
  tread::testing::AllocationCounter counter;
  double sum = 0.0;
  for (int k = 0; k < 1000; ++k) {
    sum += pid.update(1.0, 0.001 * k, 0.01, PidInputs{.feedforward = 0.1,
                                                      .scheduling_variable = 0.002 * k});
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

// ---- Gain scheduling ---------------------------------------------------------------------

TEST(Pid, ScheduledGainsFollowTheSchedulingVariable) {
  Pid pid(tread::GainSchedule({{0.0, {.kp = 1.0}}, {2.0, {.kp = 3.0}}}));
  pid.update(1.0, 0.0, 0.01, PidInputs{.scheduling_variable = 1.0});
  EXPECT_DOUBLE_EQ(pid.terms().p, 2.0);
  pid.update(1.0, 0.0, 0.01, PidInputs{.scheduling_variable = 10.0});
  EXPECT_DOUBLE_EQ(pid.terms().p, 3.0);
  pid.update(1.0, 0.0, 0.01);  // no variable: keep the last gains
  EXPECT_DOUBLE_EQ(pid.terms().p, 3.0);
  EXPECT_DOUBLE_EQ(pid.gains().kp, 3.0);
  EXPECT_EQ(pid.update(1.0, 0.0, 0.01, PidInputs{.scheduling_variable = kNan}), 3.0);
  EXPECT_TRUE(pid.terms().fault);
}

TEST(Pid, ScheduledIntegralGainChangeDoesNotBumpTheOutput) {
  Pid pid(tread::GainSchedule({{0.0, {.ki = 1.0}}, {1.0, {.ki = 10.0}}}),
          {.anti_windup = AntiWindup::none});
  for (int k = 0; k < 10; ++k) pid.update(1.0, 0.0, 0.1, PidInputs{.scheduling_variable = 0.0});
  const double before = pid.terms().output;
  pid.update(1.0, 1.0, 0.1, PidInputs{.scheduling_variable = 1.0});  // e = 0, ki x10
  EXPECT_DOUBLE_EQ(pid.terms().output, before);
}

// ---- Construction errors, one per message ------------------------------------------------

TEST(PidConfig, RejectsEachInvalidSettingWithItsMessage) {
  auto make = [](PidGains g, PidConfig c) { return [g, c] { Pid pid(g, c); }; };
  const std::vector<std::pair<std::function<void()>, std::string>> cases = {
      {make({.kp = -1.0}, {}), "kp must be finite and in [0, 1e+06], got -1"},
      {make({.ki = kNan}, {}), "ki must be finite and in [0, 1e+06], got nan"},
      {make({.kd = kInf}, {}), "kd must be finite and in [0, 1e+06], got inf"},
      {make({.kf = -0.5}, {}), "kf must be finite and in [0, 1e+06], got -0.5"},
      {make({}, {.output_min = 1.0, .output_max = -1.0}),
       "output_max must be > output_min (1), got -1"},
      {make({}, {.output_min = 1.0, .output_max = 1.0}),
       "output_max must be > output_min (1), got 1"},
      {make({}, {.output_min = kNan}), "output_min must be in [-1e+06, 1e+06] or -inf (no limit), got nan"},
      {make({}, {.output_min = kInf}), "output_min must be in [-1e+06, 1e+06] or -inf (no limit), got inf"},
      {make({}, {.output_max = kNan}), "output_max must be in [-1e+06, 1e+06] or inf (no limit), got nan"},
      {make({}, {.output_max = -kInf}), "output_max must be in [-1e+06, 1e+06] or inf (no limit), got -inf"},
      {make({}, {.anti_windup = static_cast<AntiWindup>(9)}),
       "anti_windup must be a listed AntiWindup mode, got 9"},
      {make({}, {.tracking_time = 0.0}), "tracking_time must be finite and in [1e-06, 1e+06], got 0"},
      {make({}, {.unwind_tolerance = -0.1}), "unwind_tolerance must be finite and in [0, 1e+06], got -0.1"},
      {make({}, {.integral_zone = 0.0}), "integral_zone must be in [1e-06, 1e+06] or inf (none), got 0"},
      {make({}, {.integral_zone = kNan}), "integral_zone must be in [1e-06, 1e+06] or inf (none), got nan"},
      {make({}, {.max_integral = -1.0}), "max_integral must be in [0, 1e+06] or inf (none), got -1"},
      {make({}, {.derivative_on = static_cast<DerivativeOn>(5)}),
       "derivative_on must be a listed DerivativeOn value, got 5"},
      {make({}, {.derivative_filter_time = -0.01}),
       "derivative_filter_time must be finite and in [0, 1e+06], got -0.01"},
      {make({}, {.derivative_filter_n = kNan}), "derivative_filter_n must be in [0.001, 1000] or 0 (unused), got nan"},
      {make({}, {.derivative_filter_time = 0.01, .derivative_filter_n = 10.0}),
       "derivative_filter_n must be 0 when derivative_filter_time is set, got 10"},
      {make({.kd = 0.1}, {.derivative_filter_n = 10.0}),
       "kp must be >= 1e-06 when derivative_filter_n is set and kd > 0, got 0"},
      {make({}, {.setpoint_weight_p = 1.5}), "setpoint_weight_p must be finite and in [0, 1], got 1.5"},
      {make({}, {.setpoint_weight_d = -0.5}),
       "setpoint_weight_d must be finite and in [0, 1], got -0.5"},
      {make({}, {.continuous_period = -1.0}), "continuous_period must be in [1e-06, 1e+06] or 0 (not continuous), got -1"},
      {make({}, {.setpoint_weight_p = 0.5, .continuous_period = 6.0}),
       "setpoint_weight_p must be 1 when continuous_period is set, got 0.5"},
      {make({}, {.derivative_on = DerivativeOn::error, .setpoint_weight_d = 0.5,
                 .continuous_period = 6.0}),
       "setpoint_weight_d must be 1 when continuous_period is set, got 0.5"},
      {make({}, {.max_output_rate = 0.0}), "max_output_rate must be in [1e-06, 1e+06] or inf (no limit), got 0"},
      {[] { Pid pid = Pid::series(SeriesGains{.k = 1.0, .ti = 0.0}); }, "ti must be > 0 (inf for no integral), got 0"},
      {[] { Pid pid = Pid::series(SeriesGains{.k = -1.0}); }, "k must be finite and >= 0, got -1"},
      {[] { Pid pid = Pid::series(SeriesGains{.k = 1.0, .td = kNan}); }, "td must be finite and >= 0, got nan"},
      {[] { Pid pid = Pid::series(SeriesGains{.k = 1.0, .kf = -2.0}); }, "kf must be finite and >= 0, got -2"},
      {[] {
         Pid pid(tread::GainSchedule({{0.0, {.kp = 1.0, .kd = 0.1}}, {1.0, {.kd = 0.1}}}),
                 {.derivative_filter_n = 5.0});
       },
       "schedule[1].kp must be >= 1e-06 when derivative_filter_n is set and kd > 0, got 0"},
  };
  for (const auto& [call, expected] : cases) EXPECT_EQ(message_of(call), expected);
}

TEST(PidConfig, AcceptsTheDocumentedEdgeValues) {
  EXPECT_NO_THROW(Pid({}, {.output_min = -kInf, .output_max = kInf}));
  EXPECT_NO_THROW(Pid::series({.k = 1.0, .ti = kInf}));
  EXPECT_NO_THROW(Pid({.kd = 0.1}, {.derivative_filter_n = 0.0}));
  EXPECT_NO_THROW(Pid({}, {.setpoint_weight_p = 0.0, .setpoint_weight_d = 0.0}));
}
