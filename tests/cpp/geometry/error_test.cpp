#include "tread/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include "error_message.hpp"

namespace {
using tread::testing::message_of;

}  // namespace

TEST(InvalidArgument, IsAStdInvalidArgument) {
  EXPECT_THROW(tread::require_positive("spacing", 0.0), std::invalid_argument);
}

TEST(InvalidArgument, MessageNamesParameterRuleAndValue) {
  EXPECT_EQ(message_of([] { tread::require_positive("max_velocity", -1.0); }),
            "max_velocity must be finite and > 0, got -1");
  EXPECT_EQ(message_of([] { tread::require_finite("x", std::nan(""), 3); }),
            "x must be finite, got nan (waypoint 3)");
  EXPECT_EQ(message_of([] { tread::require_non_negative("kd", -0.5); }),
            "kd must be finite and >= 0, got -0.5");
  EXPECT_EQ(message_of([] { tread::require_in_range("weight_data", 2.0, 0.0, 1.0); }),
            "weight_data must be finite and in [0, 1], got 2");
}

TEST(InvalidArgument, NanAndInfinityNeverPassPositivityChecks) {
  EXPECT_THROW(tread::require_positive("v", std::nan("")), tread::InvalidArgument);
  EXPECT_THROW(tread::require_positive("v", std::numeric_limits<double>::infinity()),
               tread::InvalidArgument);
  EXPECT_THROW(tread::require_non_negative("v", std::nan("")), tread::InvalidArgument);
  EXPECT_NO_THROW(tread::require_positive("v", 1e-300));
}

TEST(FormatNumber, IsShortestRoundTrip) {
  EXPECT_EQ(tread::format_number(0.1), "0.1");
  EXPECT_EQ(tread::format_number(-std::numeric_limits<double>::infinity()), "-inf");
}
