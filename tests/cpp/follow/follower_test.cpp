// Follower end to end on DrivetrainSim: accuracy, telemetry, no allocation, configuration
// errors, and every tick-time fault injected between the simulator and the follower.
#include "tread/follow/follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "tread/follow/closed_loop.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/error.hpp"
#include "tread/sim/model_feedforward.hpp"
#include "error_message.hpp"

using tread::DrivetrainParams;
using tread::DrivetrainSim;
using tread::ExitReason;
using tread::Follower;
using tread::FollowerConfig;
using tread::FollowerReadings;
using tread::Path;
using tread::Pose2;
using tread::PursuitFault;
using tread::PursuitState;
using tread::SensorParams;
using tread::SensorReadings;
using tread::TelemetryRecord;
using tread::Trajectory;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::nan("");
constexpr double kDt = 0.01;

using tread::testing::message_of;

const DrivetrainParams kRobot = DrivetrainParams::frc_kitbot();

FollowerConfig robot_config() {
  FollowerConfig c;
  c.track_width = kRobot.track_width;
  c.feedforward = tread::model_feedforward(kRobot);
  c.wheel_pid = {.kp = 2.0};
  c.pursuit.max_wheel_speed = 3.0;
  return c;
}

Path s_curve() { return Path::quintic({{0, 0, 0}, {3, 2, 0}}); }

Trajectory plan_for(const Path& path) {
  return Trajectory::generate(path, {.max_velocity = 3.0, .max_acceleration = 2.5,
                                     .max_centripetal_acceleration = 2.0,
                                     .track_width = kRobot.track_width, .max_wheel_speed = 3.0});
}

FollowerReadings readings_of(const SensorReadings& s) {
  return {s.left_distance, s.right_distance, s.heading, s.left_velocity, s.right_velocity};
}

// A follower and its simulated robot, with a hook that may tamper with each tick's readings
// and dt (the fault injection point) before the follower sees them.
struct Rig {
  Path path;
  Trajectory plan;
  DrivetrainSim sim;
  SensorReadings sensors;  // the simulator's last readings (before follower: it reads them)
  Follower follower;
  double left_offset = 0.0;   // m added to the encoder readings (to undo a simulator reset)
  double right_offset = 0.0;
  double time = 0.0;
  std::vector<TelemetryRecord> records;
  std::vector<double> true_cross_track;

  Rig(Path p, const FollowerConfig& config, const SensorParams& sensor_params = {},
      Pose2 offset = {})
      : path(std::move(p)),
        plan(plan_for(path)),
        sim(kRobot, sensor_params, start(plan, offset)),
        follower(path, plan, config, start(plan, offset), readings_at_rest()) {}

  static Pose2 start(const Trajectory& plan, Pose2 offset) {
    const Pose2 s = plan.start_state().pose;
    return Pose2::make(s.x + offset.x, s.y + offset.y, s.heading + offset.heading);
  }
  FollowerReadings readings_at_rest() {
    sensors = sim.step(0.0, 0.0, 0.0).sensors;
    return readings_of(sensors);
  }

  using Tamper = std::function<void(int tick, FollowerReadings&, double& dt)>;
  void run(double max_time, const Tamper& tamper = {}) {
    const int ticks = static_cast<int>(max_time / kDt);
    for (int k = 0; k < ticks; ++k) {
      FollowerReadings r = readings_of(sensors);
      r.left_distance += left_offset;
      r.right_distance += right_offset;
      double dt = kDt;
      if (tamper) tamper(k, r, dt);
      const TelemetryRecord& rec = follower.update(r, dt);
      records.push_back(rec);
      const tread::SimStepResult step = sim.step(rec.left_voltage, rec.right_voltage, kDt);
      sensors = step.sensors;
      time += kDt;
      true_cross_track.push_back(path.closest(step.state.pose.translation()).cross_track_error);
      if (follower.done() && std::abs(step.state.velocity) < 0.01) break;
    }
  }
  double rms_cross_track() const {
    double sum = 0.0;
    for (const double e : true_cross_track) sum += e * e;
    return std::sqrt(sum / static_cast<double>(true_cross_track.size()));
  }
  double final_error() const { return tread::distance(sim.pose().translation(), follower.pursuit().goal().translation()); }
};

void expect_safe_voltages(const Rig& rig, double battery) {
  for (const TelemetryRecord& r : rig.records) {
    ASSERT_TRUE(std::isfinite(r.left_voltage) && std::isfinite(r.right_voltage)) << r.pursuit.time;
    ASSERT_LE(std::abs(r.left_voltage), battery);
    ASSERT_LE(std::abs(r.right_voltage), battery);
  }
}

}  // namespace

TEST(FollowerConfig, RejectsBadFieldsNamingThem) {
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  const auto bad = [&](auto change) {
    FollowerConfig c = robot_config();
    change(c);
    return message_of([&] { Follower(path, plan, c); });
  };
  EXPECT_EQ(bad([](FollowerConfig& c) { c.track_width = 0.0; }), "track_width must be finite and in [0.01, 10], got 0");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.pursuit.track_width = 0.5; }),
            "pursuit.track_width must be 0 (inherit) or track_width (0.56), got 0.5");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.pursuit.lookahead.distance = 0.0; }),
            "pursuit.lookahead.distance must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.pursuit.max_wheel_speed = kNan; }),
            "pursuit.max_wheel_speed must be in [1e-06, 1e+06] or inf (no limit), got nan");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.odometry.track_width = 0.3; }),
            "odometry.track_width must be 0 (inherit) or track_width (0.56), got 0.3");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.odometry.max_wheel_step = 0.0; }),
            "odometry.max_wheel_step must be in [1e-06, 1e+06] or inf (no check), got 0");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.feedforward.kv_linear = -1.0; }),
            "feedforward.kv_linear must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.feedforward.track_width = 0.6; }),
            "feedforward.track_width must be 0 (inherit) or track_width (0.56), got 0.6");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.wheel_pid.kp = kNan; }), "wheel_pid.kp must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.wheel_pid.ki = kInf; }), "wheel_pid.ki must be finite and in [0, 1e+06], got inf");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.wheel_pid_config.derivative_filter_time = -1.0; }),
            "wheel_pid_config.derivative_filter_time must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.battery_voltage = 0.0; }), "battery_voltage must be finite and in [1, 1000], got 0");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.wheel_velocity_time_constant = kNan; }),
            "wheel_velocity_time_constant must be finite and in [0, 1e+06], got nan");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.max_wheel_speed_reading = -1.0; }),
            "max_wheel_speed_reading must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.max_rejected_readings = 0; }), "max_rejected_readings must be >= 1, got 0");
  EXPECT_EQ(bad([](FollowerConfig& c) { c.wheel_pid_config.output_max = -13.0; c.wheel_pid_config.output_min = -20.0; }),
            "wheel_pid_config.output_max must be > output_min within ±battery_voltage (-12), got -13");
  EXPECT_EQ(bad([](FollowerConfig&) {}), "no exception");
  EXPECT_EQ(message_of([&] { Follower(path, plan, robot_config(), Pose2{kNan, 0.0, 0.0}); }),
            "initial_pose.x must be finite, got nan");
  EXPECT_EQ(message_of([&] {
              Follower(path, plan, robot_config(), std::nullopt, FollowerReadings{.left_distance = kInf});
            }),
            "initial_readings.left_distance must be finite, got inf");
  EXPECT_EQ(message_of([&] {
              Follower(path, plan, robot_config(), std::nullopt, FollowerReadings{.heading = kNan});
            }),
            "initial_readings.heading must be finite, got nan");
}

TEST(Follower, DrivesTheSimulatedRobotAlongThePlan) {
  Rig rig(s_curve(), robot_config());
  rig.run(rig.plan.duration() + 3.0);
  ASSERT_TRUE(rig.follower.done());
  EXPECT_EQ(rig.follower.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(rig.rms_cross_track(), 0.002);
  EXPECT_LT(rig.final_error(), 0.005);
  const double done_at = rig.records.back().pursuit.time;
  EXPECT_LT(std::abs(done_at - rig.plan.duration()), 0.2);
  expect_safe_voltages(rig, kRobot.battery_voltage);
}

TEST(Follower, ConvergesFromAnOffsetStartWithNoisySensors) {
  const SensorParams noisy{.encoder_ticks_per_revolution = 2048, .imu_heading_noise = 0.002,
                           .imu_drift_rate = 0.001, .seed = 11};
  Rig rig(Path::quintic({{0, 0, 0}, {1.5, 1, tread::kPi / 2}, {0, 2, tread::kPi}}), robot_config(),
          noisy, Pose2{-0.03, 0.05, 0.04});
  rig.run(rig.plan.duration() + 3.0);
  ASSERT_TRUE(rig.follower.done());
  EXPECT_EQ(rig.follower.exit_reason(), ExitReason::error_within_tolerance);
  double late = 0.0;
  for (std::size_t i = 0; i < rig.true_cross_track.size(); ++i) {
    if (rig.records[i].pursuit.time > 1.0) late = std::max(late, std::abs(rig.true_cross_track[i]));
  }
  EXPECT_LT(late, 0.01);
  EXPECT_LT(rig.final_error(), 0.015);
}

TEST(Follower, DrivesAReversedPathBackwards) {
  // Travel toward -x (the path heading), the robot facing +x: it backs up.
  Rig rig(Path::quintic({{0, 0, tread::kPi}, {-2, -1, tread::kPi}}, {.reversed = true}), robot_config());
  EXPECT_NEAR(rig.plan.start_state().pose.heading, 0.0, 1e-9);
  rig.run(rig.plan.duration() + 3.0);
  ASSERT_TRUE(rig.follower.done());
  EXPECT_EQ(rig.follower.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(rig.rms_cross_track(), 0.003);
  EXPECT_LT(rig.final_error(), 0.006);
  for (const TelemetryRecord& r : rig.records) {
    if (r.pursuit.state == PursuitState::following) {
      ASSERT_LE(r.pursuit.v, 1e-12);
    }
  }
}

TEST(Follower, UpdateDoesNotAllocate) {
  Rig rig(s_curve(), robot_config());
  FollowerReadings r = readings_of(rig.sensors);
  std::size_t allocations = 0;
  for (int k = 0; k < 500; ++k) {
    tread::testing::AllocationCounter counter;
    const TelemetryRecord& rec = rig.follower.update(r, kDt);
    allocations += counter.count();
    r = readings_of(rig.sim.step(rec.left_voltage, rec.right_voltage, kDt).sensors);
  }
  EXPECT_EQ(allocations, 0u);
}

TEST(Follower, KeepsTheLastTicksInAFixedTelemetryRing) {
  FollowerConfig c = robot_config();
  c.telemetry_capacity = 50;
  Rig rig(s_curve(), c);
  rig.run(1.2);  // 120 ticks
  const tread::TelemetryBuffer& log = rig.follower.telemetry();
  ASSERT_EQ(log.capacity(), 50u);
  ASSERT_EQ(log.size(), 50u);
  EXPECT_EQ(log.dropped(), rig.records.size() - 50);
  for (std::size_t i = 0; i < log.size(); ++i) {
    const TelemetryRecord& expected = rig.records[rig.records.size() - 50 + i];
    ASSERT_EQ(log[i].pursuit.time, expected.pursuit.time);
    ASSERT_EQ(log[i].left_voltage, expected.left_voltage);
  }
  EXPECT_EQ(log.back().pursuit.time, rig.follower.last().pursuit.time);
  tread::TelemetryBuffer none(0);
  none.push(rig.records.front());
  EXPECT_EQ(none.size(), 0u);
}

TEST(Follower, TelemetryColumnsAreNamedOnceAndReadTheRecord) {
  const auto columns = tread::telemetry_columns();
  std::set<std::string> names;
  for (const auto& c : columns) EXPECT_TRUE(names.insert(std::string(c.name)).second) << c.name;
  EXPECT_EQ(columns.front().name, "time");
  Rig rig(s_curve(), robot_config());
  rig.run(0.5);
  const TelemetryRecord& r = rig.records.back();
  const auto value = [&](std::string_view name) {
    for (const auto& c : columns) {
      if (c.name == name) return c.get(r);
    }
    return kNan;
  };
  EXPECT_EQ(value("time"), r.pursuit.time);
  EXPECT_EQ(value("x"), r.odometry.pose.x);
  EXPECT_EQ(value("left_target_velocity"), r.pursuit.left_velocity);
  EXPECT_EQ(value("cross_track_error"), r.pursuit.cross_track_error);
  EXPECT_EQ(value("lookahead_y"), r.pursuit.lookahead_point.y);
  EXPECT_EQ(value("right_voltage"), r.right_voltage);
  EXPECT_EQ(value("state"), static_cast<double>(r.pursuit.state));
  EXPECT_EQ(value("visited_segments"), static_cast<double>(r.pursuit.visited_segments));
}

TEST(FollowerFaults, RejectsNonFiniteEncoderReadingsAndCarriesOn) {
  Rig rig(s_curve(), robot_config());
  rig.run(rig.plan.duration() + 3.0, [](int k, FollowerReadings& r, double&) {
    if (k >= 80 && k < 83) r.left_distance = kNan;
    if (k == 120) r.right_distance = kInf;
  });
  ASSERT_GT(rig.records.size(), 121u);
  EXPECT_TRUE(tread::has_fault(rig.records[80].odometry.faults, tread::OdometryFault::non_finite));
  EXPECT_TRUE(tread::has_fault(rig.records[120].odometry.faults, tread::OdometryFault::non_finite));
  EXPECT_TRUE(rig.records[84].odometry.accepted());
  EXPECT_EQ(rig.follower.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(rig.final_error(), 0.006);
  expect_safe_voltages(rig, kRobot.battery_voltage);
}

TEST(FollowerFaults, RejectsAJumpingEncoderAndCarriesOn) {
  Rig rig(s_curve(), robot_config());
  rig.run(rig.plan.duration() + 3.0, [](int k, FollowerReadings& r, double&) {
    if (k == 100) r.left_distance += 2.0;  // a one-tick glitch of 2 m
    if (k == 101) r.left_velocity = kNan;  // and a broken speed reading
  });
  EXPECT_TRUE(tread::has_fault(rig.records[100].odometry.faults, tread::OdometryFault::jump));
  EXPECT_TRUE(rig.records[101].odometry.accepted());
  EXPECT_TRUE(std::isfinite(rig.records[101].left_measured_velocity));
  EXPECT_EQ(rig.follower.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(rig.rms_cross_track(), 0.003);
  expect_safe_voltages(rig, kRobot.battery_voltage);
}

TEST(FollowerFaults, RejectsBadTicksAndHoldsTheVoltages) {
  Rig rig(s_curve(), robot_config());
  rig.run(rig.plan.duration() + 3.0, [](int k, FollowerReadings& r, double& dt) {
    if (k == 60) dt = 0.0;
    if (k == 61) dt = -0.01;
    if (k == 62) dt = kNan;
    if (k == 63) r.heading = kNan;
  });
  EXPECT_TRUE(rig.records[60].pursuit.input_rejected);
  EXPECT_TRUE(tread::has_fault(rig.records[61].odometry.faults, tread::OdometryFault::invalid_dt));
  EXPECT_EQ(rig.records[62].left_voltage, rig.records[59].left_voltage);
  EXPECT_TRUE(tread::has_fault(rig.records[63].odometry.faults, tread::OdometryFault::non_finite));
  EXPECT_EQ(rig.follower.exit_reason(), ExitReason::error_within_tolerance);
  expect_safe_voltages(rig, kRobot.battery_voltage);
}

TEST(FollowerFaults, StopsWhenTheSensorsAreLost) {
  FollowerConfig c = robot_config();
  c.max_rejected_readings = 5;
  Rig rig(s_curve(), c);
  rig.run(rig.plan.duration() + 3.0, [](int k, FollowerReadings& r, double&) {
    if (k >= 100) r.right_distance = kNan;  // the cable came out
  });
  ASSERT_TRUE(rig.follower.done());
  EXPECT_EQ(rig.follower.state(), PursuitState::fault);
  EXPECT_EQ(rig.follower.fault(), PursuitFault::sensor_lost);
  EXPECT_EQ(rig.records[106].pursuit.fault, PursuitFault::sensor_lost);
  EXPECT_EQ(rig.records[106].left_voltage, 0.0);
  EXPECT_EQ(rig.records.back().right_voltage, 0.0);
  expect_safe_voltages(rig, kRobot.battery_voltage);
}

TEST(FollowerFaults, RecoversWhenPushedAndStopsWhenPushedTooFar) {
  // The robot is shoved sideways and a pose fix tells the follower (set_pose), as a vision
  // system would; the simulator's robot is moved the same way.
  for (const double shove : {0.4, 1.5}) {
    Rig rig(Path::quintic({{0, 0, 0}, {6, 0, 0}}), robot_config());
    bool shoved = false;
    rig.run(rig.plan.duration() + 4.0, [&](int k, FollowerReadings&, double&) {
      if (k != 80 || shoved) return;
      shoved = true;
      const Pose2 pushed = Pose2::make(rig.sim.pose().x, rig.sim.pose().y + shove, rig.sim.pose().heading);
      // reset() zeroes the encoders and stops the robot; keep the readings continuous.
      rig.left_offset += rig.sensors.left_distance;
      rig.right_offset += rig.sensors.right_distance;
      rig.sim.reset(pushed);
      rig.sensors = rig.sim.step(0.0, 0.0, 0.0).sensors;
      // The fix moves the estimate by the same shove (this tick's readings still carry the
      // motion since the last tick, which the odometry adds on top).
      const Pose2 estimate = rig.follower.odometry().pose();
      ASSERT_TRUE(rig.follower.set_pose(Pose2::make(estimate.x, estimate.y + shove, estimate.heading)));
    });
    if (shove < 1.0) {
      bool searched = false;
      for (const TelemetryRecord& r : rig.records) searched = searched || r.pursuit.recovery_search;
      EXPECT_TRUE(searched);
      EXPECT_EQ(rig.follower.exit_reason(), ExitReason::error_within_tolerance);
      EXPECT_LT(rig.final_error(), 0.01);
    } else {
      EXPECT_EQ(rig.follower.state(), PursuitState::fault);
      EXPECT_EQ(rig.follower.fault(), PursuitFault::off_path);
      EXPECT_EQ(rig.records.back().left_voltage, 0.0);
    }
    expect_safe_voltages(rig, kRobot.battery_voltage);
  }
}

TEST(FollowerFaults, NeverOutputsANonFiniteVoltageWhateverItIsFed) {
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> pick(0, 7);
  const double specials[] = {kNan, kInf, -kInf, 1e300, -1e300, 0.0};
  FollowerConfig c = robot_config();
  c.max_rejected_readings = 1000;
  c.pursuit.max_rejected_ticks = 1000;
  c.pursuit.max_deviation = kInf;
  Rig rig(s_curve(), c);
  rig.run(6.0, [&](int k, FollowerReadings& r, double& dt) {
    const double special = specials[static_cast<std::size_t>(k) % 6];
    switch (pick(rng)) {
      case 0: r.left_distance = special; break;
      case 1: r.right_distance = special; break;
      case 2: r.heading = special; break;
      case 3: r.left_velocity = special; break;
      case 4: dt = special; break;
      default: break;
    }
  });
  expect_safe_voltages(rig, kRobot.battery_voltage);
}

TEST(RunClosedLoop, RunsUntilDoneAndAtRest) {
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  DrivetrainSim sim(kRobot, {}, plan.start_state().pose);
  Follower follower(path, plan, robot_config());
  const auto samples = tread::run_closed_loop(follower, sim, kDt, plan.duration() + 5.0);
  ASSERT_FALSE(samples.empty());
  EXPECT_TRUE(samples.back().telemetry.pursuit.done);
  EXPECT_EQ(follower.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(samples.size(), static_cast<std::size_t>((plan.duration() + 1.0) / kDt));
  double worst = 0.0;
  for (const auto& s : samples) worst = std::max(worst, std::abs(s.true_cross_track_error));
  EXPECT_LT(worst, 0.005);
  EXPECT_LT(tread::distance(samples.back().truth.pose.translation(), follower.pursuit().goal().translation()), 0.006);
  EXPECT_EQ(message_of([&] { tread::run_closed_loop(follower, sim, 0.0, 1.0); }), "dt must be within [1e-6, 1] s (kMinDt, kMaxDt), got 0");
  EXPECT_EQ(message_of([&] { tread::run_closed_loop(follower, sim, 1e-300, 1.0); }),
            "dt must be within [1e-6, 1] s (kMinDt, kMaxDt), got 1e-300");
  EXPECT_EQ(message_of([&] { tread::run_closed_loop(follower, sim, kDt, kInf); }),
            "max_time must be finite and > 0, got inf");
}

TEST(RunClosedLoop, ContinuesWhereTheLastRunStopped) {
  // Run in chunks (as tread.simulate does for its progress bar): same result as one run.
  const Path path = Path::quintic({{0, 0, 0}, {1.5, 1, tread::kPi / 2}, {0, 2, tread::kPi}});
  const Trajectory plan = plan_for(path);
  DrivetrainSim whole_sim(kRobot, {}, plan.start_state().pose);
  Follower whole(path, plan, robot_config());
  const auto one = tread::run_closed_loop(whole, whole_sim, kDt, plan.duration() + 3.0);
  DrivetrainSim chunk_sim(kRobot, {}, plan.start_state().pose);
  Follower chunked(path, plan, robot_config());
  std::vector<tread::ClosedLoopSample> parts;
  for (int k = 0; k < 20 && !chunked.done(); ++k) {
    const auto part = tread::run_closed_loop(chunked, chunk_sim, kDt, 0.5);
    parts.insert(parts.end(), part.begin(), part.end());
  }
  ASSERT_GE(parts.size(), one.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(parts[i].truth.pose, one[i].truth.pose) << i;
    ASSERT_EQ(parts[i].true_cross_track_error, one[i].true_cross_track_error) << i;
  }
}
