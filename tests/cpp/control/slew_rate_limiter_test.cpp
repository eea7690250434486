#include "tread/control/slew_rate_limiter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control_test_support.hpp"

using tread::SlewRateLimiter;
using tread::control_testing::message_of;

TEST(SlewRateLimiter, RampsAtTheMaxRateThenHoldsTheTarget) {
  SlewRateLimiter ramp{24.0};
  EXPECT_DOUBLE_EQ(ramp.update(12.0, 0.01), 0.24);
  for (int k = 0; k < 100; ++k) ramp.update(12.0, 0.01);
  EXPECT_EQ(ramp.value(), 12.0);
  EXPECT_DOUBLE_EQ(ramp.update(-12.0, 0.5), 0.0);
}

TEST(SlewRateLimiter, PassesSmallChangesThrough) {
  SlewRateLimiter ramp{10.0, 1.0};
  EXPECT_EQ(ramp.update(1.05, 0.01), 1.05);
}

TEST(SlewRateLimiter, HoldsOnBadInput) {
  SlewRateLimiter ramp{10.0, 1.0};
  EXPECT_EQ(ramp.update(std::nan(""), 0.01), 1.0);
  EXPECT_EQ(ramp.update(5.0, 0.0), 1.0);
  EXPECT_EQ(ramp.update(5.0, std::numeric_limits<double>::infinity()), 1.0);
  ramp.reset(std::nan(""));
  EXPECT_EQ(ramp.value(), 1.0);
  ramp.reset(3.0);
  EXPECT_EQ(ramp.value(), 3.0);
}

TEST(SlewRateLimiter, InfiniteRateDoesNotLimit) {
  SlewRateLimiter ramp{std::numeric_limits<double>::infinity()};
  EXPECT_EQ(ramp.update(100.0, 0.01), 100.0);
}

TEST(SlewRateLimiter, RejectsBadSettingsWithTheirMessages) {
  EXPECT_EQ(message_of([] { SlewRateLimiter r(0.0); }), "max_rate must be in [1e-06, 1e+06] or inf (no limit), got 0");
  EXPECT_EQ(message_of([] { SlewRateLimiter r(std::nan("")); }), "max_rate must be in [1e-06, 1e+06] or inf (no limit), got nan");
  EXPECT_EQ(message_of([] { SlewRateLimiter r(1.0, std::nan("")); }),
            "initial_value must be finite, got nan");
}
