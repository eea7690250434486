// A skills-style PROS autonomous on tread's Chassis, written as a tread::Routine: one line per
// motion, as in LemLib. The chassis task ticks the chassis every 10 ms and advances the routine
// (its motions, waits, markers and the intake's commands); autonomous() builds the routine and
// waits for it. Hardware and RTOS access is robot_io.hpp only (see there for the PROS bodies).
#include "autonomous.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "robot_io.hpp"
#include "skills_route.hpp"  // written by: tread export skills_route.json --cpp skills_route.hpp
#include "tread/chassis/chassis.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/motion/move_to.hpp"
#include "tread/route/route_data.hpp"
#include "tread/routine/blocking_waits.hpp"
#include "tread/routine/routine.hpp"
#include "tread/routine/routine_runner.hpp"

namespace {

constexpr double kTickSeconds = 0.010;  // the chassis task's period (robot_io::start_chassis_task)

// The drive, from characterization (docs/tuning.md). These figures are a six-motor blue-cartridge
// V5 drive on 3.25 in wheels geared 36:48, 6.8 kg: measure yours and replace them.
constexpr double kTrackWidth = 0.30;  // m, effective (measured by turning in place)

tread::ChassisConfig chassis_config() {
  tread::ChassisConfig config;
  config.drive.track_width = kTrackWidth;
  config.drive.feedforward = {.ks = 0.12, .kv_linear = 6.17, .ka_linear = 0.62, .kv_angular = 0.93,
                              .ka_angular = 0.10, .track_width = kTrackWidth};
  config.drive.wheel_pid = {.kp = 2.0};  // volts per m/s of wheel speed error
  config.drive.telemetry_capacity = 0;    // no ring on the brain here (a 40 s log is 1.5 MB)
  config.max_wheel_speed = 1.4;           // m/s, headroom under the 1.93 m/s top speed
  config.max_wheel_acceleration = 5.0;    // m/s²
  config.max_wheel_jerk = 60.0;           // m/s³
  config.sensor_latency = 0.010;          // s, the IMU's and motors' reading age
  return config;
}

double deg(double degrees) noexcept { return tread::deg_to_rad(degrees); }

tread::ChassisReadings read_sensors() noexcept {
  return {.left_distance = robot_io::left_distance(),
          .right_distance = robot_io::right_distance(),
          .heading = robot_io::heading(),
          .left_velocity = robot_io::left_velocity(),
          .right_velocity = robot_io::right_velocity()};
}

/** robot_io's chassis mutex as a BasicLockable (for std::lock_guard and tread's blocking waits). */
struct ChassisMutex {
  void lock() noexcept { robot_io::lock_chassis(); }
  void unlock() noexcept { robot_io::unlock_chassis(); }
};

constexpr tread::Pose2 kStart{-1.58, -0.55, -1.5707963267948966};  // facing -y, beside the wall
constexpr tread::Pose2 kEnd{-0.60, 0.90, 3.141592653589793};

// The intake, as named commands: the routine's command steps and the path's markers run them.
tread::NamedCommands intake_commands() {
  tread::NamedCommands commands;
  commands.register_command("intake_slow", [] { robot_io::set_intake_voltage(6.0); });
  commands.register_command("intake_on", [] { robot_io::set_intake_voltage(12.0); });
  commands.register_command("intake_off", [] { robot_io::set_intake_voltage(0.0); });
  return commands;
}

// The path's markers (intake_on, intake_off) as the routine's follow takes them.
std::vector<tread::EventMarker> markers_of(const tread::route::PathData& data) {
  std::vector<tread::EventMarker> markers;
  for (const tread::route::MarkerData& m : data.markers) markers.push_back({std::string(m.name), m.anchor, m.value});
  return markers;
}

// The routine: one line per motion. Field coordinates in m (origin at the centre, as path.jerryio's
// "VEX Gaming Positioning System" draws them), headings counter-clockwise from +x. A motion step
// waits for the one before it to end (a chained exit included), then starts; the steps after it
// run while it drives.
tread::Routine skills_routine() {
  const tread::route::PathData& sweep = skills_route::kRoute.path("sweep");
  tread::Path path = tread::route::build_path(sweep);
  tread::Trajectory trajectory = tread::route::plan(sweep, path);
  const tread::Pose2 sweep_start = path.sample_at_distance(0.0).pose();

  tread::Routine routine;
  routine.drive_distance(0.45, {.min_speed = 0.5, .early_exit_range = 0.03})   // 1: a chained pair ...
      .drive_distance(0.35)                                                    // 2: ... that never stops
      .wait_until({.distance = 0.10})                                          //    10 cm into it:
      .command("intake_slow")                                                  //    intake on, slowly
      .turn_to_heading(deg(0))                                                 // 3
      .move_to_pose(sweep_start.x, sweep_start.y, sweep_start.heading)        // 4: onto the path's start
      .follow(std::move(path), std::move(trajectory), {}, markers_of(sweep))  // 5: the jerryio path; its
                                                                               //    markers run intake_on, intake_off
      .swing_to_heading(deg(100), tread::SwingSide::left)                      // 6
      .move_to_point(0.55, 0.35)                                               // 7
      .turn_to_point({-0.60, 0.40}, {.forwards = false})                       // 8: back towards the goal
      .drive_distance(-0.40)                                                   // 9
      .turn_to_heading(deg(180), {.direction = tread::TurnDirection::clockwise})  // 10
      .move_to_pose(kEnd.x, kEnd.y, kEnd.heading)                              // 11
      .wait_until_done();
  return routine;
}

// Where each event is planned (m along its motion): the wait's distance, the markers' places.
double planned_place(const std::string& event) {
  if (event == "intake_slow") return 0.10;
  const tread::route::PathData& sweep = skills_route::kRoute.path("sweep");
  const tread::Path path = tread::route::build_path(sweep);
  const tread::EventMarkerSchedule markers = tread::route::marker_schedule(sweep, tread::route::plan(sweep, path));
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (markers.name(i) == event) return markers.resolved(i).distance;
  }
  return -1.0;
}

ChassisMutex g_mutex;
std::optional<tread::Chassis> g_chassis;
std::optional<tread::RoutineRunner> g_runner;
SkillsReport g_report;
std::size_t g_events_seen = 0;

// The chassis task's body, every 10 ms: one chassis tick (noexcept, allocates nothing), the
// voltages, then the routine's advance (its markers, waits and commands; a motion step that
// starts allocates its motion and plans it here).
void period() noexcept {
  const std::lock_guard<ChassisMutex> lock(g_mutex);
  if (!g_chassis || !g_runner) return;
  const double travel_before = g_chassis->progress().travel;
  const tread::ChassisRecord& tick = g_chassis->tick(read_sensors(), kTickSeconds);
  robot_io::set_drive_voltages(tick.left_voltage, tick.right_voltage);
  if (!g_runner->done()) g_runner->advance(*g_chassis);
  // For the desktop run's checks: the estimate, each motion's plan, and where each event fired.
  g_report.estimate = tick.estimate.pose;
  if (const tread::Motion* motion = g_chassis->motion(); motion != nullptr) {
    const std::uint32_t number = g_chassis->motion_count();
    if (number <= g_report.planned_durations.size()) g_report.planned_durations[number - 1] = motion->planned_duration();
  }
  const std::vector<tread::EventRecord>& events = g_runner->record().events;
  for (; g_events_seen < events.size() && g_report.event_count < g_report.events.size(); ++g_events_seen) {
    EventLog& log = g_report.events[g_report.event_count++];
    log.event = g_events_seen;
    log.motion = events[g_events_seen].motion;
    log.progress = events[g_events_seen].travel;
    log.previous_progress = tick.motion == events[g_events_seen].motion ? travel_before : 0.0;
    log.time = events[g_events_seen].time;
  }
}

// The report of the run, from the runner's record (after the run: this allocates).
void fill_report(const tread::RoutineRecord& record) {
  for (const tread::StepRecord& step : record.steps) {
    if (step.motion == 0 || g_report.motion_count >= g_report.motions.size()) continue;
    MotionLog& log = g_report.motions[g_report.motion_count++];
    std::snprintf(log.name.data(), log.name.size(), "%s", step.name.c_str());
    log.expected = step.index == 0 ? tread::MotionExit::chained : tread::MotionExit::settled;  // the chain's first
    log.exit = step.exit;
    log.start_time = step.started;
    log.end_time = step.finished;
    log.planned_duration = step.motion <= g_report.planned_durations.size() ? g_report.planned_durations[step.motion - 1] : 0.0;
  }
  for (std::size_t i = 0; i < g_report.event_count; ++i) {
    EventLog& log = g_report.events[i];
    const std::string& name = record.event_name(record.events[log.event]);
    std::snprintf(log.name.data(), log.name.size(), "%s", name.c_str());
    log.place = planned_place(name);
  }
  g_report.fault = !record.fault.empty();
}

}  // namespace

tread::Pose2 skills_start() { return kStart; }
tread::Pose2 skills_planned_end() { return kEnd; }
const SkillsReport& skills_report() noexcept { return g_report; }

void autonomous() {
  g_report = {};
  g_events_seen = 0;
  // Building the chassis, the routine and its runner, and starting the run (which plans the first
  // motion) allocate, before the chassis task ticks. A bad routine throws tread::InvalidArgument
  // here: the robot stays put.
  try {
    g_chassis.emplace(chassis_config(), kStart, read_sensors());
    g_runner.emplace(skills_routine(), intake_commands());
    g_runner->start(*g_chassis);
  } catch (const std::exception&) {
    g_runner.reset();
    robot_io::set_drive_voltages(0.0, 0.0);
    return;
  }
  g_report.planned = true;
  robot_io::start_chassis_task(period);
  tread::wait_until_done(*g_runner, g_mutex, [] { robot_io::sleep(kTickSeconds); });
  const std::lock_guard<ChassisMutex> lock(g_mutex);
  fill_report(g_runner->record());
}
