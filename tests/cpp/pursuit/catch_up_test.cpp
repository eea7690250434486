// Catch-up after a hold (issue 12): a robot held still for 0.8 s on a 1.2 m/s plan is never told
// to exceed the plan's limits; the rest of the plan is re-timed from the measured state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tread/geometry/pose2.hpp"
#include "tread/pursuit/pure_pursuit.hpp"
#include "tread/trajectory/trajectory.hpp"

using tread::Path;
using tread::Pose2;
using tread::PurePursuit;
using tread::PursuitOutput;
using tread::Trajectory;

namespace {

constexpr double kDt = 0.01;
constexpr double kTrack = 0.3;

// A robot that drives exactly the command for one tick.
Pose2 drive(const Pose2& p, const PursuitOutput& out, double dt) {
  return Pose2::make(p.x + out.v * dt * std::cos(p.heading), p.y + out.v * dt * std::sin(p.heading),
                     p.heading + out.omega * dt);
}

struct HoldRun {
  double peak_speed = 0.0;          // largest |v| commanded after the hold began, m/s
  double peak_wheel_speed = 0.0;    // m/s
  double peak_speed_rate = 0.0;     // largest rise of |v| per second between ticks after release, m/s²
  bool done = false;
};

// Drives the plan, holds the robot still (pose fixed, measured speed 0) from t = 1.5 s for 0.8 s,
// then lets it go on.
HoldRun run_with_hold(const Trajectory& plan, const Path& path) {
  tread::PurePursuitConfig config;
  config.track_width = kTrack;
  PurePursuit pursuit(path, plan, config);
  Pose2 pose = plan.start_state().pose;
  HoldRun r;
  double last_v = 0.0;
  for (int k = 0; k < 3000 && !pursuit.done(); ++k) {
    const double t = k * kDt;
    const bool held = t >= 1.5 && t < 2.3;
    const PursuitOutput out = pursuit.update(pose, kDt, held ? 0.0 : last_v);
    if (t >= 1.5) {
      r.peak_speed = std::max(r.peak_speed, std::abs(out.v));
      r.peak_wheel_speed = std::max({r.peak_wheel_speed, std::abs(out.left_velocity), std::abs(out.right_velocity)});
    }
    if (t >= 2.3) r.peak_speed_rate = std::max(r.peak_speed_rate, (std::abs(out.v) - std::abs(last_v)) / kDt);
    if (!held) pose = drive(pose, out, kDt);
    last_v = held ? 0.0 : out.v;
  }
  r.done = pursuit.done();
  return r;
}

}  // namespace

// The reproducer of issue 12 part 2 (catch-up re-timing): before eq. 6b (docs/pursuit.md) it
// failed with a peak of 3.16 m/s commanded, 3.20 m/s at a wheel and a 316 m/s² step.
TEST(CatchUp, AHeldRobotIsNeverToldToExceedThePlansLimits) {
  const Path path = Path::quintic({{0, 0, 0}, {6, 0.5, 0}});
  const Trajectory plan = Trajectory::generate(
      path, {.max_velocity = 1.2, .max_acceleration = 2.0, .track_width = kTrack, .max_wheel_speed = 1.25});
  const HoldRun r = run_with_hold(plan, path);
  ASSERT_TRUE(r.done);
  EXPECT_LE(r.peak_speed, 1.2 + 1e-9);        // the issue measured 1.93 m/s here
  EXPECT_LE(r.peak_wheel_speed, 1.25 + 1e-9);
  EXPECT_LE(r.peak_speed_rate, 2.0 + 1e-6);   // speeds up at most at the plan's acceleration
}
