// Per-tick inputs at the edges (issue 10, part 4): a dt outside [kMinDt, kMaxDt], wheel-speed
// readings that are NaN or absurd, headings far outside any range, and Pid inputs that would
// overflow. Each is rejected and flagged by every per-tick object, never ends a motion as a
// success, and never reaches a motor as a non-finite or full-scale command.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tread/control/exit_conditions.hpp"
#include "tread/control/pid.hpp"
#include "tread/control/slew_rate_limiter.hpp"
#include "tread/follow/follower.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/odometry/encoder_odometry.hpp"
#include "tread/odometry/tracking_wheel_odometry.hpp"
#include "tread/pursuit/pure_pursuit.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/sim/model_feedforward.hpp"
#include "tread/tick.hpp"

namespace {

using tread::ExitReason;
using tread::Follower;
using tread::FollowerConfig;
using tread::FollowerReadings;
using tread::OdometryFault;
using tread::Path;
using tread::Pose2;
using tread::PursuitOutput;
using tread::PursuitState;
using tread::TelemetryRecord;
using tread::Trajectory;

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::nan("");
constexpr double kDt = 0.01;
constexpr double kDenormal = 5e-324;

// Every dt a fuzzer found or that sits just outside the range, none of them usable.
const std::vector<double> kBadDts = {0.0,   -0.01, kNan, kInf,  -kInf, kDenormal,
                                     1e-300, 9e-7, 1.01, 1e4,  1e300};

const tread::DrivetrainParams kRobot = tread::DrivetrainParams::frc_kitbot();

Path s_curve() { return Path::quintic({{0, 0, 0}, {3, 2, 0}}); }

Trajectory plan_for(const Path& path) {
  return Trajectory::generate(path, {.max_velocity = 3.0, .max_acceleration = 2.5,
                                     .max_centripetal_acceleration = 2.0,
                                     .track_width = kRobot.track_width, .max_wheel_speed = 3.0});
}

FollowerConfig robot_config() {
  FollowerConfig c;
  c.track_width = kRobot.track_width;
  c.feedforward = tread::model_feedforward(kRobot);
  c.wheel_pid = {.kp = 2.0};
  c.pursuit.max_wheel_speed = 3.0;
  return c;
}

FollowerReadings readings_of(const tread::SensorReadings& s) {
  return {s.left_distance, s.right_distance, s.heading, s.left_velocity, s.right_velocity};
}

// A follower on the simulated kitbot; tamper(k, readings, dt) may corrupt tick k's inputs.
struct Loop {
  Path path = s_curve();
  Trajectory plan = plan_for(path);
  tread::DrivetrainSim sim{kRobot, {}, plan.start_state().pose};
  tread::SensorReadings sensors = sim.step(0.0, 0.0, 0.0).sensors;
  Follower follower;
  std::vector<TelemetryRecord> records;

  explicit Loop(const FollowerConfig& config = robot_config())
      : follower(path, plan, config, std::nullopt, readings_of(sensors)) {}

  template <class Tamper>
  void run(double max_time, Tamper tamper) {
    const int ticks = static_cast<int>(max_time / kDt);
    for (int k = 0; k < ticks; ++k) {
      FollowerReadings r = readings_of(sensors);
      double dt = kDt;
      tamper(k, r, dt);
      records.push_back(follower.update(r, dt));
      const tread::SimStepResult step =
          sim.step(records.back().left_voltage, records.back().right_voltage, kDt);
      sensors = step.sensors;
      if (follower.done() && std::abs(step.state.velocity) < 0.01) break;
    }
  }
  double final_error() const {
    return tread::distance(sim.pose().translation(), follower.pursuit().goal().translation());
  }
};

}  // namespace

// --- the shared range ----------------------------------------------------------------------

TEST(TickRange, ValidDtIsTheClosedRangeFromMinToMax) {
  EXPECT_TRUE(tread::valid_dt(tread::kMinDt));
  EXPECT_TRUE(tread::valid_dt(kDt));
  EXPECT_TRUE(tread::valid_dt(tread::kMaxDt));
  for (const double dt : kBadDts) EXPECT_FALSE(tread::valid_dt(dt)) << dt;
  EXPECT_TRUE(tread::plausible_reading(-tread::kMaxReading));
  EXPECT_FALSE(tread::plausible_reading(1e300));
  EXPECT_FALSE(tread::plausible_reading(kNan));
}

// --- PurePursuit: one absurd tick is not the end of the motion -------------------------------

TEST(TickInputs, PursuitRejectsAHugeDtInsteadOfTimingOut) {
  for (const double huge : {1e4, 1e300, 1.5}) {
    const Path path = s_curve();
    const Trajectory plan = plan_for(path);
    tread::PurePursuit pursuit(path, plan, {.track_width = 0.5});
    Pose2 pose = plan.start_state().pose;
    PursuitOutput out;
    for (int k = 0; k < 50; ++k) {
      out = pursuit.update(pose, kDt);
      pose = pose.exp({out.v * kDt, 0.0, out.omega * kDt});
    }
    const PursuitOutput before = out;
    out = pursuit.update(pose, huge);
    EXPECT_TRUE(out.input_rejected) << huge;
    EXPECT_FALSE(out.done) << huge;
    EXPECT_EQ(out.exit_reason, ExitReason::none) << huge;
    EXPECT_EQ(out.time, before.time) << huge;
    EXPECT_EQ(out.v, before.v) << huge;
    // The motion carries on and arrives.
    for (int k = 0; k < 1000 && !pursuit.done(); ++k) {
      out = pursuit.update(pose, kDt);
      pose = pose.exp({out.v * kDt, 0.0, out.omega * kDt});
    }
    EXPECT_EQ(out.exit_reason, ExitReason::error_within_tolerance) << huge;
  }
}

TEST(TickInputs, FollowerLoopWithOneHugeDtStillDrivesToTheGoal) {
  for (const double huge : {1e4, 1e300}) {
    Loop loop;
    loop.run(loop.plan.duration() + 3.0, [&](int k, FollowerReadings&, double& dt) {
      if (k == 100) dt = huge;
    });
    EXPECT_TRUE(loop.records[100].pursuit.input_rejected) << huge;
    EXPECT_TRUE(has_fault(loop.records[100].odometry.faults, OdometryFault::invalid_dt)) << huge;
    EXPECT_EQ(loop.follower.exit_reason(), ExitReason::error_within_tolerance) << huge;
    EXPECT_LT(loop.final_error(), 0.01) << huge;
  }
}

// --- a denormal dt -------------------------------------------------------------------------

TEST(TickInputs, ADenormalDtLeavesThePursuitsAccelerationsFinite) {
  // With the wheel-speed limit cutting the plan, the acceleration is (v - v_last) / dt.
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  tread::PurePursuitConfig c{.track_width = 0.5};
  c.max_wheel_speed = 1.0;
  tread::PurePursuit pursuit(path, plan, c);
  Pose2 pose = plan.start_state().pose;
  int rejected = 0;
  for (int k = 0; k < 3000 && !pursuit.done(); ++k) {
    const PursuitOutput out = pursuit.update(pose, k % 7 == 3 ? kDenormal : kDt);
    rejected += out.input_rejected ? 1 : 0;
    for (const double value : {out.acceleration, out.angular_acceleration, out.left_acceleration,
                               out.right_acceleration}) {
      ASSERT_TRUE(std::isfinite(value)) << k;
    }
    pose = pose.exp({out.v * kDt, 0.0, out.omega * kDt});
  }
  EXPECT_GT(rejected, 50);
  EXPECT_EQ(pursuit.exit_reason(), ExitReason::error_within_tolerance);
}

TEST(TickInputs, ADenormalDtLeavesTheFollowersRecordFinite) {
  FollowerConfig slow = robot_config();
  slow.pursuit.max_wheel_speed = 1.0;  // the limit cuts the plan, as above
  for (const double tiny : {kDenormal, 1e-300, 1e-9}) {
    Loop loop(slow);
    loop.run(2.0, [&](int k, FollowerReadings&, double& dt) {
      if (k % 7 == 3 || k == 80) dt = tiny;
    });
    const TelemetryRecord& r = loop.records[80];
    EXPECT_TRUE(r.pursuit.input_rejected) << tiny;
    for (const double value :
         {r.pursuit.acceleration, r.pursuit.angular_acceleration, r.pursuit.left_acceleration,
          r.pursuit.right_acceleration, r.odometry.acceleration_robot.x,
          r.odometry.angular_acceleration, r.left_pid.d, r.right_pid.d, r.left_voltage,
          r.right_voltage}) {
      EXPECT_TRUE(std::isfinite(value)) << tiny;
    }
    for (const TelemetryRecord& rec : loop.records) {
      ASSERT_TRUE(std::isfinite(rec.pursuit.acceleration) && std::isfinite(rec.pursuit.left_acceleration));
    }
  }
}

// --- wheel-speed readings ------------------------------------------------------------------

TEST(TickInputs, FollowerRejectsANonFiniteWheelSpeedReading) {
  Loop loop;
  loop.run(2.0, [&](int k, FollowerReadings& r, double&) {
    if (k == 90) r.left_velocity = kNan;
  });
  const TelemetryRecord& r = loop.records[90];
  EXPECT_TRUE(r.wheel_velocity_rejected);
  EXPECT_FALSE(loop.records[89].wheel_velocity_rejected);
  EXPECT_TRUE(std::isfinite(r.left_measured_velocity));
  EXPECT_NEAR(r.left_measured_velocity, loop.records[89].left_measured_velocity, 0.1);
}

TEST(TickInputs, FollowerRejectsAWheelSpeedSpikeInsteadOfDrivingFullVoltage) {
  Loop loop;
  int full_scale = 0;
  loop.run(loop.plan.duration() + 3.0, [&](int k, FollowerReadings& r, double&) {
    if (k >= 60 && k < 70) r.right_velocity = 1e3;  // ten ticks of a glitching motor report
  });
  for (int k = 60; k < 70; ++k) {
    const TelemetryRecord& r = loop.records[static_cast<std::size_t>(k)];
    EXPECT_TRUE(r.wheel_velocity_rejected) << k;
    EXPECT_LT(std::abs(r.right_measured_velocity), 10.0) << k;
    if (std::abs(r.right_voltage) >= kRobot.battery_voltage) ++full_scale;
  }
  EXPECT_EQ(full_scale, 0);
  EXPECT_EQ(loop.follower.exit_reason(), ExitReason::error_within_tolerance);
  EXPECT_LT(loop.final_error(), 0.01);
}

// --- odometry heading limit ------------------------------------------------------------------

TEST(TickInputs, OdometryRejectsAHeadingFlipAfterRejectedTicks) {
  tread::EncoderOdometry odometry({.track_width = 0.3}, Pose2{}, 0.0, 0.0, 0.0);
  ASSERT_TRUE(odometry.update(0.01, 0.01, kDt, 0.0).accepted());
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(odometry.update(0.01, 0.01, kDt, kNan).accepted());
  // The heading flips by 180 degrees while the wheels say the robot drove straight.
  const tread::OdometryOutput flipped = odometry.update(0.02, 0.02, kDt, tread::kPi);
  EXPECT_EQ(flipped.consecutive_rejections, 5u);
  EXPECT_FALSE(flipped.accepted());
  EXPECT_TRUE(has_fault(flipped.faults, OdometryFault::jump));
  EXPECT_NEAR(odometry.pose().heading, 0.0, 1e-12);
  // Even after many rejected ticks, the limit never reaches half a turn.
  for (int k = 0; k < 100; ++k) (void)odometry.update(0.02, 0.02, kDt, kNan);
  EXPECT_FALSE(odometry.update(0.02, 0.02, kDt, 3.0).accepted());
  EXPECT_TRUE(odometry.update(0.03, 0.03, kDt, 0.01).accepted());
}

TEST(TickInputs, OdometryRejectsAbsurdlyLargeReadings) {
  tread::EncoderOdometry odometry({.track_width = 0.3}, Pose2{}, 0.0, 0.0, 0.0);
  ASSERT_TRUE(odometry.update(0.01, 0.01, kDt, 0.0).accepted());
  for (const double heading : {1e300, -1e300, 1e10, 2 * tread::kPi * 1e12}) {
    EXPECT_TRUE(has_fault(odometry.update(0.02, 0.02, kDt, heading).faults, OdometryFault::out_of_range))
        << heading;
  }
  EXPECT_NEAR(odometry.pose().heading, 0.0, 1e-12);
  tread::EncoderOdometry unchecked({.track_width = 0.3, .max_wheel_step = kInf, .max_heading_step = kInf});
  EXPECT_TRUE(has_fault(unchecked.update(1e300, 1e300, kDt).faults, OdometryFault::out_of_range));
  EXPECT_TRUE(unchecked.update(1e6, 1e6, kDt).accepted());
  tread::TrackingWheelOdometry wheels({.parallel_offset = 0.0});
  EXPECT_FALSE(wheels.update({.parallel = 0.01, .heading = 1e300}, kDt).accepted());
}

// --- Pid -----------------------------------------------------------------------------------

TEST(TickInputs, PidRejectsADenormalDtAndHoldsItsOutput) {
  tread::Pid pid({.kp = 1.0, .kd = 0.1});
  const double held = pid.update(1.0, 0.0, kDt);
  for (const double dt : {1e-300, kDenormal, 1e4}) {
    EXPECT_EQ(pid.update(1.0, 0.2, dt), held) << dt;
    EXPECT_TRUE(pid.terms().fault) << dt;
  }
}

TEST(TickInputs, PidRejectsAnAbsurdMeasurementWithoutPoisoningTheDerivative) {
  tread::Pid pid({.kp = 1.0, .kd = 0.1}, {.output_min = -12, .output_max = 12,
                                          .derivative_filter_time = 0.05});
  for (int k = 0; k < 10; ++k) (void)pid.update(1.0, 0.5, kDt);
  const double held = pid.terms().output;
  EXPECT_EQ(pid.update(1.0, 1e300, kDt), held);
  EXPECT_TRUE(pid.terms().fault);
  (void)pid.update(1.0, 0.5, kDt);
  EXPECT_FALSE(pid.terms().fault);
  EXPECT_LT(std::abs(pid.terms().d), 1.0);
}

// --- every per-tick object rejects and flags a dt outside the range ------------------------

TEST(TickInputs, EveryPerTickObjectRejectsAndFlagsABadDt) {
  for (const double dt : kBadDts) {
    SCOPED_TRACE(dt);
    tread::Pid pid({.kp = 1.0});
    (void)pid.update(1.0, 0.0, kDt);
    EXPECT_EQ(pid.update(1.0, 0.5, dt), 1.0);
    EXPECT_TRUE(pid.terms().fault);

    tread::SlewRateLimiter ramp(10.0);
    (void)ramp.update(1.0, kDt);
    EXPECT_EQ(ramp.update(1.0, dt), 0.1);
    EXPECT_TRUE(ramp.rejected());
    (void)ramp.update(1.0, kDt);
    EXPECT_FALSE(ramp.rejected());

    tread::ErrorExit error_exit(0.1, 0.05);
    tread::SpeedExit speed_exit(0.1, 0.05);
    tread::TimeoutExit timeout(0.5);
    tread::ExitConditions exits(error_exit, speed_exit, timeout);
    EXPECT_FALSE(error_exit.update(0.0, dt));
    EXPECT_TRUE(error_exit.rejected());
    EXPECT_FALSE(speed_exit.update(0.0, dt));
    EXPECT_TRUE(speed_exit.rejected());
    EXPECT_FALSE(timeout.update(dt));
    EXPECT_TRUE(timeout.rejected());
    EXPECT_EQ(timeout.elapsed(), 0.0);
    EXPECT_EQ(exits.update(1.0, 1.0, dt), ExitReason::none);
    EXPECT_TRUE(exits.rejected());

    tread::EncoderOdometry encoder({.track_width = 0.3});
    EXPECT_TRUE(has_fault(encoder.update(0.01, 0.01, dt).faults, OdometryFault::invalid_dt));
    tread::TrackingWheelOdometry wheels({.parallel_offset = 0.0});
    EXPECT_TRUE(has_fault(wheels.update({.parallel = 0.01, .heading = 0.0}, dt).faults,
                          OdometryFault::invalid_dt));

    const Path path = s_curve();
    tread::PurePursuit pursuit(path, plan_for(path), {.track_width = 0.5});
    (void)pursuit.update(path.sample(0).pose(), kDt);
    EXPECT_TRUE(pursuit.update(path.sample(0).pose(), dt).input_rejected);
    EXPECT_EQ(pursuit.output().time, 0.0);

    Loop loop;
    loop.run(0.5, [&](int k, FollowerReadings&, double& tick) {
      if (k == 30) tick = dt;
    });
    EXPECT_TRUE(loop.records[30].pursuit.input_rejected);
    EXPECT_TRUE(has_fault(loop.records[30].odometry.faults, OdometryFault::invalid_dt));
    EXPECT_TRUE(loop.records[30].left_pid.fault);
    EXPECT_EQ(loop.records[30].left_voltage, loop.records[29].left_voltage);

    tread::DrivetrainSim sim(kRobot);
    const tread::SimStepResult step = sim.step(6.0, 6.0, dt);
    EXPECT_EQ(step.dt_fault, dt != 0.0);  // 0 reads the sensors: no fault, no motion
    EXPECT_EQ(sim.time(), 0.0);
  }
}

TEST(TickInputs, AMotionThatStopsOnAFaultSaysSoInItsExitReason) {
  Loop loop;
  loop.run(3.0, [&](int k, FollowerReadings& r, double&) {
    if (k >= 50) r.left_distance = kNan;
  });
  EXPECT_EQ(loop.follower.state(), PursuitState::fault);
  EXPECT_EQ(loop.follower.exit_reason(), ExitReason::fault);
  EXPECT_EQ(loop.records.back().pursuit.exit_reason, ExitReason::fault);
}

TEST(TickInputs, TheWheelSpeedBoundComesFromTheRobotUnlessSet) {
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  const auto rejected = [&](const FollowerConfig& c, double speed) {
    Follower follower(path, plan, c);
    return follower.update({.left_velocity = speed, .right_velocity = 0.0}, kDt).wheel_velocity_rejected;
  };
  FollowerConfig c = robot_config();  // the kitbot's model: free speed 12 V / kv_linear
  const double free_speed = c.battery_voltage / c.feedforward.kv_linear;
  EXPECT_FALSE(rejected(c, 1.9 * free_speed));
  EXPECT_TRUE(rejected(c, 2.1 * free_speed));
  EXPECT_TRUE(rejected(c, -kInf));
  c.feedforward = {};  // no model: twice pursuit.max_wheel_speed (3 m/s)
  EXPECT_FALSE(rejected(c, 5.9));
  EXPECT_TRUE(rejected(c, 6.1));
  c.pursuit.max_wheel_speed = kInf;  // nothing known: 50 m/s
  EXPECT_FALSE(rejected(c, 49.0));
  EXPECT_TRUE(rejected(c, 51.0));
  c.max_wheel_speed_reading = 1.0;  // set
  EXPECT_TRUE(rejected(c, 1.5));
}
