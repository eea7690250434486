// The Chassis and its motions on tread's simulated V5 drive with sensor noise and latency
// (chassis_rig.hpp): the targets of issue 12 part 5 for turns, swings and chains, asserted over
// seeded noise, and the chassis's own behaviour (start, cancel, faults, telemetry, allocation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <cstdint>
#include <memory>
#include <vector>

#include "allocation_counter.hpp"
#include "chassis_rig.hpp"
#include "error_message.hpp"
#include "tread/geometry/angle.hpp"

namespace {

using tread::deg_to_rad;
using tread::MotionExit;
using tread::rad_to_deg;
using tread::testing::ChassisRig;
using tread::testing::message_of;

const std::uint64_t kSeeds = tread::testing::routine_seeds();

/** How a turn went against the truth. */
struct TurnResult {
  MotionExit exit = MotionExit::none;
  double profile_end = 0.0;    // s since the start
  double exit_time = 0.0;      // s since the start
  double worst_late_error = 0.0;  // deg, largest true |error| from profile_end + 0.25 s to 1 s after the exit
  double overshoot = 0.0;      // deg, largest true travel past the target
};

/**
 * Runs the motion started by `begin`, which should sweep the heading by `sweep` (rad, signed: a
 * long turn may sweep more than half a turn), and measures the true heading, unwrapped, against
 * where that sweep ends.
 */
template <class Begin>
TurnResult run_turn(ChassisRig& rig, double sweep, Begin begin) {
  rig.run_for(0.1);
  const double t0 = rig.ticks.back().record.time;
  const double start = rig.ticks.back().truth.pose.heading;
  begin(rig.chassis);
  const std::size_t first = rig.ticks.size();
  const std::size_t exit = rig.run_motion();
  rig.run_for(1.0);
  TurnResult r;
  r.exit = rig.chassis.last_exit();
  r.profile_end = rig.chassis.motion()->planned_duration();
  r.exit_time = rig.ticks[exit].record.time - t0;
  double unwrapped = start;
  double last = start;
  for (std::size_t i = first; i < rig.ticks.size(); ++i) {
    unwrapped += tread::angle_difference(rig.ticks[i].truth.pose.heading, last);
    last = rig.ticks[i].truth.pose.heading;
    const double error = rad_to_deg(unwrapped - (start + sweep));
    r.overshoot = std::max(r.overshoot, sweep > 0.0 ? error : -error);
    if (rig.ticks[i].record.time - t0 >= r.profile_end + 0.25) {
      r.worst_late_error = std::max(r.worst_late_error, std::abs(error));
    }
  }
  return r;
}

void expect_turn_targets(const TurnResult& r) {
  EXPECT_EQ(r.exit, MotionExit::settled);
  EXPECT_LE(r.exit_time, r.profile_end + 0.25);
  EXPECT_LT(r.worst_late_error, 0.5);
  EXPECT_LT(r.overshoot, 1.0);
}

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

/** The worst and median of several runs, printed so the figures docs/routines.md quotes can be re-measured. */
struct Worst {
  std::vector<double> late_errors, overshoots, exits_after_profile;
  void add(const TurnResult& r) {
    late_errors.push_back(r.worst_late_error);
    overshoots.push_back(r.overshoot);
    exits_after_profile.push_back(r.exit_time - r.profile_end);
  }
  void print(const char* what) const {
    const auto worst = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
    std::printf("[ figures  ] %s over %d seeds (worst / median): true error from 0.25 s after the profile %.3f / %.3f deg, "
                "overshoot %.3f / %.3f deg, exit %.3f / %.3f s after the profile\n",
                what, static_cast<int>(kSeeds), worst(late_errors), median_of(late_errors), worst(overshoots),
                median_of(overshoots), worst(exits_after_profile), median_of(exits_after_profile));
  }
};

TEST(ChassisTurn, NinetyDegreesSettlesWithinHalfADegreeQuarterSecondAfterItsProfile) {
  Worst worst;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(seed));
    const TurnResult r = run_turn(rig, deg_to_rad(90), [](tread::Chassis& c) { c.turn_to_heading(deg_to_rad(90)); });
    expect_turn_targets(r);
    worst.add(r);
  }
  worst.print("turn_to_heading(90 deg)");
}

TEST(ChassisTurn, WithoutLatencyAlignmentTheSameTurnOvershootsPastTheTarget) {
  // The same robot and readings, but the feedback compares with the plan now instead of the plan
  // as it was sensor_latency ago: the lagging reading pushes the robot ahead of its plan.
  double least = std::numeric_limits<double>::infinity();
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    tread::ChassisConfig config = tread::testing::v5_chassis_config();
    config.sensor_latency = 0.0;
    ChassisRig rig(config, tread::testing::v5_sensors(seed));
    const TurnResult r = run_turn(rig, deg_to_rad(90), [](tread::Chassis& c) { c.turn_to_heading(deg_to_rad(90)); });
    least = std::min(least, r.overshoot);
  }
  EXPECT_GT(least, 1.0);
  std::printf("[ figures  ] turn_to_heading(90 deg) with sensor_latency 0 over %d seeds: overshoot >= %.3f deg\n",
              static_cast<int>(kSeeds), least);
}

TEST(ChassisTurn, GoesTheWayItIsToldAndMeetsTheTargetsOnALongTurn) {
  ChassisRig rig;
  // Clockwise from 0 to +90 degrees is a 270 degree turn the other way.
  const TurnResult r = run_turn(rig, deg_to_rad(-270), [](tread::Chassis& c) {
    c.turn_to_heading(deg_to_rad(90), {.direction = tread::TurnDirection::clockwise});
  });
  expect_turn_targets(r);
  double lowest = 0.0;  // the truth went through -90 degrees on its way
  for (const auto& t : rig.ticks) lowest = std::min(lowest, t.truth.pose.heading);
  EXPECT_LT(lowest, deg_to_rad(-170));
}

TEST(ChassisTurn, TurnToPointFacesThePoint) {
  ChassisRig rig;
  const TurnResult r = run_turn(rig, std::atan2(-1.0, 1.0), [](tread::Chassis& c) { c.turn_to_point({1.0, -1.0}); });
  expect_turn_targets(r);
}

TEST(ChassisSwing, NinetyDegreeSwingsMeetTheTurnTargetsHoldingTheirSide) {
  for (const tread::SwingSide side : {tread::SwingSide::left, tread::SwingSide::right}) {
    Worst worst;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      SCOPED_TRACE(seed);
      ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(seed));
      const double target = side == tread::SwingSide::left ? deg_to_rad(-90) : deg_to_rad(90);
      const std::size_t before = rig.ticks.size() + 10;  // after the 0.1 s at rest
      const TurnResult r = run_turn(rig, target, [&](tread::Chassis& c) { c.swing_to_heading(target, side); });
      expect_turn_targets(r);
      worst.add(r);
      // The held side stays put: its wheels travel under 1 cm during the swing.
      const auto held = [&](const tread::DrivetrainState& s) {
        return side == tread::SwingSide::left ? s.left_wheel_distance : s.right_wheel_distance;
      };
      double drift = 0.0;
      for (std::size_t i = before; i < rig.ticks.size(); ++i) {
        drift = std::max(drift, std::abs(held(rig.ticks[i].truth) - held(rig.ticks[before - 1].truth)));
      }
      EXPECT_LT(drift, 0.01);
    }
    worst.print(side == tread::SwingSide::left ? "swing_to_heading(-90 deg, left)" : "swing_to_heading(90 deg, right)");
  }
}

TEST(ChassisDrive, DriveDistanceEndsOnTargetHoldingItsHeading) {
  for (const double distance : {1.2, -0.6}) {
    SCOPED_TRACE(distance);
    ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(3), {0.5, -0.2, 0.4});
    rig.run_for(0.1);
    rig.chassis.drive_distance(distance);
    rig.run_motion();
    rig.run_for(0.5);
    EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
    const tread::Pose2 end = rig.ticks.back().truth.pose;
    const double along = (end.x - 0.5) * std::cos(0.4) + (end.y + 0.2) * std::sin(0.4);
    const double across = -(end.x - 0.5) * std::sin(0.4) + (end.y + 0.2) * std::cos(0.4);
    EXPECT_NEAR(along, distance, 0.015);
    EXPECT_LT(std::abs(across), 0.01);
    EXPECT_LT(std::abs(rad_to_deg(tread::angle_difference(end.heading, 0.4))), 1.0);
  }
}

TEST(ChassisChain, AChainedPairKeepsItsMinSpeedAtTheHandOff) {
  double slowest_of_all = std::numeric_limits<double>::infinity();
  std::vector<double> slowest_each;
  const double min_speed = 0.6;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(seed));
    rig.run_for(0.1);
    rig.chassis.drive_distance(0.8, {.min_speed = min_speed, .early_exit_range = 0.03});
    const std::size_t handoff = rig.run_motion();
    EXPECT_EQ(rig.chassis.last_exit(), MotionExit::chained);
    const double handoff_x = rig.ticks[handoff].truth.pose.x;
    const double handoff_estimate = rig.chassis.last().estimate.pose.x;
    rig.chassis.drive_distance(0.8);  // before the next tick: planned from the measured speed
    EXPECT_GE(rig.chassis.last().estimate.velocity_robot.x, min_speed * 0.95);
    rig.run_motion();
    EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
    // The true speed never drops under min_speed from 0.1 s before the hand-off to 0.1 s after.
    double slowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = handoff - 10; i <= handoff + 10; ++i) slowest = std::min(slowest, rig.ticks[i].truth.velocity);
    EXPECT_GE(slowest, min_speed) << "hand-off tick " << handoff;
    slowest_of_all = std::min(slowest_of_all, slowest);
    slowest_each.push_back(slowest);
    // Each drive_distance is relative to where it starts: the second one ends 0.8 m on from the
    // estimate at the hand-off (which lags the truth by the sensors' latency at 0.6 m/s).
    EXPECT_NEAR(handoff_x, 0.8, 0.05);
    EXPECT_NEAR(rig.chassis.last().estimate.pose.x - handoff_estimate, 0.8, 0.01);
    EXPECT_NEAR(rig.ticks.back().truth.pose.x - handoff_x, 0.8, 0.025);
  }
  std::printf("[ figures  ] chained drive_distance pair (min_speed %.2f m/s) over %d seeds: true speed within "
              "0.1 s of the hand-off >= %.3f m/s (median of the seeds' slowest %.3f m/s)\n", min_speed,
              static_cast<int>(kSeeds), slowest_of_all, median_of(slowest_each));
}

// On PROS the next motion of a chain may start from the autonomous task a sleep after the chained
// exit: the wheels keep the last targets meanwhile (reproducer: they got 0 V and the robot slowed).
TEST(ChassisChain, AChainedExitHoldsTheWheelsUntilALateStart) {
  ChassisRig rig(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(1));
  rig.run_for(0.1);
  const double min_speed = 0.6;
  rig.chassis.drive_distance(0.8, {.min_speed = min_speed, .early_exit_range = 0.03});
  const std::size_t handoff = rig.run_motion();
  ASSERT_EQ(rig.chassis.last_exit(), MotionExit::chained);
  rig.run_for(0.05);  // five ticks with no motion
  EXPECT_FALSE(rig.chassis.is_in_motion());
  for (std::size_t i = handoff; i < rig.ticks.size(); ++i) {
    EXPECT_GE(rig.ticks[i].truth.velocity, min_speed * 0.95) << "tick " << i - handoff << " after the exit";
    EXPECT_GT(rig.ticks[i].record.left_voltage, 1.0);
  }
  rig.chassis.drive_distance(0.4);
  EXPECT_GE(rig.chassis.last().estimate.velocity_robot.x, min_speed * 0.95);
  rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);

  // With no next start the hold ends after kChainHoldTime, and cancel() ends it at once.
  ChassisRig idle(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(2));
  idle.run_for(0.1);
  idle.chassis.drive_distance(0.8, {.min_speed = min_speed, .early_exit_range = 0.03});
  idle.run_motion();
  ASSERT_EQ(idle.chassis.last_exit(), MotionExit::chained);
  idle.run_for(tread::Chassis::kChainHoldTime - 0.02);
  EXPECT_NE(idle.ticks.back().record.left_voltage, 0.0);
  idle.run_for(0.05);
  EXPECT_EQ(idle.ticks.back().record.left_voltage, 0.0);
  EXPECT_EQ(idle.ticks.back().record.right_voltage, 0.0);

  ChassisRig cancelled(tread::testing::v5_chassis_config(), tread::testing::v5_sensors(3));
  cancelled.run_for(0.1);
  cancelled.chassis.drive_distance(0.8, {.min_speed = min_speed, .early_exit_range = 0.03});
  cancelled.run_motion();
  cancelled.chassis.cancel();
  cancelled.run_for(0.01);
  EXPECT_EQ(cancelled.ticks.back().record.left_voltage, 0.0);
}

TEST(ChassisChain, ATurnChainsIntoADriveWithoutStopping) {
  ChassisRig rig;
  rig.run_for(0.1);
  rig.chassis.turn_to_heading(deg_to_rad(90), {.min_speed = 2.0, .early_exit_range = deg_to_rad(5)});
  const std::size_t handoff = rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::chained);
  EXPECT_GE(rig.ticks[handoff].truth.angular_velocity, 2.0);
  rig.chassis.drive_distance(0.5, {.heading = deg_to_rad(90)});
  rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
  EXPECT_NEAR(rig.ticks.back().truth.pose.y, 0.5, 0.03);
}

tread::Trajectory plan_for(const tread::Path& path) {
  return tread::Trajectory::generate(path, {.max_velocity = 1.2, .max_acceleration = 2.5,
                                            .max_centripetal_acceleration = 2.0, .track_width = 0.30,
                                            .max_wheel_speed = 1.4});
}

TEST(ChassisFollow, PursuitFollowsAPathAfterATurnAndSettlesAtItsEnd) {
  ChassisRig rig;
  rig.run_for(0.1);
  rig.chassis.turn_to_heading(deg_to_rad(45));
  rig.run_motion();
  ASSERT_EQ(rig.chassis.last_exit(), MotionExit::settled);
  const tread::Pose2 here = rig.chassis.pose();
  const tread::Path path = tread::Path::quintic({here, {here.x + 1.2, here.y + 0.4, 0.0}});
  const tread::Trajectory plan = plan_for(path);
  rig.chassis.follow(path, plan);
  const std::size_t first = rig.ticks.size();
  rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
  EXPECT_NEAR(rig.chassis.motion()->planned_duration(), plan.duration(), 1e-12);
  double worst = 0.0;  // the truth's distance from the path, the whole way
  for (std::size_t i = first; i < rig.ticks.size(); ++i) {
    const tread::Pose2 p = rig.ticks[i].truth.pose;
    worst = std::max(worst, std::abs(path.closest({p.x, p.y}).cross_track_error));
  }
  EXPECT_LT(worst, 0.02);
  const tread::Pose2 end = rig.ticks.back().truth.pose;
  EXPECT_LT(std::hypot(end.x - (here.x + 1.2), end.y - (here.y + 0.4)), 0.03);
}

TEST(ChassisFollow, AnLtvTrackerRunsAsAMotionToo) {
  ChassisRig rig;
  const tread::Path path = tread::Path::quintic({{0.0, 0.0, 0.0}, {1.0, -0.5, -0.5}});
  rig.chassis.follow(tread::ReferenceTracker(path, plan_for(path), tread::LtvUnicycle({.dt = 0.01}),
                                             {.time_lead = 0.02, .settle_time = 0.3}));
  rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
  const tread::Pose2 end = rig.ticks.back().truth.pose;
  EXPECT_LT(std::hypot(end.x - 1.0, end.y + 0.5), 0.03);
}

TEST(ChassisFollow, EarlyExitChainsIntoTheNextMotionAtSpeed) {
  ChassisRig rig;
  const tread::Path path = tread::Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}});
  tread::Trajectory plan = tread::Trajectory::generate(
      path, {.max_velocity = 1.0, .max_acceleration = 2.5, .track_width = 0.30, .end_velocity = 0.6});
  rig.chassis.follow(path, plan, {.early_exit_range = 0.05});
  const std::size_t handoff = rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::chained);
  EXPECT_GE(rig.ticks[handoff].truth.velocity, 0.6);
  rig.chassis.drive_distance(0.4);
  rig.run_motion();
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::settled);
}

TEST(FollowMotion, RejectsBadOptionsNamingTheField) {
  const tread::Path path = tread::Path::quintic({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}});
  EXPECT_EQ(message_of([&] { tread::follow(path, plan_for(path), {.track_width = 0.3}, {.early_exit_range = -1.0}); }),
            "early_exit_range must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(message_of([&] { tread::follow(path, plan_for(path), {.track_width = 0.3}, {.timeout = 0.0}); }),
            "timeout must be finite and in [1e-06, 1e+06], got 0");
}

TEST(Chassis, TicksAllocateNothing) {
  ChassisRig rig;
  rig.run_for(0.1);
  rig.chassis.turn_to_heading(deg_to_rad(45));
  tread::testing::AllocationCounter counter;
  for (int i = 0; i < 200; ++i) rig.tick();  // ticks vector was reserved: no allocation from the rig
  EXPECT_EQ(counter.count(), 0u);
  const tread::Path path = tread::Path::quintic({rig.chassis.pose(), {1.0, 1.0, 1.0}});
  rig.chassis.follow(path, plan_for(path));
  tread::testing::AllocationCounter following;
  for (int i = 0; i < 200; ++i) rig.tick();
  EXPECT_EQ(following.count(), 0u);
}

TEST(Chassis, CancelEndsTheMotionAndCutsTheVoltage) {
  ChassisRig rig;
  rig.chassis.drive_distance(2.0);
  rig.run_for(0.3);
  ASSERT_TRUE(rig.chassis.is_in_motion());
  EXPECT_GT(std::abs(rig.ticks.back().record.left_voltage), 1.0);
  rig.chassis.cancel();
  EXPECT_FALSE(rig.chassis.is_in_motion());
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::cancelled);
  rig.tick();
  EXPECT_EQ(rig.ticks.back().record.left_voltage, 0.0);
  EXPECT_EQ(rig.ticks.back().record.motion, 0u);
}

TEST(Chassis, StartingAMotionCancelsTheRunningOne) {
  ChassisRig rig;
  rig.chassis.drive_distance(2.0);
  rig.run_for(0.2);
  rig.chassis.turn_to_heading(1.0);
  EXPECT_TRUE(rig.chassis.is_in_motion());
  EXPECT_EQ(rig.chassis.motion_count(), 2u);
  rig.tick();
  EXPECT_EQ(rig.ticks.back().record.motion, 2u);
}

TEST(Chassis, LostSensorsEndTheMotionWithAFault) {
  ChassisRig rig;
  rig.chassis.drive_distance(1.0);
  rig.run_for(0.1);
  tread::ChassisReadings bad = tread::testing::to_readings(rig.sensors);
  bad.left_distance = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 12 && rig.chassis.is_in_motion(); ++i) {
    const tread::ChassisRecord& r = rig.chassis.tick(bad, 0.01);
    EXPECT_TRUE(std::isfinite(r.left_voltage));
  }
  EXPECT_FALSE(rig.chassis.is_in_motion());
  EXPECT_EQ(rig.chassis.last_exit(), MotionExit::fault);
  EXPECT_TRUE(rig.chassis.last().sensor_lost);
}

TEST(Chassis, ARejectedTickHoldsTheVoltagesAndAdvancesNothing) {
  ChassisRig rig;
  rig.chassis.drive_distance(1.0);
  rig.run_for(0.2);
  const tread::ChassisRecord before = rig.chassis.last();
  const tread::ChassisRecord& r = rig.chassis.tick(tread::testing::to_readings(rig.sensors), 0.0);
  EXPECT_TRUE(r.dt_rejected);
  EXPECT_EQ(r.left_voltage, before.left_voltage);
  EXPECT_EQ(r.time, before.time);
  EXPECT_TRUE(rig.chassis.is_in_motion());
}

TEST(Chassis, KeepsTelemetryOfEveryTick) {
  tread::ChassisConfig config = tread::testing::v5_chassis_config();
  config.drive.telemetry_capacity = 20;
  ChassisRig rig(config);
  rig.chassis.turn_to_heading(1.0);
  rig.run_for(0.3);
  EXPECT_EQ(rig.chassis.telemetry().size(), 20u);
  EXPECT_EQ(rig.chassis.telemetry().dropped(), 10u);
  EXPECT_DOUBLE_EQ(rig.chassis.telemetry()[19].time, rig.chassis.last().time);
  EXPECT_DOUBLE_EQ(rig.chassis.telemetry()[0].time, rig.ticks[10].record.time);
  EXPECT_EQ(rig.chassis.telemetry()[19].motion, 1u);
}

// A pose source of a test's own: the simulator's truth, to show the chassis takes any source.
class TruthSource final : public tread::PoseSource {
 public:
  explicit TruthSource(const tread::DrivetrainSim& sim) : sim_(&sim) { out_.pose = sim.pose(); }
  const tread::OdometryOutput& update(const tread::ChassisReadings&, double) noexcept override {
    const tread::DrivetrainState s = sim_->state();
    out_.pose = s.pose;
    out_.velocity_robot = {s.velocity, 0.0};
    out_.angular_velocity = s.angular_velocity;
    ++updates;
    return out_;
  }
  bool set_pose(const tread::Pose2& pose) noexcept override {
    out_.pose = pose;
    return true;
  }
  const tread::OdometryOutput& output() const noexcept override { return out_; }
  int updates = 0;

 private:
  const tread::DrivetrainSim* sim_;
  tread::OdometryOutput out_;
};

TEST(Chassis, TakesAPoseSourceOfItsOwn) {
  tread::DrivetrainSim sim(tread::testing::v5_drive());
  auto source = std::make_unique<TruthSource>(sim);
  const TruthSource* seen = source.get();
  tread::Chassis chassis(tread::testing::v5_chassis_config(), std::move(source));
  chassis.turn_to_heading(deg_to_rad(60));
  for (int i = 0; i < 300 && chassis.is_in_motion(); ++i) {
    const tread::ChassisRecord& r = chassis.tick({}, 0.01);
    sim.step(r.left_voltage, r.right_voltage, 0.01);
  }
  EXPECT_EQ(chassis.last_exit(), MotionExit::settled);
  EXPECT_GT(seen->updates, 10);
  EXPECT_NEAR(rad_to_deg(sim.pose().heading), 60.0, 0.5);
}

TEST(Chassis, RejectsABadConfigNamingTheField) {
  tread::ChassisConfig config = tread::testing::v5_chassis_config();
  config.max_wheel_jerk = 0.0;
  EXPECT_EQ(message_of([&] { tread::Chassis c(config); }), "max_wheel_jerk must be finite and in [1e-06, 1e+06], got 0");
  config = tread::testing::v5_chassis_config();
  config.drive.track_width = -1.0;
  EXPECT_EQ(message_of([&] { tread::Chassis c(config); }), "drive.track_width must be finite and in [0.01, 10], got -1");
  config = tread::testing::v5_chassis_config();
  config.heading_pid.kp = -1.0;
  EXPECT_EQ(message_of([&] { tread::Chassis c(config); }), "heading_pid.kp must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(message_of([] { tread::Chassis c(tread::testing::v5_chassis_config(), std::unique_ptr<tread::PoseSource>()); }),
            "pose_source must not be null");
  tread::Chassis chassis(tread::testing::v5_chassis_config());
  EXPECT_EQ(message_of([&] { chassis.start(std::unique_ptr<tread::Motion>()); }), "motion must not be null");
}

TEST(EncoderPoseSource, AveragesTheImuReferenceWhileAtRestUntilTheEncodersMove) {
  // The true heading is 0.3 rad throughout the rest; the IMU reads it with noise. One reading as
  // the reference would offset every later heading by that reading's noise (+0.004 here).
  const tread::EncoderOdometryConfig odometry{.track_width = 0.3};
  tread::EncoderPoseSource source(odometry, {1.0, 2.0, 0.3}, {.left_distance = 0.5, .right_distance = 0.5, .heading = 0.004});
  const double noise[] = {-0.002, 0.001, -0.003};  // readings 2-4 at rest; the mean of all four is 0
  for (const double n : noise) source.update({.left_distance = 0.5, .right_distance = 0.5, .heading = n}, 0.01);
  // The estimate is the reference heading plus this reading's offset from the mean reading.
  EXPECT_NEAR(source.output().pose.heading, 0.3 + (-0.003 - 0.0), 1e-12);
  EXPECT_NEAR(source.output().pose.x, 1.0, 1e-12);
  // A reading exactly at the mean reads the true heading.
  source.update({.left_distance = 0.5, .right_distance = 0.5, .heading = 0.0}, 0.01);
  EXPECT_NEAR(source.output().pose.heading, 0.3, 1e-12);
  // Once the encoders move the reference is kept: the heading follows the IMU from there.
  source.update({.left_distance = 0.5 - 0.006, .right_distance = 0.5 + 0.006, .heading = 0.04}, 0.01);
  EXPECT_NEAR(source.output().pose.heading, 0.34, 1e-12);
  source.update({.left_distance = 0.5 - 0.0075, .right_distance = 0.5 + 0.0075, .heading = 0.05}, 0.01);
  EXPECT_NEAR(source.output().pose.heading, 0.35, 1e-12);
}

TEST(EncoderPoseSource, SetPoseRestartsTheAveragingAtTheNewPose) {
  tread::EncoderPoseSource source({.track_width = 0.3}, {}, {.left_distance = 0.0, .right_distance = 0.0, .heading = 0.0});
  source.update({.left_distance = 0.01, .right_distance = 0.01, .heading = 0.0}, 0.01);  // moved: averaging over
  ASSERT_TRUE(source.set_pose({0.5, 0.0, 1.0}));  // the robot placed at a known pose, at rest again
  source.update({.left_distance = 0.01, .right_distance = 0.01, .heading = 0.002}, 0.01);
  EXPECT_NEAR(source.output().pose.heading, 1.0 + 0.002 - 0.001, 1e-12);  // mean of 0 and 0.002
  EXPECT_FALSE(source.set_pose({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}));
}

}  // namespace
