#include "tread/routine/routine.hpp"

#include <string>
#include <utility>

#include "tread/error.hpp"
#include "tread/pursuit/trajectory_path.hpp"

namespace tread {
namespace {

// Rethrows a motion's or a schedule's own message with the step's name in front ("follow.").
template <class Build>
auto prefixed(const std::string& prefix, Build build) {
  try {
    return build();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(prefix + e.what());
  }
}

template <class M>
MotionFactory copy_factory(M motion) {
  return [m = std::move(motion)](const Chassis&) -> std::unique_ptr<Motion> { return std::make_unique<M>(m); };
}

}  // namespace

const char* step_kind_name(StepKind kind) noexcept {
  switch (kind) {
    case StepKind::motion: return "motion";
    case StepKind::wait_until: return "wait_until";
    case StepKind::wait_until_done: return "wait_until_done";
    case StepKind::wait: return "wait";
    case StepKind::command: return "command";
    case StepKind::parallel: return "parallel";
    case StepKind::cancel_all: return "cancel_all";
  }
  return "unknown";
}

void WaitUntil::validate() const {
  const int given = int(distance.has_value()) + int(time.has_value()) + int(fraction.has_value()) +
                    int(event.has_value());
  if (given != 1) {
    throw_invalid_message("wait_until needs exactly one of distance, time, fraction, event; got " +
                          std::to_string(given));
  }
  if (distance) require_non_negative("wait_until.distance", *distance);
  if (time) require_non_negative("wait_until.time", *time);
  if (fraction) require_non_negative("wait_until.fraction", *fraction);
  if (event && event->empty()) throw_invalid_message("wait_until.event must not be empty");
}

bool wait_satisfied(const MotionProgress& progress, const WaitUntil& condition) noexcept {
  if (condition.event) return false;
  if (!progress.running) return true;  // nothing to wait on: LemLib's waitUntil returns too
  if (condition.distance) return progress.travel >= *condition.distance;
  if (condition.time) return progress.time >= *condition.time;
  if (condition.fraction) return progress.fraction >= *condition.fraction;
  return true;
}

Routine& Routine::add(Step step) {
  steps_.push_back(std::move(step));
  return *this;
}

Routine& Routine::motion(std::unique_ptr<Motion> motion, std::string name) {
  if (!motion) throw_invalid_message("motion must not be null");
  // A unique_ptr moves out on the first run; the factory must stay copyable, so it holds it shared.
  auto held = std::make_shared<std::unique_ptr<Motion>>(std::move(motion));
  return motion_factory([held](const Chassis&) { return std::move(*held); }, std::move(name));
}

Routine& Routine::motion_factory(MotionFactory factory, std::string name) {
  if (!factory) throw_invalid_message("motion factory must not be empty");
  if (name.empty()) throw_invalid_message("motion name must not be empty");
  Step step;
  step.kind = StepKind::motion;
  step.name = std::move(name);
  step.motion = std::move(factory);
  return add(std::move(step));
}

Routine& Routine::move_to_point(double x, double y, const MoveOptions& options) {
  return motion_factory(copy_factory(prefixed("move_to_point.", [&] { return tread::move_to_point({x, y}, options); })),
                        "move_to_point");
}

Routine& Routine::move_to_pose(double x, double y, double heading, const MoveOptions& options) {
  return motion_factory(
      copy_factory(prefixed("move_to_pose.", [&] { return tread::move_to_pose({x, y, heading}, options); })),
      "move_to_pose");
}

Routine& Routine::turn_to_heading(double heading, const TurnOptions& options) {
  return motion_factory(copy_factory(prefixed("turn_to_heading.", [&] { return tread::turn_to_heading(heading, options); })),
                        "turn_to_heading");
}

Routine& Routine::turn_to_point(Vec2 point, const TurnOptions& options) {
  return motion_factory(copy_factory(prefixed("turn_to_point.", [&] { return tread::turn_to_point(point, options); })),
                        "turn_to_point");
}

Routine& Routine::swing_to_heading(double heading, SwingSide side, const TurnOptions& options) {
  return motion_factory(
      copy_factory(prefixed("swing_to_heading.", [&] { return tread::swing_to_heading(heading, side, options); })),
      "swing_to_heading");
}

Routine& Routine::drive_distance(double distance, const DriveOptions& options) {
  return motion_factory(copy_factory(prefixed("drive_distance.", [&] { return tread::drive_distance(distance, options); })),
                        "drive_distance");
}

Routine& Routine::follow(Path path, Trajectory trajectory, const FollowOptions& options,
                         std::vector<EventMarker> markers) {
  prefixed("follow.", [&] {
    options.validate();
    if (!markers.empty()) (void)EventMarkerSchedule(markers, trajectory);
    return 0;
  });
  Step step;
  step.kind = StepKind::motion;
  step.name = "follow";
  if (!markers.empty()) {
    step.markers = std::move(markers);
    step.marker_plan = trajectory;
  }
  // The pursuit's settings are the chassis's (config.drive.pursuit), known when the step starts.
  step.motion = [path = std::move(path), trajectory = std::move(trajectory), options](const Chassis& chassis) {
    return std::unique_ptr<Motion>(
        std::make_unique<FollowMotion>(tread::follow(path, trajectory, chassis.pursuit_config(), options)));
  };
  return add(std::move(step));
}

Routine& Routine::follow(Trajectory trajectory, const FollowOptions& options, std::vector<EventMarker> markers) {
  Path path = path_from_trajectory(trajectory);
  return follow(std::move(path), std::move(trajectory), options, std::move(markers));
}

Routine& Routine::follow(FollowMotion::Tracker tracker, const FollowOptions& options) {
  return motion_factory(copy_factory(prefixed("follow.", [&] { return tread::follow(std::move(tracker), options); })),
                        "follow");
}

Routine& Routine::wait_until(const WaitUntil& condition) {
  condition.validate();
  Step step;
  step.kind = StepKind::wait_until;
  step.name = "wait_until";
  step.condition = condition;
  return add(std::move(step));
}

Routine& Routine::wait_until_done() {
  Step step;
  step.kind = StepKind::wait_until_done;
  step.name = "wait_until_done";
  return add(std::move(step));
}

Routine& Routine::wait(double time) {
  require_non_negative("wait.time", time);
  Step step;
  step.kind = StepKind::wait;
  step.name = "wait";
  step.time = time;
  return add(std::move(step));
}

Routine& Routine::command(std::string name) {
  if (name.empty()) throw_invalid_message("command.name must not be empty");
  Step step;
  step.kind = StepKind::command;
  step.name = "command";
  step.command = std::move(name);
  return add(std::move(step));
}

Routine& Routine::parallel(std::vector<Routine> branches, ParallelUntil until) {
  if (branches.empty()) throw_invalid_message("parallel.branches must not be empty");
  std::size_t with_motions = branches.size();
  for (std::size_t i = 0; i < branches.size(); ++i) {
    if (!branches[i].holds_motions()) continue;
    if (with_motions != branches.size()) {
      throw_invalid_message("parallel.branches[" + std::to_string(with_motions) + "] and parallel.branches[" +
                            std::to_string(i) + "] both hold motion steps; at most one branch may");
    }
    with_motions = i;
  }
  Step step;
  step.kind = StepKind::parallel;
  step.name = "parallel";
  step.branches = std::move(branches);
  step.until = until;
  return add(std::move(step));
}

Routine& Routine::cancel_all() {
  Step step;
  step.kind = StepKind::cancel_all;
  step.name = "cancel_all";
  return add(std::move(step));
}

std::size_t Routine::step_count() const noexcept {
  std::size_t n = steps_.size();
  for (const Step& step : steps_) {
    for (const Routine& branch : step.branches) n += branch.step_count();
  }
  return n;
}

bool Routine::holds_motions() const noexcept {
  for (const Step& step : steps_) {
    if (step.kind == StepKind::motion) return true;
    for (const Routine& branch : step.branches) {
      if (branch.holds_motions()) return true;
    }
  }
  return false;
}

}  // namespace tread
