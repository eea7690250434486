// The routine layer (tread/routine/*.hpp): the Routine builder with the Chassis's keyword options,
// the RoutineRunner and its record, and run_routine on the simulator. No logic of its own: each
// call converts its arguments and calls the C++.
#include <nanobind/nanobind.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/string_view.h>
#include <nanobind/stl/vector.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "motion_options.hpp"
#include "tread/error.hpp"
#include "tread/routine/routine.hpp"
#include "tread/routine/routine_runner.hpp"
#include "tread/routine/run_routine.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

constexpr auto kSelf = nb::rv_policy::reference;  // builder calls return the same Routine object

ParallelUntil until_from(nb::handle value) {
  return enum_from<ParallelUntil>(
      value, "until", {{"all", ParallelUntil::all}, {"any", ParallelUntil::any}, {"first", ParallelUntil::first}});
}

// A dict of callables or a tread.NamedCommands (anything with items()), as C++ callbacks that
// call the Python objects.
NamedCommands commands_from(nb::handle commands) {
  NamedCommands out;
  if (commands.is_none()) return out;
  if (!nb::hasattr(commands, "items")) {
    throw_type("commands", "a tread.NamedCommands or a dict of name -> callable", commands);
  }
  for (nb::handle item : commands.attr("items")()) {
    const nb::handle name = item[0];
    nb::object command = nb::borrow<nb::object>(item[1]);
    if (!nb::isinstance<nb::str>(name)) throw_type("commands name", "a str", name);
    if (!PyCallable_Check(command.ptr())) throw_type("commands['" + nb::cast<std::string>(name) + "']", "callable", command);
    out.register_command(nb::cast<std::string>(name), [command] { command(); });
  }
  return out;
}

std::vector<Routine> branches_from(nb::handle branches) {
  if (!is_sequence(branches)) throw_type("branches", "a list of tread.Routine", branches);
  std::vector<Routine> out;
  for (nb::handle branch : branches) {
    if (!nb::isinstance<Routine>(branch)) throw_type("branches[i]", "a tread.Routine", branch);
    out.push_back(nb::cast<const Routine&>(branch));
  }
  return out;
}

void bind_records(nb::module_& m) {
  nb::enum_<TravelUnit>(m, "TravelUnit", "What a motion's travel measures.")
      .value("meters", TravelUnit::meters, "distance driven along it")
      .value("radians", TravelUnit::radians, "heading turned (turns and swings)");
  nb::class_<MotionProgress>(m, "MotionProgress", "How far the running (or last) motion has got.")
      .def_ro("motion", &MotionProgress::motion, "its number (Chassis.motion_count), 0 before any")
      .def_ro("running", &MotionProgress::running)
      .def_ro("time", &MotionProgress::time, "s since it started")
      .def_ro("travel", &MotionProgress::travel, "m driven along it, or rad turned (unit)")
      .def_ro("unit", &MotionProgress::unit)
      .def_ro("fraction", &MotionProgress::fraction, "time / its planned duration");
  nb::enum_<StepKind>(m, "StepKind", "The kind of a routine step.")
      .value("motion", StepKind::motion)
      .value("wait_until", StepKind::wait_until)
      .value("wait_until_done", StepKind::wait_until_done)
      .value("wait", StepKind::wait)
      .value("command", StepKind::command)
      .value("parallel", StepKind::parallel)
      .value("cancel_all", StepKind::cancel_all);
  nb::enum_<ParallelUntil>(m, "ParallelUntil", "When a parallel group ends.")
      .value("all", ParallelUntil::all, "when every branch has ended")
      .value("any", ParallelUntil::any, "when one branch has (a race)")
      .value("first", ParallelUntil::first, "when the first branch has (a deadline)");
  nb::class_<StepRecord>(m, "StepRecord", "What happened to one step in a run (times s on the chassis clock).")
      .def_ro("index", &StepRecord::index, "its number in the routine, depth first")
      .def_ro("name", &StepRecord::name, "the contract's step name")
      .def_ro("depth", &StepRecord::depth, "0 at the top level, 1 in a parallel branch, ...")
      .def_ro("started", &StepRecord::started, "when it took effect (NaN: never)")
      .def_ro("finished", &StepRecord::finished, "when it ended (a motion: its motion; NaN: not)")
      .def_ro("motion", &StepRecord::motion, "a motion step's chassis motion number")
      .def_ro("exit", &StepRecord::exit, "a motion step's MotionExit")
      .def("__repr__", [](const StepRecord& r) {
        return "StepRecord(" + std::to_string(r.index) + ", '" + r.name + "', started=" + format_number(r.started) +
               ", finished=" + format_number(r.finished) + ")";
      });
  nb::class_<EventRecord>(m, "EventRecord", "One event fired (a marker or a command).")
      .def_ro("event", &EventRecord::event, "index into RoutineRecord.event_names")
      .def_ro("step", &EventRecord::step, "the step that fired it")
      .def_ro("time", &EventRecord::time, "s on the chassis clock")
      .def_ro("travel", &EventRecord::travel, "the current motion's travel then (m or rad), 0 with none")
      .def_ro("motion", &EventRecord::motion, "the chassis motion running then, 0 with none");
  nb::class_<RoutineRecord>(m, "RoutineRecord", "The record of a routine's run.")
      .def_ro("steps", &RoutineRecord::steps, "a StepRecord per step, depth first")
      .def_ro("events", &RoutineRecord::events, "EventRecords in the order fired")
      .def_ro("event_names", &RoutineRecord::event_names)
      .def_ro("started", &RoutineRecord::started)
      .def_ro("finished", &RoutineRecord::finished, "s when it was done (NaN: not)")
      .def_ro("cancelled", &RoutineRecord::cancelled)
      .def_ro("fault", &RoutineRecord::fault, "'' or why a motion step could not start")
      .def("event_name", &RoutineRecord::event_name, "event"_a, "The name of an EventRecord's event.")
      .def("fired_count", &RoutineRecord::fired_count, "name"_a, "How many times the named event fired.");
}

void bind_builder_motions(nb::class_<Routine>& r) {
  r.def("move_to_point",
        [](Routine& self, double x, double y, bool forwards, double max_speed, double min_speed,
           double early_exit_range, double settle_error, double settle_heading_error, double settle_time,
           double stop_speed, double stop_time, std::optional<double> timeout) -> Routine& {
          return self.move_to_point(x, y, move_options(forwards, std::nullopt, max_speed, min_speed, early_exit_range,
                                                       settle_error, settle_heading_error, settle_time, stop_speed,
                                                       stop_time, timeout));
        },
        "x"_a, "y"_a, nb::kw_only(), TREAD_MOVE_ARGS, kSelf,
        "A move_to_point step (m), planned when it starts; options as Chassis.move_to_point.")
      .def("move_to_pose",
           [](Routine& self, double x, double y, double heading, bool forwards, std::optional<double> lead,
              double max_speed, double min_speed, double early_exit_range, double settle_error,
              double settle_heading_error, double settle_time, double stop_speed, double stop_time,
              std::optional<double> timeout) -> Routine& {
             return self.move_to_pose(x, y, heading,
                                      move_options(forwards, lead, max_speed, min_speed, early_exit_range, settle_error,
                                                   settle_heading_error, settle_time, stop_speed, stop_time, timeout));
           },
           "x"_a, "y"_a, "heading"_a, nb::kw_only(), "forwards"_a = kMove.forwards, "lead"_a = nb::none(),
           "max_speed"_a = kMove.max_speed, "min_speed"_a = kMove.min_speed,
           "early_exit_range"_a = kMove.early_exit_range, "settle_error"_a = kMove.settle_error,
           "settle_heading_error"_a = kMove.settle_heading_error, "settle_time"_a = kMove.settle_time,
           "stop_speed"_a = kMove.stop_speed, "stop_time"_a = kMove.stop_time, "timeout"_a = nb::none(), kSelf,
           "A move_to_pose step (m, m, rad): planned, or LemLib's boomerang with lead; options as\n"
           "Chassis.move_to_pose.")
      .def("turn_to_heading",
        [](Routine& self, double heading, nb::handle direction, double max_speed, double min_speed,
           double early_exit_range, bool forwards, double settle_error, double settle_time, double stop_speed,
           double stop_time, std::optional<double> timeout) -> Routine& {
          return self.turn_to_heading(heading, turn_options(direction, max_speed, min_speed, early_exit_range, forwards,
                                                            settle_error, settle_time, stop_speed, stop_time, timeout));
        },
        "heading"_a, TREAD_TURN_ARGS, kSelf, "A turn_to_heading step (rad); options as Chassis.turn_to_heading.")
      .def("turn_to_point",
           [](Routine& self, nb::handle point, nb::handle direction, double max_speed, double min_speed,
              double early_exit_range, bool forwards, double settle_error, double settle_time, double stop_speed,
              double stop_time, std::optional<double> timeout) -> Routine& {
             return self.turn_to_point(point_from(point),
                                       turn_options(direction, max_speed, min_speed, early_exit_range, forwards,
                                                    settle_error, settle_time, stop_speed, stop_time, timeout));
           },
           "point"_a, TREAD_TURN_ARGS, kSelf, "A turn_to_point step ((x, y) m); options as Chassis.turn_to_point.")
      .def("swing_to_heading",
           [](Routine& self, double heading, nb::handle side, nb::handle direction, double max_speed,
              double min_speed, double early_exit_range, bool forwards, double settle_error, double settle_time,
              double stop_speed, double stop_time, std::optional<double> timeout) -> Routine& {
             return self.swing_to_heading(heading, side_from(side),
                                          turn_options(direction, max_speed, min_speed, early_exit_range, forwards,
                                                       settle_error, settle_time, stop_speed, stop_time, timeout));
           },
           "heading"_a, "side"_a, TREAD_TURN_ARGS, kSelf,
           "A swing_to_heading step (rad, side 'left' or 'right' held); options as Chassis.swing_to_heading.")
      .def("drive_distance",
           [](Routine& self, double distance, double max_speed, double min_speed, double early_exit_range,
              std::optional<double> heading, double settle_error, double settle_time, double stop_speed,
              double stop_time, std::optional<double> timeout) -> Routine& {
             return self.drive_distance(distance, DriveOptions{max_speed, min_speed, early_exit_range, heading,
                                                               settle_error, settle_time, stop_speed, stop_time,
                                                               timeout});
           },
           "distance"_a, "max_speed"_a = kDrive.max_speed, "min_speed"_a = kDrive.min_speed,
           "early_exit_range"_a = kDrive.early_exit_range, "heading"_a = nb::none(),
           "settle_error"_a = kDrive.settle_error, "settle_time"_a = kDrive.settle_time,
           "stop_speed"_a = kDrive.stop_speed, "stop_time"_a = kDrive.stop_time, "timeout"_a = nb::none(), kSelf,
           "A drive_distance step (m, negative backwards); options as Chassis.drive_distance.")
      .def("follow",
           [](Routine& self, nb::handle plan, std::optional<Path> path, std::optional<double> timeout,
              double early_exit_range, std::vector<EventMarker> markers) -> Routine& {
             const FollowOptions options{timeout, early_exit_range};
             if (nb::isinstance<Trajectory>(plan)) {
               const Trajectory& trajectory = nb::cast<const Trajectory&>(plan);
               if (path) return self.follow(*path, trajectory, options, std::move(markers));
               return self.follow(trajectory, options, std::move(markers));
             }
             if (!markers.empty()) throw_invalid_message("follow.markers need a tread.Trajectory plan");
             if (nb::isinstance<ReferenceTracker>(plan)) {
               return self.follow(FollowMotion::Tracker(nb::cast<const ReferenceTracker&>(plan)), options);
             }
             if (nb::isinstance<PursuitTracker>(plan)) {
               return self.follow(FollowMotion::Tracker(nb::cast<const PursuitTracker&>(plan)), options);
             }
             throw_type("plan", "a tread.Trajectory, tread.ReferenceTracker or tread.PursuitTracker", plan);
           },
           "plan"_a, "path"_a = nb::none(), "timeout"_a = nb::none(), "early_exit_range"_a = 0.0,
           "markers"_a = std::vector<EventMarker>{}, kSelf,
           "A follow step: a Trajectory (along path) with the chassis's adaptive pure pursuit, or a tracker;\n"
           "markers (EventMarkers on the trajectory) fire events and their commands once each per run.");
}

void bind_builder_steps(nb::class_<Routine>& r) {
  r.def("wait_until",
        [](Routine& self, std::optional<double> distance, std::optional<double> time, std::optional<double> fraction,
           std::optional<std::string> event) -> Routine& {
          return self.wait_until({distance, time, fraction, std::move(event)});
        },
        nb::kw_only(), "distance"_a = nb::none(), "time"_a = nb::none(), "fraction"_a = nb::none(),
        "event"_a = nb::none(), kSelf,
        "Wait for exactly one of: distance m driven (rad turned for a turn) into the current motion, time s\n"
        "since it started, fraction of its plan (these release at once when no motion runs), or an event.")
      .def("wait_until_done", &Routine::wait_until_done, kSelf, "Wait until the current motion has ended.")
      .def("wait", &Routine::wait, "time"_a, kSelf, "Wait time s.")
      .def("command", &Routine::command, "name"_a, kSelf, "Run the named command once, at once (fires its event).")
      .def("parallel",
           [](Routine& self, nb::handle branches, nb::handle until) -> Routine& {
             return self.parallel(branches_from(branches), until_from(until));
           },
           "branches"_a, "until"_a = "all", kSelf,
           "Run branches (Routines) together until 'all', 'any' or the 'first' has ended; at most one\n"
           "branch may hold motions. A cut branch's motion is cancelled.")
      .def("cancel_all", &Routine::cancel_all, kSelf, "End the running motion and the rest of the routine.")
      .def("__len__", &Routine::size)
      .def_prop_ro("step_count", &Routine::step_count, "steps with those of every parallel branch")
      .def_prop_ro("holds_motions", &Routine::holds_motions)
      .def_prop_ro("step_names", [](const Routine& self) {
        std::vector<std::string> names;
        for (const Routine::Step& step : self.steps()) names.push_back(step.name);
        return names;
      }, "the steps' contract names, in order (a parallel's branches not included)");
}

void bind_runner(nb::module_& m) {
  nb::class_<RoutineRunner>(
      m, "RoutineRunner",
      "Runs a Routine on a Chassis: tick(chassis, ...) each period ticks the chassis, then advances the\n"
      "routine; commands (a tread.NamedCommands or a dict name -> callable) run from the tick.\n\n"
      ">>> runner = tread.RoutineRunner(routine, {'intake_on': intake_on})\n"
      ">>> while not runner.done:\n"
      "...     tick = runner.tick_from_sensors(chassis, sensors, 0.01)")
      .def("__init__",
           [](RoutineRunner* self, const Routine& routine, nb::handle commands) {
             new (self) RoutineRunner(routine, commands_from(commands));
           },
           "routine"_a, "commands"_a = nb::none(),
           "ValueError for a command step with no command, or a wait on an event nothing fires.")
      .def("start", &RoutineRunner::start, "chassis"_a, "Start (or restart) the run now.")
      .def("tick",
           [](RoutineRunner& self, Chassis& chassis, double left_distance, double right_distance, double dt,
              std::optional<double> heading, std::optional<double> left_velocity,
              std::optional<double> right_velocity) {
             return self.tick(chassis, readings(left_distance, right_distance, heading, left_velocity, right_velocity),
                              dt);
           },
           "chassis"_a, "left_distance"_a, "right_distance"_a, "dt"_a, "heading"_a = nb::none(),
           "left_velocity"_a = nb::none(), "right_velocity"_a = nb::none(),
           "One period: the chassis's tick (readings as Chassis.tick), then the routine -> ChassisRecord.")
      .def("tick_from_sensors",
           [](RoutineRunner& self, Chassis& chassis, const SensorReadings& s, double dt) {
             return self.tick(chassis,
                              readings(s.left_distance, s.right_distance, s.heading, s.left_velocity, s.right_velocity),
                              dt);
           },
           "chassis"_a, "sensors"_a, "dt"_a, "tick() from a DrivetrainSim step's SensorReadings.")
      .def("advance", &RoutineRunner::advance, "chassis"_a, "Advance the routine after the chassis ticked elsewhere.")
      .def("cancel_all", &RoutineRunner::cancel_all, "chassis"_a, "End the running motion and the routine.")
      .def_prop_ro("started", &RoutineRunner::started)
      .def_prop_ro("done", &RoutineRunner::done, "every step has run and the last motion ended (or cancelled, faulted)")
      .def("fired", &RoutineRunner::fired, "event"_a, "Whether the named event has fired in this run.")
      .def_prop_ro("record", &RoutineRunner::record, nb::rv_policy::copy, "the RoutineRecord so far (a copy)");

  m.def("run_routine",
        [](Chassis& chassis, nb::handle routine, DrivetrainSim& sim, double dt, double timeout, nb::handle commands) {
          std::unique_ptr<RoutineRunner> owned;
          RoutineRunner* runner = nullptr;
          if (nb::isinstance<RoutineRunner>(routine)) {
            if (!commands.is_none()) throw_invalid_message("commands go to the RoutineRunner, not run_routine");
            runner = &nb::cast<RoutineRunner&>(routine);
          } else if (nb::isinstance<Routine>(routine)) {
            owned = std::make_unique<RoutineRunner>(nb::cast<const Routine&>(routine), commands_from(commands));
            runner = owned.get();
          } else {
            throw_type("routine", "a tread.Routine or tread.RoutineRunner", routine);
          }
          run_routine(*runner, chassis, sim, dt, timeout);
          return runner->record();
        },
        "chassis"_a, "routine"_a, "sim"_a, "dt"_a = 0.01, "timeout"_a = 30.0, "commands"_a = nb::none(),
        "Run a Routine (with commands) or a RoutineRunner on chassis driving the DrivetrainSim, dt s a tick,\n"
        "until it is done or timeout s of simulated time; returns the RoutineRecord (finished is NaN\n"
        "when the timeout came first).");
}

}  // namespace

void bind_routine(nb::module_& m) {
  bind_records(m);
  auto routine = nb::class_<Routine>(
      m, "Routine",
      "An autonomous as data, in the routine contract's steps. Motion steps wait for the previous\n"
      "motion to end and start theirs, and the routine goes on at once (LemLib 0.5); waits hold it.\n"
      "Each call returns the routine, so calls chain.\n\n"
      ">>> routine = (tread.Routine().drive_distance(0.6, min_speed=0.5, early_exit_range=0.03)\n"
      "...            .wait_until(distance=0.3).command('intake_on').turn_to_heading(1.57))");
  routine.def(nb::init<>());
  bind_builder_motions(routine);
  bind_builder_steps(routine);
  bind_runner(m);
}

}  // namespace tread::bindings
