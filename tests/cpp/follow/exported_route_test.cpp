// A route exported by `tread export ROUTE --cpp` (tests/data/exported/vex_skills.hpp, proven
// current by tests/python/test_cpp_export.py) planned and driven on the robot's side: no file read.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <vector>

#include "../../data/exported/features.hpp"
#include "../../data/exported/routine.hpp"
#include "../../data/exported/vex_skills.hpp"
#include "tread/follow/follower.hpp"
#include "tread/route/route_data.hpp"
#include "tread/routine/run_routine.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/sim/model_feedforward.hpp"

namespace {

// The exported robot's figures on the V5 preset's motor (the route's robot is a V5 blue drive).
tread::DrivetrainParams drivetrain(const tread::route::RobotData& robot) {
  tread::DrivetrainParams params = tread::DrivetrainParams::vex_v5(tread::V5Cartridge::blue);
  params.track_width = robot.track_width;
  params.wheel_radius = robot.wheel_radius;
  params.gear_ratio = robot.gear_ratio;
  params.motors_per_side = robot.motors_per_side;
  params.mass = robot.mass;
  params.moment_of_inertia = robot.moment_of_inertia;
  params.battery_voltage = robot.battery_voltage;
  return params;
}

TEST(ExportedRoute, PlansEveryPathAsThePythonPlanDid) {
  ASSERT_EQ(vex_skills::kRoute.paths.size(), 3u);
  for (const tread::route::PathData& data : vex_skills::kRoute.paths) {
    const tread::Path path = tread::route::build_path(data);
    const tread::Trajectory trajectory = tread::route::plan(data, path);
    EXPECT_NEAR(trajectory.duration(), data.planned_duration, 1e-9) << data.name;
    EXPECT_GT(trajectory.duration(), 0.5) << data.name;
  }
}

// features.hpp carries every field the exporter writes: tangent scales, WPILib control vectors,
// reversed paths of each builder, velocity zones, jerk and end-speed limits, each marker anchor.
TEST(ExportedRoute, PlansEveryFieldOfTheFeatureRouteAsThePythonPlanDid) {
  ASSERT_EQ(features::kRoute.paths.size(), 4u);
  for (const tread::route::PathData& data : features::kRoute.paths) {
    const tread::Path path = tread::route::build_path(data);
    EXPECT_EQ(path.reversed(), data.reversed) << data.name;
    const tread::Trajectory trajectory = tread::route::plan(data, path);
    EXPECT_NEAR(trajectory.duration(), data.planned_duration, 1e-9) << data.name;
  }
  const tread::route::PathData& scaled = features::kRoute.path("scaled");
  ASSERT_EQ(scaled.constraints.velocity_zones.size(), 1u);
  EXPECT_DOUBLE_EQ(scaled.constraints.velocity_zones[0].max_velocity, 20 * 0.0254);
  EXPECT_EQ(tread::route::constraints(scaled).velocity_zones.size(), 1u);
  const tread::Trajectory trajectory = tread::route::plan(scaled, tread::route::build_path(scaled));
  const tread::EventMarkerSchedule markers = tread::route::marker_schedule(scaled, trajectory);
  ASSERT_EQ(markers.size(), 4u);
  EXPECT_EQ(markers.name(0), "a");
  EXPECT_DOUBLE_EQ(markers.resolved(0).distance, 0.0);
  EXPECT_DOUBLE_EQ(markers.resolved(1).time, 0.5);
  EXPECT_NEAR(markers.resolved(2).distance, trajectory.length() - 5 * 0.0254, 1e-12);
  EXPECT_DOUBLE_EQ(markers.resolved(3).time, trajectory.duration());
  EXPECT_EQ(features::kRoute.path("wpilib_back").interior, tread::QuinticInterior::kWpilib);
  EXPECT_EQ(features::kRoute.path("smooth").max_iterations, std::optional<std::size_t>{500});
}

// features.json's routine uses every step of the contract, nested parallel groups included.
TEST(ExportedRoute, CarriesTheRoutineStepsInSiAndTheCommandsToRegister) {
  using tread::route::StepKind;
  const tread::route::RoutineData& routine = features::kRoute.routine;
  ASSERT_FALSE(routine.empty());
  ASSERT_EQ(routine.top().size(), 14u);
  EXPECT_TRUE(vex_skills::kRoute.routine.empty());
  const tread::route::StepData& follow = routine.top()[0];
  EXPECT_EQ(follow.kind, StepKind::kFollow);
  EXPECT_EQ(follow.name, "scaled");
  EXPECT_EQ(follow.timeout, std::optional<double>{6.0});
  EXPECT_DOUBLE_EQ(*follow.early_exit_range, 0.0254);
  const tread::route::StepData& turn = routine.top()[4];
  EXPECT_EQ(turn.kind, StepKind::kTurnToHeading);
  EXPECT_DOUBLE_EQ(*turn.heading, std::numbers::pi);
  EXPECT_EQ(turn.direction, tread::route::StepDirection::kCounterClockwise);
  EXPECT_NEAR(*turn.max_speed, 300 * std::numbers::pi / 180, 1e-15);  // deg/s in the file: a turn's speed is angular
  const tread::route::StepData& group = routine.top()[7];
  ASSERT_EQ(group.kind, StepKind::kParallel);
  EXPECT_EQ(group.until, tread::route::StepUntil::kFirst);
  ASSERT_EQ(group.branch_count, 2u);
  const auto drive = routine.branch(group, 0);
  ASSERT_EQ(drive.size(), 3u);
  EXPECT_EQ(drive[0].kind, StepKind::kDriveDistance);
  EXPECT_DOUBLE_EQ(drive[0].distance, -10 * 0.0254);
  EXPECT_EQ(drive[1].wait, tread::route::WaitKind::kDistance);
  EXPECT_DOUBLE_EQ(drive[1].value, 5 * 0.0254);
  const auto mechanism = routine.branch(group, 1);
  ASSERT_EQ(mechanism.size(), 3u);
  EXPECT_EQ(mechanism[1].name, "score");
  ASSERT_EQ(mechanism[2].kind, StepKind::kParallel);
  EXPECT_EQ(mechanism[2].until, tread::route::StepUntil::kAny);
  EXPECT_EQ(routine.branch(mechanism[2], 0).size(), 1u);
  EXPECT_TRUE(routine.branch(mechanism[2], 1).empty());
  EXPECT_EQ(routine.top().back().kind, StepKind::kCancelAll);
  ASSERT_EQ(features::kRoute.commands.size(), 7u);
  EXPECT_EQ(features::kRoute.commands[5], "clamp");
  // build_routine makes one builder call per step, with the contract's names
  const tread::Routine built = tread::route::build_routine(features::kRoute);
  EXPECT_EQ(built.step_count(), routine.steps.size());
  std::vector<std::string> names;
  for (const tread::Routine::Step& step : built.steps()) names.push_back(step.name);
  EXPECT_EQ(names, (std::vector<std::string>{"follow", "wait_until", "command", "wait_until_done", "turn_to_heading",
                                             "wait_until", "swing_to_heading", "parallel", "move_to_point",
                                             "move_to_pose", "wait_until", "turn_to_point", "wait_until_done",
                                             "cancel_all"}));
}

TEST(ExportedRoute, FindsPathsByNameAndRefusesAMissingOne) {
  EXPECT_EQ(vex_skills::kRoute.path("to_corner").builder, tread::route::Builder::kQuintic);
  EXPECT_EQ(vex_skills::kRoute.path("sweep").markers.size(), 2u);
  EXPECT_THROW((void)vex_skills::kRoute.path("nowhere"), tread::InvalidArgument);
}

TEST(ExportedRoute, EachPathRunsToItsEndInTheSimulatorWithEveryMarkerFiredOnce) {
  const tread::route::RobotData& robot = vex_skills::kRoute.robot;
  const tread::DrivetrainParams params = drivetrain(robot);
  constexpr double kDt = 0.01;
  for (const tread::route::PathData& data : vex_skills::kRoute.paths) {
    const tread::Path path = tread::route::build_path(data);
    const tread::Trajectory trajectory = tread::route::plan(data, path);
    tread::EventMarkerSchedule markers = tread::route::marker_schedule(data, trajectory);
    tread::FollowerConfig config{.track_width = robot.track_width};
    config.feedforward = tread::model_feedforward(params);
    config.wheel_pid = {.kp = robot.wheel_kp, .ki = robot.wheel_ki, .kd = robot.wheel_kd};
    config.pursuit.max_wheel_speed = robot.max_wheel_speed;
    const tread::Pose2 start = trajectory.start_state().pose;
    tread::DrivetrainSim sim(params, {}, start);
    tread::SensorReadings sensors = sim.step(0.0, 0.0, 0.0).sensors;
    tread::Follower follower(path, trajectory, config, start,
                             {.left_distance = sensors.left_distance, .right_distance = sensors.right_distance,
                              .heading = sensors.heading});
    std::vector<std::size_t> count(markers.size(), 0);
    double t = 0.0;
    while (!follower.done() && t < trajectory.duration() + 3.0) {
      const tread::TelemetryRecord& record =
          follower.update({.left_distance = sensors.left_distance, .right_distance = sensors.right_distance,
                           .heading = sensors.heading, .left_velocity = sensors.left_velocity,
                           .right_velocity = sensors.right_velocity},
                          kDt);
      sensors = sim.step(record.left_voltage, record.right_voltage, kDt).sensors;
      t += kDt;
      for (std::size_t i : markers.update(record.pursuit.closest.s, t).fired) ++count[i];
    }
    for (std::size_t i : markers.finish().fired) ++count[i];
    ASSERT_TRUE(follower.done()) << data.name << " did not finish in " << t << " s";
    EXPECT_EQ(follower.fault(), tread::PursuitFault::none) << data.name;
    const tread::Pose2 end = sim.state().pose;
    const tread::Pose2 goal = trajectory.end_state().pose;
    EXPECT_LT(std::hypot(end.x - goal.x, end.y - goal.y), 0.05) << data.name;
    for (std::size_t i = 0; i < count.size(); ++i) EXPECT_EQ(count[i], 1u) << data.name << " " << markers.name(i);
  }
}

// routine.hpp (tests/data/exported/routine.json): the routine as the robot runs it, built from
// the header's constant data by build_routine and run by a RoutineRunner on the simulated V5 drive.
TEST(ExportedRoute, TheRoutineRunsToItsEndWithEveryEventOnce) {
  const tread::route::RouteData& route = routine::kRoute;
  const tread::Routine built = tread::route::build_routine(route);
  ASSERT_EQ(built.size(), route.routine.top().size());
  ASSERT_EQ(built.step_count(), route.routine.steps.size());
  const tread::DrivetrainParams params = drivetrain(route.robot);
  tread::FollowerConfig drive{.track_width = route.robot.track_width};
  drive.feedforward = tread::model_feedforward(params);
  drive.wheel_pid = {.kp = route.robot.wheel_kp, .ki = route.robot.wheel_ki, .kd = route.robot.wheel_kd};
  drive.pursuit.max_wheel_speed = route.robot.max_wheel_speed;
  const tread::ChassisConfig config{.drive = drive, .max_wheel_speed = route.robot.max_wheel_speed};
  const tread::route::PoseData& s = route.routine.start;
  const tread::Pose2 start{s.x, s.y, s.heading};
  tread::DrivetrainSim sim(params, {}, start);
  const tread::SensorReadings first = sim.step(0.0, 0.0, 0.0).sensors;
  tread::Chassis chassis(config, start,
                         {.left_distance = first.left_distance, .right_distance = first.right_distance,
                          .heading = first.heading});
  std::vector<std::string> ran;
  tread::NamedCommands commands;
  for (std::string_view name : route.commands) {
    commands.register_command(std::string(name), [&ran, name] { ran.emplace_back(name); });
  }
  tread::RoutineRunner runner(built, commands);
  const tread::RoutineRunResult result = tread::run_routine(runner, chassis, sim, 0.01, 60.0);
  const tread::RoutineRecord& record = runner.record();
  ASSERT_TRUE(result.done) << "not done after " << result.time << " s; fault: " << record.fault;
  EXPECT_TRUE(record.fault.empty()) << record.fault;
  EXPECT_FALSE(record.cancelled);
  for (const tread::StepRecord& step : record.steps) {
    EXPECT_FALSE(std::isnan(step.started)) << "step " << step.index << " " << step.name << " never ran";
  }
  for (const char* name : {"intake_on", "intake_off", "arm_up", "score", "park"}) {
    EXPECT_EQ(record.fired_count(name), 1u) << name;
  }
  EXPECT_EQ(ran, (std::vector<std::string>{"intake_on", "arm_up", "intake_off", "score", "park"}));
  // The last motion turned to face (0, 0): the true heading points at it.
  const tread::Pose2 end = sim.state().pose;
  const double facing = std::atan2(-end.y, -end.x);
  EXPECT_LT(std::abs(tread::angle_difference(end.heading, facing)), tread::deg_to_rad(1.0));
}

TEST(ExportedRoute, BuildRoutineRefusesARouteWithoutOne) {
  EXPECT_THROW((void)tread::route::build_routine(vex_skills::kRoute), tread::InvalidArgument);
}

}  // namespace
