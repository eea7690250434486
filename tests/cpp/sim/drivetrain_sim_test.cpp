#include "tread/sim/drivetrain_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/sim/random.hpp"
#include "error_message.hpp"

using tread::DrivetrainParams;
using tread::DrivetrainSim;
using tread::MotorParams;
using tread::Pose2;
using tread::SensorParams;
using tread::SimStepResult;
using tread::V5Cartridge;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using tread::testing::message_of;

// The V5 preset without friction: a linear system while the current stays below its 2.5 A limit.
DrivetrainParams frictionless_v5() {
  DrivetrainParams p = DrivetrainParams::vex_v5(V5Cartridge::blue);
  p.rolling_resistance = 0.0;
  p.viscous_friction = 0.0;
  return p;
}

SimStepResult hold(DrivetrainSim& sim, double left, double right, double seconds, double dt = 0.01) {
  SimStepResult r;
  const int ticks = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < ticks; ++i) r = sim.step(left, right, dt);
  return r;
}

double wheel_speed_at_free_speed(const DrivetrainParams& p) {
  return p.motor.free_speed / p.gear_ratio * p.wheel_radius;
}

}  // namespace

// --- physics -------------------------------------------------------------------------------

TEST(DrivetrainSim, ReachesMotorFreeSpeedThroughTheGearingWithNoLoad) {
  for (V5Cartridge c : {V5Cartridge::red, V5Cartridge::green, V5Cartridge::blue}) {
    DrivetrainParams p = frictionless_v5();
    p.motor = MotorParams::vex_v5(c);
    DrivetrainSim sim(p);
    const SimStepResult r = hold(sim, 12.0, 12.0, 10.0);
    EXPECT_NEAR(r.state.velocity, wheel_speed_at_free_speed(p), 1e-9);
    EXPECT_NEAR(r.state.left_wheel_angular_velocity, p.motor.free_speed / p.gear_ratio, 1e-7);
  }
}

TEST(DrivetrainSim, FreeCurrentFrictionHoldsAnFrcDriveAtFreeSpeed) {
  DrivetrainParams p = DrivetrainParams::frc_kitbot();
  p.rolling_resistance = 0.0;
  DrivetrainSim sim(p);
  const SimStepResult r = hold(sim, 12.0, 12.0, 10.0);
  // The CIM's free current is its internal friction: the drive settles at the free speed (the
  // smoothed friction is 1 - 2e-5 of full strength there).
  EXPECT_NEAR(r.state.velocity / wheel_speed_at_free_speed(p), 1.0, 1e-5);
  EXPECT_NEAR(r.left_current, p.motor.free_current, 1e-3);
}

TEST(DrivetrainSim, RollingResistanceLowersTopSpeedAsTheLinearModelPredicts) {
  DrivetrainParams p = DrivetrainParams::frc_kitbot();
  p.rolling_resistance = 0.05;
  DrivetrainSim sim(p);
  const SimStepResult r = hold(sim, 12.0, 12.0, 10.0);
  // Steady state of eq. 11-12: n kt G/r (V - G v/(r kv))/R = n G τ_f / r + c_rr m g / 2.
  const tread::DcMotor& m = sim.motor();
  const double n = p.motors_per_side;
  const double per_amp = n * m.torque_constant() * p.gear_ratio / p.wheel_radius;
  const double loss = n * m.friction_torque() * p.gear_ratio / p.wheel_radius +
                      p.rolling_resistance * 0.5 * p.mass * tread::kStandardGravity;
  const double expected =
      (12.0 - loss * m.resistance() / per_amp) * m.velocity_constant() * p.wheel_radius / p.gear_ratio;
  EXPECT_NEAR(r.state.velocity, expected, 1e-4 * expected);
  EXPECT_LT(r.state.velocity, wheel_speed_at_free_speed(p));
}

TEST(DrivetrainSim, StartsWithStallTorqueAtZeroSpeed) {
  DrivetrainParams p = frictionless_v5();
  p.motor = MotorParams::cim();  // no current limit, so stall is the data-sheet stall
  p.motor.free_current = 0.0;
  p.gear_ratio = 10.0;
  p.wheel_radius = 0.05;
  p.mass = 500.0;  // a slow time constant (0.5 s), so one step barely moves off stall
  p.wheel_inertia = 0.0;
  DrivetrainSim sim(p);
  const SimStepResult r = sim.step(12.0, 12.0, sim.internal_step());
  const double force = 2.0 * p.motors_per_side * p.motor.stall_torque * p.gear_ratio / p.wheel_radius;
  // One internal step of a first-order system from rest: v(h) = a0 h (1 - h / (2 τ) + ...).
  EXPECT_NEAR(r.state.velocity / sim.internal_step(), force / p.mass, 0.002 * force / p.mass);
  EXPECT_NEAR(r.left_current, p.motor.stall_current, 0.005 * p.motor.stall_current);
}

TEST(DrivetrainSim, SymmetricVoltagesDriveStraight) {
  DrivetrainSim sim(DrivetrainParams::vex_v5(), {}, Pose2{1.0, -2.0, 0.3});
  const SimStepResult r = hold(sim, 7.0, 7.0, 2.0);
  EXPECT_EQ(r.state.angular_velocity, 0.0);
  EXPECT_EQ(r.state.pose.heading, 0.3);
  EXPECT_GT(r.state.velocity, 0.5);
  EXPECT_NEAR((r.state.pose.y + 2.0) / (r.state.pose.x - 1.0), std::tan(0.3), 1e-12);
  EXPECT_EQ(r.state.left_wheel_distance, r.state.right_wheel_distance);
}

TEST(DrivetrainSim, OppositeVoltagesTurnInPlaceAboutTheCenter) {
  DrivetrainSim sim(DrivetrainParams::vex_v5(), {}, Pose2{0.5, 0.5, 0.0});
  const SimStepResult r = hold(sim, -6.0, 6.0, 1.0);
  EXPECT_EQ(r.state.velocity, 0.0);
  EXPECT_EQ(r.state.pose.x, 0.5);
  EXPECT_EQ(r.state.pose.y, 0.5);
  EXPECT_GT(r.state.angular_velocity, 1.0);  // counter-clockwise: right side forward
  EXPECT_EQ(r.state.left_wheel_distance, -r.state.right_wheel_distance);
  // The wheels roll around a circle of diameter track_width: the heading turned (mod 2π) is the
  // wheel distance over half the track width.
  EXPECT_GT(r.state.right_wheel_distance, 0.0);
  EXPECT_NEAR(tread::angle_difference(r.state.right_wheel_distance / 0.15, r.state.pose.heading),
              0.0, 1e-9);
}

TEST(DrivetrainSim, SpeedFollowsTheAnalyticFirstOrderSolution) {
  // Without Coulomb friction and below the current limit the model is linear (eq. 13):
  // M dv/dt = 2 (n kt G/r)(V - G v/(r kv))/R - 2 c_v v, so v(t) = v_inf (1 - exp(-t / tau)).
  DrivetrainParams p = frictionless_v5();
  p.viscous_friction = 3.0;
  DrivetrainSim sim(p);
  const tread::DcMotor& m = sim.motor();
  const double n = p.motors_per_side, g_r = p.gear_ratio / p.wheel_radius;
  const double mass = p.mass + 2.0 * p.wheel_inertia / (p.wheel_radius * p.wheel_radius);
  const double drive = 2.0 * n * m.torque_constant() * g_r / m.resistance();  // N per V
  const double damping = drive * g_r / m.velocity_constant() + 2.0 * p.viscous_friction;  // N·s/m
  const double voltage = 5.0;  // stall current 5 V / 2.4 Ω = 2.08 A < 2.5 A limit
  const double v_inf = drive * voltage / damping;
  const double tau = mass / damping;
  for (int tick = 1; tick <= 200; ++tick) {
    const SimStepResult r = sim.step(voltage, voltage, 0.01);
    const double t = 0.01 * tick;
    ASSERT_NEAR(r.state.velocity, v_inf * (1.0 - std::exp(-t / tau)), 1e-9) << "t = " << t;
  }
}

TEST(DrivetrainSim, TurnRateFollowsTheAnalyticFirstOrderSolution) {
  DrivetrainParams p = frictionless_v5();
  DrivetrainSim sim(p);
  const tread::DcMotor& m = sim.motor();
  const double n = p.motors_per_side, g_r = p.gear_ratio / p.wheel_radius, b = p.track_width / 2;
  const double inertia =
      p.moment_of_inertia + 2.0 * p.wheel_inertia / (p.wheel_radius * p.wheel_radius) * b * b;
  const double drive = n * m.torque_constant() * g_r / m.resistance();  // N per V per side
  const double damping = drive * g_r / m.velocity_constant();          // N·s/m per side
  const double voltage = 4.0;
  // I dω/dt = 2 b (drive V - damping b ω).
  const double w_inf = drive * voltage / (damping * b);
  const double tau = inertia / (2.0 * damping * b * b);
  for (int tick = 1; tick <= 100; ++tick) {
    const SimStepResult r = sim.step(-voltage, voltage, 0.01);
    ASSERT_NEAR(r.state.angular_velocity, w_inf * (1.0 - std::exp(-0.01 * tick / tau)), 1e-8);
  }
}

TEST(DrivetrainSim, Rk4ErrorShrinksSixteenfoldWhenTheStepHalves) {
  auto final_pose = [](double internal_step) {
    DrivetrainParams p = frictionless_v5();
    p.viscous_friction = 2.0;
    p.mass = 1.0;  // a light robot: fast dynamics, so the truncation error stands clear of rounding
    p.moment_of_inertia = 0.02;
    p.max_internal_step = internal_step;
    DrivetrainSim sim(p);
    EXPECT_EQ(sim.internal_step(), internal_step);
    SimStepResult r;
    for (int tick = 0; tick < 150; ++tick) {
      const double t = 0.01 * tick;
      r = sim.step(4.0 + 1.5 * std::sin(3.0 * t), 4.0 - 1.5 * std::cos(5.0 * t), 0.01);
    }
    return r.state;
  };
  const auto a = final_pose(1e-3), b = final_pose(5e-4), c = final_pose(2.5e-4);
  for (auto field : {&tread::DrivetrainState::velocity, &tread::DrivetrainState::angular_velocity}) {
    const double coarse = std::abs(a.*field - b.*field);
    const double fine = std::abs(b.*field - c.*field);
    ASSERT_GT(fine, 0.0);
    EXPECT_NEAR(coarse / fine, 16.0, 2.0);
  }
  const double coarse = std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y);
  const double fine = std::hypot(b.pose.x - c.pose.x, b.pose.y - c.pose.y);
  EXPECT_NEAR(coarse / fine, 16.0, 2.0);
}

TEST(DrivetrainSim, CoastsToRestWithoutChattering) {
  DrivetrainSim sim(DrivetrainParams::vex_v5());
  hold(sim, 12.0, 12.0, 1.0);
  double previous = sim.state().velocity;
  for (int tick = 0; tick < 300; ++tick) {
    const SimStepResult r = sim.step(0.0, 0.0, 0.01);
    ASSERT_GE(r.state.velocity, 0.0);
    ASSERT_LE(r.state.velocity, previous);
    previous = r.state.velocity;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(DrivetrainSim, RestsWhenNoVoltageIsApplied) {
  DrivetrainSim sim(DrivetrainParams::frc_kitbot(), {}, Pose2{1.0, 2.0, 3.0});
  const SimStepResult r = hold(sim, 0.0, 0.0, 1.0);
  EXPECT_EQ(r.state.pose, (Pose2{1.0, 2.0, 3.0}));
  EXPECT_EQ(r.state.velocity, 0.0);
}

TEST(DrivetrainSim, CurrentLimitCapsCurrentAndStallForce) {
  DrivetrainParams p = DrivetrainParams::frc_kitbot();
  p.motor.current_limit = 40.0;
  DrivetrainSim limited(p);
  DrivetrainSim free_sim(DrivetrainParams::frc_kitbot());
  const SimStepResult a = limited.step(12.0, 12.0, 0.01);
  const SimStepResult b = free_sim.step(12.0, 12.0, 0.01);
  EXPECT_DOUBLE_EQ(a.left_current, 40.0);
  EXPECT_GT(b.left_current, 100.0);
  EXPECT_LT(a.state.velocity, 0.5 * b.state.velocity);
}

TEST(DrivetrainSim, TractionLimitCapsAccelerationAtMuG) {
  DrivetrainParams p = DrivetrainParams::frc_kitbot();  // stall force 2700 N >> μ m g
  p.traction_coefficient = 0.6;
  DrivetrainSim sim(p);
  hold(sim, 12.0, 12.0, 0.1);
  const double v0 = sim.state().velocity;
  const SimStepResult r = hold(sim, 12.0, 12.0, 0.3);
  const double accel = (r.state.velocity - v0) / 0.3;
  const double mu_g = 0.6 * tread::kStandardGravity;
  EXPECT_LE(accel, mu_g);
  EXPECT_GT(accel, 0.97 * mu_g);
  // The wheels spin faster than the robot moves, and the encoders see the wheels.
  EXPECT_GT(r.state.left_wheel_angular_velocity * p.wheel_radius, r.state.velocity + 0.1);
  EXPECT_GT(r.sensors.left_distance, r.state.pose.x + 0.01);
}

TEST(DrivetrainSim, TractionLimitChangesNothingWhenFarFromSlipping) {
  DrivetrainParams p = DrivetrainParams::vex_v5();
  DrivetrainSim rigid(p);
  p.traction_coefficient = 3.0;
  p.slip_speed = 0.01;
  DrivetrainSim grippy(p);
  EXPECT_LT(grippy.internal_step(), p.max_internal_step);  // stiff: the step was divided
  SimStepResult a, b;
  for (int tick = 0; tick < 200; ++tick) {
    const double t = 0.01 * tick;
    a = rigid.step(3.0 + std::sin(t), 3.0 - std::sin(2.0 * t), 0.01);
    b = grippy.step(3.0 + std::sin(t), 3.0 - std::sin(2.0 * t), 0.01);
  }
  EXPECT_NEAR(a.state.pose.x, b.state.pose.x, 0.005);
  EXPECT_NEAR(a.state.pose.y, b.state.pose.y, 0.005);
  EXPECT_NEAR(a.state.pose.heading, b.state.pose.heading, 0.01);
  EXPECT_NEAR(a.state.left_wheel_angular_velocity, b.state.left_wheel_angular_velocity, 0.05);
}

// --- inputs, time and faults ---------------------------------------------------------------

TEST(DrivetrainSim, ClampsVoltageToTheBattery) {
  DrivetrainSim sim(DrivetrainParams::vex_v5());
  const SimStepResult r = sim.step(20.0, -30.0, 0.01);
  EXPECT_EQ(r.left_voltage, 12.0);
  EXPECT_EQ(r.right_voltage, -12.0);
  EXPECT_FALSE(r.voltage_fault);
}

TEST(DrivetrainSim, NonFiniteVoltageIsAppliedAsZeroAndFlagged) {
  DrivetrainSim sim(DrivetrainParams::vex_v5());
  DrivetrainSim reference(DrivetrainParams::vex_v5());
  const SimStepResult r = sim.step(kNan, 6.0, 0.01);
  const SimStepResult expected = reference.step(0.0, 6.0, 0.01);
  EXPECT_TRUE(r.voltage_fault);
  EXPECT_EQ(r.left_voltage, 0.0);
  EXPECT_EQ(r.state.pose, expected.state.pose);
  EXPECT_TRUE(sim.step(1.0, -kInf, 0.01).voltage_fault);
  EXPECT_FALSE(sim.step(1.0, 1.0, 0.01).voltage_fault);
}

TEST(DrivetrainSim, BadDtAdvancesNothingAndIsFlagged) {
  DrivetrainSim sim(DrivetrainParams::vex_v5());
  sim.step(5.0, 5.0, 0.05);
  const Pose2 before = sim.pose();
  for (double dt : {-0.01, kNan, kInf, 1e9}) {
    const SimStepResult r = sim.step(5.0, 5.0, dt);
    EXPECT_TRUE(r.dt_fault);
    EXPECT_EQ(r.state.pose, before);
    EXPECT_DOUBLE_EQ(r.state.time, 0.05);
  }
  EXPECT_FALSE(sim.step(5.0, 5.0, 0.0).dt_fault);
}

TEST(DrivetrainSim, CarriesTheRemainderOfDtToTheNextStep) {
  DrivetrainSim sim(DrivetrainParams::vex_v5());
  ASSERT_DOUBLE_EQ(sim.internal_step(), 0.001);
  EXPECT_DOUBLE_EQ(sim.step(1.0, 1.0, 0.0015).state.time, 0.001);
  EXPECT_DOUBLE_EQ(sim.step(1.0, 1.0, 0.0015).state.time, 0.003);
  EXPECT_DOUBLE_EQ(sim.step(1.0, 1.0, 0.0004).state.time, 0.003);
  EXPECT_DOUBLE_EQ(sim.step(1.0, 1.0, 0.0006).state.time, 0.004);
  // A thousand 10 ms ticks land exactly on 10 s: no drift from summing dt.
  for (int i = 0; i < 1000; ++i) sim.step(1.0, 1.0, 0.01);
  EXPECT_NEAR(sim.time(), 10.004, 1e-12);
}

TEST(DrivetrainSim, OneLongStepEqualsManyShortOnes) {
  SensorParams s;
  s.imu_heading_noise = 0.01;
  s.imu_rate_noise = 0.02;
  s.imu_bias_random_walk = 0.001;
  s.latency = 0.005;
  s.seed = 9;
  DrivetrainSim coarse(DrivetrainParams::vex_v5(), s);
  DrivetrainSim fine(DrivetrainParams::vex_v5(), s);
  SimStepResult a, b;
  for (int tick = 0; tick < 50; ++tick) {
    a = coarse.step(8.0, 6.0, 0.01);
    for (int i = 0; i < 10; ++i) b = fine.step(8.0, 6.0, 0.001);
    ASSERT_EQ(a.state.pose, b.state.pose);
    ASSERT_EQ(a.sensors.heading, b.sensors.heading);
    ASSERT_EQ(a.sensors.heading_rate, b.sensors.heading_rate);
  }
}

TEST(DrivetrainSim, NeverProducesNanUnderWildInputs) {
  tread::SeededRandom rng(1);
  for (int variant = 0; variant < 3; ++variant) {
    DrivetrainParams p = variant == 0 ? DrivetrainParams::vex_v5() : DrivetrainParams::frc_kitbot();
    if (variant == 2) p.traction_coefficient = 0.8;
    DrivetrainSim sim(p, {.encoder_ticks_per_revolution = 360, .imu_heading_noise = 0.1});
    for (int tick = 0; tick < 2000; ++tick) {
      const double l = (rng.uniform() - 0.5) * 1e6;
      const double r = tick % 97 == 0 ? kNan : (rng.uniform() - 0.5) * 30.0;
      const SimStepResult out = sim.step(l, r, rng.uniform() * 0.05);
      const auto& st = out.state;
      for (double value : {st.pose.x, st.pose.y, st.pose.heading, st.velocity, st.angular_velocity,
                           st.left_wheel_angular_velocity, st.left_wheel_distance,
                           out.sensors.heading, out.sensors.left_distance, out.left_current}) {
        ASSERT_TRUE(std::isfinite(value)) << "tick " << tick;
      }
      ASSERT_LE(std::abs(out.left_voltage), p.battery_voltage);
    }
  }
}

TEST(DrivetrainSim, ResetReturnsToRestAndRestartsTheNoise) {
  SensorParams s;
  s.imu_heading_noise = 0.05;
  s.seed = 3;
  DrivetrainSim sim(DrivetrainParams::vex_v5(), s);
  const SimStepResult first = hold(sim, 9.0, 4.0, 0.5);
  sim.reset(Pose2{2.0, 1.0, 0.5});
  EXPECT_EQ(sim.pose(), (Pose2{2.0, 1.0, 0.5}));
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.state().velocity, 0.0);
  EXPECT_EQ(sim.state().left_wheel_distance, 0.0);
  sim.reset();
  const SimStepResult again = hold(sim, 9.0, 4.0, 0.5);
  EXPECT_EQ(again.state.pose, first.state.pose);
  EXPECT_EQ(again.sensors.heading, first.sensors.heading);
}

TEST(DrivetrainSim, StepRunAndResetAllocateNothing) {
  SensorParams s;
  s.latency = 0.05;
  s.imu_heading_noise = 0.01;
  s.imu_bias_random_walk = 0.01;
  s.encoder_ticks_per_revolution = 900;
  DrivetrainParams p = DrivetrainParams::vex_v5();
  p.traction_coefficient = 0.9;
  DrivetrainSim sim(p, s);
  std::vector<double> left(100, 6.0), right(100, -3.0);
  std::vector<SimStepResult> out(100);
  tread::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) sim.step(12.0, 11.0, 0.01);
  sim.reset(Pose2{1.0, 1.0, 1.0});
  sim.run(left, right, 0.01, out);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(DrivetrainSim, RunEqualsRepeatedStep) {
  DrivetrainSim a(DrivetrainParams::vex_v5(), {.imu_heading_noise = 0.01, .seed = 4});
  DrivetrainSim b(DrivetrainParams::vex_v5(), {.imu_heading_noise = 0.01, .seed = 4});
  std::vector<double> left, right;
  for (int i = 0; i < 50; ++i) {
    left.push_back(0.2 * i);
    right.push_back(10.0 - 0.1 * i);
  }
  std::vector<SimStepResult> out(50);
  a.run(left, right, 0.01, out);
  for (std::size_t i = 0; i < 50; ++i) {
    const SimStepResult r = b.step(left[i], right[i], 0.01);
    ASSERT_EQ(out[i].state.pose, r.state.pose);
    ASSERT_EQ(out[i].sensors.heading, r.sensors.heading);
  }
}

TEST(DrivetrainSim, RunRejectsSpansOfDifferentSizes) {
  DrivetrainSim sim(DrivetrainParams::vex_v5());
  std::vector<double> left(3), right(2);
  std::vector<SimStepResult> out(3);
  EXPECT_EQ(message_of([&] { sim.run(left, right, 0.01, out); }),
            "run needs left_voltages, right_voltages and out of one size, got 3, 2 and 3");
}

// --- sensors -------------------------------------------------------------------------------

TEST(DrivetrainSimSensors, NoiseFreeReadingsAreTheTruth) {
  DrivetrainSim sim(DrivetrainParams::vex_v5());
  const SimStepResult r = hold(sim, 9.0, 5.0, 1.0);
  EXPECT_EQ(r.sensors.left_distance, r.state.left_wheel_distance);
  EXPECT_EQ(r.sensors.right_velocity, r.state.right_wheel_angular_velocity * 0.041275);
  EXPECT_EQ(r.sensors.heading, r.state.pose.heading);
  EXPECT_EQ(r.sensors.heading_rate, r.state.angular_velocity);
  EXPECT_EQ(r.sensors.timestamp, r.state.time);
}

TEST(DrivetrainSimSensors, SameSeedSameReadingsDifferentSeedDifferentNoise) {
  auto readings = [](std::uint64_t seed) {
    SensorParams s;
    s.imu_heading_noise = 0.02;
    s.imu_rate_noise = 0.05;
    s.imu_bias_random_walk = 0.002;
    s.seed = seed;
    DrivetrainSim sim(DrivetrainParams::vex_v5(), s);
    std::vector<double> out;
    for (int i = 0; i < 100; ++i) {
      const SimStepResult r = sim.step(6.0, 8.0, 0.01);
      out.push_back(r.sensors.heading);
      out.push_back(r.sensors.heading_rate);
    }
    return out;
  };
  EXPECT_EQ(readings(17), readings(17));
  const auto a = readings(17), b = readings(18);
  int differences = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differences += a[i] != b[i];
  EXPECT_EQ(differences, static_cast<int>(a.size()));
}

TEST(DrivetrainSimSensors, EncoderReadsWholeTicks) {
  const double ticks = 300.0 / (4.0 / 3.0);  // blue cartridge, 36:48: 225 ticks per wheel turn
  DrivetrainSim sim(DrivetrainParams::vex_v5(), {.encoder_ticks_per_revolution = ticks});
  const double tick = 2.0 * tread::kPi * 0.041275 / ticks;
  int distinct = 0;
  double last = 0.0;
  for (int i = 0; i < 300; ++i) {
    const SimStepResult r = sim.step(i < 150 ? 4.0 : -12.0, 3.0, 0.01);
    for (auto [reading, truth] : {std::pair{r.sensors.left_distance, r.state.left_wheel_distance},
                                  std::pair{r.sensors.right_distance, r.state.right_wheel_distance}}) {
      const double count = reading / tick;
      ASSERT_NEAR(count, std::round(count), 1e-9);
      ASSERT_LE(reading, truth + 1e-12);
      ASSERT_GT(reading, truth - tick);
    }
    if (r.sensors.left_distance != last) ++distinct;
    last = r.sensors.left_distance;
  }
  EXPECT_GT(distinct, 100);
}

TEST(DrivetrainSimSensors, LatencyDelaysEveryReadingByExactlyTheConfiguredTime) {
  SensorParams noisy;
  noisy.imu_heading_noise = 0.01;
  noisy.imu_rate_noise = 0.01;
  noisy.encoder_ticks_per_revolution = 500;
  noisy.seed = 5;
  SensorParams delayed = noisy;
  delayed.latency = 0.025;
  DrivetrainSim now(DrivetrainParams::vex_v5(), noisy);
  DrivetrainSim late(DrivetrainParams::vex_v5(), delayed);
  ASSERT_EQ(late.latency_steps(), 25u);
  std::vector<tread::SensorReadings> history;
  for (int i = 0; i < 200; ++i) {
    const double l = 6.0 + 4.0 * std::sin(0.05 * i), r = 6.0 - 4.0 * std::sin(0.03 * i);
    history.push_back(now.step(l, r, 0.001).sensors);
    const tread::SensorReadings got = late.step(l, r, 0.001).sensors;
    if (i >= 25) {
      const tread::SensorReadings& want = history[static_cast<std::size_t>(i - 25)];
      ASSERT_EQ(got.left_distance, want.left_distance);
      ASSERT_EQ(got.right_velocity, want.right_velocity);
      ASSERT_EQ(got.heading, want.heading);
      ASSERT_EQ(got.heading_rate, want.heading_rate);
      ASSERT_EQ(got.timestamp, want.timestamp);
      ASSERT_NEAR(got.timestamp, 0.001 * (i + 1) - 0.025, 1e-12);
    } else {
      ASSERT_EQ(got.timestamp, 0.0);  // nothing older than time 0 exists
      ASSERT_EQ(got.left_distance, 0.0);
    }
  }
}

TEST(DrivetrainSimSensors, ConstantDriftRateTiltsTheHeadingLinearly) {
  DrivetrainSim sim(DrivetrainParams::vex_v5(), {.imu_drift_rate = 0.002});
  const SimStepResult r = hold(sim, 5.0, 7.0, 3.0);
  EXPECT_NEAR(tread::angle_difference(r.sensors.heading, r.state.pose.heading), 0.006, 1e-12);
  EXPECT_NEAR(r.sensors.heading_rate - r.state.angular_velocity, 0.002, 1e-12);
}

TEST(DrivetrainSimSensors, HeadingNoiseHasTheConfiguredSpread) {
  DrivetrainSim sim(DrivetrainParams::vex_v5(), {.imu_heading_noise = 0.03, .seed = 12});
  double sum = 0.0, sum_sq = 0.0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const SimStepResult r = sim.step(0.0, 0.0, 0.001);
    const double e = tread::angle_difference(r.sensors.heading, r.state.pose.heading);
    sum += e;
    sum_sq += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.03, 0.0015);
}

TEST(DrivetrainSimSensors, BiasRandomWalkGrowsLikeTheSquareRootOfTime) {
  // After T seconds the walk's bias has standard deviation sigma sqrt(T), across seeds.
  const double sigma = 0.01, seconds = 1.0;
  double sum_sq = 0.0;
  const int runs = 300;
  for (int seed = 0; seed < runs; ++seed) {
    SensorParams s;
    s.imu_bias_random_walk = sigma;
    s.seed = static_cast<std::uint64_t>(seed);
    DrivetrainSim sim(DrivetrainParams::vex_v5(), s);
    const SimStepResult r = sim.step(0.0, 0.0, seconds);
    const double bias = r.sensors.heading_rate - r.state.angular_velocity;
    sum_sq += bias * bias;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / runs), sigma * std::sqrt(seconds), 0.1 * sigma);
}

// --- configuration errors ------------------------------------------------------------------

TEST(DrivetrainParams, PresetsAreValid) {
  for (V5Cartridge c : {V5Cartridge::red, V5Cartridge::green, V5Cartridge::blue}) {
    EXPECT_NO_THROW(tread::validate_drivetrain_params(DrivetrainParams::vex_v5(c)));
  }
  EXPECT_NO_THROW(tread::validate_drivetrain_params(DrivetrainParams::frc_kitbot()));
  EXPECT_NO_THROW(tread::validate_sensor_params(SensorParams{}));
}

TEST(DrivetrainParams, RejectsEachBadFieldByName) {
  auto with = [](auto change) {
    DrivetrainParams p = DrivetrainParams::vex_v5();
    change(p);
    return message_of([&] { DrivetrainSim sim(p); });
  };
  EXPECT_EQ(with([](DrivetrainParams& p) { p.mass = 0.0; }), "mass must be finite and in [0.01, 10000], got 0");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.mass = kNan; }), "mass must be finite and in [0.01, 10000], got nan");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.moment_of_inertia = -1.0; }),
            "moment_of_inertia must be finite and in [1e-06, 1e+05], got -1");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.wheel_radius = kInf; }),
            "wheel_radius must be finite and in [0.001, 1], got inf");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.gear_ratio = -2.0; }),
            "gear_ratio must be finite and in [0.01, 1000], got -2");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.motors_per_side = 0; }),
            "motors_per_side must be in [1, 100], got 0");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.motor.free_speed = 0.0; }),
            "motor.free_speed must be finite and in [1, 1e+05], got 0");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.motor.current_limit = -1.0; }),
            "motor.current_limit must be finite and in [0.001, 1e+05], got -1");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.track_width = 0.0; }),
            "track_width must be finite and in [0.01, 10], got 0");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.rolling_resistance = -0.1; }),
            "rolling_resistance must be finite and in [0, 10], got -0.1");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.viscous_friction = kNan; }),
            "viscous_friction must be finite and in [0, 1e+05], got nan");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.wheel_inertia = -1e-3; }),
            "wheel_inertia must be finite and in [0, 1e+05], got -0.001");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.traction_coefficient = 0.0; }),
            "traction_coefficient must be finite and in [0.001, 10], got 0");
  EXPECT_EQ(with([](DrivetrainParams& p) {
              p.traction_coefficient = 1.0;
              p.wheel_inertia = 0.0;
            }),
            "wheel_inertia must be finite and > 0 when traction_coefficient is set, got 0");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.slip_speed = 0.0; }),
            "slip_speed must be finite and in [1e-06, 1e+06], got 0");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.friction_smoothing_speed = -0.01; }),
            "friction_smoothing_speed must be finite and in [1e-06, 1e+06], got -0.01");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.battery_voltage = 0.0; }),
            "battery_voltage must be finite and in [1, 1000], got 0");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.max_internal_step = 0.01; }),
            "max_internal_step must be finite and in (0, 0.001], got 0.01");
  EXPECT_EQ(with([](DrivetrainParams& p) { p.max_internal_step = 0.0; }),
            "max_internal_step must be finite and in (0, 0.001], got 0");
}

TEST(DrivetrainParams, RejectsDynamicsTooStiffToSimulate) {
  DrivetrainParams p = DrivetrainParams::vex_v5();
  p.traction_coefficient = 1.0;
  p.wheel_inertia = 1e-12;
  const std::string message = message_of([&] { DrivetrainSim sim(p); });
  EXPECT_EQ(message.rfind("the drivetrain dynamics are too stiff to simulate: they need an internal step of ", 0), 0u)
      << message;
  EXPECT_NE(message.find("increase wheel_inertia, slip_speed or friction_smoothing_speed"),
            std::string::npos);
}

TEST(SensorParams, RejectsEachBadFieldByName) {
  auto with = [](auto change) {
    SensorParams s;
    change(s);
    return message_of([&] { DrivetrainSim sim(DrivetrainParams::vex_v5(), s); });
  };
  EXPECT_EQ(with([](SensorParams& s) { s.encoder_ticks_per_revolution = -1.0; }),
            "encoder_ticks_per_revolution must be in [1, 1e+09] or 0 (ideal encoder), got -1");
  EXPECT_EQ(with([](SensorParams& s) { s.imu_heading_noise = kNan; }),
            "imu_heading_noise must be finite and in [0, 1000], got nan");
  EXPECT_EQ(with([](SensorParams& s) { s.imu_rate_noise = -0.1; }),
            "imu_rate_noise must be finite and in [0, 1000], got -0.1");
  EXPECT_EQ(with([](SensorParams& s) { s.imu_drift_rate = kInf; }),
            "imu_drift_rate must be finite and in [-1000, 1000], got inf");
  EXPECT_EQ(with([](SensorParams& s) { s.imu_bias_random_walk = -1.0; }),
            "imu_bias_random_walk must be finite and in [0, 1000], got -1");
  EXPECT_EQ(with([](SensorParams& s) { s.latency = 11.0; }),
            "latency must be finite and in [0, 10], got 11");
  EXPECT_EQ(with([](SensorParams& s) { s.latency = -0.001; }),
            "latency must be finite and in [0, 10], got -0.001");
}
