#include "tread/routine/routine_runner.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "tread/error.hpp"

namespace tread {
namespace {

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", '" : "'") + names[i] + "'";
  return out + "]";
}

// A wait of `time` s that started at `since` is over at `now` (the chassis clock sums dt, so
// 100 ticks of 0.01 s may read 0.99999999 s).
bool elapsed(double now, double since, double time) noexcept { return now - since + 1e-9 >= time; }

}  // namespace

NamedCommands& NamedCommands::register_command(std::string name, Command command) {
  if (name.empty()) throw_invalid_message("command name must not be empty");
  if (!command) throw_invalid_message("command '" + name + "' must not be empty");
  commands_.insert_or_assign(std::move(name), std::move(command));
  return *this;
}

bool NamedCommands::has(std::string_view name) const noexcept { return commands_.find(name) != commands_.end(); }

const NamedCommands::Command* NamedCommands::find(std::string_view name) const noexcept {
  const auto it = commands_.find(name);
  return it == commands_.end() ? nullptr : &it->second;
}

std::vector<std::string> NamedCommands::names() const {
  std::vector<std::string> out;
  out.reserve(commands_.size());
  for (const auto& entry : commands_) out.push_back(entry.first);
  return out;
}

std::size_t RoutineRecord::fired_count(std::string_view name) const noexcept {
  return static_cast<std::size_t>(
      std::count_if(events.begin(), events.end(), [&](const EventRecord& e) { return event_names[e.event] == name; }));
}

RoutineRunner::RoutineRunner(Routine routine, NamedCommands commands)
    : routine_(std::move(routine)), commands_(std::move(commands)) {
  nodes_.reserve(routine_.step_count());
  record_.steps.reserve(routine_.step_count());
  compile(routine_, kNone, 0);
  resolve_waits();
  states_.resize(sequences_.size());
  fired_.assign(record_.event_names.size(), 0);
  std::size_t capacity = 0;  // each marker and each command fires once per run
  for (const Node& node : nodes_) capacity += node.marker_events.size() + (node.command ? 1 : 0);
  record_.events.reserve(capacity);
}

std::size_t RoutineRunner::event_id(const std::string& name) {
  auto& names = record_.event_names;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  names.push_back(name);
  return names.size() - 1;
}

void RoutineRunner::compile(const Routine& routine, std::size_t parent, std::size_t depth) {
  const std::size_t sequence = sequences_.size();
  sequences_.push_back({.nodes = {}, .parent = parent});
  for (const Routine::Step& step : routine.steps()) {
    const std::size_t index = nodes_.size();
    nodes_.push_back({});
    nodes_[index].step = &step;
    nodes_[index].sequence = sequence;
    sequences_[sequence].nodes.push_back(index);
    record_.steps.push_back({.index = index, .name = step.name, .depth = depth});
    if (step.kind == StepKind::motion && !step.markers.empty()) {
      nodes_[index].schedule = schedules_.size();
      schedules_.emplace_back(step.markers, *step.marker_plan);
      for (const EventMarker& marker : step.markers) {
        nodes_[index].marker_events.push_back(event_id(marker.name));
        nodes_[index].marker_commands.push_back(commands_.find(marker.name));
      }
    } else if (step.kind == StepKind::command) {
      nodes_[index].event = event_id(step.command);
      nodes_[index].command = commands_.find(step.command);
      if (!nodes_[index].command) {
        throw_invalid_message("step " + std::to_string(index) + ": command '" + step.command +
                              "' is not registered; registered: " + quoted_list(commands_.names()));
      }
    } else if (step.kind == StepKind::parallel) {
      for (const Routine& branch : step.branches) {
        const std::size_t child = sequences_.size();
        compile(branch, sequence, depth + 1);
        nodes_[index].branches.push_back(child);
      }
    }
  }
}

void RoutineRunner::resolve_waits() {
  // After compile: a wait may name an event that a later step fires.
  const auto& names = record_.event_names;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Routine::Step& step = *nodes_[i].step;
    if (step.kind != StepKind::wait_until || !step.condition.event) continue;
    const auto it = std::find(names.begin(), names.end(), *step.condition.event);
    if (it == names.end()) {
      throw_invalid_message("step " + std::to_string(i) + ": wait_until.event '" + *step.condition.event +
                            "' is fired by no marker or command of the routine; they fire " + quoted_list(names));
    }
    nodes_[i].event = static_cast<std::size_t>(it - names.begin());
  }
}

void RoutineRunner::start(Chassis& chassis) {
  started_ = true;
  done_ = false;
  motion_node_ = kNone;
  motion_number_ = 0;
  now_ = chassis.last().time;
  std::fill(states_.begin(), states_.end(), SequenceState{});
  std::fill(fired_.begin(), fired_.end(), 0u);
  for (EventMarkerSchedule& schedule : schedules_) schedule.reset();
  for (StepRecord& step : record_.steps) {
    step.started = step.finished = std::numeric_limits<double>::quiet_NaN();
    step.motion = 0;
    step.exit = MotionExit::none;
  }
  record_.events.clear();
  record_.started = now_;
  record_.finished = std::numeric_limits<double>::quiet_NaN();
  record_.cancelled = false;
  record_.fault.clear();
  if (run_sequence(chassis, 0) && !done_) finish_run(false);
}

const ChassisRecord& RoutineRunner::tick(Chassis& chassis, const ChassisReadings& readings, double dt) {
  if (!started_) start(chassis);
  const ChassisRecord& record = chassis.tick(readings, dt);
  advance(chassis);
  return record;
}

void RoutineRunner::advance(Chassis& chassis) {
  if (!started_ || done_) return;
  now_ = chassis.last().time;
  observe_motion(chassis);
  if (run_sequence(chassis, 0) && !done_) finish_run(false);
}

void RoutineRunner::cancel_all(Chassis& chassis) noexcept {
  chassis.cancel();
  now_ = chassis.last().time;
  if (motion_node_ != kNone) end_motion(MotionExit::cancelled);
  started_ = true;
  if (!done_) finish_run(true);
}

bool RoutineRunner::fired(std::string_view event) const noexcept {
  const auto& names = record_.event_names;
  const auto it = std::find(names.begin(), names.end(), event);
  return it != names.end() && fired_[static_cast<std::size_t>(it - names.begin())] > 0;
}

void RoutineRunner::finish_run(bool cancelled) noexcept {
  done_ = true;
  record_.finished = now_;
  record_.cancelled = cancelled;
}

bool RoutineRunner::owns_motion(std::size_t sequence) const noexcept {
  if (motion_node_ == kNone) return false;
  for (std::size_t s = nodes_[motion_node_].sequence; s != kNone; s = sequences_[s].parent) {
    if (s == sequence) return true;
  }
  return false;
}

bool RoutineRunner::run_sequence(Chassis& chassis, std::size_t sequence) {
  const std::vector<std::size_t>& steps = sequences_[sequence].nodes;
  while (states_[sequence].cursor < steps.size()) {
    if (!run_step(chassis, steps[states_[sequence].cursor])) return false;
    if (done_) return true;
    ++states_[sequence].cursor;
  }
  // A sequence that started a motion has ended once that motion has (a deadline's follow).
  return !owns_motion(sequence);
}

bool RoutineRunner::run_step(Chassis& chassis, std::size_t index) {
  const Node& node = nodes_[index];
  const Routine::Step& step = *node.step;
  StepRecord& r = record_.steps[index];
  // A step that has taken effect is not run again (a command whose callback threw included).
  if (step.kind == StepKind::motion ? !std::isnan(r.started) : !std::isnan(r.finished)) return true;
  if (std::isnan(r.started) && step.kind != StepKind::motion) r.started = now_;
  switch (step.kind) {
    case StepKind::motion:
      if (motion_node_ != kNone) return false;  // LemLib: wait for the previous motion to end
      start_motion(chassis, index);
      return true;
    case StepKind::wait_until_done:
      if (motion_node_ != kNone) return false;
      break;
    case StepKind::wait_until: {
      const bool over = step.condition.event ? fired_[node.event] > 0
                                             : motion_node_ == kNone || wait_satisfied(chassis.progress(), step.condition);
      if (!over) return false;
      break;
    }
    case StepKind::wait:
      if (!elapsed(now_, r.started, step.time)) return false;
      break;
    case StepKind::command:
      r.finished = now_;
      fire(node.event, index, chassis);
      (*node.command)();
      return true;
    case StepKind::parallel: {
      bool all = true;
      bool any = false;
      for (std::size_t branch : node.branches) {
        if (!states_[branch].finished) states_[branch].finished = run_sequence(chassis, branch);
        if (done_) return true;
        all = all && states_[branch].finished;
        any = any || states_[branch].finished;
      }
      const bool over = step.until == ParallelUntil::all   ? all
                        : step.until == ParallelUntil::any ? any
                                                           : states_[node.branches.front()].finished;
      if (!over) return false;
      for (std::size_t branch : node.branches) {
        if (!states_[branch].finished) abandon(chassis, branch);
      }
      break;
    }
    case StepKind::cancel_all:
      r.finished = now_;
      cancel_all(chassis);
      return true;
  }
  r.finished = now_;
  return true;
}

void RoutineRunner::start_motion(Chassis& chassis, std::size_t index) {
  const Routine::Step& step = *nodes_[index].step;
  StepRecord& r = record_.steps[index];
  r.started = now_;
  std::unique_ptr<Motion> motion;
  try {
    motion = step.motion(chassis);
  } catch (const std::exception& e) {
    record_.fault = "step " + std::to_string(index) + " (" + step.name + "): " + e.what();
  }
  if (!motion && record_.fault.empty()) {
    record_.fault = "step " + std::to_string(index) + " (" + step.name +
                    "): no motion to start (a prebuilt std::unique_ptr motion runs once; "
                    "give it by value or as a factory to run the routine again)";
  }
  if (!motion) {
    r.finished = now_;
    r.exit = MotionExit::fault;
    chassis.cancel();
    finish_run(false);
    return;
  }
  chassis.start(std::move(motion));
  r.motion = chassis.motion_count();
  motion_node_ = index;
  motion_number_ = r.motion;
  if (!chassis.is_in_motion()) end_motion(chassis.last_exit());  // no plan could be made: fault at once
}

void RoutineRunner::observe_motion(Chassis& chassis) {
  if (motion_node_ == kNone) return;
  const MotionProgress p = chassis.progress();
  const bool same = p.motion == motion_number_;
  const std::size_t schedule = nodes_[motion_node_].schedule;
  if (same && schedule != kNone) fire_markers(motion_node_, schedules_[schedule].update(p.travel, p.time), chassis);
  if (same && p.running) return;
  const MotionExit exit = same ? chassis.last_exit() : MotionExit::cancelled;
  // A follow that ended (not cut off) fires the markers it did not reach, its end markers included.
  if (schedule != kNone && exit != MotionExit::cancelled && exit != MotionExit::fault) {
    fire_markers(motion_node_, schedules_[schedule].finish(), chassis);
  }
  end_motion(exit);
}

void RoutineRunner::end_motion(MotionExit exit) {
  StepRecord& r = record_.steps[motion_node_];
  r.finished = now_;
  r.exit = exit;
  motion_node_ = kNone;
}

void RoutineRunner::abandon(Chassis& chassis, std::size_t sequence) noexcept {
  // A branch cut off by its group (any, first) stops: the motion it started is cancelled.
  if (!owns_motion(sequence)) return;
  chassis.cancel();
  end_motion(MotionExit::cancelled);
}

void RoutineRunner::fire(std::size_t event, std::size_t step, const Chassis& chassis) {
  ++fired_[event];
  const bool moving = motion_node_ != kNone;
  record_.events.push_back({.event = event,
                            .step = step,
                            .time = now_,
                            .travel = moving ? chassis.progress().travel : 0.0,
                            .motion = moving ? motion_number_ : 0});
}

void RoutineRunner::fire_markers(std::size_t index, MarkerUpdate update, const Chassis& chassis) {
  const Node& node = nodes_[index];
  for (std::size_t marker : update.fired) {
    fire(node.marker_events[marker], index, chassis);
    if (node.marker_commands[marker]) (*node.marker_commands[marker])();
  }
}

}  // namespace tread
