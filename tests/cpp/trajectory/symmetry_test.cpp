// Trajectory::mirrored() and Trajectory::flipped(): the geometry mapped, the timing kept exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "error_message.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/geometry/field.hpp"
#include "tread/trajectory/trajectory.hpp"

using tread::Constraints;
using tread::FieldSize;
using tread::kPi;
using tread::Path;
using tread::Pose2;
using tread::Trajectory;
using tread::TrajectoryState;

namespace {
constexpr FieldSize kField{16.54, 8.07};
constexpr double kTol = 1e-12;

Constraints robot() {
  Constraints c;
  c.max_velocity = 3.0;
  c.max_acceleration = 2.5;
  c.max_centripetal_acceleration = 2.0;
  c.track_width = 0.6;
  c.max_wheel_speed = 3.2;
  return c;
}

const Path& slalom() {
  static const Path path = Path::quintic({{1.0, 1.0, 0.0}, {3.0, 2.5, 0.8}, {5.0, 1.0, -1.2}, {7.0, 3.0, 0.0}});
  return path;
}

/** Plain, backwards, jerk-limited, and joined trajectories. */
std::vector<Trajectory> test_trajectories() {
  Constraints backwards = robot();
  backwards.reversed = true;
  Constraints jerk = robot();
  jerk.max_jerk = 8.0;
  Constraints first = robot();
  first.end_velocity = 1.0;
  Constraints second = robot();
  second.start_velocity = 1.0;
  const Trajectory a = Trajectory::generate(Path::quintic({{1.0, 1.0, 0.0}, {3.0, 2.0, 0.5}}), first);
  const Trajectory b = Trajectory::generate(Path::quintic({{3.0, 2.0, 0.5}, {5.0, 1.0, -0.5}}), second);
  return {Trajectory::generate(slalom(), robot()), Trajectory::generate(slalom(), backwards),
          Trajectory::generate(slalom(), jerk), a.then(b)};
}

void expect_pose_near(const Pose2& actual, double x, double y, double heading, double t) {
  EXPECT_NEAR(actual.x, x, kTol) << "t " << t;
  EXPECT_NEAR(actual.y, y, kTol) << "t " << t;
  EXPECT_NEAR(tread::angle_difference(actual.heading, heading), 0.0, kTol) << "t " << t;
}

std::vector<double> probe_times(const Trajectory& trajectory) {
  std::vector<double> out;
  for (int i = 0; i <= 400; ++i) out.push_back(trajectory.duration() * i / 400.0);
  return out;
}
}  // namespace

TEST(TrajectorySymmetry, MirroredTrajectoryKeepsItsTimingAndMirrorsItsGeometry) {
  for (const Trajectory& original : test_trajectories()) {
    const Trajectory mirrored = original.mirrored(kField);
    EXPECT_EQ(mirrored.duration(), original.duration());
    EXPECT_EQ(mirrored.length(), original.length());
    EXPECT_EQ(mirrored.jerk_free_duration(), original.jerk_free_duration());
    EXPECT_EQ(mirrored.size(), original.size());
    for (double t : probe_times(original)) {
      const TrajectoryState o = original.sample(t);
      const TrajectoryState m = mirrored.sample(t);
      EXPECT_EQ(m.t, o.t);
      EXPECT_EQ(m.s, o.s);
      EXPECT_EQ(m.velocity, o.velocity);
      EXPECT_EQ(m.acceleration, o.acceleration);
      EXPECT_EQ(m.jerk, o.jerk);
      expect_pose_near(m.pose, kField.length - o.pose.x, o.pose.y, kPi - o.pose.heading, t);
      EXPECT_NEAR(m.curvature, -o.curvature, kTol);
      EXPECT_NEAR(m.angular_velocity, -o.angular_velocity, kTol);
      EXPECT_NEAR(m.left_velocity, o.right_velocity, kTol);
      EXPECT_NEAR(m.right_velocity, o.left_velocity, kTol);
      EXPECT_NEAR(m.left_acceleration, o.right_acceleration, 1e-9);
      EXPECT_NEAR(m.right_acceleration, o.left_acceleration, 1e-9);
    }
    for (double s : {0.0, 0.3, 1.7, original.length()}) EXPECT_EQ(mirrored.time_at_distance(s), original.time_at_distance(s));
  }
}

TEST(TrajectorySymmetry, FlippedTrajectoryKeepsEverythingButThePose) {
  for (const Trajectory& original : test_trajectories()) {
    const Trajectory flipped = original.flipped(kField);
    EXPECT_EQ(flipped.duration(), original.duration());
    for (double t : probe_times(original)) {
      const TrajectoryState o = original.sample(t);
      const TrajectoryState f = flipped.sample(t);
      EXPECT_EQ(f.s, o.s);
      EXPECT_EQ(f.velocity, o.velocity);
      EXPECT_EQ(f.acceleration, o.acceleration);
      expect_pose_near(f.pose, kField.length - o.pose.x, kField.width - o.pose.y, o.pose.heading + kPi, t);
      EXPECT_NEAR(f.curvature, o.curvature, kTol);
      EXPECT_NEAR(f.angular_velocity, o.angular_velocity, kTol);
      EXPECT_NEAR(f.left_velocity, o.left_velocity, kTol);
      EXPECT_NEAR(f.right_velocity, o.right_velocity, kTol);
    }
  }
}

TEST(TrajectorySymmetry, TwiceIsTheIdentityAndFlippedThenMirroredIsTheOtherMirror) {
  for (const Trajectory& original : test_trajectories()) {
    const Trajectory twice = original.mirrored(kField).mirrored(kField);
    const Trajectory other = original.flipped(kField).mirrored(kField);
    for (double t : probe_times(original)) {
      const TrajectoryState o = original.sample(t);
      expect_pose_near(twice.sample(t).pose, o.pose.x, o.pose.y, o.pose.heading, t);
      expect_pose_near(other.sample(t).pose, o.pose.x, kField.width - o.pose.y, -o.pose.heading, t);
      EXPECT_NEAR(other.sample(t).curvature, -o.curvature, kTol);
    }
  }
}

TEST(TrajectorySymmetry, PlanningTheMirroredPathTakesTheSameTime) {
  for (Constraints c : {robot(), [] { Constraints j = robot(); j.max_jerk = 8.0; return j; }()}) {
    const Trajectory planned = Trajectory::generate(slalom(), c);
    for (const Path& mapped : {slalom().mirrored(kField), slalom().flipped(kField)}) {
      const Trajectory replanned = Trajectory::generate(mapped, c);
      EXPECT_NEAR(replanned.duration(), planned.duration(), 1e-9 * planned.duration());
    }
    // And it is the mirrored trajectory: the same states at every time.
    const Trajectory replanned = Trajectory::generate(slalom().mirrored(kField), c);
    const Trajectory mirrored = planned.mirrored(kField);
    for (double t : probe_times(planned)) {
      const TrajectoryState a = replanned.sample(t);
      const TrajectoryState b = mirrored.sample(t);
      EXPECT_NEAR(a.s, b.s, 1e-9);
      EXPECT_NEAR(a.velocity, b.velocity, 1e-9);
      expect_pose_near(a.pose, b.pose.x, b.pose.y, b.pose.heading, t);
    }
  }
}

TEST(TrajectorySymmetry, RejectsAFieldThatIsNotPositive) {
  const Trajectory trajectory = Trajectory::generate(slalom(), robot());
  EXPECT_EQ(tread::testing::message_of([&] { (void)trajectory.mirrored({0.0, 8.07}); }),
            "field.length must be finite and > 0, got 0");
  EXPECT_EQ(tread::testing::message_of([&] { (void)trajectory.flipped({16.54, INFINITY}); }),
            "field.width must be finite and > 0, got inf");
}
