// A PROS autonomous routine: plan a path when the routine starts, then run tread::Follower every
// 10 ms until it reports done. Hardware access is robot_io.hpp only (see there for PROS bodies).
#include "autonomous.hpp"

#include <exception>
#include <optional>
#include <utility>

#include "robot_io.hpp"
#include "tread/follow/follower.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace {

constexpr double kTickSeconds = 0.010;  // the loop period that robot_io::wait_next_tick() keeps

// The drive, from characterization (docs/tuning.md). These figures are a six-motor blue-cartridge
// V5 drive on 3.25 in wheels geared 36:48, 6.8 kg: measure yours and replace them.
constexpr double kTrackWidth = 0.30;    // m, effective (measured by turning in place)
constexpr double kTopWheelSpeed = 1.9;  // m/s at 12 V

tread::FollowerConfig follower_config() {
  tread::FollowerConfig config{
      .track_width = kTrackWidth,
      .feedforward = {.ks = 0.12, .kv_linear = 6.17, .ka_linear = 0.62, .kv_angular = 0.93, .ka_angular = 0.10},
      .wheel_pid = {.kp = 2.0},   // volts per m/s of wheel speed error
      .telemetry_capacity = 1500  // keep the last 15 s of ticks for a log after the match
  };
  config.pursuit.max_wheel_speed = kTopWheelSpeed;
  return config;
}

}  // namespace

std::vector<tread::Pose2> autonomous_route() {
  return {{0.0, 0.0, 0.0}, {1.2, 0.6, 0.8}, {1.8, 1.6, 1.5708}};
}

void autonomous() {
  // Startup: plan. This is the only part that allocates (the path's samples, the trajectory, the
  // telemetry ring) and the only part that may throw (tread::InvalidArgument for a bad route).
  std::optional<tread::Follower> follower;
  try {
    tread::Path path = tread::Path::quintic(autonomous_route());
    tread::Trajectory trajectory = tread::Trajectory::generate(
        path, {.max_velocity = 1.2, .max_acceleration = 2.0, .max_centripetal_acceleration = 2.0,
               .track_width = kTrackWidth, .max_wheel_speed = 0.9 * kTopWheelSpeed});
    follower.emplace(std::move(path), std::move(trajectory), follower_config(), std::nullopt,
                     tread::FollowerReadings{.left_distance = robot_io::left_distance(),
                                             .right_distance = robot_io::right_distance(),
                                             .heading = robot_io::heading()});
  } catch (const std::exception&) {
    robot_io::set_drive_voltages(0.0, 0.0);  // a route that cannot be planned: stay put
    return;
  }

  // Every 10 ms: read the sensors, one follower tick, command the motors. update() is noexcept,
  // allocates nothing and costs the same on any path length; a bad reading is rejected and
  // flagged in the tick's record, never thrown.
  while (!follower->done()) {
    const tread::TelemetryRecord& tick = follower->update({.left_distance = robot_io::left_distance(),
                                                           .right_distance = robot_io::right_distance(),
                                                           .heading = robot_io::heading()},
                                                          kTickSeconds);
    robot_io::set_drive_voltages(tick.left_voltage, tick.right_voltage);
    robot_io::wait_next_tick();
  }
  robot_io::set_drive_voltages(0.0, 0.0);
}
