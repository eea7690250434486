// Path::mirrored() and Path::flipped() against an oracle: the field map applied to the original
// path's points, written here from tread/geometry/field.hpp's formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "error_message.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/geometry/field.hpp"
#include "tread/path/path.hpp"

using tread::FieldSize;
using tread::kPi;
using tread::Path;
using tread::PathSample;

namespace {
constexpr FieldSize kField{16.54, 8.07};
constexpr double kTol = 1e-12;

enum class Map { mirror, flip, other_mirror };

/** The oracle: a sample under a field map (other_mirror: reflection about y = width / 2). */
PathSample expected_under(Map map, const PathSample& p) {
  switch (map) {
    case Map::mirror:
      return {p.s, kField.length - p.x, p.y, kPi - p.heading, -p.curvature, -p.dcurvature};
    case Map::flip:
      return {p.s, kField.length - p.x, kField.width - p.y, p.heading + kPi, p.curvature, p.dcurvature};
    case Map::other_mirror:
      return {p.s, p.x, kField.width - p.y, -p.heading, -p.curvature, -p.dcurvature};
  }
  return p;
}

void expect_same_sample(const PathSample& actual, const PathSample& expected, double s) {
  EXPECT_EQ(actual.s, expected.s) << "s " << s;
  EXPECT_NEAR(actual.x, expected.x, kTol) << "s " << s;
  EXPECT_NEAR(actual.y, expected.y, kTol) << "s " << s;
  EXPECT_GT(actual.heading, -kPi);
  EXPECT_LE(actual.heading, kPi);
  EXPECT_NEAR(tread::angle_difference(actual.heading, expected.heading), 0.0, kTol) << "s " << s;
  EXPECT_NEAR(actual.curvature, expected.curvature, kTol * (1.0 + std::abs(expected.curvature))) << "s " << s;
  EXPECT_NEAR(actual.dcurvature, expected.dcurvature, kTol * (1.0 + std::abs(expected.dcurvature))) << "s " << s;
}

/** Every stored sample, and 5 points inside every segment. */
std::vector<double> probe_distances(const Path& path) {
  std::vector<double> out;
  const auto s = path.s();
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    for (int k = 0; k < 6; ++k) out.push_back(s[i] + (s[i + 1] - s[i]) * k / 6.0);
  }
  out.push_back(path.length());
  return out;
}

void expect_mapped(const Path& original, const Path& mapped, Map map) {
  ASSERT_EQ(mapped.size(), original.size());
  EXPECT_EQ(mapped.length(), original.length());
  EXPECT_EQ(mapped.reversed(), original.reversed());
  EXPECT_EQ(mapped.curvature_tolerance(), original.curvature_tolerance());
  ASSERT_EQ(mapped.knot_s().size(), original.knot_s().size());
  for (std::size_t i = 0; i < original.knot_s().size(); ++i) EXPECT_EQ(mapped.knot_s()[i], original.knot_s()[i]);
  for (double s : probe_distances(original)) {
    expect_same_sample(mapped.sample_at_distance(s), expected_under(map, original.sample_at_distance(s)), s);
  }
}

/** Paths that turn both ways, cross the heading wrap at ±π, and drive backwards. */
std::vector<Path> test_paths() {
  return {
      Path::quintic({{1.0, 1.0, 0.0}, {3.0, 2.5, 0.8}, {5.0, 1.0, -1.2}, {7.0, 3.0, 0.0}}),
      Path::quintic({{12.0, 5.0, 3.0}, {9.0, 6.0, -2.9}, {6.0, 4.0, 2.5}}),  // heading near ±π
      Path::bezier({{2.0, 2.0}, {3.0, 2.0}, {4.0, 4.0}, {5.0, 4.0}, {6.0, 4.0}, {6.0, 2.0}, {8.0, 1.0}}),
      Path::quintic({{4.0, 4.0, 0.0}, {2.0, 3.0, 0.5}}).with_reversed(true),
  };
}
}  // namespace

TEST(PathSymmetry, MirroredPathIsTheMirroredPointsAtEverySample) {
  for (const Path& path : test_paths()) expect_mapped(path, path.mirrored(kField), Map::mirror);
}

TEST(PathSymmetry, FlippedPathIsTheRotatedPointsAtEverySample) {
  for (const Path& path : test_paths()) expect_mapped(path, path.flipped(kField), Map::flip);
}

TEST(PathSymmetry, FlippedThenMirroredIsTheReflectionAboutTheLongAxis) {
  for (const Path& path : test_paths()) {
    expect_mapped(path, path.flipped(kField).mirrored(kField), Map::other_mirror);
    expect_mapped(path, path.mirrored(kField).flipped(kField), Map::other_mirror);
  }
}

TEST(PathSymmetry, TwiceIsTheIdentity) {
  for (const Path& path : test_paths()) {
    for (const Path& twice : {path.mirrored(kField).mirrored(kField), path.flipped(kField).flipped(kField)}) {
      for (double s : probe_distances(path)) expect_same_sample(twice.sample_at_distance(s), path.sample_at_distance(s), s);
    }
  }
}

TEST(PathSymmetry, MirrorSwapsTheSidesOfThePathAndFlipKeepsThem) {
  const Path path = test_paths().front();
  const tread::Vec2 query{3.5, 2.9};
  const tread::ClosestPoint original = path.closest(query);
  const tread::ClosestPoint mirrored = path.mirrored(kField).closest({kField.length - query.x, query.y});
  EXPECT_NEAR(mirrored.sample.s, original.sample.s, 1e-9);
  EXPECT_NEAR(mirrored.cross_track_error, -original.cross_track_error, 1e-9);
  const tread::ClosestPoint flipped = path.flipped(kField).closest({kField.length - query.x, kField.width - query.y});
  EXPECT_NEAR(flipped.sample.s, original.sample.s, 1e-9);
  EXPECT_NEAR(flipped.cross_track_error, original.cross_track_error, 1e-9);
}

TEST(PathSymmetry, RejectsAFieldThatIsNotPositive) {
  const Path path = test_paths().front();
  EXPECT_EQ(tread::testing::message_of([&] { (void)path.mirrored({-16.54, 8.07}); }),
            "field.length must be finite and > 0, got -16.54");
  EXPECT_EQ(tread::testing::message_of([&] { (void)path.flipped({16.54, 0.0}); }),
            "field.width must be finite and > 0, got 0");
}
