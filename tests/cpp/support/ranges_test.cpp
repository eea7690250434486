// Issue 10 part 3 in C++: parameters are checked against their physical range (ranges.hpp), not
// only their sign, so finite accepted input never gives a non-finite result.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "error_message.hpp"
#include "tread/follow/closed_loop.hpp"
#include "tread/follow/follower.hpp"
#include "tread/path/path.hpp"
#include "tread/pursuit/trajectory_path.hpp"
#include "tread/ranges.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/sim/model_feedforward.hpp"
#include "tread/trajectory/trajectory.hpp"

using tread::Constraints;
using tread::DrivetrainParams;
using tread::DrivetrainSim;
using tread::Path;
using tread::Pose2;
using tread::SensorParams;
using tread::Trajectory;
using tread::testing::message_of;

namespace {

const double kNan = std::nan("");
constexpr double kDenormal = 5e-324;

Path s_curve() { return Path::quintic({{0, 0, 0}, {2, 1, 0}}); }

bool all_finite(const Trajectory& t) {
  if (!std::isfinite(t.duration())) return false;
  for (int i = 0; i <= 50; ++i) {
    const auto s = t.sample(t.duration() * i / 50.0);
    for (double v : {s.pose.x, s.pose.y, s.pose.heading, s.velocity, s.acceleration, s.curvature}) {
      if (!std::isfinite(v)) return false;
    }
  }
  return true;
}

}  // namespace

TEST(Ranges, RequireRangeNamesTheParameterTheRangeAndTheValue) {
  EXPECT_EQ(message_of([] { tread::require_range("wheel_radius", kDenormal, tread::range::kWheelRadius); }),
            "wheel_radius must be finite and in [0.001, 1], got 5e-324");
  EXPECT_EQ(message_of([] { tread::require_limit("max_jerk", 1e-300); }),
            "max_jerk must be in [1e-06, 1e+06] or inf (no limit), got 1e-300");
  EXPECT_EQ(message_of([] { tread::require_limit("max_jerk", std::numeric_limits<double>::infinity()); }),
            "no exception");
}

TEST(Ranges, ConstraintsAtTheEdgeOfFloatsAreRejected) {
  const auto with = [](auto edit) {
    Constraints c{.max_velocity = 2.0, .max_acceleration = 2.0};
    edit(c);
    return message_of([&] { c.validate(); });
  };
  EXPECT_EQ(with([](Constraints& c) { c.max_velocity = 1e-300; }),
            "max_velocity must be in [1e-06, 1e+06] or inf (no limit), got 1e-300");
  EXPECT_EQ(with([](Constraints& c) { c.max_acceleration = 1e-300; }),
            "max_acceleration must be finite and in [1e-06, 1e+06], got 1e-300");
  EXPECT_EQ(with([](Constraints& c) { c.track_width = 1e300; }),
            "track_width must be in [0.01, 10] or 0 (no wheels modelled), got 1e+300");
  EXPECT_EQ(with([](Constraints& c) { c.max_centripetal_acceleration = kDenormal; }),
            "max_centripetal_acceleration must be in [1e-06, 1e+06] or inf (no limit), got 5e-324");
}

TEST(Ranges, ConstraintsAtTheEndsOfTheirRangesGiveFiniteTrajectories) {
  const Path path = s_curve();
  for (Constraints c : {Constraints{.max_velocity = 1e-6, .max_acceleration = 1e-6},
                        Constraints{.max_velocity = 1e6, .max_acceleration = 1e6},
                        Constraints{.max_velocity = 1.0, .max_acceleration = 1.0, .max_jerk = 1e-6},
                        Constraints{.max_velocity = 1.0, .max_acceleration = 1.0, .track_width = 10.0,
                                    .max_wheel_speed = 1e-6}}) {
    EXPECT_TRUE(all_finite(Trajectory::generate(path, c))) << c.max_velocity << " " << c.max_jerk;
  }
}

TEST(Ranges, DrivetrainParametersAreRangeChecked) {
  DrivetrainParams p = DrivetrainParams::frc_kitbot();
  p.wheel_radius = kDenormal;
  EXPECT_EQ(message_of([&] { DrivetrainSim sim(p); }), "wheel_radius must be finite and in [0.001, 1], got 5e-324");
  p = DrivetrainParams::frc_kitbot();
  p.motor.free_speed = kDenormal;
  EXPECT_EQ(message_of([&] { DrivetrainSim sim(p); }), "motor.free_speed must be finite and in [1, 1e+05], got 5e-324");
  SensorParams s;
  s.encoder_ticks_per_revolution = kDenormal;
  EXPECT_EQ(message_of([&] { DrivetrainSim sim(DrivetrainParams::frc_kitbot(), s); }),
            "encoder_ticks_per_revolution must be in [1, 1e+09] or 0 (ideal encoder), got 5e-324");
}

TEST(Ranges, SimulatorPosesMustBeFiniteAndOnAField) {
  EXPECT_EQ(message_of([] { DrivetrainSim sim(DrivetrainParams::frc_kitbot(), {}, Pose2{kNan, 0.0, 0.0}); }),
            "pose.x must be finite and in [-1e+06, 1e+06], got nan");
  DrivetrainSim sim(DrivetrainParams::frc_kitbot(), {}, Pose2{1.0, 2.0, 0.5});
  EXPECT_EQ(message_of([&] { sim.reset(Pose2{0.0, kNan, 0.0}); }),
            "pose.y must be finite and in [-1e+06, 1e+06], got nan");
  EXPECT_DOUBLE_EQ(sim.pose().x, 1.0);  // a rejected reset leaves the state as it was
}

TEST(Ranges, RobotsAtTheEndsOfTheRangesSimulateFinitely) {
  for (double radius : {1e-3, 1.0}) {
    DrivetrainParams p = DrivetrainParams::frc_kitbot();
    p.wheel_radius = radius;
    DrivetrainSim sim(p);
    tread::SimStepResult r;
    for (int k = 0; k < 50; ++k) r = sim.step(12.0, 11.0, 0.01);
    EXPECT_TRUE(std::isfinite(r.state.pose.x) && std::isfinite(r.state.pose.heading)) << radius;
  }
}

TEST(Ranges, ClosedLoopAndResamplingWorkIsBounded) {
  const Path path = s_curve();
  const Trajectory plan = Trajectory::generate(path, {.max_velocity = 2.0, .max_acceleration = 2.0,
                                                      .track_width = 0.56, .max_wheel_speed = 3.0});
  EXPECT_EQ(message_of([&] { (void)tread::path_from_trajectory(plan, 1e-12); }).substr(0, 41),
            "spacing must be at least length / 1000000");
  tread::FollowerConfig config;
  config.track_width = 0.56;
  config.feedforward = tread::model_feedforward(DrivetrainParams::frc_kitbot());
  tread::Follower follower(path, plan, config);
  DrivetrainSim sim(DrivetrainParams::frc_kitbot());
  // dt itself is in [1e-6, 1] s (tread/tick.hpp); the tick count is bounded on its own.
  EXPECT_EQ(message_of([&] { (void)tread::run_closed_loop(follower, sim, 1e-3, 1e4); }),
            "dt must be at least max_time / 500000 = 0.02 s (at most 500000 ticks), got 0.001");
  EXPECT_EQ(message_of([&] { (void)tread::run_closed_loop(follower, sim, 1e-300, 5.0); }).substr(0, 26),
            "dt must be within [1e-6, 1");
  config.telemetry_capacity = std::size_t{1} << 40;
  EXPECT_EQ(message_of([&] { config.validate(); }), "telemetry_capacity must be at most 262144 records, got 1099511627776");
}

TEST(Ranges, CircleIntersectionOutsideTheRangesIsNoIntersection) {
  const Path path = s_curve();
  EXPECT_FALSE(path.circle_intersection({1e300, 0.0}, 0.5, 0.0).has_value());
  EXPECT_FALSE(path.circle_intersection({0.0, 0.0}, 1e300, 0.0).has_value());
  const auto hit = path.circle_intersection({0.0, 0.0}, 1.0, 0.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(std::hypot(hit->x, hit->y), 1.0, 1e-9);
}
