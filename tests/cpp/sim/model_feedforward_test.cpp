#include "tread/sim/model_feedforward.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tread/control/feedforward.hpp"
#include "tread/error.hpp"
#include "tread/sim/drivetrain_sim.hpp"

namespace {

tread::DrivetrainParams kitbot() { return tread::DrivetrainParams::frc_kitbot(); }

}  // namespace

TEST(ModelFeedforward, SteadySpeedMatchesTheVoltage) {
  const tread::DrivetrainParams p = kitbot();
  const tread::DifferentialFeedforwardConfig c = tread::model_feedforward(p);
  tread::DrivetrainSim sim(p);
  const double volts = 6.0;
  tread::SimStepResult r{};
  for (int i = 0; i < 600; ++i) r = sim.step(volts, volts, 0.01);
  EXPECT_NEAR(r.state.velocity, (volts - c.ks) / c.kv_linear, 1e-4);
  EXPECT_NEAR(tread::model_max_wheel_speed(p), (12.0 - c.ks) / c.kv_linear, 1e-12);
}

TEST(ModelFeedforward, OpenLoopFeedforwardTracksAnAccelerationRamp) {
  const tread::DrivetrainParams p = kitbot();
  const tread::DifferentialFeedforward ff(tread::model_feedforward(p));
  tread::DrivetrainSim sim(p);
  const double accel = 1.5;  // m/s², reaching 2.25 m/s after 1.5 s
  const double dt = 0.001;
  double worst = 0.0;
  for (int i = 0; i < 1500; ++i) {
    const double v = accel * (i + 0.5) * dt;  // mid-step velocity
    const tread::WheelVoltages volts = ff.calculate(v, 0.0, accel, 0.0);
    const tread::SimStepResult r = sim.step(volts.left, volts.right, dt);
    if (i > 100) worst = std::max(worst, std::abs(r.state.velocity - accel * (i + 1) * dt));
  }
  // The only model difference is the smoothed Coulomb friction near zero speed.
  EXPECT_LT(worst, 0.01);
}

TEST(ModelFeedforward, OpenLoopFeedforwardTracksATurnInPlace) {
  const tread::DrivetrainParams p = kitbot();
  const tread::DifferentialFeedforward ff(tread::model_feedforward(p));
  tread::DrivetrainSim sim(p);
  const double alpha = 4.0;  // rad/s²
  const double dt = 0.001;
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double omega = alpha * (i + 0.5) * dt;
    const tread::WheelVoltages volts = ff.calculate(0.0, omega, 0.0, alpha);
    const tread::SimStepResult r = sim.step(volts.left, volts.right, dt);
    if (i > 100) worst = std::max(worst, std::abs(r.state.angular_velocity - alpha * (i + 1) * dt));
    ASSERT_NEAR(r.state.velocity, 0.0, 1e-9);
  }
  EXPECT_LT(worst, 0.03);
}

TEST(ModelFeedforward, RejectsAnInvalidDrivetrain) {
  tread::DrivetrainParams p = kitbot();
  p.mass = 0.0;
  EXPECT_THROW(tread::model_feedforward(p), tread::InvalidArgument);
}
