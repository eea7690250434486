// Pursuit geometry: arc curvature, the lookahead distance, and PathCursor's closest and
// lookahead points.
#include "tread/pursuit/path_cursor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "pursuit_test_support.hpp"
#include "route_coverage.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/pursuit/lookahead.hpp"

using tread::arc_curvature;
using tread::LookaheadConfig;
using tread::LookaheadSource;
using tread::Path;
using tread::PathCursor;
using tread::Pose2;
using tread::Vec2;
using tread::pursuit_test::arc;
using tread::pursuit_test::message_of;
using tread::pursuit_test::straight;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::nan("");
}  // namespace

TEST(ArcCurvature, StraightAheadIsZero) {
  EXPECT_EQ(arc_curvature({1.0, 2.0, 0.0}, {3.0, 2.0}), 0.0);
  EXPECT_NEAR(arc_curvature({1.0, 2.0, tread::kPi / 2}, {1.0, 5.0}), 0.0, 1e-15);
}

TEST(ArcCurvature, PointOnACircleGivesItsCurvature) {
  // A robot at the origin heading +x is tangent to the circle of radius R centred at (0, R).
  for (const double r : {0.3, 1.0, 4.0}) {
    for (const double phi : {0.1, 0.7, 2.0}) {
      const Vec2 on_circle{r * std::sin(phi), r - r * std::cos(phi)};
      EXPECT_NEAR(arc_curvature({0.0, 0.0, 0.0}, on_circle), 1.0 / r, 1e-12);
      // Mirrored: the circle to the right turns clockwise.
      EXPECT_NEAR(arc_curvature({0.0, 0.0, 0.0}, {on_circle.x, -on_circle.y}), -1.0 / r, 1e-12);
    }
  }
}

TEST(ArcCurvature, IsTwoLateralOffsetOverDistanceSquaredInTheRobotFrame) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const Pose2 pose = Pose2::make(u(rng), u(rng), u(rng));
    const Vec2 target{u(rng), u(rng)};
    const Vec2 local = pose.inverse_transform_point(target);
    ASSERT_NEAR(arc_curvature(pose, target), 2.0 * local.y / local.squared_norm(), 1e-9);
  }
}

TEST(ArcCurvature, DegenerateInputGivesZero) {
  EXPECT_EQ(arc_curvature({1.0, 1.0, 0.3}, {1.0, 1.0}), 0.0);
  EXPECT_EQ(arc_curvature({kNan, 1.0, 0.3}, {2.0, 1.0}), 0.0);
  EXPECT_EQ(arc_curvature({0.0, 0.0, 0.0}, {kInf, 1.0}), 0.0);
}

TEST(LookaheadDistance, FixedWhenGainsAreZero) {
  const LookaheadConfig fixed{.distance = 0.5};
  EXPECT_EQ(tread::lookahead_distance(fixed, 0.0, 0.0), 0.5);
  EXPECT_EQ(tread::lookahead_distance(fixed, 3.0, 0.2), 0.5);
}

TEST(LookaheadDistance, GrowsWithSpeedAndErrorAndIsClamped) {
  const LookaheadConfig c{.distance = 0.15, .speed_gain = 0.15, .error_gain = 1.0,
                          .min_distance = 0.1, .max_distance = 1.0};
  EXPECT_DOUBLE_EQ(tread::lookahead_distance(c, 2.0, 0.05), 0.15 + 0.3 + 0.05);
  EXPECT_DOUBLE_EQ(tread::lookahead_distance(c, -2.0, -0.05), 0.5);  // magnitudes
  EXPECT_EQ(tread::lookahead_distance(c, 10.0, 0.0), 1.0);
  const LookaheadConfig low{.distance = 0.05, .min_distance = 0.1};
  EXPECT_EQ(tread::lookahead_distance(low, 0.0, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(tread::lookahead_distance(c, kNan, kInf), 0.15);
}

TEST(LookaheadConfig, RejectsBadFieldsWithTheirNames) {
  EXPECT_EQ(message_of([] { LookaheadConfig{.distance = 0.0}.validate(); }),
            "lookahead.distance must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(message_of([] { LookaheadConfig{.speed_gain = -1.0}.validate(); }),
            "lookahead.speed_gain must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(message_of([] { LookaheadConfig{.error_gain = kNan}.validate("pursuit.lookahead."); }),
            "pursuit.lookahead.error_gain must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(message_of([] { LookaheadConfig{.min_distance = 0.0}.validate(); }),
            "lookahead.min_distance must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(message_of([] { LookaheadConfig{.min_distance = 0.5, .max_distance = 0.4}.validate(); }),
            "lookahead.max_distance must be <= 1e+06 and >= min_distance (0.5), got 0.4");
  EXPECT_EQ(message_of([] { LookaheadConfig{.max_distance = kInf}.validate(); }),
            "lookahead.max_distance must be <= 1e+06 and >= min_distance (0.05), got inf");
  EXPECT_EQ(message_of([] { LookaheadConfig{}.validate(); }), "no exception");
}

TEST(ExtendedSample, ContinuesAlongTheEndTangents) {
  const Path path = arc(1.0, tread::kPi / 2, 400);  // ends at (1, 1) heading +y
  const tread::PathSample past = tread::extended_sample(path, path.length() + 0.3);
  EXPECT_NEAR(past.x, 1.0, 1e-9);
  EXPECT_NEAR(past.y, 1.3, 1e-9);
  EXPECT_NEAR(past.heading, tread::kPi / 2, 1e-12);
  EXPECT_EQ(past.curvature, 0.0);
  EXPECT_DOUBLE_EQ(past.s, path.length() + 0.3);
  const tread::PathSample before = tread::extended_sample(path, -0.2);
  EXPECT_NEAR(before.x, -0.2, 1e-12);
  EXPECT_NEAR(before.y, 0.0, 1e-12);
  const tread::PathSample inside = tread::extended_sample(path, 0.5);
  EXPECT_EQ(inside, path.sample_at_distance(0.5));
}

TEST(PathCursor, RejectsBadSettingsWithTheirMessages) {
  EXPECT_EQ(message_of([] { PathCursor(0.0, 0.3); }), "search_window must be finite and > 0, got 0");
  EXPECT_EQ(message_of([] { PathCursor(kInf, 0.3); }),
            "search_window must be finite and > 0, got inf");
  EXPECT_EQ(message_of([] { PathCursor(0.5, kNan); }),
            "recovery_distance must be > 0 (inf: never search the recovery window), got nan");
  EXPECT_EQ(message_of([] { PathCursor(0.5, 0.3, 0.0); }),
            "recovery_window must be finite and > 0, got 0");
  EXPECT_EQ(message_of([] { PathCursor(0.5, 0.3, kInf); }),
            "recovery_window must be finite and > 0, got inf");
  EXPECT_EQ(message_of([] { PathCursor(0.5, kInf); }), "no exception");
}

TEST(PathCursor, FindsTheClosestPointAndItsSide) {
  const Path path = straight(5.0, 1001);
  PathCursor cursor{0.5, 0.3};
  const auto c = cursor.closest(path, {0.2, 0.04});
  EXPECT_NEAR(c.closest.sample.s, 0.2, 1e-12);
  EXPECT_NEAR(c.closest.cross_track_error, 0.04, 1e-12);
  EXPECT_FALSE(c.recovery_search);
  const auto right = cursor.closest(path, {0.3, -0.02});
  EXPECT_NEAR(right.closest.cross_track_error, -0.02, 1e-12);
}

TEST(PathCursor, ClosestPointNeverMovesBackwardsOnThePath) {
  const Path path = straight(5.0, 1001);
  PathCursor cursor{0.5, 0.3, 2.5};
  const auto ahead = cursor.closest(path, {2.0, 0.0});
  // The window from 0 covers only 0.5 m, so the robot at 2 m is found in the recovery window
  // (a straight path: its arc length equals the robot's way to it, eq. 8).
  EXPECT_TRUE(ahead.recovery_search);
  EXPECT_NEAR(ahead.closest.sample.s, 2.0, 1e-12);
  const auto back = cursor.closest(path, {1.9, 0.0});
  EXPECT_FALSE(back.recovery_search);
  EXPECT_GE(back.closest.sample.s, 2.0 - 0.005);  // at most the start of the segment held
  EXPECT_GE(back.closest.index, ahead.closest.index);
  EXPECT_DOUBLE_EQ(cursor.progress(), back.closest.sample.s);
}

TEST(PathCursor, PushedOffThePathItSearchesTheBoundedRecoveryWindow) {
  const Path path = straight(5.0, 1001);
  PathCursor cursor{0.5, 0.3};
  for (double x = 0.0; x < 3.0; x += 0.02) cursor.closest(path, {x, 0.0});
  // Pushed back 1 m and 0.4 m sideways: nothing within recovery_distance in either window, so
  // the progress moves back to the nearest point the recovery window holds.
  const auto pushed = cursor.closest(path, {2.0, 0.4});
  EXPECT_TRUE(pushed.recovery_search);
  EXPECT_NEAR(pushed.closest.sample.s, 2.0, 1e-12);
  EXPECT_NEAR(pushed.closest.cross_track_error, 0.4, 1e-12);
  // The forward window (100 or 101 segments of 5 mm) plus 1 m either side (400 or 401): never
  // the whole path.
  EXPECT_GE(pushed.visited_segments, 100u + 400u);
  EXPECT_LE(pushed.visited_segments, 101u + 401u);
  // And follows the path forward from there.
  const auto next = cursor.closest(path, {2.1, 0.3});
  EXPECT_FALSE(next.recovery_search);
  EXPECT_NEAR(next.closest.sample.s, 2.1, 1e-12);
}

TEST(PathCursor, NeverJumpsToAnotherLegHoweverNearItIs) {
  // A hairpin: legs 0.5 m apart. Beside the first leg at 1.25 m, 0.31 m toward the return leg
  // (0.19 m from it): the progress stays on the first leg, and its distance is the 0.31 m.
  const Path path = tread::pursuit_test::hairpin();
  PathCursor cursor{0.5, 0.3};
  for (double x = 0.0; x <= 1.25; x += 0.01) cursor.closest(path, {x, 0.0});
  const auto shoved = cursor.closest(path, {1.25, 0.31});
  EXPECT_TRUE(shoved.recovery_search);
  EXPECT_NEAR(shoved.closest.sample.s, 1.25, 1e-9);
  EXPECT_NEAR(shoved.closest.cross_track_error, 0.31, 1e-9);
  // Even standing on the return leg (distance 0 there) the progress does not move to it.
  for (int k = 0; k < 50; ++k) {
    const auto on_return = cursor.closest(path, {1.25, 0.5});
    EXPECT_LE(on_return.closest.sample.s, 1.25 + 1e-9);
    EXPECT_NEAR(on_return.closest.distance, 0.5, 1e-9);
  }
  // Driving the first leg on (the robot back on it) moves the progress on, and through the turn.
  for (double x = 1.25; x <= 3.0; x += 0.01) cursor.closest(path, {x, 0.0});
  for (double phi = 0.0; phi <= tread::kPi; phi += 0.01) {
    cursor.closest(path, {3.0 + 0.25 * std::sin(phi), 0.25 - 0.25 * std::cos(phi)});
  }
  EXPECT_NEAR(cursor.progress(), 3.0 + 0.25 * tread::kPi, 0.01);
}

TEST(PathCursor, FollowsACornerThatTheRobotCuts) {
  // A right-angle polyline corner at (1, 0); the robot passes 5 cm inside it: the progress
  // goes round the corner, a step at a time (from (0.95, 0) to (1, y) the path is 0.05 + y,
  // the chord sqrt(0.05² + y²): within 1.25 times it once y > 0.08 m, eq. 8: the robot is then at most 0.09 m from it).
  tread::PathSamples p;
  for (int i = 0; i <= 200; ++i) {
    const double s = 0.01 * i;
    p.s.push_back(s);
    p.x.push_back(std::min(s, 1.0));
    p.y.push_back(std::max(0.0, s - 1.0));
    p.heading.push_back(s < 1.0 ? 0.0 : tread::kPi / 2);
    p.curvature.push_back(0.0);
    p.dcurvature.push_back(0.0);
  }
  const Path path = Path::from_samples(p);
  PathCursor cursor{0.5, 0.3};
  for (double x = 0.0; x <= 0.95; x += 0.01) cursor.closest(path, {x, 0.0});
  for (double y = 0.0; y <= 0.5; y += 0.01) {
    const auto c = cursor.closest(path, {0.95, y});
    EXPECT_FALSE(c.recovery_search);
    EXPECT_LE(c.closest.distance, 0.0901);
  }
  EXPECT_NEAR(cursor.progress(), 1.5, 0.011);
}

TEST(PathCursor, NonFinitePositionLeavesTheCursorWhereItWas) {
  const Path path = straight(5.0, 1001);
  PathCursor cursor{0.5, 0.3};
  cursor.closest(path, {0.4, 0.0});
  const std::size_t index = cursor.index();
  const auto bad = cursor.closest(path, {kNan, 0.0});
  EXPECT_TRUE(std::isnan(bad.closest.distance));
  EXPECT_EQ(cursor.index(), index);
}

TEST(PathCursor, VisitedSegmentsDoNotGrowWithPathLength) {
  // Same 5 mm spacing, paths from 100 to 100,000 samples (0.5 m to 500 m): a robot driving
  // along each visits at most search_window / spacing + 1 segments per tick, whatever the length.
  std::size_t worst_short = 0;
  for (const std::size_t n : {100u, 1000u, 10000u, 100000u}) {
    const double length = 0.005 * static_cast<double>(n - 1);
    const Path path = straight(length, n);
    PathCursor cursor{0.5, 0.3};
    std::size_t worst = 0;
    const double travel = std::min(length, 0.5);
    for (double x = 0.0; x <= travel; x += 0.02) {
      const auto c = cursor.closest(path, {x, 0.05});
      ASSERT_FALSE(c.recovery_search);
      worst = std::max(worst, c.visited_segments);
    }
    EXPECT_LE(worst, 101u) << n;
    if (n == 1000u) worst_short = worst;
    if (n > 1000u) {
      EXPECT_EQ(worst, worst_short) << n;
    }
  }
}

TEST(PathCursor, LookaheadPointIsOneLookaheadAwayOnTheLine) {
  const Path path = straight(5.0, 1001);
  PathCursor cursor{0.5, 0.3};
  const Vec2 robot{1.0, 0.1};
  const auto c = cursor.closest(path, robot);
  const auto target = cursor.lookahead(path, robot, 0.5, c.closest.sample.s);
  EXPECT_EQ(target.source, LookaheadSource::intersection);
  EXPECT_NEAR(target.point.x, 1.0 + std::sqrt(0.25 - 0.01), 1e-12);
  EXPECT_NEAR(target.point.y, 0.0, 1e-12);
  EXPECT_NEAR(tread::distance(target.point, robot), 0.5, 1e-12);
}

TEST(PathCursor, LookaheadOnACircleIsOnTheCircle) {
  const Path path = arc(1.0, tread::kPi, 2000);
  PathCursor cursor{0.5, 0.3};
  const Vec2 robot{0.0, 0.0};
  const auto c = cursor.closest(path, robot);
  const auto target = cursor.lookahead(path, robot, 0.4, c.closest.sample.s);
  EXPECT_NEAR(tread::distance(target.point, robot), 0.4, 1e-9);
  EXPECT_NEAR(tread::distance(target.point, {0.0, 1.0}), 1.0, 1e-5);  // on the circle (chords)
  // The pursuit arc to a point of the circle is the circle itself.
  EXPECT_NEAR(arc_curvature({0.0, 0.0, 0.0}, target.point), 1.0, 1e-4);
}

TEST(PathCursor, LookaheadNeverMovesBackwards) {
  const Path path = straight(5.0, 1001);
  PathCursor cursor{0.5, 0.3};
  const auto first = cursor.lookahead(path, {2.0, 0.0}, 0.5, 2.0);
  EXPECT_NEAR(first.s, 2.5, 1e-12);
  // The robot backs up and the lookahead shrinks: the point stays where it was.
  const auto second = cursor.lookahead(path, {1.8, 0.0}, 0.3, 1.8);
  EXPECT_GE(second.s, first.s);
  EXPECT_EQ(second.source, LookaheadSource::held);
  EXPECT_NEAR(second.point.x, 2.5, 1e-12);
  // Moving forward again, it moves forward with the robot.
  const auto third = cursor.lookahead(path, {2.4, 0.0}, 0.5, 2.4);
  EXPECT_NEAR(third.s, 2.9, 1e-12);
}

TEST(PathCursor, LookaheadExtendsAlongTheFinalTangentPastTheEnd) {
  const Path path = arc(1.0, tread::kPi / 2, 800);  // ends at (1, 1) heading +y
  PathCursor cursor{0.5, 0.3};
  const Vec2 robot{1.0, 0.9};
  const auto target = cursor.lookahead(path, robot, 0.5, path.length() - 0.1);
  EXPECT_EQ(target.source, LookaheadSource::extension);
  EXPECT_NEAR(target.point.x, 1.0, 1e-9);
  EXPECT_NEAR(target.point.y, 1.4, 1e-9);
  EXPECT_NEAR(target.s, path.length() + 0.4, 1e-9);
}

TEST(PathCursor, FarOffThePathAimsOneLookaheadAlongIt) {
  const Path path = straight(5.0, 1001);
  PathCursor cursor{0.5, kInf};
  const Vec2 robot{0.3, 0.8};  // farther than the lookahead from the path
  const auto c = cursor.closest(path, robot);
  const auto target = cursor.lookahead(path, robot, 0.5, c.closest.sample.s);
  EXPECT_EQ(target.source, LookaheadSource::along_path);
  EXPECT_NEAR(target.point.x, 0.8, 1e-12);
  EXPECT_NEAR(target.point.y, 0.0, 1e-12);
}

TEST(PathCursor, PerTickQueriesDoNotAllocate) {
  const Path path = arc(2.0, tread::kPi, 4000);
  PathCursor cursor{0.5, 0.3};
  tread::testing::AllocationCounter counter;
  double sum = 0.0;
  for (double phi = 0.0; phi < 3.0; phi += 0.01) {
    const Vec2 robot{2.0 * std::sin(phi), 2.0 - 2.05 * std::cos(phi)};
    const auto c = cursor.closest(path, robot);
    sum += cursor.lookahead(path, robot, 0.4, c.closest.sample.s).s;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sum, 0.0);
}

TEST(PathCursor, ResetStartsOver) {
  const Path path = straight(5.0, 1001);
  PathCursor cursor{0.5, 0.3};
  for (double x = 0.0; x < 2.0; x += 0.02) {
    cursor.lookahead(path, {x, 0.0}, 0.4, cursor.closest(path, {x, 0.0}).closest.sample.s);
  }
  EXPECT_GT(cursor.index(), 0u);
  cursor.reset();
  EXPECT_EQ(cursor.index(), 0u);
  EXPECT_LT(cursor.lookahead_s(), 0.0);
  EXPECT_NEAR(cursor.closest(path, {0.1, 0.0}).closest.sample.s, 0.1, 1e-12);
}
