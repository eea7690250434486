#include "tread/control/gain_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "control_test_support.hpp"

using tread::GainSchedule;
using tread::PidGains;
using tread::control_testing::message_of;

TEST(GainSchedule, InterpolatesLinearlyBetweenRows) {
  GainSchedule s({{0.0, {.kp = 4.0, .ki = 1.0, .kd = 0.2, .kf = 0.0}},
                  {2.0, {.kp = 1.5, .ki = 0.0, .kd = 0.1, .kf = 1.0}},
                  {3.0, {.kp = 1.0, .ki = 0.0, .kd = 0.0, .kf = 1.0}}});
  const PidGains g = s.gains_at(1.0);
  EXPECT_DOUBLE_EQ(g.kp, 2.75);
  EXPECT_DOUBLE_EQ(g.ki, 0.5);
  EXPECT_DOUBLE_EQ(g.kd, 0.15);
  EXPECT_DOUBLE_EQ(g.kf, 0.5);
  EXPECT_DOUBLE_EQ(s.gains_at(2.5).kp, 1.25);
}

TEST(GainSchedule, HitsEachRowExactly) {
  GainSchedule s({{-1.0, {.kp = 1.0}}, {0.5, {.kp = 2.0}}, {4.0, {.kp = 7.0}}});
  for (const auto& entry : s.entries()) EXPECT_EQ(s.gains_at(entry.key), entry.gains);
}

TEST(GainSchedule, ClampsAtTheEnds) {
  GainSchedule s({{0.0, {.kp = 4.0}}, {2.0, {.kp = 1.5}}});
  EXPECT_EQ(s.gains_at(-100.0).kp, 4.0);
  EXPECT_EQ(s.gains_at(100.0).kp, 1.5);
  EXPECT_EQ(s.gains_at(std::numeric_limits<double>::infinity()).kp, 1.5);
  EXPECT_EQ(s.gains_at(std::nan("")).kp, 4.0);
}

TEST(GainSchedule, SingleRowIsConstant) {
  GainSchedule s(std::vector<tread::GainScheduleEntry>{{1.0, {.kp = 3.0}}});
  EXPECT_EQ(s.gains_at(-5.0).kp, 3.0);
  EXPECT_EQ(s.gains_at(5.0).kp, 3.0);
}

TEST(GainSchedule, RejectsBadTablesWithTheirMessages) {
  EXPECT_EQ(message_of([] { GainSchedule s({}); }), "schedule size must be >= 1, got 0");
  EXPECT_EQ(message_of([] { GainSchedule s({{0.0, {}}, {2.0, {}}, {1.0, {}}}); }),
            "schedule[2].key must be finite and > 2 (the previous key), got 1");
  EXPECT_EQ(message_of([] { GainSchedule s({{0.0, {}}, {0.0, {}}}); }),
            "schedule[1].key must be finite and > 0 (the previous key), got 0");
  EXPECT_EQ(message_of([] { GainSchedule s(std::vector<tread::GainScheduleEntry>{{std::nan(""), {}}}); }),
            "schedule[0].key must be finite and in [-1e+06, 1e+06], got nan");
  EXPECT_EQ(message_of([] { GainSchedule s({{0.0, {}}, {1.0, {.ki = -1.0}}}); }),
            "schedule[1].ki must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(message_of([] {
              GainSchedule s(std::vector<tread::GainScheduleEntry>{
                  {0.0, {.kf = std::numeric_limits<double>::infinity()}}});
            }),
            "schedule[0].kf must be finite and in [0, 1e+06], got inf");
}
