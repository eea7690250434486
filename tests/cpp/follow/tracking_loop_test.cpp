// TrackingLoop: with tread's pursuit it is the Follower's tick (checked against Follower +
// run_closed_loop), every tracker gets the same wheel loop, no tick allocates, and a tracker's
// non-finite command never reaches a motor.
#include "tread/follow/tracking_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "allocation_counter.hpp"
#include "error_message.hpp"
#include "tread/follow/closed_loop.hpp"
#include "tread/sim/model_feedforward.hpp"

using namespace tread;

namespace {

constexpr double kDt = 0.01;
const DrivetrainParams kRobot = DrivetrainParams::frc_kitbot();

FollowerConfig robot_config() {
  FollowerConfig c;
  c.track_width = kRobot.track_width;
  c.feedforward = model_feedforward(kRobot);
  c.wheel_pid = {.kp = 2.0};
  c.pursuit.max_wheel_speed = 3.0;
  return c;
}

Path s_curve() { return Path::quintic({{0, 0, 0}, {3, 2, 0}}); }

Trajectory plan_for(const Path& path) {
  return Trajectory::generate(path, {.max_velocity = 3.0, .max_acceleration = 2.5,
                                     .track_width = kRobot.track_width, .max_wheel_speed = 3.0});
}

const Pose2 kStart{0.03, -0.04, 0.05};

class ConstantTracker final : public ChassisTracker {
 public:
  explicit ConstantTracker(ChassisCommand command) : command_(command) {}
  ChassisCommand update(const TrackerInput& input) noexcept override {
    last_ = input;
    ++ticks_;
    return command_;
  }
  void reset() noexcept override {}
  ChassisCommand command_;
  TrackerInput last_;
  int ticks_ = 0;
};

}  // namespace

TEST(TrackingLoop, WithPurePursuitIsTheFollowersTick) {
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  const FollowerConfig config = robot_config();
  DrivetrainSim follower_sim(kRobot, {}, kStart);
  const SensorReadings first = follower_sim.step(0, 0, 0).sensors;
  Follower follower(path, plan, config, kStart,
                    {.left_distance = first.left_distance, .right_distance = first.right_distance,
                     .heading = first.heading});
  const auto expected = run_closed_loop(follower, follower_sim, kDt, plan.duration() + 3.0);

  DrivetrainSim sim(kRobot, {}, kStart);
  PursuitTracker tracker(PurePursuit(path, plan, [&] {
    PurePursuitConfig p = config.pursuit;
    p.track_width = config.track_width;
    return p;
  }()));
  const auto got = run_tracking_loop(tracker, path, sim, config, kDt, plan.duration() + 3.0);

  ASSERT_EQ(got.size(), expected.size());
  double worst_voltage = 0.0;
  double worst_position = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    worst_voltage = std::max({worst_voltage, std::abs(got[i].record.left_voltage - expected[i].telemetry.left_voltage),
                              std::abs(got[i].record.right_voltage - expected[i].telemetry.right_voltage)});
    worst_position = std::max(worst_position, (got[i].truth.pose.translation() -
                                               expected[i].truth.pose.translation()).norm());
    EXPECT_EQ(got[i].record.done, expected[i].telemetry.pursuit.done) << i;
    EXPECT_NEAR(got[i].true_cross_track_error, expected[i].true_cross_track_error, 1e-9) << i;
  }
  EXPECT_LT(worst_voltage, 1e-9);
  EXPECT_LT(worst_position, 1e-9);
}

TEST(TrackingLoop, LtvAndRamseteFollowTheSamePlanOnTheSameLoop) {
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  for (int law = 0; law < 2; ++law) {
    ReferenceTracker tracker(path, plan,
                             law == 0 ? ReferenceTracker::Law(LtvUnicycle({.dt = kDt})) : ReferenceTracker::Law(Ramsete()),
                             {.time_lead = 0.0, .settle_time = 0.5});
    DrivetrainSim sim(kRobot, {}, kStart);
    const auto out = run_tracking_loop(tracker, path, sim, robot_config(), kDt, plan.duration() + 3.0);
    double worst = 0.0;
    for (const TrackingSample& s : out) worst = std::max(worst, std::abs(s.true_cross_track_error));
    EXPECT_LT(worst, 0.08) << law;
    const Pose2 goal = plan.end_state().pose;
    // Ramsete's gain vanishes as the reference speed goes to 0, so it ends farther off than LTV.
    EXPECT_LT((out.back().truth.pose.translation() - goal.translation()).norm(), law == 0 ? 0.03 : 0.15) << law;
    EXPECT_TRUE(out.back().record.done);
  }
}

TEST(TrackingLoop, GivesTheTrackerThePoseTimeAndDtAndDifferentiatesAMissingFeedforward) {
  ConstantTracker tracker({.v = 1.0, .omega = 0.5});
  TrackingLoop loop(robot_config(), kStart);
  const TrackingRecord& first = loop.update(tracker, {}, kDt);
  EXPECT_EQ(tracker.last_.time, 0.0);
  EXPECT_EQ(tracker.last_.dt, kDt);
  EXPECT_DOUBLE_EQ(tracker.last_.pose.x, kStart.x);
  // No acceleration given: the change of the command over dt (from rest).
  EXPECT_DOUBLE_EQ(first.acceleration, 1.0 / kDt);
  EXPECT_DOUBLE_EQ(first.angular_acceleration, 0.5 / kDt);
  const TrackingRecord& second = loop.update(tracker, {}, kDt);
  EXPECT_DOUBLE_EQ(tracker.last_.time, kDt);
  EXPECT_EQ(second.acceleration, 0.0);
  const double half = kRobot.track_width / 2;
  EXPECT_DOUBLE_EQ(second.left_target_velocity, 1.0 - 0.5 * half);
  EXPECT_DOUBLE_EQ(second.right_target_velocity, 1.0 + 0.5 * half);
}

TEST(TrackingLoop, LimitsWheelSpeedAndNeverSendsANan) {
  ConstantTracker fast({.v = 10.0, .omega = 0.0, .acceleration = 0.0, .angular_acceleration = 0.0});
  TrackingLoop loop(robot_config(), kStart);
  const TrackingRecord& r = loop.update(fast, {}, kDt);
  EXPECT_DOUBLE_EQ(r.left_target_velocity, 3.0);
  EXPECT_LE(std::abs(r.left_voltage), 12.0);
  ConstantTracker broken({.v = std::nan(""), .omega = std::numeric_limits<double>::infinity()});
  TrackingLoop other(robot_config(), kStart);
  for (int k = 0; k < 5; ++k) {
    const TrackingRecord& b = other.update(broken, {}, kDt);
    EXPECT_TRUE(std::isfinite(b.left_voltage) && std::isfinite(b.right_voltage));
    EXPECT_TRUE(std::isfinite(b.v) && std::isfinite(b.omega));
  }
}

TEST(TrackingLoop, StopsOnDoneAndOnLostSensors) {
  ConstantTracker done({.v = 1.0, .done = true});
  TrackingLoop loop(robot_config(), kStart);
  EXPECT_EQ(loop.update(done, {}, kDt).left_voltage, 0.0);
  EXPECT_TRUE(loop.done());
  EXPECT_EQ(loop.update(done, {}, kDt).left_voltage, 0.0);
  EXPECT_EQ(done.ticks_, 1);  // not asked again once done

  ConstantTracker going({.v = 1.0});
  FollowerConfig config = robot_config();
  config.max_rejected_readings = 2;
  TrackingLoop lost(config, kStart);
  const FollowerReadings bad{.left_distance = std::nan("")};
  for (int k = 0; k < 2; ++k) EXPECT_FALSE(lost.update(going, bad, kDt).sensor_lost);
  const TrackingRecord& r = lost.update(going, bad, kDt);
  EXPECT_TRUE(r.sensor_lost);
  EXPECT_TRUE(r.done);
  EXPECT_EQ(r.left_voltage, 0.0);
}

TEST(TrackingLoop, TicksDoNotAllocate) {
  const Path path = s_curve();
  const Trajectory plan = plan_for(path);
  ReferenceTracker ltv(path, plan, LtvUnicycle({.dt = kDt}));
  TrackingLoop loop(robot_config(), plan.start_state().pose);
  DrivetrainSim sim(kRobot, {}, plan.start_state().pose);
  SensorReadings s = sim.step(0, 0, 0).sensors;
  tread::testing::AllocationCounter counter;
  for (int k = 0; k < 200; ++k) {
    const TrackingRecord& r = loop.update(ltv, {.left_distance = s.left_distance, .right_distance = s.right_distance,
                                                .heading = s.heading}, kDt);
    s = sim.step(r.left_voltage, r.right_voltage, kDt).sensors;
  }
  EXPECT_EQ(counter.count(), 0u);
}

TEST(TrackingLoop, RejectsBadSettingsNamingTheField) {
  FollowerConfig config = robot_config();
  config.battery_voltage = -1.0;
  EXPECT_EQ(tread::testing::message_of([&] { TrackingLoop loop(config, kStart); }),
            "battery_voltage must be finite and in [1, 1000], got -1");
  EXPECT_EQ(tread::testing::message_of([&] { TrackingLoop loop(robot_config(), {std::nan(""), 0, 0}); }),
            "initial_pose.x must be finite, got nan");
  ConstantTracker t({});
  DrivetrainSim sim(kRobot);
  EXPECT_EQ(tread::testing::message_of([&] { run_tracking_loop(t, s_curve(), sim, robot_config(), 0.0, 1.0); }),
            "dt must be within [1e-6, 1] s (kMinDt, kMaxDt), got 0");
}

TEST(WheelDrive, AddsThePidToTheFeedforwardClampsToTheBatteryAndNeverReturnsANan) {
  const DifferentialFeedforwardConfig ff{.ks = 0.5, .kv_linear = 2.0, .ka_linear = 0.3, .kv_angular = 2.0,
                                         .ka_angular = 0.3, .track_width = 0.6};
  WheelDrive wheels(ff, {.kp = 2.0}, {}, 12.0);
  const WheelDriveOutput out = wheels.update(1.0, 1.0, 0.0, 0.0, 0.8, 0.8, kDt);
  EXPECT_DOUBLE_EQ(out.feedforward.left, 0.5 + 2.0);
  EXPECT_DOUBLE_EQ(out.left_voltage, 0.5 + 2.0 + 2.0 * 0.2);
  EXPECT_FALSE(out.voltage_limited);
  const WheelDriveOutput high = wheels.update(10.0, -10.0, 0.0, 0.0, 0.0, 0.0, kDt);
  EXPECT_EQ(high.left_voltage, 12.0);
  EXPECT_EQ(high.right_voltage, -12.0);
  EXPECT_TRUE(high.voltage_limited);
  const WheelDriveOutput nan = wheels.update(std::nan(""), 1.0, 0.0, 0.0, 0.0, 0.0, kDt);
  EXPECT_TRUE(std::isfinite(nan.left_voltage));
  const WheelDriveOutput stopped = wheels.stop();
  EXPECT_EQ(stopped.left_voltage, 0.0);
  EXPECT_EQ(stopped.right_voltage, 0.0);
}
