// Alliance symmetry of a pose: mirrored() and flipped() about the field's centre line and point.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "error_message.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/geometry/field.hpp"
#include "tread/geometry/pose2.hpp"

using tread::FieldSize;
using tread::kPi;
using tread::Pose2;
using tread::testing::message_of;

namespace {
constexpr FieldSize kField{16.54, 8.07};

/** A point `ahead` meters in front of pose: the oracle checks headings through geometry. */
tread::Vec2 ahead_of(const Pose2& pose, double ahead) {
  return {pose.x + ahead * std::cos(pose.heading), pose.y + ahead * std::sin(pose.heading)};
}
}  // namespace

TEST(FieldSymmetry, MirrorReflectsAboutTheCentreLine) {
  const Pose2 p = Pose2{1.0, 2.0, 0.3}.mirrored(kField);
  EXPECT_DOUBLE_EQ(p.x, 15.54);
  EXPECT_EQ(p.y, 2.0);
  EXPECT_DOUBLE_EQ(p.heading, kPi - 0.3);
  EXPECT_EQ(Pose2{}.mirrored(kField).heading, kPi);  // facing +x becomes facing -x
}

TEST(FieldSymmetry, FlipRotatesAboutTheCentrePoint) {
  const Pose2 p = Pose2{1.0, 2.0, 0.3}.flipped(kField);
  EXPECT_DOUBLE_EQ(p.x, 15.54);
  EXPECT_DOUBLE_EQ(p.y, 6.07);
  EXPECT_DOUBLE_EQ(p.heading, 0.3 - kPi);
  const Pose2 centre{kField.length / 2, kField.width / 2, 1.0};
  EXPECT_NEAR(tread::angle_difference(centre.flipped(kField).heading, 1.0 + kPi), 0.0, 1e-15);
  EXPECT_EQ(centre.flipped(kField).translation(), centre.translation());
}

TEST(FieldSymmetry, MapsPointsAheadOfThePoseLikeTheFieldMap) {
  // Oracle: the symmetry is an isometry of the field, so a point ahead of the pose maps to the
  // point ahead of the mapped pose.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(0.0, kField.length), y(0.0, kField.width), h(-kPi, kPi);
  for (int i = 0; i < 2000; ++i) {
    const Pose2 pose = Pose2::make(x(rng), y(rng), h(rng));
    const tread::Vec2 tip = ahead_of(pose, 0.5);
    const tread::Vec2 mirror_tip = ahead_of(pose.mirrored(kField), 0.5);
    ASSERT_NEAR(mirror_tip.x, kField.length - tip.x, 1e-12);
    ASSERT_NEAR(mirror_tip.y, tip.y, 1e-12);
    const tread::Vec2 flip_tip = ahead_of(pose.flipped(kField), 0.5);
    ASSERT_NEAR(flip_tip.x, kField.length - tip.x, 1e-12);
    ASSERT_NEAR(flip_tip.y, kField.width - tip.y, 1e-12);
  }
}

TEST(FieldSymmetry, TwiceIsTheIdentityAndTheTwoComposeToTheOtherMirror) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> x(0.0, kField.length), y(0.0, kField.width), h(-kPi, kPi);
  for (int i = 0; i < 2000; ++i) {
    const Pose2 pose = Pose2::make(x(rng), y(rng), h(rng));
    for (const Pose2& twice : {pose.mirrored(kField).mirrored(kField), pose.flipped(kField).flipped(kField)}) {
      ASSERT_NEAR(twice.x, pose.x, 1e-12);
      ASSERT_NEAR(twice.y, pose.y, 1e-12);
      ASSERT_NEAR(tread::angle_difference(twice.heading, pose.heading), 0.0, 1e-12);
    }
    // Reflection about y = width / 2: (x, width - y, -heading), in either order.
    for (const Pose2& other : {pose.flipped(kField).mirrored(kField), pose.mirrored(kField).flipped(kField)}) {
      ASSERT_NEAR(other.x, pose.x, 1e-12);
      ASSERT_NEAR(other.y, kField.width - pose.y, 1e-12);
      ASSERT_NEAR(tread::angle_difference(other.heading, -pose.heading), 0.0, 1e-12);
    }
  }
}

TEST(FieldSymmetry, RejectsAFieldThatIsNotPositive) {
  EXPECT_EQ(message_of([] { (void)Pose2{}.mirrored({0.0, 8.0}); }), "field.length must be finite and > 0, got 0");
  EXPECT_EQ(message_of([] { (void)Pose2{}.flipped({16.0, NAN}); }), "field.width must be finite and > 0, got nan");
  EXPECT_EQ(message_of([] { FieldSize{-1.0, 2.0}.validate(); }), "field.length must be finite and > 0, got -1");
}
