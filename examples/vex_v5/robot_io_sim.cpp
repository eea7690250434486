// robot_io on tread's simulator: runs the VEX V5 skills autonomous on a desktop, as CI does.
//
// The two PROS tasks are stepped deterministically in this one thread, as the V5's scheduler
// runs them: time advances only while autonomous() sleeps; every 10 ms of it the world moves
// 10 ms and then the chassis task's period runs (its priority is the higher one, so the
// autonomous task, waking at the same instant, sees that tick). Real threads would interleave
// differently on every run (the autonomous task's checks just before or just after a tick), so
// the checks below could not be exact, and the allocation counter, which counts the whole
// process, could not tell a tick's allocations from the autonomous task's.
//
// The simulated robot is the six-motor blue V5 drive the routine was characterized on, with
// quantized encoders, a noisy drifting IMU and 10 ms of sensor latency. The program checks that
// the robot ends within 2 cm and 1 degree of the routine's planned end (the simulator's true
// pose), that every motion ends as expected, that each intake event fires on the first tick
// past its place, that no chassis tick allocates, and that no task sleeps holding the mutex.
//   vex_v5_sim [seed]      (the sensor noise seed, default 1)
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "allocation_counter.hpp"
#include "autonomous.hpp"
#include "robot_io.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/sim/drivetrain_sim.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPeriod = 0.010;  // s, the chassis task's period
constexpr double kMaxSimTime = 60.0;  // s, a skills run

std::uint64_t g_seed = 1;

tread::DrivetrainSim& sim() {
  static tread::DrivetrainSim robot(tread::DrivetrainParams::vex_v5(tread::V5Cartridge::blue),
                                    {.encoder_ticks_per_revolution = 300,
                                     .imu_heading_noise = 0.002,
                                     .imu_rate_noise = 0.01,
                                     .imu_drift_rate = 0.0005,
                                     .latency = 0.010,
                                     .seed = g_seed},
                                    skills_start());
  return robot;
}

tread::SensorReadings g_sensors{};
double g_left = 0.0, g_right = 0.0;  // V, held until the next period
void (*g_period)() noexcept = nullptr;
bool g_locked = false;
bool g_lock_misuse = false;  // a second take, a give without a take, or a sleep holding the mutex

struct IntakeSwitch {
  double time = 0.0;
  double volts = 0.0;
};
std::array<IntakeSwitch, 16> g_intake{};
std::size_t g_intake_count = 0;

std::array<tread::DrivetrainState, 8000> g_truth{};  // the true state after each period's world step
std::array<double, 8000> g_tick_us{};  // each period's chassis tick (to the voltages), µs (fixed storage)
std::size_t g_periods = 0;
std::size_t g_tick_allocations = 0;     // in the chassis ticks (period start to set_drive_voltages)
std::size_t g_advance_allocations = 0;  // in the routine's advances (the rest of the period)
std::size_t g_allocating_advances = 0;  // the periods whose advance allocated
double g_longest_advance_ms = 0.0;
std::size_t g_period_start_allocations = 0;
Clock::time_point g_period_start{};
bool g_voltages_set = false;
double g_longest_burst_ms = 0.0;  // the autonomous task's longest run between sleeps (planning)
Clock::time_point g_burst_start{};

// One period of the chassis task, timed and counted in two parts: from its start to
// set_drive_voltages() (reading the sensors and the Chassis tick) and from there to its end (the
// routine's advance: markers, waits, commands, and the start of a motion step, which allocates).
void run_period() {
  g_voltages_set = false;
  g_period_start_allocations = tread::testing::allocations_so_far();
  g_period_start = Clock::now();
  g_period();
  if (g_voltages_set) {
    const std::size_t allocations = tread::testing::allocations_so_far() - g_period_start_allocations;
    g_advance_allocations += allocations;
    if (allocations > 0) ++g_allocating_advances;
    g_longest_advance_ms = std::max(
        g_longest_advance_ms, std::chrono::duration<double, std::milli>(Clock::now() - g_period_start).count());
  }
  ++g_periods;
}

// One 10 ms period of the world, then the chassis task's tick.
void advance_one_period() {
  const tread::SimStepResult step = sim().step(g_left, g_right, kPeriod);
  g_sensors = step.sensors;
  if (g_periods < g_truth.size()) g_truth[g_periods] = step.state;
  if (g_period != nullptr) run_period();
  if (sim().time() > kMaxSimTime) {
    std::fprintf(stderr, "autonomous() did not finish in %.0f s of simulated time\n", kMaxSimTime);
    std::exit(1);
  }
}

const char* exit_name(tread::MotionExit exit) {
  static constexpr const char* kNames[] = {"none", "settled", "stopped", "timeout", "chained", "cancelled", "fault"};
  return kNames[static_cast<int>(exit)];
}

}  // namespace

double robot_io::left_distance() noexcept { return g_sensors.left_distance; }
double robot_io::right_distance() noexcept { return g_sensors.right_distance; }
double robot_io::left_velocity() noexcept { return g_sensors.left_velocity; }
double robot_io::right_velocity() noexcept { return g_sensors.right_velocity; }
double robot_io::heading() noexcept { return g_sensors.heading; }

void robot_io::set_drive_voltages(double left, double right) noexcept {
  if (g_period != nullptr && !g_voltages_set) {  // the end of a chassis tick
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - g_period_start).count();
    if (g_periods < g_tick_us.size()) g_tick_us[g_periods] = us;
    g_tick_allocations += tread::testing::allocations_so_far() - g_period_start_allocations;
    g_voltages_set = true;
    g_period_start_allocations = tread::testing::allocations_so_far();
    g_period_start = Clock::now();
  }
  g_left = left;
  g_right = right;
}

void robot_io::set_intake_voltage(double volts) noexcept {
  if (g_intake_count < g_intake.size()) g_intake[g_intake_count++] = {sim().time(), volts};
}

void robot_io::start_chassis_task(void (*period)() noexcept) noexcept { g_period = period; }

void robot_io::lock_chassis() noexcept {
  if (g_locked) g_lock_misuse = true;  // on the V5 this task would deadlock
  g_locked = true;
}

void robot_io::unlock_chassis() noexcept {
  if (!g_locked) g_lock_misuse = true;
  g_locked = false;
}

void robot_io::sleep(double seconds) noexcept {
  if (g_locked) g_lock_misuse = true;  // the chassis task could not tick
  g_longest_burst_ms = std::max(g_longest_burst_ms,
                                std::chrono::duration<double, std::milli>(Clock::now() - g_burst_start).count());
  const long periods = std::lround(seconds / kPeriod);
  for (long i = 0; i < periods; ++i) advance_one_period();
  g_burst_start = Clock::now();
}

int main(int argc, char** argv) {
  if (argc > 1) g_seed = std::stoull(argv[1]);
  g_sensors = sim().step(0.0, 0.0, 0.0).sensors;
  g_burst_start = Clock::now();
  const std::size_t allocations_before = tread::testing::allocations_so_far();
  autonomous();
  const std::size_t autonomous_allocations =
      tread::testing::allocations_so_far() - allocations_before - g_tick_allocations - g_advance_allocations;
  const std::size_t routine_periods = g_periods;
  const double routine_time = sim().time();
  for (int i = 0; i < 50; ++i) advance_one_period();  // the chassis task goes on: 0 V, the robot at rest

  const SkillsReport& report = skills_report();
  bool ok = report.planned && !report.fault && !g_lock_misuse;
  std::printf("%-36s %-8s %7s %7s %7s  %s\n", "motion", "exit", "start s", "took s", "plan s",
              "true pose and speed at its exit");
  for (std::size_t i = 0; i < report.motion_count; ++i) {
    const MotionLog& m = report.motions[i];
    const bool as_expected = m.exit == m.expected;
    // The exit tick's world state: the chassis's tick k (time k x 10 ms) follows world step k - 1.
    const auto tick = static_cast<std::size_t>(std::lround(m.end_time / kPeriod));
    const tread::DrivetrainState truth = g_truth[std::min(tick, g_truth.size()) - 1];
    // A chain's first motion hands over at speed: at least the 0.5 m/s min_speed it was given.
    const bool kept_speed = m.expected != tread::MotionExit::chained || truth.velocity >= 0.5;
    ok = ok && as_expected && kept_speed;
    std::printf("%-36s %-8s %7.2f %7.2f %7.2f  (%.3f, %.3f, %.1f deg) %.2f m/s%s\n", m.name.data(), exit_name(m.exit),
                m.start_time, m.end_time - m.start_time, m.planned_duration, truth.pose.x, truth.pose.y,
                tread::rad_to_deg(truth.pose.heading), truth.velocity,
                !as_expected ? "  <- expected another exit" : (kept_speed ? "" : "  <- under min_speed"));
  }
  ok = ok && report.motion_count >= 10;

  std::printf("\nevent              motion  place m  fired at m  tick before m  intake switched\n");
  for (std::size_t i = 0; i < report.event_count; ++i) {
    const EventLog& e = report.events[i];
    // It fired on the first tick that reached its place: within one tick's travel of it.
    const bool on_time = e.previous_progress < e.place && e.progress >= e.place;
    bool switched = false;
    for (std::size_t j = 0; j < g_intake_count; ++j) switched = switched || std::abs(g_intake[j].time - e.time) < 1e-9;
    ok = ok && on_time && switched;
    std::printf("%-18s %6u %8.3f %11.3f %14.3f  %s%s\n", e.name.data(), e.motion, e.place, e.progress, e.previous_progress,
                switched ? "at once" : "NO", on_time ? "" : "  <- not on the first tick past its place");
  }
  ok = ok && report.event_count == 3 && g_intake_count == 3;

  const tread::Pose2 end = sim().pose();
  const tread::Pose2 goal = skills_planned_end();
  const double miss = std::hypot(end.x - goal.x, end.y - goal.y);
  const double heading_miss = std::abs(tread::wrap_angle(end.heading - goal.heading));
  ok = ok && miss <= 0.02 && heading_miss <= tread::deg_to_rad(1.0) && g_left == 0.0 && g_right == 0.0;
  std::printf("\nautonomous() returned after %.2f s (%zu chassis ticks); robot at rest at (%.3f, %.3f, %.2f deg), "
              "%.1f mm and %.2f deg from its planned end (%.3f, %.3f, %.2f deg); seed %llu\n",
              routine_time, routine_periods, end.x, end.y, tread::rad_to_deg(end.heading), 1000.0 * miss,
              tread::rad_to_deg(heading_miss), goal.x, goal.y, tread::rad_to_deg(goal.heading),
              static_cast<unsigned long long>(g_seed));

  const tread::Pose2& estimate = report.estimate;
  std::printf("its estimate there: %.1f mm and %.2f deg from the planned end, %.1f mm and %.2f deg from the truth\n",
              1000.0 * std::hypot(estimate.x - goal.x, estimate.y - goal.y),
              tread::rad_to_deg(std::abs(tread::wrap_angle(estimate.heading - goal.heading))),
              1000.0 * std::hypot(estimate.x - end.x, estimate.y - end.y),
              tread::rad_to_deg(std::abs(tread::wrap_angle(estimate.heading - end.heading))));

  const std::size_t timed = std::min(g_periods, g_tick_us.size());
  std::sort(g_tick_us.begin(), g_tick_us.begin() + static_cast<std::ptrdiff_t>(timed));
  std::printf("on this computer: a chassis tick median %.1f us, 99th percentile %.1f us, worst %.1f us over %zu "
              "ticks; the routine's longest advance (starting a motion: its plan) %.2f ms; the autonomous task's "
              "longest run between sleeps (building the routine and starting it) %.2f ms\n",
              g_tick_us[timed / 2], g_tick_us[timed * 99 / 100], g_tick_us[timed - 1], timed, g_longest_advance_ms,
              g_longest_burst_ms);
  std::printf("heap allocations: %zu in the %zu chassis ticks, %zu in the routine's advances (in %zu periods: "
              "the motions it started), %zu in the autonomous task (the chassis, the routine, the first plan)\n",
              g_tick_allocations, g_periods, g_advance_allocations, g_allocating_advances, autonomous_allocations);
  ok = ok && g_tick_allocations == 0;
  if (g_lock_misuse) std::printf("the chassis mutex was misused (taken twice, or held in a sleep)\n");
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
