// The per-tick objects fed random streams: Pid, EncoderOdometry, DrivetrainSim and Follower, each
// built from fuzzed (possibly rejected) configuration and then ticked with readings, commands
// and dt values that include NaN, infinities, spikes and wild steps. Properties: construction
// returns or throws tread::InvalidArgument; a tick never throws (they are noexcept; an exception
// would terminate) and always returns finite outputs: the PID output within its limits, the
// odometry pose, the simulated state, and the follower's voltages within the battery voltage.
#include <cmath>
#include <optional>

#include "fuzz_support.hpp"
#include "tread/control/pid.hpp"
#include "tread/follow/follower.hpp"
#include "tread/odometry/encoder_odometry.hpp"
#include "tread/path/path.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/trajectory/trajectory.hpp"

using namespace tread;
using tread::fuzz::Numbers;

namespace {

double tick_dt(Numbers& in) { return in.flag() ? 0.01 : in.mostly(1e-4, 0.1); }

void fuzz_pid(Numbers& in) {
  PidGains gains{in.mostly(0.0, 10.0), in.mostly(0.0, 5.0), in.mostly(0.0, 1.0), in.mostly(0.0, 1.0)};
  PidConfig config;
  if (in.flag()) {
    config.output_min = -in.mostly(1.0, 12.0);
    config.output_max = in.mostly(1.0, 12.0);
  }
  config.anti_windup = static_cast<AntiWindup>(in.integer<int>(0, 3));
  config.derivative_on = static_cast<DerivativeOn>(in.integer<int>(0, 1));
  if (in.flag()) config.derivative_filter_time = in.mostly(0.0, 0.1);
  if (in.flag()) config.continuous_period = in.mostly(0.0, 7.0);
  if (in.flag()) config.max_output_rate = in.mostly(1.0, 1000.0);
  std::optional<Pid> pid;
  if (!fuzz::plans([&] { pid.emplace(gains, config); })) return;
  fuzz::note("kp", gains.kp), fuzz::note("ki", gains.ki), fuzz::note("kd", gains.kd), fuzz::note("kf", gains.kf);
  fuzz::note("output_min", config.output_min), fuzz::note("output_max", config.output_max);
  fuzz::note("anti_windup", static_cast<int>(config.anti_windup));
  fuzz::note("derivative_filter_time", config.derivative_filter_time);
  fuzz::note("continuous_period", config.continuous_period), fuzz::note("max_output_rate", config.max_output_rate);
  while (!in.empty()) {
    const double setpoint = in.any(), measurement = in.any(), dt = in.flag() ? 0.01 : in.any();
    fuzz::note("tick: setpoint", setpoint), fuzz::note("measurement", measurement), fuzz::note("dt", dt);
    const double out = pid->update(setpoint, measurement, dt);
    fuzz::require_finite(out, "Pid output");
    if (out < config.output_min || out > config.output_max) fuzz::fail("Pid output outside its limits");
  }
}

void fuzz_odometry(Numbers& in) {
  EncoderOdometryConfig config{.track_width = in.mostly(0.1, 1.0), .max_wheel_step = in.mostly(0.01, 1.0),
                               .max_heading_step = in.mostly(0.1, 3.0)};
  std::optional<EncoderOdometry> odometry;
  if (!fuzz::plans([&] { odometry.emplace(config); })) return;
  double left = 0, right = 0;
  while (!in.empty()) {
    left += in.flag() ? in.typical(-0.02, 0.02) : in.any();
    right += in.flag() ? in.typical(-0.02, 0.02) : in.any();
    const std::optional<double> heading = in.flag() ? std::optional<double>(in.any()) : std::nullopt;
    const OdometryOutput& out = odometry->update(left, right, tick_dt(in), heading);
    if (!fuzz::all_finite({out.pose.x, out.pose.y, out.pose.heading, out.velocity_robot.x, out.velocity_robot.y,
                           out.angular_velocity})) {
      fuzz::fail("odometry output not finite");
    }
    if (!std::isfinite(left) || !std::isfinite(right)) left = right = 0;  // an odometry reset's job
  }
}

void fuzz_sim(Numbers& in) {
  DrivetrainParams params = in.flag() ? DrivetrainParams::frc_kitbot() : DrivetrainParams::vex_v5();
  if (in.flag()) params.mass = in.mostly(1.0, 80.0);
  if (in.flag()) params.wheel_radius = in.mostly(0.02, 0.1);
  if (in.flag()) params.track_width = in.mostly(0.2, 1.0);
  SensorParams sensors;
  if (in.flag()) sensors.encoder_ticks_per_revolution = in.mostly(100.0, 4096.0);
  if (in.flag()) sensors.imu_heading_noise = in.mostly(0.0, 0.01);
  std::optional<DrivetrainSim> sim;
  const Pose2 start{in.finite(), in.finite(), in.finite()};
  fuzz::note("mass", params.mass), fuzz::note("wheel_radius", params.wheel_radius);
  fuzz::note("track_width", params.track_width), fuzz::note("ticks_per_rev", sensors.encoder_ticks_per_revolution);
  fuzz::note("imu_heading_noise", sensors.imu_heading_noise), fuzz::note("start.x", start.x);
  fuzz::note("start.y", start.y), fuzz::note("start.heading", start.heading);
  if (!fuzz::plans([&] { sim.emplace(params, sensors, start); })) return;
  for (int k = 0; k < 64 && !in.empty(); ++k) {
    const double left = in.any(), right = in.any(), dt = in.flag() ? 0.01 : in.mostly(1e-4, 0.1);
    fuzz::note("step: left", left), fuzz::note("right", right), fuzz::note("dt", dt);
    const SimStepResult r = sim->step(left, right, dt);
    const DrivetrainState& s = r.state;
    if (!fuzz::all_finite({s.pose.x, s.pose.y, s.pose.heading, s.velocity, s.angular_velocity, r.left_voltage,
                           r.right_voltage, r.sensors.left_distance, r.sensors.right_distance, r.sensors.heading})) {
      fuzz::fail("DrivetrainSim step not finite");
    }
  }
}

void fuzz_follower(Numbers& in) {
  std::optional<Path> path;
  std::optional<Trajectory> trajectory;
  const Pose2 end{in.typical(0.5, 4.0), in.typical(-2.0, 2.0), in.typical(-1.5, 1.5)};
  if (!fuzz::plans([&] { path = Path::quintic({{0, 0, 0}, end}); })) return;
  const Constraints limits{.max_velocity = 2.0, .max_acceleration = 2.0, .track_width = 0.5, .max_wheel_speed = 2.5};
  if (!fuzz::plans([&] { trajectory = Trajectory::generate(*path, limits); })) return;
  FollowerConfig config{.track_width = 0.5, .telemetry_capacity = 64};
  config.wheel_pid.kp = in.mostly(0.0, 5.0);
  config.battery_voltage = in.flag() ? 12.0 : in.mostly(6.0, 14.0);
  config.feedforward = {.ks = in.mostly(0.0, 1.0), .kv_linear = in.mostly(0.5, 4.0), .ka_linear = in.mostly(0.0, 1.0),
                        .track_width = 0.5};
  std::optional<Follower> follower;
  if (!fuzz::plans([&] { follower.emplace(*path, *trajectory, config); })) return;
  double left = 0, right = 0;
  while (!in.empty()) {
    FollowerReadings r;
    left += in.flag() ? in.typical(-0.03, 0.03) : in.any();
    right += in.flag() ? in.typical(-0.03, 0.03) : in.any();
    r.left_distance = left;
    r.right_distance = right;
    if (in.flag()) r.heading = in.any();
    if (in.flag()) r.left_velocity = in.any();
    if (in.flag()) r.right_velocity = in.any();
    const double dt = in.flag() ? 0.01 : in.any();
    fuzz::note("tick: left", r.left_distance), fuzz::note("right", r.right_distance), fuzz::note("dt", dt);
    fuzz::note("heading", r.heading.value_or(-99)), fuzz::note("left_velocity", r.left_velocity.value_or(-99));
    fuzz::note("right_velocity", r.right_velocity.value_or(-99));
    const TelemetryRecord& rec = follower->update(r, dt);
    if (!fuzz::all_finite({rec.left_voltage, rec.right_voltage, rec.pursuit.v, rec.pursuit.omega,
                           rec.odometry.pose.x, rec.odometry.pose.y, rec.odometry.pose.heading})) {
      fuzz::fail("Follower output not finite");
    }
    const double battery = config.battery_voltage * (1 + 1e-12);
    if (std::abs(rec.left_voltage) > battery || std::abs(rec.right_voltage) > battery) {
      fuzz::fail("Follower voltage above the battery voltage");
    }
    if (!std::isfinite(left) || !std::isfinite(right)) left = right = 0;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Numbers in(data, size);
  fuzz::context().clear();
  switch (in.integer<int>(0, 3)) {
    case 0: fuzz_pid(in); break;
    case 1: fuzz_odometry(in); break;
    case 2: fuzz_sim(in); break;
    default: fuzz_follower(in); break;
  }
  return 0;
}
