// Every error path of the trajectory layer, against its message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "trajectory_test_support.hpp"
#include "tread/trajectory/trajectory.hpp"

using tread::Constraints;
using tread::Path;
using tread::Trajectory;
using namespace tread::testing;

namespace {

// 1 m straight, a 0.5 m radius arc of 1.5 rad, 2 m straight: three waypoint segments.
Path test_path() { return make_path({line_piece(1.0), arc_piece(0.5, 1.5), line_piece(2.0)}); }

Constraints test_constraints() {
  Constraints c;
  c.max_velocity = 3.0;
  c.max_acceleration = 2.5;
  c.max_centripetal_acceleration = 2.0;
  return c;
}

std::string generate_message(Constraints c) {
  const Path path = test_path();
  return message_of([&] { (void)Trajectory::generate(path, c); });
}

}  // namespace

TEST(TrajectoryErrors, EachFieldNamesItsRule) {
  const auto with = [](auto edit) {
    Constraints c = test_constraints();
    edit(c);
    return generate_message(c);
  };
  EXPECT_EQ(with([](Constraints& c) { c.max_velocity = 0.0; }), "max_velocity must be in [1e-06, 1e+06] or inf (no limit), got 0");
  EXPECT_EQ(with([](Constraints& c) { c.max_velocity = std::nan(""); }), "max_velocity must be in [1e-06, 1e+06] or inf (no limit), got nan");
  EXPECT_EQ(with([](Constraints& c) { c.max_acceleration = 0.0; }),
            "max_acceleration must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(with([](Constraints& c) { c.max_deceleration = 0.0; }),
            "max_deceleration must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(with([](Constraints& c) { c.max_centripetal_acceleration = 0.0; }),
            "max_centripetal_acceleration must be in [1e-06, 1e+06] or inf (no limit), got 0");
  EXPECT_EQ(with([](Constraints& c) { c.max_centripetal_acceleration = std::nan(""); }),
            "max_centripetal_acceleration must be in [1e-06, 1e+06] or inf (no limit), got nan");
  EXPECT_EQ(with([](Constraints& c) { c.max_angular_velocity = -1.0; }),
            "max_angular_velocity must be in [1e-06, 1e+06] or inf (no limit), got -1");
  EXPECT_EQ(with([](Constraints& c) { c.track_width = -1.0; }), "track_width must be in [0.01, 10] or 0 (no wheels modelled), got -1");
  EXPECT_EQ(with([](Constraints& c) { c.max_wheel_speed = 2.0; }),
            "track_width must be > 0 when max_wheel_speed is set, got 0");
  EXPECT_EQ(with([](Constraints& c) { c.max_wheel_acceleration = 2.0; }),
            "track_width must be > 0 when max_wheel_acceleration is set, got 0");
  EXPECT_EQ(with([](Constraints& c) { c.track_width = 0.5; c.max_wheel_speed = 0.0; }),
            "max_wheel_speed must be in [1e-06, 1e+06] or inf (no limit), got 0");
  EXPECT_EQ(with([](Constraints& c) { c.track_width = 0.5; c.max_wheel_acceleration = 0.0; }),
            "max_wheel_acceleration must be in [1e-06, 1e+06] or inf (no limit), got 0");
  EXPECT_EQ(with([](Constraints& c) { c.max_jerk = 0.0; }), "max_jerk must be in [1e-06, 1e+06] or inf (no limit), got 0");
  EXPECT_EQ(with([](Constraints& c) { c.start_velocity = -1.0; }), "start_velocity must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(with([](Constraints& c) { c.end_velocity = INFINITY; }), "end_velocity must be finite and in [0, 1e+06], got inf");
}

TEST(TrajectoryErrors, VelocityZonesAreValidated) {
  const auto with_zone = [](tread::VelocityZone zone) {
    Constraints c = test_constraints();
    c.velocity_zones = {{0.1, 0.2, 1.0}, zone};
    return generate_message(c);
  };
  EXPECT_EQ(with_zone({-1.0, 0.5, 1.0}), "velocity_zones[1].start_distance must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(with_zone({1.0, 0.5, 1.0}),
            "velocity_zones[1].end_distance must be finite and > start_distance 1, got 0.5");
  EXPECT_EQ(with_zone({0.0, 0.5, 0.0}), "velocity_zones[1].max_velocity must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(with_zone({9.0, 10.0, 1.0}),
            "velocity_zones[1].start_distance must be < the path length 3.75 m, got 9");
  // A zone may run past the end of the path: it is clamped.
  EXPECT_EQ(with_zone({3.0, 10.0, 1.0}), "no exception");
}

TEST(TrajectoryErrors, StartVelocityAboveALimitNamesTheLimitAndPlace) {
  Constraints c = test_constraints();
  c.start_velocity = 4.0;
  EXPECT_EQ(generate_message(c),
            "start_velocity must be <= 3 m/s, the max_velocity limit at distance 0 m in waypoint "
            "segment 0, got 4");
  c.start_velocity = 2.0;
  c.velocity_zones = {{0.0, 0.5, 1.0}};
  EXPECT_EQ(generate_message(c),
            "start_velocity must be <= 1 m/s, the velocity_zones[0].max_velocity limit at distance 0 m "
            "in waypoint segment 0, got 2");
}

TEST(TrajectoryErrors, StartVelocityThatCannotSlowDownInTimeNamesTheCorner) {
  Constraints c = test_constraints();
  c.start_velocity = 2.5;
  // The arc allows sqrt(2 * 0.5) = 1 m/s; braking at 2.5 m/s² over its first metre gives sqrt(6).
  EXPECT_EQ(generate_message(c),
            "start_velocity must be <= 2.4545 m/s to slow down in time for the "
            "max_centripetal_acceleration limit at distance 1.005 m in waypoint segment 1 with "
            "max_deceleration 2.5 m/s², got 2.5");
  c.track_width = 0.6;
  c.max_wheel_acceleration = 1.0;
  c.start_velocity = 1.5;
  // The curvature jumps where the arc starts (within one 5 mm step of the path): the wheels
  // change speed there in almost no time.
  EXPECT_EQ(generate_message(c),
            "start_velocity must be <= 1.4167 m/s to slow down in time for the max_wheel_acceleration "
            "limit at distance 1 m in waypoint segment 1 with max_deceleration 2.5 m/s² and "
            "max_wheel_acceleration 1 m/s², got 1.5");
}

TEST(TrajectoryErrors, EndVelocityAboveALimitOrUnreachable) {
  Constraints c = test_constraints();
  c.max_velocity = 2.0;
  c.end_velocity = 2.9;
  EXPECT_EQ(generate_message(c),
            "end_velocity must be <= 2 m/s, the max_velocity limit at distance 3.75 m in waypoint "
            "segment 2, got 2.9");
  c.max_velocity = 5.0;
  c.end_velocity = 3.9;
  // Leaving the arc at 1 m/s, 2 m of acceleration at 2.5 m/s² reach sqrt(11).
  EXPECT_EQ(generate_message(c),
            "end_velocity must be <= 3.3166 m/s, the fastest reachable at the end of the path "
            "(3.75 m) accelerating at max_acceleration 2.5 m/s² after the max_centripetal_acceleration "
            "limit at distance 1.75 m in waypoint segment 2, got 3.9");
  const Path line = make_path({line_piece(1.0)});
  Constraints d = test_constraints();
  d.end_velocity = 2.5;
  EXPECT_EQ(message_of([&] { (void)Trajectory::generate(line, d); }),
            "end_velocity must be <= 2.236 m/s, the fastest reachable at the end of the path (1 m) "
            "accelerating at max_acceleration 2.5 m/s² from start_velocity 0 m/s, got 2.5");
}

TEST(TrajectoryErrors, JerkHoldThatDoesNotFit) {
  Constraints c = test_constraints();
  c.max_jerk = 0.1;
  c.start_velocity = 1.0;
  c.end_velocity = 1.0;
  EXPECT_EQ(generate_message(c),
            "max_jerk must be large enough that start_velocity and end_velocity can each be held for "
            "half a jerk ramp within the path's 3.75 m (needs 25 m), got 0.1");
}

TEST(TrajectoryErrors, JoinChecksEveryJoint) {
  const Path first = make_path({line_piece(1.0)});
  const Path second = make_path({line_piece(1.0)}, 0.005, {1.0, 0.0, 0.0});
  const Path elsewhere = make_path({line_piece(1.0)}, 0.005, {1.5, 0.0, 0.0});
  const Path turned = make_path({line_piece(1.0)}, 0.005, {1.0, 0.0, 0.5});
  Constraints a = test_constraints();
  a.end_velocity = 1.0;
  Constraints b = test_constraints();
  b.start_velocity = 1.0;
  const Trajectory t1 = Trajectory::generate(first, a);
  EXPECT_EQ(message_of([&] { (void)Trajectory::join({}); }), "parts size must be at least 1, got 0");
  EXPECT_EQ(message_of([&] { (void)t1.then(Trajectory::generate(second, test_constraints())); }),
            "parts[1] start velocity must be equal to the end velocity of parts[0] (1 m/s) to chain "
            "the motion; generate it with start_velocity = the previous end_velocity, got 0");
  EXPECT_EQ(message_of([&] { (void)t1.then(Trajectory::generate(elsewhere, b)); }),
            "parts[1] start position offset must be <= 1e-6 m from the end of parts[0] (1, 0), got 0.5");
  EXPECT_EQ(message_of([&] { (void)t1.then(Trajectory::generate(turned, b)); }),
            "parts[1] start heading must be equal to the end heading of parts[0] (0 rad), got 0.5");
  Constraints wide = b;
  wide.track_width = 0.5;
  EXPECT_EQ(message_of([&] { (void)t1.then(Trajectory::generate(second, wide)); }),
            "parts[1] track_width must be equal to the track_width of parts[0] (0 m), got 0.5");
  EXPECT_EQ(message_of([&] { (void)t1.then(Trajectory::generate(second, b)); }), "no exception");
}
