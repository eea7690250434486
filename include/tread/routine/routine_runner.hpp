#pragma once
/**
 * @file
 * RoutineRunner: runs a Routine on a Chassis in one loop (tick the chassis, then advance the
 * routine), firing named commands and events, and keeps a record of what happened; and
 * NamedCommands, the registry of callbacks by name (docs/routines.md, "Routines").
 */
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "tread/chassis/chassis.hpp"
#include "tread/follow/event_markers.hpp"
#include "tread/routine/routine.hpp"

namespace tread {

/**
 * Callbacks by name (PathPlanner's NamedCommands): a routine's command steps and its follows'
 * markers run them. A routine that names a command not registered is refused when its runner is
 * built, never at tick time.
 * @code
 * tread::NamedCommands commands;
 * commands.register_command("intake_on", [] { intake.move_voltage(12000); });
 * @endcode
 */
class NamedCommands {
 public:
  using Command = std::function<void()>;
  /** Registers command under name (replacing an earlier one). @throws InvalidArgument for an empty name or command. */
  NamedCommands& register_command(std::string name, Command command);
  bool has(std::string_view name) const noexcept;
  /** The command registered under name, or nullptr. */
  const Command* find(std::string_view name) const noexcept;
  /** The registered names, sorted. */
  std::vector<std::string> names() const;

 private:
  std::map<std::string, Command, std::less<>> commands_;
};

/** What happened to one step in a run (steps numbered in order, a parallel's branches after it). */
struct StepRecord {
  std::size_t index = 0;   ///< its number in the routine (depth first)
  std::string name;        ///< the contract's step name ("turn_to_heading", "wait_until", ...)
  std::size_t depth = 0;   ///< 0 at the top level, 1 inside a parallel branch, ...
  /** s on the chassis clock when it took effect (a motion: when it started); NaN if it never ran. */
  double started = std::numeric_limits<double>::quiet_NaN();
  /** s when it ended (a motion: when its motion ended; a wait: when it released); NaN if not. */
  double finished = std::numeric_limits<double>::quiet_NaN();
  std::uint32_t motion = 0;  ///< a motion step: the chassis's number of its motion (0 if none started)
  MotionExit exit = MotionExit::none;  ///< a motion step: how its motion ended
};

/** One event fired: a follow's marker or a command. */
struct EventRecord {
  std::size_t event = 0;    ///< index into RoutineRecord::event_names
  std::size_t step = 0;     ///< the step that fired it (the follow or the command)
  double time = 0.0;        ///< s on the chassis clock
  double travel = 0.0;      ///< the current motion's travel then (m, or rad for a turn), 0 with none
  std::uint32_t motion = 0;  ///< the chassis's number of the motion running then, 0 with none
};

/** The record of a run, for tests, plots and `tread sim`. */
struct RoutineRecord {
  std::vector<StepRecord> steps;         ///< one per step (Routine::step_count())
  std::vector<std::string> event_names;  ///< every event the routine can fire, by index
  std::vector<EventRecord> events;       ///< in the order fired
  double started = std::numeric_limits<double>::quiet_NaN();   ///< s, chassis clock
  double finished = std::numeric_limits<double>::quiet_NaN();  ///< s, when it was done
  bool cancelled = false;  ///< a cancel_all step or RoutineRunner::cancel_all ended it
  std::string fault;       ///< empty, or why a motion step could not start (the routine then ended)

  /** The name of an event record's event. */
  const std::string& event_name(const EventRecord& event) const { return event_names.at(event.event); }
  /** How many times the named event fired. */
  std::size_t fired_count(std::string_view name) const noexcept;
};

/**
 * Runs a Routine on a Chassis. In one loop, call tick(chassis, readings, dt) every period: it
 * ticks the chassis, then advances the routine (markers and motion ends first, then the steps
 * until one waits), so a motion step that follows a chained exit starts before the next tick and
 * plans from the measured speed. The first tick starts the run (or call start() before it, for
 * the first motion to be ticked at once). With the chassis ticked elsewhere (a PROS task), call
 * advance(chassis) after each chassis tick instead, under the same lock.
 *
 * Allocation: the constructor and start() allocate (start() plans the first motions); a tick or
 * advance() that starts a motion step allocates that motion (the Chassis's start); ticks that
 * start no motion allocate nothing (the record's storage is sized at construction). tick and
 * advance throw nothing of their own: a motion that cannot start ends the run with
 * RoutineRecord::fault; a command's own exception reaches the caller with the step already done.
 * @code
 * tread::RoutineRunner runner(routine, commands);
 * while (!runner.done()) {                              // every 10 ms
 *   const tread::ChassisRecord& tick = runner.tick(chassis, read_sensors(), 0.01);
 *   set_drive_voltages(tick.left_voltage, tick.right_voltage);
 * }
 * @endcode
 */
class RoutineRunner {
 public:
  /**
   * @throws InvalidArgument when a command step names no registered command ("step 3: command
   *         'intake' is not registered; registered: [...]"), or a wait_until event is fired by no
   *         marker or command of the routine.
   */
  explicit RoutineRunner(Routine routine, NamedCommands commands = {});
  RoutineRunner(const RoutineRunner&) = delete;
  RoutineRunner& operator=(const RoutineRunner&) = delete;

  /** Starts (or restarts) the run now: the record is cleared and the steps run until one waits. */
  void start(Chassis& chassis);
  /** One loop period: starts the run if not started, ticks the chassis, advances the routine. */
  const ChassisRecord& tick(Chassis& chassis, const ChassisReadings& readings, double dt);
  /** Advances the routine after the chassis has ticked (the PROS-task mode); nothing before start(). */
  void advance(Chassis& chassis);
  /** Ends the running motion (Chassis::cancel) and the rest of the routine. */
  void cancel_all(Chassis& chassis) noexcept;

  bool started() const noexcept { return started_; }
  /** Every step has run and the last motion has ended, or the routine was cancelled or faulted. */
  bool done() const noexcept { return done_; }
  /** The named event has fired in this run (false for a name the routine cannot fire). */
  bool fired(std::string_view event) const noexcept;
  const RoutineRecord& record() const noexcept { return record_; }
  const Routine& routine() const noexcept { return routine_; }
  const NamedCommands& commands() const noexcept { return commands_; }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  struct Node {  // one step, numbered depth first
    const Routine::Step* step = nullptr;
    std::size_t sequence = 0;              // the sequence it belongs to
    std::vector<std::size_t> branches;     // parallel: its branches' sequences
    std::size_t schedule = kNone;          // follow with markers: index into schedules_
    std::vector<std::size_t> marker_events;  // the event of each marker
    std::vector<const NamedCommands::Command*> marker_commands;  // each marker's command, or nullptr
    std::size_t event = kNone;             // command or wait_until event: its event
    const NamedCommands::Command* command = nullptr;  // command: its callback
  };
  struct Sequence {  // the top level (0) or one parallel branch
    std::vector<std::size_t> nodes;
    std::size_t parent = kNone;  // the sequence holding its parallel step
  };
  struct SequenceState {
    std::size_t cursor = 0;
    bool finished = false;
  };

  void compile(const Routine& routine, std::size_t parent, std::size_t depth);
  std::size_t event_id(const std::string& name);
  void resolve_waits();
  bool run_sequence(Chassis& chassis, std::size_t sequence);
  bool run_step(Chassis& chassis, std::size_t node);
  void start_motion(Chassis& chassis, std::size_t node);
  void observe_motion(Chassis& chassis);
  void end_motion(MotionExit exit);
  void fire(std::size_t event, std::size_t step, const Chassis& chassis);
  void fire_markers(std::size_t node, MarkerUpdate update, const Chassis& chassis);
  bool owns_motion(std::size_t sequence) const noexcept;
  void abandon(Chassis& chassis, std::size_t sequence) noexcept;
  void finish_run(bool cancelled) noexcept;

  Routine routine_;
  NamedCommands commands_;
  std::vector<Node> nodes_;
  std::vector<Sequence> sequences_;
  std::vector<SequenceState> states_;
  std::vector<EventMarkerSchedule> schedules_;
  std::vector<std::uint32_t> fired_;  // per event: times fired in this run
  RoutineRecord record_;
  bool started_ = false;
  bool done_ = false;
  double now_ = 0.0;
  std::size_t motion_node_ = kNone;  // the step whose motion is running, kNone when none
  std::uint32_t motion_number_ = 0;  // its chassis motion number
};

}  // namespace tread
