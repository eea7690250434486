// 05_follow: the Follower driving a simulated VEX V5 robot tick by tick, exactly as the robot's
// 10 ms loop would drive the real one: read sensors, follower.update, send the voltages.
// Twin of 05_follow.py.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tread/follow/follower.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/sim/model_feedforward.hpp"

namespace {

const char* name(tread::ExitReason reason) {
  switch (reason) {
    case tread::ExitReason::error_within_tolerance: return "error_within_tolerance";
    case tread::ExitReason::speed_below_threshold: return "speed_below_threshold";
    case tread::ExitReason::timeout: return "timeout";
    case tread::ExitReason::fault: return "fault";
    case tread::ExitReason::none: break;
  }
  return "none";
}

}  // namespace

int main() {
  // The robot: a six-motor blue-cartridge V5 drive (see DrivetrainParams::vex_v5 for its figures).
  const tread::DrivetrainParams robot = tread::DrivetrainParams::vex_v5(tread::V5Cartridge::blue);
  const double top_speed = tread::model_max_wheel_speed(robot);  // m/s on a full battery

  // Plan once, before the motion: path, then trajectory (keep 10% of top speed for corrections).
  const tread::Path path = tread::Path::quintic({{0.0, 0.0, 0.0}, {1.2, 0.6, 0.8}, {1.8, 1.6, 1.5708}});
  const tread::Trajectory trajectory = tread::Trajectory::generate(
      path, {.max_velocity = 1.2, .max_acceleration = 2.0, .max_centripetal_acceleration = 2.0,
             .track_width = robot.track_width, .max_wheel_speed = 0.9 * top_speed});

  // The follower: the motor model as feedforward, a P loop on each wheel's speed.
  tread::FollowerConfig config{.track_width = robot.track_width,
                               .feedforward = tread::model_feedforward(robot),
                               .wheel_pid = {.kp = 2.0}};
  config.pursuit.max_wheel_speed = top_speed;

  // Sensors as a real robot has them: quantized encoders and a noisy IMU.
  tread::DrivetrainSim sim(robot,
                           {.encoder_ticks_per_revolution = 300, .imu_heading_noise = 0.002, .seed = 1});
  tread::SensorReadings sensors = sim.step(0.0, 0.0, 0.0).sensors;
  tread::Follower follower(path, trajectory, config, std::nullopt,
                           {.left_distance = sensors.left_distance, .right_distance = sensors.right_distance,
                            .heading = sensors.heading});

  const double dt = 0.01;  // s
  double sum_squared = 0.0, max_error = 0.0;
  int ticks = 0;
  while (!follower.done() && sim.time() < trajectory.duration() + 3.0) {
    const tread::TelemetryRecord& tick = follower.update({.left_distance = sensors.left_distance,
                                                          .right_distance = sensors.right_distance,
                                                          .heading = sensors.heading,
                                                          .left_velocity = sensors.left_velocity,
                                                          .right_velocity = sensors.right_velocity},
                                                         dt);
    const tread::SimStepResult step = sim.step(tick.left_voltage, tick.right_voltage, dt);
    sensors = step.sensors;
    // How far the true robot is from the path (the follower only knows its estimate).
    const double error = path.closest(step.state.pose.translation()).cross_track_error;
    sum_squared += error * error;
    max_error = std::max(max_error, std::abs(error));
    ++ticks;
  }
  const tread::Pose2 goal = trajectory.end_state().pose;
  const tread::Pose2 end = sim.pose();
  std::printf("trajectory: %.4f m in %.4f s\n", trajectory.length(), trajectory.duration());
  std::printf("finished in %.2f s (%+.2f s after the plan), exit %s\n", ticks * dt,
              ticks * dt - trajectory.duration(), name(follower.exit_reason()));
  std::printf("cross-track error: RMS %.2f mm, max %.2f mm\n", 1000.0 * std::sqrt(sum_squared / ticks),
              1000.0 * max_error);
  std::printf("final position error %.2f mm, heading error %.2f mrad\n",
              1000.0 * std::hypot(end.x - goal.x, end.y - goal.y),
              1000.0 * std::abs(tread::angle_difference(end.heading, goal.heading)));
  return 0;
}
