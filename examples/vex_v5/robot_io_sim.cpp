// robot_io on tread's simulator: runs the VEX V5 autonomous routine on a desktop, as CI does.
// The simulated robot is the six-motor blue V5 drive the routine was characterized on, with
// quantized encoders and a noisy IMU. It reports where the robot stopped, how long planning and
// each tick took on this computer, and how many heap allocations the ticks made (none).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "allocation_counter.hpp"
#include "autonomous.hpp"
#include "robot_io.hpp"
#include "tread/sim/drivetrain_sim.hpp"

namespace {

using Clock = std::chrono::steady_clock;

tread::DrivetrainSim& sim() {
  static tread::DrivetrainSim robot(
      tread::DrivetrainParams::vex_v5(tread::V5Cartridge::blue),
      {.encoder_ticks_per_revolution = 300, .imu_heading_noise = 0.002, .seed = 7});
  return robot;
}

tread::SensorReadings g_sensors{};
double g_left = 0.0, g_right = 0.0;  // V, held until the next tick
Clock::time_point g_tick_start{};    // when the current tick's work began
std::size_t g_tick_allocations = 0;  // allocations at the start of the current tick
std::array<double, 4000> g_tick_us{};  // per-tick work, µs (fixed storage: no allocation here)
std::size_t g_ticks = 0;
std::size_t g_allocations_in_ticks = 0;
double g_startup_ms = 0.0;

}  // namespace

double robot_io::left_distance() noexcept { return g_sensors.left_distance; }
double robot_io::right_distance() noexcept { return g_sensors.right_distance; }
double robot_io::heading() noexcept { return g_sensors.heading; }

void robot_io::set_drive_voltages(double left, double right) noexcept {
  const double elapsed_us = std::chrono::duration<double, std::micro>(Clock::now() - g_tick_start).count();
  if (g_ticks == 0) {
    g_startup_ms = elapsed_us / 1000.0;  // planning, the follower's construction and the first tick
  } else {
    g_allocations_in_ticks += tread::testing::allocations_so_far() - g_tick_allocations;
    if (g_ticks < g_tick_us.size()) g_tick_us[g_ticks] = elapsed_us;
  }
  g_left = left;
  g_right = right;
}

void robot_io::wait_next_tick() noexcept {
  g_sensors = sim().step(g_left, g_right, 0.010).sensors;
  ++g_ticks;
  if (sim().time() > 20.0) {
    std::fprintf(stderr, "autonomous() did not finish in 20 s of simulated time\n");
    std::exit(1);
  }
  g_tick_allocations = tread::testing::allocations_so_far();
  g_tick_start = Clock::now();
}

int main() {
  g_sensors = sim().step(0.0, 0.0, 0.0).sensors;
  g_tick_start = Clock::now();
  autonomous();

  const std::size_t timed = std::min(g_ticks, g_tick_us.size()) - 1;  // ticks 2..n
  std::sort(g_tick_us.begin() + 1, g_tick_us.begin() + 1 + static_cast<std::ptrdiff_t>(timed));
  const tread::Pose2 end = sim().pose();
  const tread::Pose2 goal = autonomous_route().back();
  const double miss = std::hypot(end.x - goal.x, end.y - goal.y);
  std::printf("autonomous() finished after %zu ticks (%.2f s); robot at (%.3f, %.3f, %.3f rad), %.1f mm from "
              "the route's end\n", g_ticks, sim().time(), end.x, end.y, end.heading, 1000.0 * miss);
  std::printf("on this computer: startup (plan + first tick) %.2f ms, tick median %.1f us, worst %.1f us\n",
              g_startup_ms, g_tick_us[1 + timed / 2], g_tick_us[timed]);
  std::printf("heap allocations in ticks 2..%zu: %zu\n", g_ticks, g_allocations_in_ticks);
  const bool stopped = g_left == 0.0 && g_right == 0.0;
  return miss < 0.03 && stopped && g_allocations_in_ticks == 0 ? 0 : 1;
}
