#include "tread/control/exit_conditions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "control_test_support.hpp"

using tread::ErrorExit;
using tread::ExitConditions;
using tread::ExitReason;
using tread::SpeedExit;
using tread::TimeoutExit;
using tread::control_testing::message_of;

TEST(ErrorExit, HoldsAfterTheErrorStaysWithinForTheDuration) {
  ErrorExit exit{0.01, 0.1};
  int ticks = 0;
  while (!exit.update(0.005, 0.01)) ++ticks;
  // Seen within on ticks 0..10, which span 0.1 s; ten 0.01 s steps despite their rounding.
  EXPECT_EQ(ticks, 10);
  EXPECT_NEAR(exit.time_within(), 0.1, 1e-12);
}

TEST(ErrorExit, LeavingTheToleranceRestartsTheClock) {
  ErrorExit exit{0.01, 0.05};
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(exit.update(0.0, 0.01));
  EXPECT_FALSE(exit.update(0.02, 0.01));
  EXPECT_EQ(exit.time_within(), 0.0);
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(exit.update(-0.01, 0.01));  // inclusive tolerance
  EXPECT_TRUE(exit.update(0.0, 0.01));
}

TEST(ErrorExit, ZeroDurationHoldsOnTheFirstTickWithin) {
  ErrorExit exit{0.1, 0.0};
  EXPECT_FALSE(exit.update(0.5, 0.01));
  EXPECT_TRUE(exit.update(0.05, 0.01));
}

TEST(ErrorExit, NanErrorCountsAsOutsideAndBadDtIsIgnored) {
  ErrorExit exit{0.1, 0.02};
  exit.update(0.0, 0.01);
  exit.update(0.0, 0.01);
  EXPECT_FALSE(exit.update(std::nan(""), 0.01));
  EXPECT_EQ(exit.time_within(), 0.0);
  exit.update(0.0, 0.01);
  exit.update(0.0, 0.01);
  EXPECT_FALSE(exit.update(0.0, std::nan("")));  // ignored: still 0.01 s
  EXPECT_FALSE(exit.update(0.0, -1.0));
  EXPECT_TRUE(exit.update(0.0, 0.01));
}

TEST(SpeedExit, HoldsWhenTheRobotHasStoppedForTheDuration) {
  SpeedExit exit{0.02, 0.03};
  EXPECT_FALSE(exit.update(0.5, 0.01));
  EXPECT_FALSE(exit.update(-0.01, 0.01));
  EXPECT_FALSE(exit.update(0.01, 0.01));
  EXPECT_FALSE(exit.update(0.0, 0.01));
  EXPECT_TRUE(exit.update(0.0, 0.01));
  exit.reset();
  EXPECT_EQ(exit.time_below(), 0.0);
}

TEST(TimeoutExit, FiresWhenTheBudgetIsSpent) {
  TimeoutExit exit{1.0};
  int ticks = 0;
  while (!exit.update(0.01)) ++ticks;
  EXPECT_EQ(ticks, 99);  // the 100th tick reaches 1 s
  exit.reset();
  EXPECT_EQ(exit.elapsed(), 0.0);
}

TEST(ExitConditions, ReportsWhichConditionEndedTheMotion) {
  ExitConditions settle{ErrorExit{0.01, 0.02}, SpeedExit{0.01, 0.5}, TimeoutExit{2.0}};
  EXPECT_EQ(settle.update(0.5, 1.0, 0.01), ExitReason::none);
  settle.update(0.0, 1.0, 0.01);
  settle.update(0.0, 1.0, 0.01);
  EXPECT_EQ(settle.update(0.0, 1.0, 0.01), ExitReason::error_within_tolerance);

  ExitConditions stuck{ErrorExit{0.01, 0.02}, SpeedExit{0.01, 0.05}, TimeoutExit{2.0}};
  ExitReason reason = ExitReason::none;
  for (int k = 0; k < 100 && reason == ExitReason::none; ++k) reason = stuck.update(0.3, 0.0, 0.01);
  EXPECT_EQ(reason, ExitReason::speed_below_threshold);

  ExitConditions late{ErrorExit{0.01, 0.02}, std::nullopt, TimeoutExit{0.5}};
  for (int k = 0; k < 100 && !late.done(); ++k) late.update(0.3, 1.0, 0.01);
  EXPECT_EQ(late.reason(), ExitReason::timeout);
  EXPECT_NEAR(late.timeout_exit()->elapsed(), 0.5, 1e-9);
}

TEST(ExitConditions, ReasonLatchesUntilReset) {
  ExitConditions exit{ErrorExit{0.01, 0.0}, std::nullopt, TimeoutExit{1.0}};
  EXPECT_EQ(exit.update(0.0, 0.0, 0.01), ExitReason::error_within_tolerance);
  EXPECT_EQ(exit.update(5.0, 0.0, 0.01), ExitReason::error_within_tolerance);
  exit.reset();
  EXPECT_EQ(exit.update(5.0, 0.0, 0.01), ExitReason::none);
}

TEST(ExitConditions, ErrorWinsWhenSeveralHoldOnTheSameTick) {
  ExitConditions exit{ErrorExit{0.01, 0.0}, SpeedExit{0.01, 0.0}, TimeoutExit{0.01}};
  EXPECT_EQ(exit.update(0.0, 0.0, 0.01), ExitReason::error_within_tolerance);
}

TEST(ExitConditions, UpdateAllocatesNothing) {
  ExitConditions exit{ErrorExit{0.01, 0.1}, SpeedExit{0.01, 0.1}, TimeoutExit{5.0}};
  tread::testing::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) exit.update(0.001 * k, 0.5, 0.01);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(ExitConditions, RejectsBadSettingsWithTheirMessages) {
  EXPECT_EQ(message_of([] { ErrorExit e(-1.0, 0.1); }), "tolerance must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(message_of([] { ErrorExit e(0.1, std::nan("")); }),
            "duration must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(message_of([] { SpeedExit e(-0.5, 0.1); }), "max_speed must be finite and in [0, 1e+06], got -0.5");
  EXPECT_EQ(message_of([] { SpeedExit e(0.5, -0.1); }), "duration must be finite and in [0, 1e+06], got -0.1");
  EXPECT_EQ(message_of([] { TimeoutExit e(0.0); }), "timeout must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(message_of([] { ExitConditions e(std::nullopt, std::nullopt, std::nullopt); }),
            "ExitConditions needs at least one of error, speed or timeout");
}
