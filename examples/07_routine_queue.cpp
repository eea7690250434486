// 07_routine_queue: an autonomous written as a tread::Routine, LemLib's way (each motion starts
// when the previous one ends, the steps after it run while it drives), run by tread::run_routine on
// the simulated VEX V5 drive (encoders, a noisy IMU, 10 ms of sensor latency): a chained drive with
// an intake started 0.3 m into it, a turn, a move to a pose while a lift rises, a path with an
// event marker, a wait on that event, a swing. Prints when each step ran and each event fired.
// Twin of 07_routine_queue.py.
#include <cstdio>
#include <string>
#include <vector>

#include "tread/chassis/chassis.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/path/path.hpp"
#include "tread/routine/routine.hpp"
#include "tread/routine/routine_runner.hpp"
#include "tread/routine/run_routine.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/sim/model_feedforward.hpp"
#include "tread/trajectory/trajectory.hpp"

int main() {
  const tread::DrivetrainParams robot = tread::DrivetrainParams::vex_v5(tread::V5Cartridge::blue);
  tread::DrivetrainSim sim(robot, {.encoder_ticks_per_revolution = 300, .imu_heading_noise = 0.002,
                                   .latency = 0.01, .seed = 1});
  tread::ChassisConfig config;
  config.drive.track_width = robot.track_width;
  config.drive.feedforward = tread::model_feedforward(robot);
  config.drive.wheel_pid = {.kp = 2.0};
  config.max_wheel_speed = 1.4;
  config.max_wheel_acceleration = 5.0;
  config.max_wheel_jerk = 60.0;
  config.sensor_latency = 0.01;
  const tread::SensorReadings sensors = sim.step(0.0, 0.0, 0.0).sensors;
  tread::Chassis chassis(config, tread::Pose2{},
                         {.left_distance = sensors.left_distance, .right_distance = sensors.right_distance,
                          .heading = sensors.heading});
  const tread::Path path = tread::Path::quintic({{0.6, 0.9, 0.0}, {1.4, 1.2, 0.3}});
  const tread::Trajectory trajectory = tread::Trajectory::generate(
      path, {.max_velocity = 1.2, .max_acceleration = 2.5, .track_width = robot.track_width, .max_wheel_speed = 1.4});

  tread::Routine routine;
  routine.drive_distance(0.6, {.min_speed = 0.5, .early_exit_range = 0.03})  // chains into the turn
      .wait_until({.distance = 0.3})
      .command("intake_on")  // 0.3 m into the drive
      .turn_to_heading(tread::deg_to_rad(90))
      .parallel({tread::Routine().move_to_pose(0.6, 0.9, 0.0),  // the lift rises meanwhile
                 tread::Routine().wait(0.2).command("lift_up")})
      .follow(path, trajectory, {}, {{"intake_off", tread::MarkerAnchor::distance, 0.4}})
      .wait_until({.event = "intake_off"})
      .command("score")
      .swing_to_heading(0.0, tread::SwingSide::right)
      .wait_until_done();
  std::vector<std::string> actions;
  tread::NamedCommands commands;
  for (const char* name : {"intake_on", "lift_up", "intake_off", "score"}) {
    commands.register_command(name, [&actions, name] { actions.emplace_back(name); });
  }
  tread::RoutineRunner runner(routine, commands);
  tread::run_routine(runner, chassis, sim, 0.01, 30.0);

  static constexpr const char* kExitNames[] = {"none", "settled", "stopped", "timeout", "chained", "cancelled", "fault"};
  const tread::RoutineRecord& record = runner.record();
  for (const tread::StepRecord& step : record.steps) {
    const bool motion = step.motion != 0;
    std::printf("step %zu %s%s: %.2f s to %.2f s%s%s\n", step.index, std::string(2 * step.depth, ' ').c_str(),
                step.name.c_str(), step.started, step.finished, motion ? " " : "",
                motion ? kExitNames[static_cast<int>(step.exit)] : "");
  }
  for (const tread::EventRecord& event : record.events) {
    std::printf("event %s at %.2f s, motion %u, travel %.3f\n", record.event_name(event).c_str(), event.time,
                static_cast<unsigned>(event.motion), event.travel);
  }
  std::string done;
  for (const std::string& action : actions) done += (done.empty() ? "" : " ") + action;
  const tread::Pose2 truth = sim.pose();
  std::printf("routine: %zu steps in %.2f s, true pose (%.3f, %.3f, %.2f deg), commands %s\n", record.steps.size(),
              record.finished - record.started, truth.x, truth.y, tread::rad_to_deg(truth.heading), done.c_str());
  return 0;
}
