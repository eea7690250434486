// move_to_point and move_to_pose on tread's simulated V5 drive with sensor noise and latency
// (chassis_rig.hpp): the issue 12 target (move_to_pose from rest ends within 1 cm and 1 degree),
// targets behind, beside and on top of the robot, the boomerang mode, chaining, and the motion's
// own contract (bad options, no allocation per tick).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "allocation_counter.hpp"
#include "chassis_rig.hpp"
#include "error_message.hpp"
#include "tread/geometry/angle.hpp"

namespace {

using tread::deg_to_rad;
using tread::MotionExit;
using tread::Pose2;
using tread::rad_to_deg;
using tread::testing::ChassisRig;
using tread::testing::message_of;

const std::uint64_t kSeeds = tread::testing::routine_seeds();

/** Where a move ended, against the truth. */
struct MoveResult {
  MotionExit exit = MotionExit::none;
  double position_error = 0.0;  // m, true distance to the target 0.5 s after the exit
  double heading_error = 0.0;   // deg, true |heading error| then
  double estimate_error = 0.0;  // m, the chassis's own estimate's distance to the target then
  double exit_time = 0.0;       // s from the start
  double planned = 0.0;         // s, the plan's duration
};

template <class Begin>
MoveResult run_move(ChassisRig& rig, const Pose2& target, Begin begin) {
  rig.run_for(0.1);
  const double t0 = rig.ticks.back().record.time;
  begin(rig.chassis);
  const std::size_t exit = rig.run_motion(20.0);
  rig.run_for(0.5);
  MoveResult r;
  r.exit = rig.chassis.last_exit();
  r.exit_time = rig.ticks[exit].record.time - t0;
  r.planned = rig.chassis.motion()->planned_duration();
  const Pose2 end = rig.ticks.back().truth.pose;
  r.position_error = std::hypot(end.x - target.x, end.y - target.y);
  r.heading_error = std::abs(rad_to_deg(tread::angle_difference(end.heading, target.heading)));
  const Pose2 estimate = rig.chassis.pose();
  r.estimate_error = std::hypot(estimate.x - target.x, estimate.y - target.y);
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void print_figures(const char* what, const std::vector<double>& position, const std::vector<double>& heading,
                   const std::vector<double>& estimate) {
  std::printf("[ figures  ] %s over %d seeds: true position error worst %.2f mm, median %.2f mm; heading error "
              "worst %.3f deg, median %.3f deg; the estimate's own position error worst %.2f mm\n",
              what, static_cast<int>(position.size()), 1e3 * *std::max_element(position.begin(), position.end()),
              1e3 * median(position), *std::max_element(heading.begin(), heading.end()), median(heading),
              1e3 * *std::max_element(estimate.begin(), estimate.end()));
}

}  // namespace

TEST(ChassisMoveToPose, FromRestEndsWithinOneCentimetreAndOneDegree) {
  const Pose2 target{1.2, 0.6, deg_to_rad(90)};
  std::vector<double> position, heading, estimate;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(seed));
    const MoveResult r = run_move(rig, target, [&](tread::Chassis& c) { c.move_to_pose(target.x, target.y, target.heading); });
    EXPECT_EQ(r.exit, MotionExit::settled);
    EXPECT_LT(r.position_error, 0.01);
    EXPECT_LT(r.heading_error, 1.0);
    position.push_back(r.position_error);
    heading.push_back(r.heading_error);
    estimate.push_back(r.estimate_error);
  }
  print_figures("move_to_pose(1.2, 0.6, 90 deg) from rest", position, heading, estimate);
}

TEST(ChassisMoveToPose, ReachesTargetsBehindBesideAndOnTopOfTheRobot) {
  struct Case {
    const char* name;
    Pose2 target;
    bool forwards;
  };
  const Case cases[] = {
      {"behind, facing away", {-1.0, 0.3, 0.0}, true},
      {"behind, backwards", {-1.0, 0.3, 0.0}, false},
      {"behind, facing back", {-0.8, -0.2, tread::kPi}, true},
      {"beside", {0.0, 0.8, 0.0}, true},
      {"beside, facing it", {0.0, -0.7, deg_to_rad(-90)}, true},
      {"on top, turned", {0.0005, 0.0, deg_to_rad(120)}, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(2));
    const MoveResult r = run_move(rig, c.target, [&](tread::Chassis& chassis) {
      chassis.move_to_pose(c.target.x, c.target.y, c.target.heading, {.forwards = c.forwards});
    });
    EXPECT_EQ(r.exit, MotionExit::settled);
    EXPECT_LT(r.position_error, 0.01);
    EXPECT_LT(r.heading_error, 1.0);
    std::printf("[ figures  ] move_to_pose %s: %.2f mm, %.3f deg, exit %.2f s (plan %.2f s)\n", c.name,
                1e3 * r.position_error, r.heading_error, r.exit_time, r.planned);
  }
}

TEST(ChassisMoveToPoint, ReachesPointsAheadBehindAndBeside) {
  const tread::Vec2 points[] = {{1.0, 0.5}, {-0.8, 0.2}, {0.0, -0.9}};
  for (const tread::Vec2 p : points) {
    SCOPED_TRACE(p.x);
    ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(3));
    const MoveResult r = run_move(rig, {p.x, p.y, 0.0}, [&](tread::Chassis& c) { c.move_to_point(p.x, p.y); });
    EXPECT_EQ(r.exit, MotionExit::settled);
    EXPECT_LT(r.position_error, 0.01);
  }
}

TEST(ChassisMoveToPose, PlansFromTheMeasuredSpeedAndChainsAtMinSpeed) {
  ChassisRig rig;
  rig.run_for(0.1);
  rig.chassis.move_to_point(1.0, 0.0, {.min_speed = 0.6, .early_exit_range = 0.03});
  const std::size_t handoff = rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::chained);
  EXPECT_GE(rig.ticks[handoff].truth.velocity, 0.6);
  // Planned from the measured speed: the next plan starts at it, not from rest.
  rig.chassis.move_to_pose(1.8, 0.5, deg_to_rad(60));
  const auto* move = dynamic_cast<const tread::MoveToMotion*>(rig.chassis.motion());
  ASSERT_NE(move, nullptr);
  EXPECT_GT(move->plan().start_velocity, 0.5);
  double slowest = std::numeric_limits<double>::infinity();
  const std::size_t first = rig.ticks.size();
  rig.run_motion();
  for (std::size_t i = handoff - 10; i < first + 10; ++i) slowest = std::min(slowest, rig.ticks[i].truth.velocity);
  EXPECT_GE(slowest, 0.6);
  rig.run_for(0.5);
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
  const Pose2 end = rig.ticks.back().truth.pose;
  EXPECT_LT(std::hypot(end.x - 1.8, end.y - 0.5), 0.01);
}

TEST(ChassisMoveToPose, MaxSpeedCapsThePlan) {
  ChassisRig rig;
  rig.chassis.move_to_pose(1.5, 0.0, 0.0, {.max_speed = 0.5});
  rig.run_motion();
  double fastest = 0.0;
  for (const auto& t : rig.ticks) fastest = std::max(fastest, t.truth.velocity);
  EXPECT_LT(fastest, 0.55);
  EXPECT_GT(fastest, 0.45);
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
}

TEST(ChassisMoveToPose, BoomerangReachesThePoseChasingTheCarrot) {
  const Pose2 target{1.2, 0.6, deg_to_rad(90)};
  ChassisRig rig;
  const MoveResult r = run_move(rig, target, [&](tread::Chassis& c) {
    c.move_to_pose(target.x, target.y, target.heading, {.lead = tread::kLemLibDefaultLead, .max_speed = 1.0});
  });
  // A proportional chase stalls on friction within millimetres: stopped there is an arrival too.
  EXPECT_TRUE(r.exit == MotionExit::settled || r.exit == MotionExit::stopped) << static_cast<int>(r.exit);
  EXPECT_LT(r.position_error, 0.02);
  EXPECT_LT(r.heading_error, 3.0);
  std::printf("[ figures  ] boomerang (lead 0.6) to (1.2, 0.6, 90 deg): %.2f mm, %.3f deg, exit %.2f s\n",
              1e3 * r.position_error, r.heading_error, r.exit_time);
}

TEST(MoveToMotion, RejectsBadInputNamingTheField) {
  EXPECT_EQ(message_of([] { tread::move_to_pose({0.0, 0.0, 0.0}, {.lead = 1.5}); }),
            "lead must be finite and in [0, 1], got 1.5");
  EXPECT_EQ(message_of([] { tread::move_to_point({0.0, 0.0}, {.lead = 0.5}); }),
            "lead is for move_to_pose only, not move_to_point");
  EXPECT_EQ(message_of([] { tread::move_to_point({std::nan(""), 0.0}); }), "x must be finite and in [-1e+06, 1e+06], got nan");
  EXPECT_EQ(message_of([] { tread::move_to_point({0.0, 0.0}, {.max_speed = 0.5, .min_speed = 0.6}); }),
            "min_speed must be <= max_speed (0.5), got 0.6");
}

TEST(MoveToMotion, TicksAllocateNothingAcrossItsSteps) {
  ChassisRig rig;
  rig.run_for(0.1);
  rig.chassis.move_to_pose(-0.6, 0.2, tread::kPi);  // a turn, then a drive: steps start at tick time
  tread::testing::AllocationCounter counter;
  for (int i = 0; i < 400 && rig.chassis.is_in_motion(); ++i) rig.tick();
  EXPECT_EQ(counter.count(), 0u);
  const auto* move = dynamic_cast<const tread::MoveToMotion*>(rig.chassis.motion());
  ASSERT_NE(move, nullptr);
  EXPECT_GE(move->plan().steps.size(), 2u);
  EXPECT_GE(move->current_step(), 1u);
}

// The default wheel acceleration bound of the chassis's plans (eq. A1), checked against the
// feedforward itself: at every corner of the box |wheel speed| <= max_wheel_speed,
// |wheel acceleration| <= A the side voltages stay within 90 % of the battery, and one corner
// reaches it (A is the largest such bound).
TEST(ChassisConfig, PlanWheelAccelerationKeepsTheFeedforwardWithinTheHeadroom) {
  const tread::ChassisConfig config = tread::testing::v5_chassis_config();
  const double a = config.plan_wheel_acceleration();
  EXPECT_GT(a, 1.0);
  EXPECT_LT(a, config.max_wheel_acceleration);
  tread::DifferentialFeedforwardConfig f = config.drive.feedforward;
  f.track_width = config.drive.track_width;
  const tread::DifferentialFeedforward ff(f);
  const double v = config.max_wheel_speed;
  const double budget = (1.0 - tread::kPlanVoltageHeadroom) * config.drive.battery_voltage;
  double largest = 0.0;
  for (const double left : {-v, v}) {
    for (const double right : {-v, v}) {
      for (const double left_a : {-a, a}) {
        for (const double right_a : {-a, a}) {
          const tread::WheelVoltages volts = ff.calculate_wheels(left, right, left_a, right_a);
          largest = std::max({largest, std::abs(volts.left), std::abs(volts.right)});
        }
      }
    }
  }
  EXPECT_LE(largest, budget + 1e-9);
  EXPECT_NEAR(largest, budget, 1e-9);
  // Without acceleration gains, or with a top speed the motors cannot hold, the config's bound.
  tread::ChassisConfig no_ka = config;
  no_ka.drive.feedforward.ka_linear = no_ka.drive.feedforward.ka_angular = 0.0;
  EXPECT_EQ(no_ka.plan_wheel_acceleration(), config.max_wheel_acceleration);
  tread::ChassisConfig too_fast = config;
  too_fast.max_wheel_speed = 2.5;
  EXPECT_EQ(too_fast.plan_wheel_acceleration(), config.max_wheel_acceleration);
}

// Every plan a move makes keeps its wheel accelerations within that bound (sampled every 1 ms,
// the trajectory's own wheel accelerations against a finite difference of its wheel speeds).
TEST(MoveToMotion, PlansBoundTheWheelAccelerationByTheMotorModel) {
  ChassisRig rig;
  const double bound = rig.chassis.context().plan_wheel_acceleration;
  EXPECT_DOUBLE_EQ(bound, rig.chassis.config().plan_wheel_acceleration());
  rig.chassis.move_to_pose(1.0, 0.8, deg_to_rad(150));
  const auto* move = dynamic_cast<const tread::MoveToMotion*>(rig.chassis.motion());
  ASSERT_NE(move, nullptr);
  int drives = 0;
  for (const tread::PlanStep& step : move->plan().steps) {
    if (!step.trajectory) continue;
    ++drives;
    const tread::Trajectory& t = *step.trajectory;
    double worst = 0.0;
    tread::TrajectoryState last = t.sample(0.0);
    for (double time = 1e-3; time <= t.duration(); time += 1e-3) {
      const tread::TrajectoryState now = t.sample(time);
      worst = std::max({worst, std::abs(now.left_velocity - last.left_velocity) / 1e-3,
                        std::abs(now.right_velocity - last.right_velocity) / 1e-3});
      last = now;
    }
    EXPECT_LE(worst, bound * 1.01);
  }
  EXPECT_GE(drives, 1);
}

// Real starts (issue 12): a robot 1.2 m off its path faults off_path on its first tick when it
// follows a plan made beforehand; follow(path, constraints) plans at start and drives onto the
// path first, within the declared bound.
namespace {
const tread::Path kRoute = tread::Path::quintic({{0.0, 0.0, 0.0}, {3.0, 0.5, 0.0}});
const tread::Constraints kRouteLimits{.max_velocity = 1.2, .max_acceleration = 2.5,
                                      .max_centripetal_acceleration = 2.0, .track_width = 0.3,
                                      .max_wheel_speed = 1.4};
const Pose2 kOffRoute{0.2, -1.2, 0.3};
}  // namespace

TEST(ChassisFollowPath, APlanMadeBeforehandFaultsOffPathOnItsFirstTick) {
  ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(1), kOffRoute);
  rig.chassis.follow(kRoute, tread::Trajectory::generate(kRoute, kRouteLimits));
  rig.tick();
  EXPECT_FALSE(rig.chassis.is_in_motion());
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::fault);
}

TEST(ChassisFollowPath, ARobotOffThePathDrivesOntoItFirstAndFinishes) {
  ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(1), kOffRoute);
  rig.chassis.follow(kRoute, kRouteLimits);
  const auto* motion = dynamic_cast<const tread::FollowPathMotion*>(rig.chassis.motion());
  ASSERT_NE(motion, nullptr);
  ASSERT_TRUE(rig.chassis.is_in_motion());
  EXPECT_TRUE(motion->approached());
  rig.tick();
  EXPECT_TRUE(rig.chassis.is_in_motion());  // no off_path fault on the first tick
  rig.run_motion();
  rig.run_for(0.3);
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
  const Pose2 end = rig.ticks.back().truth.pose;
  EXPECT_LT(std::hypot(end.x - 3.0, end.y - 0.5), 0.03);
  // The joined plan has a curvature jump at the join; the chassis's wheel acceleration bound
  // (eq. A1) keeps its wheel-speed targets from stepping there.
  const auto* pursuit = std::get_if<tread::PursuitTracker>(&motion->follow()->tracker());
  ASSERT_NE(pursuit, nullptr);
  const tread::Trajectory& plan = pursuit->pursuit().trajectory();
  const double bound = rig.chassis.context().plan_wheel_acceleration;
  double worst = 0.0;
  tread::TrajectoryState last = plan.sample(0.0);
  for (double t = 1e-3; t <= plan.duration(); t += 1e-3) {
    const tread::TrajectoryState now = plan.sample(t);
    worst = std::max({worst, std::abs(now.left_velocity - last.left_velocity) / 1e-3,
                      std::abs(now.right_velocity - last.right_velocity) / 1e-3});
    last = now;
  }
  EXPECT_LE(worst, bound * 1.01);
  std::printf("[ figures  ] follow from 1.2 m off the path: end %.2f mm from the goal, plan %.2f s, largest "
              "wheel acceleration %.2f m/s^2 (bound %.2f)\n",
              1e3 * std::hypot(end.x - 3.0, end.y - 0.5), plan.duration(), worst, bound);
}

TEST(ChassisFollowPath, OnThePathItFollowsThePathAsItIs) {
  ChassisRig rig;
  rig.chassis.follow(kRoute, kRouteLimits);
  const auto* motion = dynamic_cast<const tread::FollowPathMotion*>(rig.chassis.motion());
  ASSERT_NE(motion, nullptr);
  EXPECT_FALSE(motion->approached());
  rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
}

TEST(ChassisFollowPath, BeyondTheDeclaredBoundItFaultsAtStart) {
  const Pose2 lost{0.0, -3.5, 0.0};
  ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(1), lost);
  rig.chassis.follow(kRoute, kRouteLimits);
  EXPECT_FALSE(rig.chassis.is_in_motion());
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::fault);
  // A wider bound, declared by the caller, drives it.
  rig.chassis.follow(kRoute, kRouteLimits, {.approach = {.max_approach_distance = 4.0}});
  EXPECT_TRUE(rig.chassis.is_in_motion());
  EXPECT_EQ(message_of([] { tread::follow_path(kRoute, kRouteLimits, {.start_tolerance = 0.0}); }),
            "start_tolerance must be finite and in [1e-06, 1], got 0");
  EXPECT_EQ(message_of([] { tread::follow_path(kRoute, kRouteLimits, {.approach = {.join_distance = 0.0}}); }),
            "join_distance must be finite and in [0.001, 100], got 0");
}
