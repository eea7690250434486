// The physical ranges of Pid's own options, the odometry configurations and the exit conditions
// (docs/reliability.md): one test per new message, and a seeded property per object that finite
// values drawn from the whole accepted ranges never give a non-finite tick output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "control_test_support.hpp"
#include "tread/control/exit_conditions.hpp"
#include "tread/control/gain_schedule.hpp"
#include "tread/control/pid.hpp"
#include "tread/control/slew_rate_limiter.hpp"
#include "tread/odometry/encoder_odometry.hpp"
#include "tread/odometry/tracking_wheel_odometry.hpp"
#include "tread/ranges.hpp"
#include "tread/tick.hpp"

namespace tread {
namespace {

using control_testing::message_of;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kDenormal = 5e-324;

// ---- Messages ----------------------------------------------------------------------------------

std::string pid_message(const PidConfig& config, const PidGains& gains = {.kp = 1.0}) {
  return message_of([&] { Pid pid(gains, config); });
}

TEST(RangeGapsPid, OutputLimitsHaveAPhysicalRange) {
  EXPECT_EQ(pid_message({.output_min = -1e300}),
            "output_min must be in [-1e+06, 1e+06] or -inf (no limit), got -1e+300");
  EXPECT_EQ(pid_message({.output_min = kNan}), "output_min must be in [-1e+06, 1e+06] or -inf (no limit), got nan");
  EXPECT_EQ(pid_message({.output_min = kInf}), "output_min must be in [-1e+06, 1e+06] or -inf (no limit), got inf");
  EXPECT_EQ(pid_message({.output_max = 2e6}), "output_max must be in [-1e+06, 1e+06] or inf (no limit), got 2e+06");
  EXPECT_EQ(pid_message({.output_max = -kInf}), "output_max must be in [-1e+06, 1e+06] or inf (no limit), got -inf");
  EXPECT_EQ(pid_message({.output_min = 1.0, .output_max = 1.0}), "output_max must be > output_min (1), got 1");
  EXPECT_EQ(pid_message({.max_output_rate = kDenormal}),
            "max_output_rate must be in [1e-06, 1e+06] or inf (no limit), got 5e-324");
  EXPECT_EQ(pid_message({.max_output_rate = 0.0}), "max_output_rate must be in [1e-06, 1e+06] or inf (no limit), got 0");
  // The ends of the ranges are accepted.
  EXPECT_EQ(pid_message({.output_min = -1e6, .output_max = 1e6, .max_output_rate = 1e-6}), "no exception");
}

TEST(RangeGapsPid, IntegralOptionsHaveAPhysicalRange) {
  EXPECT_EQ(pid_message({.tracking_time = kDenormal}), "tracking_time must be finite and in [1e-06, 1e+06], got 5e-324");
  EXPECT_EQ(pid_message({.tracking_time = 1e7}), "tracking_time must be finite and in [1e-06, 1e+06], got 1e+07");
  EXPECT_EQ(pid_message({.unwind_tolerance = -0.1}), "unwind_tolerance must be finite and in [0, 1e+06], got -0.1");
  EXPECT_EQ(pid_message({.unwind_tolerance = 1e300}), "unwind_tolerance must be finite and in [0, 1e+06], got 1e+300");
  EXPECT_EQ(pid_message({.integral_zone = kDenormal}), "integral_zone must be in [1e-06, 1e+06] or inf (none), got 5e-324");
  EXPECT_EQ(pid_message({.integral_zone = kNan}), "integral_zone must be in [1e-06, 1e+06] or inf (none), got nan");
  EXPECT_EQ(pid_message({.max_integral = -1.0}), "max_integral must be in [0, 1e+06] or inf (none), got -1");
  EXPECT_EQ(pid_message({.max_integral = 1e200}), "max_integral must be in [0, 1e+06] or inf (none), got 1e+200");
}

TEST(RangeGapsPid, DerivativeFiltersHaveAPhysicalRange) {
  EXPECT_EQ(pid_message({.derivative_filter_time = 1e300}),
            "derivative_filter_time must be finite and in [0, 1e+06], got 1e+300");
  EXPECT_EQ(pid_message({.derivative_filter_time = -0.01}),
            "derivative_filter_time must be finite and in [0, 1e+06], got -0.01");
  EXPECT_EQ(pid_message({.derivative_filter_n = kDenormal}),
            "derivative_filter_n must be in [0.001, 1000] or 0 (unused), got 5e-324");
  EXPECT_EQ(pid_message({.derivative_filter_n = kNan}), "derivative_filter_n must be in [0.001, 1000] or 0 (unused), got nan");
  EXPECT_EQ(pid_message({.derivative_filter_n = 1e4}), "derivative_filter_n must be in [0.001, 1000] or 0 (unused), got 10000");
  // Tf = kd / (kp N) must stay finite: a denormal kp with a filter ratio is refused.
  EXPECT_EQ(pid_message({.derivative_filter_n = 10.0}, {.kp = kDenormal, .kd = 1.0}),
            "kp must be >= 1e-06 when derivative_filter_n is set and kd > 0, got 5e-324");
}

TEST(RangeGapsPid, SetpointHandlingHasAPhysicalRange) {
  EXPECT_EQ(pid_message({.setpoint_weight_p = 1.5}), "setpoint_weight_p must be finite and in [0, 1], got 1.5");
  EXPECT_EQ(pid_message({.setpoint_weight_d = kNan}), "setpoint_weight_d must be finite and in [0, 1], got nan");
  EXPECT_EQ(pid_message({.continuous_period = kDenormal}),
            "continuous_period must be in [1e-06, 1e+06] or 0 (not continuous), got 5e-324");
  EXPECT_EQ(pid_message({.continuous_period = 1e300}),
            "continuous_period must be in [1e-06, 1e+06] or 0 (not continuous), got 1e+300");
  EXPECT_EQ(pid_message({.continuous_period = -1.0}),
            "continuous_period must be in [1e-06, 1e+06] or 0 (not continuous), got -1");
}

TEST(RangeGapsPid, SlewRateLimiterRateHasAPhysicalRange) {
  EXPECT_EQ(message_of([] { SlewRateLimiter r(kDenormal); }),
            "max_rate must be in [1e-06, 1e+06] or inf (no limit), got 5e-324");
  EXPECT_EQ(message_of([] { SlewRateLimiter r(1e300); }),
            "max_rate must be in [1e-06, 1e+06] or inf (no limit), got 1e+300");
  EXPECT_EQ(message_of([] { SlewRateLimiter r(kInf); }), "no exception");
}

TEST(RangeGapsPid, GainScheduleKeysHaveAPhysicalRange) {
  auto schedule = [](double k0, double k1) {
    return message_of([&] { GainSchedule s({{k0, {.kp = 1.0}}, {k1, {.kp = 2.0}}}); });
  };
  EXPECT_EQ(schedule(-1e300, 0.0), "schedule[0].key must be finite and in [-1e+06, 1e+06], got -1e+300");
  EXPECT_EQ(schedule(0.0, 1e7), "schedule[1].key must be finite and in [-1e+06, 1e+06], got 1e+07");
  EXPECT_EQ(schedule(kNan, 0.0), "schedule[0].key must be finite and in [-1e+06, 1e+06], got nan");
  EXPECT_EQ(schedule(-1e6, 1e6), "no exception");
}

std::string encoder_message(const EncoderOdometryConfig& config) {
  return message_of([&] { EncoderOdometry odometry(config); });
}

std::string tracking_message(const TrackingWheelConfig& config) {
  return message_of([&] { TrackingWheelOdometry odometry(config); });
}

TEST(RangeGapsOdometry, EncoderConfigHasAPhysicalRange) {
  EXPECT_EQ(encoder_message({.track_width = 1e300}), "track_width must be finite and in [0.01, 10], got 1e+300");
  EXPECT_EQ(encoder_message({.track_width = kDenormal}), "track_width must be finite and in [0.01, 10], got 5e-324");
  EXPECT_EQ(encoder_message({.track_width = 0.3, .max_wheel_step = kDenormal}),
            "max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got 5e-324");
  EXPECT_EQ(encoder_message({.track_width = 0.3, .max_wheel_step = 0.0}),
            "max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got 0");
  EXPECT_EQ(encoder_message({.track_width = 0.3, .max_heading_step = 7.0}),
            "max_heading_step must be in [1e-06, 6.283185307179586] or inf (no check), got 7");
  EXPECT_EQ(encoder_message({.track_width = 0.3, .max_heading_step = kNan}),
            "max_heading_step must be in [1e-06, 6.283185307179586] or inf (no check), got nan");
  EXPECT_EQ(encoder_message({.track_width = 0.3, .velocity_time_constant = 1e300}),
            "velocity_time_constant must be finite and in [0, 1e+06], got 1e+300");
  EXPECT_EQ(encoder_message({.track_width = 0.3, .acceleration_time_constant = -1.0}),
            "acceleration_time_constant must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(encoder_message({.track_width = 0.3, .max_wheel_step = kInf, .max_heading_step = kInf}), "no exception");
}

TEST(RangeGapsOdometry, TrackingWheelConfigHasAPhysicalRange) {
  EXPECT_EQ(tracking_message({.parallel_offset = 1e300}), "parallel_offset must be finite and in [-10, 10], got 1e+300");
  EXPECT_EQ(tracking_message({.parallel_offset = 0.1, .second_parallel_offset = -11.0}),
            "second_parallel_offset must be finite and in [-10, 10], got -11");
  EXPECT_EQ(tracking_message({.parallel_offset = 0.1, .second_parallel_offset = 0.1}),
            "second_parallel_offset must be at least 0.01 m from parallel_offset (0.1), got 0.1");
  EXPECT_EQ(tracking_message({.parallel_offset = 0.1, .second_parallel_offset = 0.1 + 1e-3}),
            "second_parallel_offset must be at least 0.01 m from parallel_offset (0.1), got 0.101");
  EXPECT_EQ(tracking_message({.perpendicular_offset = kNan}), "perpendicular_offset must be finite and in [-10, 10], got nan");
  EXPECT_EQ(tracking_message({.max_heading_step = kDenormal}),
            "max_heading_step must be in [1e-06, 6.283185307179586] or inf (no check), got 5e-324");
  EXPECT_EQ(tracking_message({.parallel_offset = 0.1, .second_parallel_offset = 0.09}), "no exception");
  EXPECT_EQ(tracking_message({.parallel_offset = 0.12, .second_parallel_offset = 0.11}), "no exception");
}

TEST(RangeGapsExit, ExitConditionsHaveAPhysicalRange) {
  EXPECT_EQ(message_of([] { ErrorExit e(1e300, 0.0); }), "tolerance must be finite and in [0, 1e+06], got 1e+300");
  EXPECT_EQ(message_of([] { ErrorExit e(0.01, 1e7); }), "duration must be finite and in [0, 1e+06], got 1e+07");
  EXPECT_EQ(message_of([] { SpeedExit e(1e300, 0.1); }), "max_speed must be finite and in [0, 1e+06], got 1e+300");
  EXPECT_EQ(message_of([] { SpeedExit e(0.1, -1.0); }), "duration must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(message_of([] { TimeoutExit e(kDenormal); }), "timeout must be finite and in [1e-06, 1e+06], got 5e-324");
  EXPECT_EQ(message_of([] { TimeoutExit e(1e300); }), "timeout must be finite and in [1e-06, 1e+06], got 1e+300");
  EXPECT_EQ(message_of([] { ExitConditions e({}, {}, {}); }),
            "ExitConditions needs at least one of error, speed or timeout");
}

// ---- Properties: finite accepted values give finite tick outputs -------------------------------

/** Draws from [r.min, r.max]: an end 10% of the time each, else log-uniform in magnitude. */
class Sampler {
 public:
  explicit Sampler(unsigned seed) : rng_(seed) {}

  double in(Range r) {
    const double pick = unit();
    if (pick < 0.1) return r.min;
    if (pick < 0.2) return r.max;
    if (r.min >= 0.0) return magnitude(std::max(r.min, 1e-9), r.max, r.min == 0.0);
    // A signed range: a magnitude up to the nearer bound's size, either sign.
    const double largest = std::min(-r.min, r.max);
    const double m = magnitude(1e-9, largest, true);
    return unit() < 0.5 ? -m : m;
  }
  /** In r, or `also` a quarter of the time. */
  double in_or(Range r, double also) { return unit() < 0.25 ? also : in(r); }
  double unit() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  bool coin() { return unit() < 0.5; }
  /** A tick's reading: any magnitude up to kMaxReading, either sign, sometimes zero. */
  double reading() {
    const double m = magnitude(1e-9, kMaxReading, true);
    return coin() ? -m : m;
  }
  double dt() { return magnitude(kMinDt, kMaxDt, false); }

 private:
  double magnitude(double lo, double hi, bool zero_allowed) {
    if (zero_allowed && unit() < 0.05) return 0.0;
    const double e = std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng_);
    return std::clamp(std::exp(e), lo, hi);
  }
  std::mt19937_64 rng_;
};

constexpr int kConfigs = 400;
constexpr int kTicks = 200;

PidConfig sample_pid_config(Sampler& s) {
  PidConfig c;
  c.output_min = s.in_or(range::kOutput, -kInf);
  c.output_max = s.in_or(range::kOutput, kInf);
  if (!(c.output_max > c.output_min)) std::swap(c.output_min, c.output_max);
  if (!(c.output_max > c.output_min)) c.output_max = kInf;
  c.anti_windup = static_cast<AntiWindup>(static_cast<int>(s.unit() * 4.0) % 4);
  if (s.coin()) c.tracking_time = s.in(range::kPositiveTime);
  c.unwind_tolerance = s.in(range::kMagnitude);
  c.integral_zone = s.in_or(range::kPositiveMagnitude, kInf);
  c.max_integral = s.in_or(range::kMagnitude, kInf);
  c.derivative_on = s.coin() ? DerivativeOn::measurement : DerivativeOn::error;
  if (s.coin()) {
    c.derivative_filter_time = s.in(range::kTime);
  } else {
    c.derivative_filter_n = s.in_or(range::kFilterRatio, 0.0);
  }
  c.continuous_period = s.in_or(range::kPositiveMagnitude, 0.0);
  if (c.continuous_period == 0.0) {
    c.setpoint_weight_p = s.in(range::kWeight);
    c.setpoint_weight_d = s.in(range::kWeight);
  }
  c.max_output_rate = s.in_or(range::kLimit, kInf);
  return c;
}

PidGains sample_gains(Sampler& s, const PidConfig& c) {
  PidGains g{.kp = s.in(range::kGain), .ki = s.in(range::kGain), .kd = s.in(range::kGain), .kf = s.in(range::kGain)};
  if (c.derivative_filter_n > 0.0 && g.kd > 0.0 && g.kp < range::kPositiveGain.min) g.kp = s.in(range::kPositiveGain);
  return g;
}

TEST(RangeGapsProperty, PidTicksStayFiniteAndUnfaultedOverTheAcceptedRanges) {
  Sampler s(20261217);
  int faulted = 0;
  for (int n = 0; n < kConfigs; ++n) {
    const PidConfig config = sample_pid_config(s);
    Pid pid = [&] {
      if (!s.coin()) return Pid(sample_gains(s, config), config);
      const double k0 = s.in(range::kScheduleKey);
      const double k1 = std::min(k0 + s.in(range::kPositiveMagnitude), range::kScheduleKey.max);
      if (!(k1 > k0)) return Pid(sample_gains(s, config), config);
      return Pid(GainSchedule({{k0, sample_gains(s, config)}, {k1, sample_gains(s, config)}}), config);
    }();
    for (int t = 0; t < kTicks; ++t) {
      PidInputs inputs{.feedforward = s.coin() ? 0.0 : s.reading()};
      if (pid.schedule() && s.coin()) inputs.scheduling_variable = s.reading();
      const double out = pid.update(s.reading(), s.reading(), s.dt(), inputs);
      ASSERT_TRUE(std::isfinite(out)) << "config " << n << " tick " << t;
      ASSERT_GE(out, config.output_min) << "config " << n << " tick " << t;
      ASSERT_LE(out, config.output_max) << "config " << n << " tick " << t;
      const PidTerms& terms = pid.terms();
      ASSERT_TRUE(std::isfinite(terms.p) && std::isfinite(terms.i) && std::isfinite(terms.d) &&
                  std::isfinite(terms.f) && std::isfinite(terms.error));
      faulted += terms.fault ? 1 : 0;
    }
  }
  // Every tick was in range, so none needed the overflow guard either.
  EXPECT_EQ(faulted, 0);
}

TEST(RangeGapsProperty, SlewRateLimiterTicksStayFiniteOverTheAcceptedRange) {
  Sampler s(3);
  for (int n = 0; n < kConfigs; ++n) {
    SlewRateLimiter ramp(s.in_or(range::kLimit, kInf), s.reading());
    for (int t = 0; t < kTicks; ++t) {
      const double before = ramp.value();
      const double dt = s.dt();
      const double out = ramp.update(s.reading(), dt);
      ASSERT_TRUE(std::isfinite(out)) << "config " << n << " tick " << t;
      if (!std::isinf(ramp.max_rate())) {
        // The difference of two values near 1e9 is known to their last bits only.
        const double rounding = 4e-16 * std::max(std::abs(before), std::abs(out));
        ASSERT_LE(std::abs(out - before), ramp.max_rate() * dt * (1 + 1e-12) + rounding);
      }
    }
  }
}

void expect_finite(const OdometryOutput& o, int n, int t) {
  const double values[] = {o.pose.x,         o.pose.y,           o.pose.heading,       o.velocity_robot.x,
                           o.velocity_robot.y, o.velocity_field.x, o.velocity_field.y, o.angular_velocity,
                           o.acceleration_robot.x, o.acceleration_robot.y, o.acceleration_field.x,
                           o.acceleration_field.y, o.angular_acceleration};
  for (double v : values) ASSERT_TRUE(std::isfinite(v)) << "config " << n << " tick " << t;
}

/** A cumulative reading walking by steps of any size, sometimes a non-finite or absurd one. */
double next_reading(Sampler& s, double previous) {
  const double pick = s.unit();
  if (pick < 0.02) return kNan;
  if (pick < 0.04) return 1e300;
  const double step = s.reading() * (s.coin() ? 1e-9 : 1.0);
  const double next = previous + step;
  return std::abs(next) <= kMaxReading ? next : previous - step;
}

TEST(RangeGapsProperty, EncoderOdometryTicksStayFiniteOverTheAcceptedRanges) {
  Sampler s(42);
  for (int n = 0; n < kConfigs; ++n) {
    const EncoderOdometryConfig config{.track_width = s.in(range::kTrackWidth),
                                       .max_wheel_step = s.in_or(range::kLength, kInf),
                                       .max_heading_step = s.in_or(range::kHeadingStep, kInf),
                                       .velocity_time_constant = s.in(range::kTime),
                                       .acceleration_time_constant = s.in(range::kTime)};
    EncoderOdometry odometry(config);
    double left = 0.0;
    double right = 0.0;
    for (int t = 0; t < kTicks; ++t) {
      const double l = next_reading(s, std::isfinite(left) && std::abs(left) <= kMaxReading ? left : 0.0);
      const double r = next_reading(s, std::isfinite(right) && std::abs(right) <= kMaxReading ? right : 0.0);
      std::optional<double> heading;
      if (s.coin()) heading = s.reading();
      expect_finite(odometry.update(l, r, s.dt(), heading), n, t);
      left = l;
      right = r;
    }
  }
}

TEST(RangeGapsProperty, TrackingWheelOdometryTicksStayFiniteOverTheAcceptedRanges) {
  Sampler s(7);
  for (int n = 0; n < kConfigs; ++n) {
    TrackingWheelConfig config{.parallel_offset = s.in(range::kOffset),
                               .max_wheel_step = s.in_or(range::kLength, kInf),
                               .max_heading_step = s.in_or(range::kHeadingStep, kInf),
                               .velocity_time_constant = s.in(range::kTime),
                               .acceleration_time_constant = s.in(range::kTime)};
    const bool two_wheels = s.coin();
    if (two_wheels) {
      double second = s.in(range::kOffset);
      if (std::abs(second - config.parallel_offset) < range::kMinWheelSpacing) {
        second = config.parallel_offset + (config.parallel_offset > 0.0 ? -1.0 : 1.0) * range::kMinWheelSpacing;
      }
      config.second_parallel_offset = second;
    }
    if (s.coin()) config.perpendicular_offset = s.in(range::kOffset);
    TrackingWheelOdometry odometry(config);
    TrackingWheelReading reading;
    for (int t = 0; t < kTicks; ++t) {
      auto keep = [](double v) { return std::isfinite(v) && std::abs(v) <= kMaxReading ? v : 0.0; };
      reading.parallel = next_reading(s, keep(reading.parallel));
      reading.second_parallel = next_reading(s, keep(reading.second_parallel));
      reading.perpendicular = next_reading(s, keep(reading.perpendicular));
      reading.heading = (!two_wheels || s.coin()) ? std::optional<double>(s.reading()) : std::nullopt;
      expect_finite(odometry.update(reading, s.dt()), n, t);
    }
  }
}

TEST(RangeGapsProperty, ExitConditionClocksStayFiniteOverTheAcceptedRanges) {
  Sampler s(99);
  for (int n = 0; n < kConfigs; ++n) {
    ExitConditions exits(ErrorExit(s.in(range::kMagnitude), s.in(range::kTime)),
                         SpeedExit(s.in(range::kSpeed), s.in(range::kTime)), TimeoutExit(s.in(range::kPositiveTime)));
    for (int t = 0; t < kTicks; ++t) {
      const double dt = s.unit() < 0.05 ? 1e300 : s.dt();
      exits.update(s.reading(), s.reading(), dt);
      ASSERT_TRUE(std::isfinite(exits.error_exit()->time_within()));
      ASSERT_TRUE(std::isfinite(exits.speed_exit()->time_below()));
      ASSERT_TRUE(std::isfinite(exits.timeout_exit()->elapsed()));
      ASSERT_LE(exits.timeout_exit()->elapsed(), (t + 1) * kMaxDt);
    }
  }
}

}  // namespace
}  // namespace tread
