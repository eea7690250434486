// Recovery after a shove: the pursuit drives the whole route or faults, and never moves its
// progress past path the robot has not driven (issue 9, part 2). Routes that come back near
// themselves: a hairpin, a figure-eight whose legs cross, an out-and-back on one line, and a
// VEX-skills-like route through one tile twice; PurePursuit alone on a kinematic robot and the
// Follower on DrivetrainSim. The oracle (route_coverage.hpp) sees only the robot's positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "route_coverage.hpp"
#include "tread/follow/follower.hpp"
#include "tread/pursuit/pure_pursuit.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/sim/model_feedforward.hpp"

using tread::Constraints;
using tread::ExitReason;
using tread::Path;
using tread::Pose2;
using tread::PurePursuit;
using tread::PurePursuitConfig;
using tread::PursuitFault;
using tread::PursuitOutput;
using tread::PursuitState;
using tread::Trajectory;
using tread::Vec2;
using tread::pursuit_test::first_skip;
using tread::pursuit_test::first_unvisited;
using tread::pursuit_test::RouteLog;

namespace {

constexpr double kDt = 0.01;

// 1 m/s after 0.5 s: at t = 1.5 s the robot is 1.25 m along the hairpin's first leg.
const Constraints kLimits{.max_velocity = 1.0, .max_acceleration = 2.0,
                          .max_centripetal_acceleration = 2.0, .track_width = 0.5,
                          .max_wheel_speed = 2.0};

// A shove: at `time` s the robot is moved `sideways` m to its left (negative: right).
struct Shove {
  double time = 0.0;
  double sideways = 0.0;
};

Pose2 shoved(const Pose2& pose, double sideways) {
  return Pose2::make(pose.x - sideways * std::sin(pose.heading),
                     pose.y + sideways * std::cos(pose.heading), pose.heading);
}

struct Outcome {
  PursuitState state = PursuitState::following;
  PursuitFault fault = PursuitFault::none;
  ExitReason exit_reason = ExitReason::none;
  RouteLog log;
  double final_error = 0.0;  // m from the goal at the end
  double largest_jump = 0.0; // largest forward step of the progress in one tick, m
};

std::string describe(const Outcome& o) {
  return "state " + std::to_string(static_cast<int>(o.state)) + ", fault " +
         std::to_string(static_cast<int>(o.fault)) + ", exit " +
         std::to_string(static_cast<int>(o.exit_reason)) + ", final error " +
         std::to_string(o.final_error) + " m, largest progress step " +
         std::to_string(o.largest_jump) + " m";
}

// A robot whose wheels follow their targets through a first-order lag (0.05 s).
Outcome run_pursuit(const Path& path, Shove shove, PurePursuitConfig config = {.track_width = 0.5}) {
  const Trajectory plan = Trajectory::generate(path, kLimits);
  PurePursuit pursuit(path, plan, config);
  Pose2 pose = plan.start_state().pose;
  double left = 0.0;
  double right = 0.0;
  Outcome o;
  const int shove_tick = static_cast<int>(std::lround(shove.time / kDt));
  const int ticks = static_cast<int>((plan.duration() + 6.0) / kDt);
  for (int k = 0; k < ticks && !pursuit.done(); ++k) {
    if (k == shove_tick) pose = shoved(pose, shove.sideways);
    const PursuitOutput& out = pursuit.update(pose, kDt);
    if (!o.log.progress.empty()) {
      o.largest_jump = std::max(o.largest_jump, out.closest.s - o.log.progress.back());
    }
    o.log.add(pose.translation(), out.closest.s);
    const double a = 1.0 - std::exp(-kDt / 0.05);
    left += (out.left_velocity - left) * a;
    right += (out.right_velocity - right) * a;
    pose = pose.exp({(left + right) / 2 * kDt, 0.0, (right - left) / 0.5 * kDt});
  }
  o.state = pursuit.state();
  o.fault = pursuit.fault();
  o.exit_reason = pursuit.exit_reason();
  o.final_error = tread::distance(pose.translation(), pursuit.goal().translation());
  return o;
}

// The Follower on the FRC kit-of-parts DrivetrainSim; the shove moves the simulated robot and a
// pose fix tells the follower (set_pose), as a vision system would.
Outcome run_follower(const Path& path, Shove shove) {
  const tread::DrivetrainParams robot = tread::DrivetrainParams::frc_kitbot();
  tread::FollowerConfig config;
  config.track_width = robot.track_width;
  config.feedforward = tread::model_feedforward(robot);
  config.wheel_pid = {.kp = 2.0};
  config.pursuit.max_wheel_speed = 3.0;
  const Constraints limits{.max_velocity = 1.0, .max_acceleration = 2.0,
                           .max_centripetal_acceleration = 2.0, .track_width = robot.track_width,
                           .max_wheel_speed = 2.0};
  const Trajectory plan = Trajectory::generate(path, limits);
  tread::DrivetrainSim sim(robot, {}, plan.start_state().pose);
  tread::SensorReadings sensors = sim.step(0.0, 0.0, 0.0).sensors;
  const auto readings = [&](double left_offset, double right_offset) {
    return tread::FollowerReadings{sensors.left_distance + left_offset,
                                   sensors.right_distance + right_offset, sensors.heading,
                                   sensors.left_velocity, sensors.right_velocity};
  };
  tread::Follower follower(path, plan, config, plan.start_state().pose, readings(0.0, 0.0));
  double left_offset = 0.0;
  double right_offset = 0.0;
  Outcome o;
  const int shove_tick = static_cast<int>(std::lround(shove.time / kDt));
  const int ticks = static_cast<int>((plan.duration() + 6.0) / kDt);
  for (int k = 0; k < ticks && !follower.done(); ++k) {
    if (k == shove_tick) {
      // reset() zeroes the encoders and stops the robot: keep the readings continuous (the
      // simulated IMU reads the true heading).
      left_offset += sensors.left_distance;
      right_offset += sensors.right_distance;
      sim.reset(shoved(sim.pose(), shove.sideways));
      sensors = sim.step(0.0, 0.0, 0.0).sensors;
      EXPECT_TRUE(follower.set_pose(shoved(follower.odometry().pose(), shove.sideways)));
    }
    const tread::TelemetryRecord& rec = follower.update(readings(left_offset, right_offset), kDt);
    if (!o.log.progress.empty()) {
      o.largest_jump = std::max(o.largest_jump, rec.pursuit.closest.s - o.log.progress.back());
    }
    o.log.add(sim.pose().translation(), rec.pursuit.closest.s);
    sensors = sim.step(rec.left_voltage, rec.right_voltage, kDt).sensors;
  }
  o.state = follower.state();
  o.fault = follower.fault();
  o.exit_reason = follower.exit_reason();
  o.final_error = tread::distance(sim.pose().translation(), follower.pursuit().goal().translation());
  return o;
}

// Drove the whole route (finished within tolerance, every sample passed near) or stopped with
// off_path; and, either way, the progress never ran ahead of the driven part of the path.
void expect_whole_route_or_fault(const Path& path, const Outcome& o, double shove) {
  // A robot recovering from a shove of d m drives back diagonally, and may overshoot on a bend:
  // the path beside it is passed at up to about d, or the robot's largest distance from the
  // nearest point of the path (which is small beside another leg: a robot that drives the
  // return leg instead of the U-turn never comes within 1.6 m of the U-turn). The parts a skip
  // leaves out are meters away (the U-turn, the loop).
  const double pass = std::max({0.4, std::abs(shove) + 0.1,
                                tread::pursuit_test::largest_excursion(path, o.log) + 0.05});
  EXPECT_EQ(first_skip(path, o.log, pass, 0.05), "") << describe(o);
  if (o.state == PursuitState::fault) {
    EXPECT_EQ(o.fault, PursuitFault::off_path) << describe(o);
    return;
  }
  // Done without a fault: the whole route was passed near. A robot shoved sideways during its
  // final approach may stop beside the goal (speed_below_threshold: a drive cannot close a
  // lateral offset standing still), never short of it along the route.
  EXPECT_EQ(first_unvisited(path, o.log, pass), -1.0) << describe(o);
  if (o.exit_reason == ExitReason::speed_below_threshold) {
    EXPECT_LT(o.final_error, pass) << describe(o);
    return;
  }
  ASSERT_EQ(o.exit_reason, ExitReason::error_within_tolerance) << describe(o);
  EXPECT_LT(o.final_error, 0.03) << describe(o);
}

}  // namespace

TEST(PursuitRecovery, HairpinShovedTowardItsReturnLegDrivesTheUTurn) {
  // The reviewer's reproducer: shoved 0.31 m to the left at t = 1.5 s (1.25 m along the first
  // leg, 0.19 m from the return leg). A whole-path search re-acquired the return leg at 5.54 m
  // and finished "within tolerance" without ever driving the U-turn.
  const Path path = tread::pursuit_test::hairpin();
  const Outcome o = run_pursuit(path, {1.5, 0.31});
  EXPECT_EQ(o.exit_reason, ExitReason::error_within_tolerance) << describe(o);
  EXPECT_LT(o.largest_jump, 0.1) << describe(o);
  expect_whole_route_or_fault(path, o, 0.31);
  // The U-turn's tip (3.25, 0.25) was driven.
  double nearest_tip = 1e9;
  for (const Vec2& p : o.log.robot) nearest_tip = std::min(nearest_tip, tread::distance(p, {3.25, 0.25}));
  EXPECT_LT(nearest_tip, 0.05);
}

TEST(PursuitRecovery, HairpinShovedFromATenthToEightTenthsOfAMeterNeverSkips) {
  const Path path = tread::pursuit_test::hairpin();
  for (const double shove : {0.2, 0.25, 0.29, 0.31, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.8}) {
    for (const double time : {1.5, 3.0, 4.5}) {  // first leg, end of it, in the U-turn
      SCOPED_TRACE("shove " + std::to_string(shove) + " m at " + std::to_string(time) + " s");
      expect_whole_route_or_fault(path, run_pursuit(path, {time, shove}), shove);
      expect_whole_route_or_fault(path, run_pursuit(path, {time, -shove}), shove);
    }
  }
}

TEST(PursuitRecovery, NarrowHairpinWithinTheSearchWindowIsNotCut) {
  // Legs 0.2 m apart: near the end of the first leg the return leg lies inside the 0.5 m
  // forward window itself (3.36 m of path from 2.95 m), so even an ordinary windowed tick must
  // not move the progress across; shoves from 0.05 m, within recovery_distance.
  const Path path = tread::pursuit_test::hairpin(0.1);
  const Trajectory plan = Trajectory::generate(path, kLimits);
  const double end_of_leg = plan.time_at_distance(2.9);
  for (const double shove : {0.05, 0.08, 0.11, 0.14, 0.2, 0.3}) {
    for (const double time : {end_of_leg - 0.2, end_of_leg, end_of_leg + 0.05}) {
      SCOPED_TRACE("shove " + std::to_string(shove) + " m at " + std::to_string(time) + " s");
      const Outcome o = run_pursuit(path, {time, shove});
      expect_whole_route_or_fault(path, o, shove);
      if (o.state == PursuitState::fault) continue;
      // The U-turn (its tip at x = 3.1) was driven, not cut across between the legs (x <= 3).
      double farthest = -1e9;
      for (const Vec2& p : o.log.robot) farthest = std::max(farthest, p.x);
      EXPECT_GT(farthest, 3.07) << describe(o);
    }
  }
}

TEST(PursuitRecovery, HairpinWithSpatialTimingOrClassicPursuitNeverSkips) {
  const Path path = tread::pursuit_test::hairpin();
  for (const bool spatial : {true, false}) {
    PurePursuitConfig config{.track_width = 0.5};
    if (spatial) {
      // Spatial timing never catches up: every delay adds to the finish time (docs/pursuit.md,
      // "Timing"), so a robot shoved 0.8 m needs more than the default 2 s after the plan.
      config.timing = tread::PursuitTiming::spatial;
      config.settle_timeout = 5.0;
    } else {
      config.steering = tread::SteeringLaw::pure;
    }
    for (const double shove : {0.2, 0.31, 0.5, 0.8}) {
      for (const double time : {1.5, 3.0, 4.5}) {
        SCOPED_TRACE((spatial ? "spatial, shove " : "classic, shove ") + std::to_string(shove) +
                     " m at " + std::to_string(time) + " s");
        expect_whole_route_or_fault(path, run_pursuit(path, {time, shove}, config), shove);
        expect_whole_route_or_fault(path, run_pursuit(path, {time, -shove}, config), shove);
      }
    }
  }
}

TEST(PursuitRecovery, FigureEightShovedAtItsCrossingNeverSkipsALoop) {
  const Path path = tread::pursuit_test::figure_eight();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  // The crossing is passed at s = 0 and at s = r + 1.5 π r + r (the middle of the diagonal).
  const double crossing_s = 0.8 * (2.0 + 1.5 * tread::pursuit_test::kPi);
  const double crossing_t = plan.time_at_distance(crossing_s);
  for (const double shove : {0.2, 0.4, 0.6, 0.8}) {
    for (const double time : {crossing_t - 0.3, crossing_t, 1.0, 3.0}) {
      SCOPED_TRACE("shove " + std::to_string(shove) + " m at " + std::to_string(time) + " s");
      expect_whole_route_or_fault(path, run_pursuit(path, {time, shove}), shove);
      expect_whole_route_or_fault(path, run_pursuit(path, {time, -shove}), shove);
    }
  }
}

TEST(PursuitRecovery, OutAndBackOnOneLineNeverSkipsTheTurn) {
  // The return leg lies on the out leg: a shove anywhere on the out leg puts the robot as near
  // the return leg as the out leg.
  const Path path = tread::pursuit_test::out_and_back();
  for (const double shove : {0.0, 0.2, 0.4, 0.6, 0.8}) {
    for (const double time : {1.0, 1.5, 2.5}) {
      SCOPED_TRACE("shove " + std::to_string(shove) + " m at " + std::to_string(time) + " s");
      expect_whole_route_or_fault(path, run_pursuit(path, {time, shove}), shove);
      expect_whole_route_or_fault(path, run_pursuit(path, {time, -shove}), shove);
    }
  }
}

TEST(PursuitRecovery, SkillsRouteThroughOneTileTwiceNeverSkips) {
  const Path path = tread::pursuit_test::skills_route();
  const Trajectory plan = Trajectory::generate(path, kLimits);
  for (const double shove : {0.2, 0.4, 0.6, 0.8}) {
    for (double time = 0.5; time < plan.duration(); time += 1.0) {
      SCOPED_TRACE("shove " + std::to_string(shove) + " m at " + std::to_string(time) + " s");
      expect_whole_route_or_fault(path, run_pursuit(path, {time, shove}), shove);
      expect_whole_route_or_fault(path, run_pursuit(path, {time, -shove}), shove);
    }
  }
}

TEST(PursuitRecovery, OffPathIsMeasuredFromTheExpectedProgressNotAnotherLeg) {
  // Shoved 1.2 m left on the hairpin's first leg: 0.7 m beyond the return leg, which is nearer
  // than max_deviation (1 m), but the robot is 1.2 m from where it should be: a fault.
  const Path path = tread::pursuit_test::hairpin();
  const Outcome o = run_pursuit(path, {1.5, 1.2});
  EXPECT_EQ(o.state, PursuitState::fault) << describe(o);
  EXPECT_EQ(o.fault, PursuitFault::off_path) << describe(o);
  EXPECT_EQ(first_skip(path, o.log, 1.3, 0.05), "");
}

TEST(FollowerRecovery, HairpinShovedOnDrivetrainSimDrivesTheWholeRouteOrFaults) {
  const Path path = tread::pursuit_test::hairpin();
  for (const double shove : {0.2, 0.31, 0.4, 0.5, 0.6, 0.8}) {
    for (const double time : {1.5, 3.0}) {
      SCOPED_TRACE("shove " + std::to_string(shove) + " m at " + std::to_string(time) + " s");
      expect_whole_route_or_fault(path, run_follower(path, {time, shove}), shove);
      expect_whole_route_or_fault(path, run_follower(path, {time, -shove}), shove);
    }
  }
}

TEST(FollowerRecovery, CrossingAndRevisitingRoutesOnDrivetrainSimNeverSkip) {
  const Path routes[] = {tread::pursuit_test::figure_eight(), tread::pursuit_test::out_and_back(),
                         tread::pursuit_test::skills_route()};
  for (std::size_t r = 0; r < 3; ++r) {
    for (const double shove : {0.3, 0.6}) {
      for (const double time : {1.5, 4.0, 6.5}) {
        SCOPED_TRACE("route " + std::to_string(r) + ", shove " + std::to_string(shove) + " m at " +
                     std::to_string(time) + " s");
        expect_whole_route_or_fault(routes[r], run_follower(routes[r], {time, shove}), shove);
        expect_whole_route_or_fault(routes[r], run_follower(routes[r], {time, -shove}), shove);
      }
    }
  }
}
