#include "tread/path/path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "error_message.hpp"
#include "test_paths.hpp"

using tread::Path;
using tread::PathSamples;

namespace {

// A quarter circle of radius r in n samples, as a builder would produce it.
PathSamples quarter_circle(double r, std::size_t n) { return tread::testing::arc_samples(r, tread::kPi / 2, n); }

using tread::testing::message_of;

}  // namespace

TEST(Path, ReportsLengthAndArrays) {
  const Path path = Path::from_samples(quarter_circle(2.0, 101));
  EXPECT_DOUBLE_EQ(path.length(), tread::kPi);
  EXPECT_EQ(path.size(), 101u);
  EXPECT_EQ(path.x().size(), 101u);
  EXPECT_FALSE(path.reversed());
  EXPECT_TRUE(path.with_reversed(true).reversed());
}

TEST(Path, SampleAtDistanceInterpolatesAndClamps) {
  const Path path = Path::from_samples(quarter_circle(2.0, 1001));
  const auto mid = path.sample_at_distance(path.length() / 2);
  EXPECT_NEAR(mid.x, 2.0 * std::sin(tread::kPi / 4), 1e-5);
  EXPECT_NEAR(mid.y, 2.0 - 2.0 * std::cos(tread::kPi / 4), 1e-5);
  EXPECT_NEAR(mid.heading, tread::kPi / 4, 1e-12);
  EXPECT_DOUBLE_EQ(mid.curvature, 0.5);
  EXPECT_EQ(path.sample_at_distance(-1.0), path.sample(0));
  EXPECT_EQ(path.sample_at_distance(100.0), path.sample(1000));
  EXPECT_EQ(path.sample_at_distance(std::nan("")), path.sample(0));
}

TEST(Path, HeadingInterpolatesAcrossTheWrap) {
  PathSamples p;
  p.s = {0.0, 1.0};
  p.x = {0.0, -1.0};
  p.y = {0.0, 0.0};
  p.heading = {tread::kPi - 0.1, -tread::kPi + 0.1};
  p.curvature = {0.0, 0.0};
  p.dcurvature = {0.0, 0.0};
  const auto mid = Path::from_samples(p).sample_at_distance(0.5);
  EXPECT_NEAR(std::abs(mid.heading), tread::kPi, 1e-12);
}

TEST(Path, SegmentAtDistanceUsesTheKnots) {
  const Path path = Path::from_samples(quarter_circle(1.0, 11), {0.0, 0.5, 1.0, tread::kPi / 2});
  EXPECT_EQ(path.segment_at_distance(0.2), 0u);
  EXPECT_EQ(path.segment_at_distance(0.7), 1u);
  EXPECT_EQ(path.segment_at_distance(1.2), 2u);
  EXPECT_EQ(path.segment_at_distance(99.0), 2u);
  EXPECT_EQ(Path::from_samples(quarter_circle(1.0, 11)).segment_at_distance(0.7), 0u);
}

TEST(Path, RejectsBadSamplesWithTheirIndex) {
  PathSamples one = quarter_circle(1.0, 3);
  one.s.pop_back();
  EXPECT_EQ(message_of([&] { Path::from_samples(one); }),
            "samples.x must have 2 entries like samples.s, got 3");
  PathSamples nan_x = quarter_circle(1.0, 5);
  nan_x.x[3] = std::nan("");
  EXPECT_EQ(message_of([&] { Path::from_samples(nan_x); }), "x[3] must be finite, got nan");
  PathSamples not_increasing = quarter_circle(1.0, 5);
  not_increasing.s[2] = not_increasing.s[1];
  EXPECT_EQ(message_of([&] { Path::from_samples(not_increasing); }).substr(0, 40),
            "s must be strictly increasing, got s[2] ");
  PathSamples offset = quarter_circle(1.0, 5);
  offset.s[0] = -0.1;
  EXPECT_EQ(message_of([&] { Path::from_samples(offset); }), "s[0] must be 0, got -0.1");
  EXPECT_EQ(message_of([&] { Path::from_samples(quarter_circle(1.0, 5), {0.0, 5.0}); }),
            "knot_s must be non-decreasing within [0, length], got knot_s[1] = 5");
  PathSamples tiny;
  tiny.s = {0.0};
  EXPECT_EQ(message_of([&] { Path::from_samples(tiny); }), "samples.s size must be at least 2, got 1");
}
