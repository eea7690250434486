#pragma once
// A Chassis driving tread's simulated VEX V5 drive (blue cartridge, six motors) with quantized
// encoders, a noisy drifting IMU and 10 ms of sensor latency: the rig of the routine targets
// (issue 12, part 5). Each tick the chassis reads the sensors from the end of the previous tick.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "tread/chassis/chassis.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/sim/model_feedforward.hpp"

namespace tread::testing {

/** Noise seeds per target: 6, or TREAD_ROUTINE_SEEDS from the environment for a longer sweep. */
inline std::uint64_t routine_seeds() {
  const char* text = std::getenv("TREAD_ROUTINE_SEEDS");
  const long long n = text ? std::atoll(text) : 0;
  return n > 0 ? static_cast<std::uint64_t>(n) : std::uint64_t{6};
}

inline DrivetrainParams v5_drive() { return DrivetrainParams::vex_v5(V5Cartridge::blue); }

/** The V5 preset's sensors with noise and latency. */
inline SensorParams v5_sensors(std::uint64_t seed = 1) {
  return {.encoder_ticks_per_revolution = 300,
          .imu_heading_noise = 0.002,
          .imu_rate_noise = 0.01,
          .imu_drift_rate = 0.0005,
          .latency = 0.01,
          .seed = seed};
}

/** The chassis settings of the V5 drive: its exact feedforward and limits with headroom. */
inline ChassisConfig v5_chassis_config() {
  const DrivetrainParams p = v5_drive();
  ChassisConfig c;
  c.drive.track_width = p.track_width;
  c.drive.feedforward = model_feedforward(p);
  c.drive.wheel_pid = {.kp = 2.0};
  c.drive.battery_voltage = p.battery_voltage;
  c.max_wheel_speed = 1.4;
  c.max_wheel_acceleration = 5.0;
  c.max_wheel_jerk = 60.0;
  c.sensor_latency = 0.01;
  return c;
}

inline ChassisReadings to_readings(const SensorReadings& s) {
  return {.left_distance = s.left_distance,
          .right_distance = s.right_distance,
          .heading = s.heading,
          .left_velocity = s.left_velocity,
          .right_velocity = s.right_velocity};
}

/** One tick of the rig: the chassis's record and the truth after it. */
struct RigTick {
  ChassisRecord record;
  DrivetrainState truth;
};

struct ChassisRig {
  DrivetrainSim sim;
  SensorReadings sensors;
  Chassis chassis;
  std::vector<RigTick> ticks;
  double dt = 0.01;

  explicit ChassisRig(const ChassisConfig& config = v5_chassis_config(), const SensorParams& sensor_params = v5_sensors(),
                      const Pose2& start = {})
      : sim(v5_drive(), sensor_params, start),
        sensors(sim.step(0.0, 0.0, 0.0).sensors),
        chassis(config, start, to_readings(sensors)) {
    ticks.reserve(20000);
  }

  void tick() {
    RigTick t;
    t.record = chassis.tick(to_readings(sensors), dt);
    const SimStepResult step = sim.step(t.record.left_voltage, t.record.right_voltage, dt);
    sensors = step.sensors;
    t.truth = step.state;
    ticks.push_back(t);
  }
  /** Ticks until the motion ends (or max_time s). @return the index of the exit tick. */
  std::size_t run_motion(double max_time = 10.0) {
    for (double t = 0.0; chassis.is_in_motion() && t < max_time; t += dt) tick();
    return ticks.size() - 1;
  }
  /** Ticks for a fixed time (the robot coasting or held). */
  void run_for(double seconds) {
    for (double t = 0.0; t < seconds - 1e-9; t += dt) tick();
  }
};

}  // namespace tread::testing
