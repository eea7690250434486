// Trajectory::from_samples: exact at the samples, stopped at every sign change of the velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "error_message.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/trajectory/trajectory.hpp"

using tread::Pose2;
using tread::TimedSample;
using tread::Trajectory;

namespace {

using tread::testing::message_of;

// A robot on a circle of radius 2 m whose speed v(t) = cos(t) changes sign at t = pi/2 (between
// samples 0.1 s apart): position and heading in closed form, the heading the robot's.
std::vector<TimedSample> circle_samples() {
  std::vector<TimedSample> samples;
  for (int i = 0; i <= 30; ++i) {
    const double t = 0.1 * i;
    const double s = std::sin(t);  // arc length travelled (signed)
    const double angle = s / 2.0;
    samples.push_back({t, Pose2::make(2.0 * std::sin(angle), 2.0 - 2.0 * std::cos(angle), angle), std::cos(t)});
  }
  return samples;
}

TEST(TrajectoryFromSamples, PassesThroughEverySampleExactly) {
  const std::vector<TimedSample> samples = circle_samples();
  const Trajectory trajectory = Trajectory::from_samples(samples, 0.5);
  EXPECT_NEAR(trajectory.duration(), 3.0, 1e-12);
  for (const TimedSample& s : samples) {
    const tread::TrajectoryState state = trajectory.sample(s.t);
    EXPECT_NEAR(state.pose.x, s.pose.x, 1e-12) << s.t;
    EXPECT_NEAR(state.pose.y, s.pose.y, 1e-12) << s.t;
    EXPECT_NEAR(tread::angle_difference(state.pose.heading, s.pose.heading), 0.0, 1e-9) << s.t;
    EXPECT_NEAR(state.velocity, s.velocity, 1e-12) << s.t;
  }
}

TEST(TrajectoryFromSamples, StopsAtTheInterpolatedSignChangeAndDrivesOneWayEachSide) {
  const std::vector<TimedSample> samples = circle_samples();
  const Trajectory trajectory = Trajectory::from_samples(samples);
  // Linear interpolation of cos between t = 1.5 and 1.6.
  const double a = std::cos(1.5), b = std::cos(1.6);
  const double crossing = 1.5 + 0.1 * a / (a - b);
  EXPECT_NEAR(crossing, std::acos(0.0), 1e-3);
  EXPECT_NEAR(trajectory.sample(crossing).velocity, 0.0, 1e-12);
  for (int i = 0; i <= 600; ++i) {
    const double t = 0.005 * i;
    const double v = trajectory.sample(t).velocity;
    if (t < crossing - 1e-9) {
      EXPECT_GE(v, 0.0) << t;
    }
    if (t > crossing + 1e-9) {
      EXPECT_LE(v, 0.0) << t;
    }
  }
  // The backward part retraces the circle: the robot ends where it was at t = pi - 3.
  const tread::TrajectoryState end = trajectory.end_state();
  EXPECT_NEAR(end.pose.x, samples.back().pose.x, 1e-12);
}

TEST(TrajectoryFromSamples, ErrorsNameTheSample) {
  std::vector<TimedSample> samples = circle_samples();
  samples[3].t = 0.25;
  samples[4].t = 0.25;
  EXPECT_EQ(message_of([&] { Trajectory::from_samples(samples); }),
            "samples[4].t must be > the previous sample's t (0.25 s), got 0.25");
  samples = circle_samples();
  samples[2].pose.x = std::nan("");
  EXPECT_NE(message_of([&] { Trajectory::from_samples(samples); }).find("x"), std::string::npos);
  const std::vector<TimedSample> still = {{0.0, Pose2::make(1, 1, 0), 0.0}, {1.0, Pose2::make(1, 1, 0.5), 0.0}};
  EXPECT_EQ(message_of([&] { Trajectory::from_samples(still); }),
            "samples never move the robot (every sample at one position)");
  EXPECT_NE(message_of([&] { Trajectory::from_samples(circle_samples(), -1.0); }).find("track_width"),
            std::string::npos);
}

}  // namespace
