// A skills-style PROS autonomous on tread's Chassis: one line per motion, as in LemLib. The
// chassis ticks in its own task every 10 ms; autonomous() starts motions and waits, each motion
// first waiting for the one before it to end (a chained exit included), as LemLib's do. Hardware
// and RTOS access is robot_io.hpp only (see there for the PROS bodies).
#include "autonomous.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <exception>
#include <optional>
#include <string_view>
#include <utility>
#include <variant>

#include "robot_io.hpp"
#include "skills_route.hpp"  // written by: tread export skills_route.json --cpp skills_route.hpp
#include "tread/chassis/chassis.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/route/route_data.hpp"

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
  config.drive.wheel_pid = {.kp = 2.0};       // volts per m/s of wheel speed error
  config.drive.telemetry_capacity = 0;         // no ring on the brain here (a 40 s log is 1.5 MB)
  config.max_wheel_speed = 1.4;                // m/s, headroom under the 1.93 m/s top speed
  config.max_wheel_acceleration = 5.0;         // m/s²
  config.max_wheel_jerk = 60.0;                // m/s³
  config.sensor_latency = 0.010;               // s, the IMU's and motors' reading age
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

SkillsReport g_report;

/** robot_io's chassis mutex, held for a scope. */
class ChassisLock {
 public:
  ChassisLock() noexcept { robot_io::lock_chassis(); }
  ~ChassisLock() { robot_io::unlock_chassis(); }
  ChassisLock(const ChassisLock&) = delete;
  ChassisLock& operator=(const ChassisLock&) = delete;
};

/**
 * The Chassis shared by the chassis task (period(), every 10 ms) and the autonomous task (the
 * motion calls and waits, under the mutex; they sleep outside it). A motion call waits for the
 * running motion to end, then starts its motion and returns at once: the lines after it run
 * while the robot drives, as in LemLib. Waits poll once a tick.
 */
class TaskChassis {
 public:
  /** Builds the chassis at start (allocates: before the chassis task runs) and starts the task. */
  void begin(const tread::Pose2& start) {
    chassis_.emplace(chassis_config(), start, read_sensors());
    robot_io::start_chassis_task(+[]() noexcept { instance().period(); });
  }

  static TaskChassis& instance() noexcept {
    static TaskChassis chassis;
    return chassis;
  }

  /** The chassis task's body: one tick. noexcept, allocates nothing, no clock, no sleep. */
  void period() noexcept {
    ChassisLock lock;
    if (!chassis_) return;
    const tread::ChassisRecord& tick = chassis_->tick(read_sensors(), kTickSeconds);
    robot_io::set_drive_voltages(tick.left_voltage, tick.right_voltage);
    g_report.estimate = tick.estimate.pose;
    previous_progress_ = progress_;
    progress_ = progress_of(tick);
    if (markers_ && tick.motion == marker_motion_) {
      const double along = path_progress();
      for (const std::size_t i : markers_->update(along, tick.motion_time).fired) {
        if (i < fired_.size()) fired_[i] = {true, along, previous_path_progress_, tick.time};
      }
      previous_path_progress_ = along;
    }
    if (tick.motion != 0 && tick.command.exit != tread::MotionExit::none) log_end(tick.motion, tick.command.exit, tick.time);
  }

  // The motions (LemLib: turnToHeading, turnToPoint, swingToHeading, moveToPoint, moveToPose,
  // follow; EZ-Template: pid_drive_set). Headings rad, points m.
  void turn_to_heading(double heading, const tread::TurnOptions& options = {}) {
    start(Kind::turn, "turn_to_heading(%.0f deg)", tread::rad_to_deg(heading), 0.0, 0.0, options.min_speed > 0.0,
          [&](tread::Chassis& c) { c.turn_to_heading(heading, options); });
  }
  void turn_to_point(tread::Vec2 point, const tread::TurnOptions& options = {}) {
    start(Kind::turn, options.forwards ? "turn_to_point(%.2f, %.2f)" : "turn_to_point(%.2f, %.2f, back)", point.x,
          point.y, 0.0, options.min_speed > 0.0, [&](tread::Chassis& c) { c.turn_to_point(point, options); });
  }
  void swing_to_heading(double heading, tread::SwingSide side, const tread::TurnOptions& options = {}) {
    start(Kind::turn, side == tread::SwingSide::left ? "swing_to_heading(%.0f deg, left)" : "swing_to_heading(%.0f deg, right)",
          tread::rad_to_deg(heading), 0.0, 0.0, options.min_speed > 0.0,
          [&](tread::Chassis& c) { c.swing_to_heading(heading, side, options); });
  }
  void drive_distance(double distance, const tread::DriveOptions& options = {}) {
    start(Kind::drive, options.min_speed > 0.0 ? "drive_distance(%.2f m, chained)" : "drive_distance(%.2f m)", distance,
          0.0, 0.0, options.min_speed > 0.0, [&](tread::Chassis& c) { c.drive_distance(distance, options); });
  }
  /** Moves to a pose, planned on the fly from the measured pose and speed (turns and curves). */
  void move_to_pose(const tread::Pose2& target, const tread::MoveOptions& options = {}) {
    start(Kind::move, "move_to_pose(%.2f, %.2f, %.0f deg)", target.x, target.y, tread::rad_to_deg(target.heading),
          options.min_speed > 0.0, [&](tread::Chassis& c) { c.move_to_pose(target.x, target.y, target.heading, options); });
  }
  /** Moves to a point, the end heading free. */
  void move_to_point(tread::Vec2 target, const tread::MoveOptions& options = {}) {
    start(Kind::move, "move_to_point(%.2f, %.2f)", target.x, target.y, 0.0, options.min_speed > 0.0,
          [&](tread::Chassis& c) { c.move_to_point(target.x, target.y, options); });
  }
  /** Follows an exported path (skills_route.hpp) with adaptive pure pursuit; its markers fire. */
  void follow(const tread::route::PathData& data) {
    tread::Path path = tread::route::build_path(data);
    tread::Trajectory trajectory = tread::route::plan(data, path);
    tread::EventMarkerSchedule markers = tread::route::marker_schedule(data, trajectory);
    wait_until_done();
    ChassisLock lock;
    markers_.emplace(std::move(markers));
    fired_ = {};
    chassis_->follow(std::move(path), std::move(trajectory));
    marker_motion_ = chassis_->motion_count();
    previous_path_progress_ = 0.0;
    began(Kind::follow, tread::MotionExit::settled);
    name_motion("follow(%.*s)", static_cast<int>(data.name.size()),
                  data.name.data());
  }

  /** Ends the running motion (LemLib: cancelMotion). */
  void cancel() noexcept {
    ChassisLock lock;
    if (chassis_) chassis_->cancel();
  }

  // The waits (LemLib: waitUntil, waitUntilDone).
  /** Until the running motion has gone distance m (rad for a turn) or ended. */
  void wait_until(double distance) {
    for (;;) {
      {
        ChassisLock lock;
        if (!chassis_->is_in_motion() || progress_ >= distance) {
          log_event("wait_until", distance, progress_, previous_progress_);
          return;
        }
      }
      robot_io::sleep(kTickSeconds);
    }
  }
  /** Until the followed path's marker called name has fired (or the follow ended). */
  void wait_until_event(std::string_view name) {
    for (;;) {
      {
        ChassisLock lock;
        const std::size_t i = marker_index(name);
        if (i >= fired_.size() || fired_[i].fired || !chassis_->is_in_motion()) {
          if (i < fired_.size()) log_event(markers_->name(i).c_str(), markers_->resolved(i).distance, fired_[i].progress,
                                           fired_[i].previous_progress, fired_[i].time);
          return;
        }
      }
      robot_io::sleep(kTickSeconds);
    }
  }
  /** Until the running motion has ended. */
  void wait_until_done() {
    for (;;) {
      {
        ChassisLock lock;
        if (!chassis_->is_in_motion()) return;
      }
      robot_io::sleep(kTickSeconds);
    }
  }

 private:
  enum class Kind { turn, drive, move, follow };
  struct Fired {
    bool fired = false;
    double progress = 0.0, previous_progress = 0.0, time = 0.0;
  };

  // m the running motion has driven (the estimate's path length since it started), rad for a turn.
  double progress_of(const tread::ChassisRecord& tick) noexcept {
    const tread::Motion* motion = chassis_->motion();
    const tread::Vec2 here = tick.estimate.pose.translation();
    const double step = (here - last_position_).norm();
    last_position_ = here;
    if (tick.motion == 0 || motion == nullptr) return progress_;
    if (kind_ == Kind::turn) {
      const auto& turn = static_cast<const tread::TurnMotion&>(*motion);
      return std::abs(turn.planned_angle() - tick.command.remaining);
    }
    return progress_ + step;
  }
  // m along the followed path (its closest point), for its markers.
  double path_progress() const noexcept {
    const auto& follow = static_cast<const tread::FollowMotion&>(*chassis_->motion());
    const auto* pursuit = std::get_if<tread::PursuitTracker>(&follow.tracker());
    return pursuit ? pursuit->pursuit().output().closest.s : 0.0;
  }

  // Waits for the running motion to end, then starts one (begin_motion) and logs it by name.
  template <class Start>
  void start(Kind kind, const char* format, double a, double b, double c, bool chains, Start&& begin_motion) {
    wait_until_done();
    ChassisLock lock;
    begin_motion(*chassis_);
    began(kind, chains ? tread::MotionExit::chained : tread::MotionExit::settled);
    name_motion(format, a, b, c);
  }

  void began(Kind kind, tread::MotionExit expected) noexcept {
    kind_ = kind;
    progress_ = previous_progress_ = 0.0;
    if (g_report.motion_count < g_report.motions.size()) {
      MotionLog& entry = g_report.motions[g_report.motion_count++];
      entry = {};
      entry.expected = expected;
      entry.start_time = chassis_->last().time;
      entry.planned_duration = chassis_->motion()->planned_duration();
      if (!chassis_->is_in_motion()) {  // its plan could not be made: it ended at once
        entry.exit = chassis_->last_exit();
        entry.end_time = entry.start_time;
      }
    }
    number_ = chassis_->motion_count();
  }
  MotionLog& log() noexcept { return g_report.motions[g_report.motion_count - 1]; }
  // The logged motion's name, printf-style (cut to the log's size).
  void name_motion(const char* format, ...) noexcept {
    std::va_list args;
    va_start(args, format);
    std::vsnprintf(log().name.data(), log().name.size(), format, args);
    va_end(args);
  }
  void log_end(std::uint32_t motion, tread::MotionExit exit, double time) noexcept {
    if (motion != number_ || g_report.motion_count == 0) return;
    log().exit = exit;
    log().end_time = time;
  }
  void log_event(const char* name, double place, double progress, double previous, double time = -1.0) noexcept {
    if (g_report.event_count >= g_report.events.size()) return;
    g_report.events[g_report.event_count++] = {.name = name, .motion = number_, .place = place, .progress = progress,
                                               .previous_progress = previous,
                                               .time = time >= 0.0 ? time : chassis_->last().time};
  }
  std::size_t marker_index(std::string_view name) const noexcept {
    if (!markers_) return fired_.size();
    for (std::size_t i = 0; i < markers_->size() && i < fired_.size(); ++i) {
      if (markers_->name(i) == name) return i;
    }
    return fired_.size();
  }

  std::optional<tread::Chassis> chassis_;
  Kind kind_ = Kind::turn;
  std::uint32_t number_ = 0;          // the chassis's number of the logged motion
  double progress_ = 0.0;             // m or rad along the running motion, at the last tick
  double previous_progress_ = 0.0;    // at the tick before
  tread::Vec2 last_position_;         // m, the estimate at the last tick
  double previous_path_progress_ = 0.0;  // m along the followed path at the last tick
  std::optional<tread::EventMarkerSchedule> markers_;  // of the path being followed
  std::uint32_t marker_motion_ = 0;
  std::array<Fired, 8> fired_{};
};

constexpr tread::Pose2 kStart{-1.58, -0.55, -1.5707963267948966};  // facing -y, beside the wall
constexpr tread::Pose2 kEnd{-0.60, 0.90, 3.141592653589793};

void intake(double volts) noexcept { robot_io::set_intake_voltage(volts); }

// The routine: one line per motion. Field coordinates in m (origin at the centre, +x towards the
// red side as path.jerryio's "VEX Gaming Positioning System" draws them), headings in degrees
// counter-clockwise from +x.
void skills(TaskChassis& chassis) {
  const tread::route::PathData& sweep = skills_route::kRoute.path("sweep");
  const tread::route::PointData sweep_start = sweep.points[0];
  const double sweep_heading = std::atan2(sweep.points[1].y - sweep.points[0].y, sweep.points[1].x - sweep.points[0].x);

  chassis.drive_distance(0.45, {.min_speed = 0.5, .early_exit_range = 0.03});  // 1: a chained pair ...
  chassis.drive_distance(0.35);                                                // 2: ... that never stops
  chassis.wait_until(0.10);                                                    //    10 cm into it:
  intake(6.0);                                                                 //    intake on, slowly
  chassis.turn_to_heading(deg(0));                                             // 3
  chassis.move_to_pose({sweep_start.x, sweep_start.y, sweep_heading});         // 4: onto the path's start
  chassis.follow(sweep);                                                       // 5: the jerryio path
  chassis.wait_until_event("intake_on");                                       //    its markers:
  intake(12.0);                                                                //    full speed, then off
  chassis.wait_until_event("intake_off");
  intake(0.0);
  chassis.swing_to_heading(deg(100), tread::SwingSide::left);                  // 6
  chassis.move_to_point({0.55, 0.35});                                         // 7
  chassis.turn_to_point({-0.60, 0.40}, {.forwards = false});                   // 8: back towards the goal
  chassis.drive_distance(-0.40);                                               // 9
  chassis.turn_to_heading(deg(180), {.direction = tread::TurnDirection::clockwise});  // 10
  chassis.move_to_pose(kEnd);                                                  // 11
  chassis.wait_until_done();
}

}  // namespace

tread::Pose2 skills_start() { return kStart; }
tread::Pose2 skills_planned_end() { return kEnd; }
const SkillsReport& skills_report() noexcept { return g_report; }

void autonomous() {
  g_report = {};
  TaskChassis& chassis = TaskChassis::instance();
  // Building the chassis, planning a move or a path and starting a motion allocate, in this
  // task; the chassis task's ticks do not. A plan that cannot be made throws
  // tread::InvalidArgument: the routine stops there and the robot stays put.
  try {
    chassis.begin(kStart);
    g_report.planned = true;
    skills(chassis);
  } catch (const std::exception&) {
    g_report.planned = false;
    chassis.cancel();  // the chassis commands 0 V from its next tick
  }
}
