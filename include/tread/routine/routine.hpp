#pragma once
/**
 * @file
 * Routine: an autonomous as data, in the step vocabulary of the routine contract (motion steps,
 * wait_until, wait_until_done, wait, command, parallel, cancel_all), built once and run by a
 * RoutineRunner (routine_runner.hpp) in one loop or from a PROS task (blocking_waits.hpp).
 * docs/routines.md, "Routines".
 */
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tread/chassis/chassis.hpp"
#include "tread/follow/event_markers.hpp"

namespace tread {

/** The kind of a routine step (the contract's names; a motion step's own name is Step::name). */
enum class StepKind : std::uint8_t {
  motion,           ///< start a motion once the previous one has ended, then go on at once
  wait_until,       ///< wait for the current motion's distance, time or fraction, or for an event
  wait_until_done,  ///< wait until the current motion has ended
  wait,             ///< wait a time, s
  command,          ///< run a named command once, at once (it fires the event of its name)
  parallel,         ///< run branches together until all, any or the first have ended
  cancel_all,       ///< end the running motion and the rest of the routine
};

/** The contract's name of a step kind ("wait_until", "parallel", ...; "motion" for motions). */
const char* step_kind_name(StepKind kind) noexcept;

/** When a parallel group ends. */
enum class ParallelUntil : std::uint8_t {
  all,    ///< when every branch has ended
  any,    ///< when one branch has (PathPlanner's race group)
  first,  ///< when the first branch has (PathPlanner's deadline group)
};

/**
 * What a wait_until step waits for: exactly one of the fields. distance, time and fraction are
 * about the current motion (MotionProgress: m driven, or rad turned for a turn or swing; s since
 * it started; fraction of its planned duration) and release at once when no motion is running;
 * event waits until the named event (a follow's marker, or a command) has fired in this run.
 * @code
 * routine.wait_until({.distance = 0.3});   // 0.3 m into the current motion
 * routine.wait_until({.event = "intake_on"});
 * @endcode
 */
struct WaitUntil {
  std::optional<double> distance = std::nullopt;  ///< m (rad for turns and swings), finite, >= 0
  std::optional<double> time = std::nullopt;      ///< s since the motion started, finite, >= 0
  std::optional<double> fraction = std::nullopt;  ///< of its planned duration, finite, >= 0
  std::optional<std::string> event = std::nullopt;  ///< an event's name, not empty

  /**
   * @throws InvalidArgument "wait_until needs exactly one of distance, time, fraction, event; got 2",
   *         or naming the field ("wait_until.distance must be finite and >= 0, got -1").
   */
  void validate() const;
};

/**
 * True when a wait on distance, time or fraction is over for this progress: at once when the
 * motion is not running (ended, or none started), else when its travel, time or fraction has
 * reached the value. An event condition is never satisfied here (a RoutineRunner tracks events).
 * noexcept, no allocation; the one check the runner and the blocking waits share.
 */
bool wait_satisfied(const MotionProgress& progress, const WaitUntil& condition) noexcept;

/**
 * Builds the motion of a motion step when it starts, from the chassis as it is then (its pose,
 * its pursuit settings): plan a path from where the robot is, for instance. nullptr or a throw
 * ends the routine with RoutineRecord::fault.
 */
using MotionFactory = std::function<std::unique_ptr<Motion>(const Chassis&)>;

/**
 * A routine: steps run in order, LemLib 0.5's way. A motion step waits for the previous motion
 * to end (a chained exit included) and starts it, and the routine goes on at once, so the steps
 * after it run while it drives; the waits hold the routine; a command runs at once. A parallel
 * group runs branches (sub-routines) together; at most one may hold motion steps. Builder calls
 * validate their input (InvalidArgument naming the step and field) and return the routine, so
 * calls chain.
 * @code
 * tread::Routine routine;
 * routine.drive_distance(0.6, {.min_speed = 0.5, .early_exit_range = 0.03})
 *     .wait_until({.distance = 0.3})
 *     .command("intake_on")                   // 0.3 m into the drive
 *     .turn_to_heading(tread::deg_to_rad(90))  // starts when the drive has chained out
 *     .parallel({tread::Routine().follow(path, trajectory, {}, {{"score", tread::MarkerAnchor::distance, 0.4}}),
 *                tread::Routine().wait(0.2).command("lift_up")})
 *     .wait_until_done();
 * @endcode
 */
class Routine {
 public:
  /** One step (read by RoutineRunner and exporters; build steps with the calls below). */
  struct Step {
    StepKind kind = StepKind::motion;
    /** The contract's step name: "turn_to_heading", "follow", ..., "motion" for a generic motion, or step_kind_name(kind). */
    std::string name;
    MotionFactory motion;               ///< motion: builds the motion when it starts
    std::vector<EventMarker> markers;   ///< motion (a follow): markers on its plan, each fires an event
    std::optional<Trajectory> marker_plan;  ///< the plan the markers are placed on
    WaitUntil condition;                ///< wait_until
    double time = 0.0;                  ///< wait: s
    std::string command;                ///< command: the name
    std::vector<Routine> branches;      ///< parallel
    ParallelUntil until = ParallelUntil::all;  ///< parallel
  };

  Routine() = default;

  /**
   * A prebuilt motion (any Motion: a move_to_pose, a tracker follow ...). It can run once: a
   * second run of the routine ends with a fault; pass it by value or as a factory to rerun.
   * @throws InvalidArgument "motion must not be null".
   */
  Routine& motion(std::unique_ptr<Motion> motion, std::string name = "motion");
  /** A motion held by value: copied for each run. */
  template <std::derived_from<Motion> M>
    requires std::copy_constructible<M>
  Routine& motion(M motion, std::string name = "motion") {
    return motion_factory(
        [m = std::move(motion)](const Chassis&) -> std::unique_ptr<Motion> { return std::make_unique<M>(m); },
        std::move(name));
  }
  /** A motion built when its step starts (from the chassis as it is then). @throws InvalidArgument for an empty factory. */
  Routine& motion_factory(MotionFactory factory, std::string name = "motion");

  /** move_to_point(x, y m, options): planned when it starts, from the measured pose and speed. @throws InvalidArgument as MoveToMotion. */
  Routine& move_to_point(double x, double y, const MoveOptions& options = {});
  /** move_to_pose(x, y m, heading rad, options): planned, or LemLib's boomerang with options.lead. */
  Routine& move_to_pose(double x, double y, double heading, const MoveOptions& options = {});
  /** turn_to_heading(heading rad, options). @throws InvalidArgument as TurnMotion. */
  Routine& turn_to_heading(double heading, const TurnOptions& options = {});
  /** turn_to_point(point m, options). */
  Routine& turn_to_point(Vec2 point, const TurnOptions& options = {});
  /** swing_to_heading(heading rad, side, options). */
  Routine& swing_to_heading(double heading, SwingSide side, const TurnOptions& options = {});
  /** drive_distance(distance m, options). */
  Routine& drive_distance(double distance, const DriveOptions& options = {});
  /**
   * follow(path, trajectory) with the chassis's adaptive pure pursuit; markers on the trajectory
   * fire events (and their commands) once each per run, distance markers on the motion's travel.
   * @throws InvalidArgument as FollowOptions and EventMarkerSchedule ("follow.markers[0].name ...").
   */
  Routine& follow(Path path, Trajectory trajectory, const FollowOptions& options = {},
                  std::vector<EventMarker> markers = {});
  /** follow(trajectory) along path_from_trajectory(trajectory). */
  Routine& follow(Trajectory trajectory, const FollowOptions& options = {}, std::vector<EventMarker> markers = {});
  /** follow with a tracker built beforehand (LTV, Ramsete or pure pursuit). */
  Routine& follow(FollowMotion::Tracker tracker, const FollowOptions& options = {});

  /** wait_until: see WaitUntil. @throws InvalidArgument as WaitUntil::validate. */
  Routine& wait_until(const WaitUntil& condition);
  /** wait_until_done: until the current motion has ended. */
  Routine& wait_until_done();
  /** wait(time s, finite, >= 0). @throws InvalidArgument "wait.time must be finite and >= 0, got -1". */
  Routine& wait(double time);
  /** command(name): runs the named command (RoutineRunner's NamedCommands). @throws InvalidArgument for an empty name. */
  Routine& command(std::string name);
  /**
   * parallel(branches, until). @throws InvalidArgument "parallel.branches must not be empty", or
   * "parallel.branches[0] and parallel.branches[2] both hold motion steps; at most one branch may".
   */
  Routine& parallel(std::vector<Routine> branches, ParallelUntil until = ParallelUntil::all);
  /** cancel_all: ends the running motion and the rest of the routine. */
  Routine& cancel_all();

  /** The steps, in order. */
  const std::vector<Step>& steps() const noexcept { return steps_; }
  /** The number of steps at this level. */
  std::size_t size() const noexcept { return steps_.size(); }
  /** The number of steps with those of every parallel branch (the RoutineRecord's step count). */
  std::size_t step_count() const noexcept;
  /** Some step, here or in a branch, is a motion. */
  bool holds_motions() const noexcept;

 private:
  Routine& add(Step step);
  std::vector<Step> steps_;
};

}  // namespace tread
