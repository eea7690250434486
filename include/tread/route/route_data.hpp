#pragma once
/**
 * @file
 * A route as constant data, the way `tread export ROUTE --cpp FILE.hpp` writes it, and the
 * functions that turn it into tread Paths, Constraints, Trajectories and marker schedules on the
 * robot, with no file I/O. Every number is in SI units (meters, radians, seconds): the exporter
 * has converted the route file's declared units. Header-only: a generated header includes it.
 *
 * @code
 * #include "my_route.hpp"   // written by: tread export my_route.json --cpp my_route.hpp
 * const tread::route::PathData& sweep = my_route::kRoute.path("sweep");
 * tread::Path path = tread::route::build_path(sweep);
 * tread::Trajectory trajectory = tread::route::plan(sweep, path);
 * tread::EventMarkerSchedule markers = tread::route::marker_schedule(sweep, trajectory);
 * tread::Routine routine = tread::route::build_routine(my_route::kRoute);  // its routine section
 * @endcode
 */
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tread/error.hpp"
#include "tread/follow/event_markers.hpp"
#include "tread/path/params.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/constraints.hpp"
#include "tread/motion/move_to.hpp"
#include "tread/routine/routine.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread::route {

/** The builder a path's points go to (the route file's "builder"). */
enum class Builder { kQuintic, kBezier, kSmoothed };

/** A quintic waypoint as the builder takes it: m, m, heading of travel in rad. */
struct PoseData {
  double x = 0.0, y = 0.0, heading = 0.0;
};

/** A point (Bezier control point or smoothed polyline vertex), m. */
struct PointData {
  double x = 0.0, y = 0.0;
};

/** A velocity zone: arc lengths start..end (m) at most max_velocity (m/s). */
struct ZoneData {
  double start = 0.0, end = 0.0, max_velocity = 0.0;
};

/** An event marker: name, anchor, value (m or s, see MarkerAnchor). */
struct MarkerData {
  std::string_view name;
  MarkerAnchor anchor = MarkerAnchor::distance;
  double value = 0.0;
};

/** The trajectory constraints of one path, SI (tread::Constraints' fields, zones as a span). */
struct ConstraintsData {
  double max_velocity = 0.0;
  double max_acceleration = 0.0;
  std::optional<double> max_deceleration = std::nullopt;
  double max_centripetal_acceleration = Constraints::kNoLimit;
  double max_angular_velocity = Constraints::kNoLimit;
  double track_width = 0.0;
  double max_wheel_speed = Constraints::kNoLimit;
  double max_wheel_acceleration = Constraints::kNoLimit;
  double max_jerk = Constraints::kNoLimit;
  double start_velocity = 0.0;
  double end_velocity = 0.0;
  std::span<const ZoneData> velocity_zones = {};
};

/** One path of a route: its builder's input, its constraints and its markers. */
struct PathData {
  std::string_view name;
  Builder builder = Builder::kQuintic;
  bool reversed = false;
  std::span<const PoseData> waypoints = {};     ///< quintic
  std::span<const PointData> points = {};       ///< bezier control points, smoothed polyline
  std::span<const double> tangent_scales = {};  ///< quintic, one per waypoint or empty
  std::span<const double> tangent_lengths = {}; ///< quintic with interior kWpilib, m, or empty
  QuinticInterior interior = QuinticInterior::kC2;
  std::optional<double> spacing = std::nullopt;    ///< m; unset: the builder's default
  std::optional<double> tolerance = std::nullopt;  ///< m; unset: the builder's default
  std::optional<double> weight_data = std::nullopt;         ///< smoothed
  std::optional<double> weight_smooth = std::nullopt;       ///< smoothed
  std::optional<std::size_t> max_iterations = std::nullopt; ///< smoothed
  ConstraintsData constraints = {};
  std::span<const MarkerData> markers = {};
  /** The duration of the exporter's own plan of this path, s (a check that the robot plans the same). */
  double planned_duration = 0.0;
};

/** The route's robot figures, SI (from its robot section, or the default robot). */
struct RobotData {
  double track_width = 0.0;         ///< m
  double wheel_radius = 0.0;        ///< m
  double gear_ratio = 1.0;          ///< motor revolutions per wheel revolution
  int motors_per_side = 1;
  double mass = 0.0;                ///< kg
  double moment_of_inertia = 0.0;   ///< kg m²
  double battery_voltage = 12.0;    ///< V
  double max_wheel_speed = 0.0;     ///< m/s, fastest steady wheel speed on a full battery
  double wheel_kp = 0.0, wheel_ki = 0.0, wheel_kd = 0.0;  ///< wheel velocity PID, V per m/s ...
};

/** The step of a routine (the routine contract's names; docs/formats.md, "Routines"). */
enum class StepKind {
  kMoveToPoint, kMoveToPose, kTurnToHeading, kTurnToPoint, kSwingToHeading, kDriveDistance, kFollow,
  kWaitUntil, kWaitUntilDone, kWait, kCommand, kParallel, kCancelAll
};

/** What a wait_until step waits for: distance (m, rad for a turn), time (s), fraction, event. */
enum class WaitKind { kDistance, kTime, kFraction, kEvent };

/** A turn's way round. */
enum class StepDirection { kShortest, kClockwise, kCounterClockwise };

/** The side a swing holds. */
enum class StepSide { kLeft, kRight };

/** When a parallel group ends: every branch ended (all), one (any), the first (first). */
enum class StepUntil { kAll, kAny, kFirst };

/**
 * One routine step, SI (m, rad, s; a turn's distances and speeds in rad and rad/s). The fields a
 * step does not use keep their defaults; the optional exit options are unset where the route
 * file leaves them out (the motion's defaults apply).
 */
struct StepData {
  StepKind kind = StepKind::kWaitUntilDone;
  double x = 0.0, y = 0.0;                    ///< m: move_to_point, move_to_pose, turn_to_point
  std::optional<double> heading = std::nullopt;  ///< rad: move_to_pose, turn/swing target, drive_distance's held heading
  double distance = 0.0;                      ///< m: drive_distance (negative: backwards)
  std::optional<bool> forwards = std::nullopt;
  std::optional<double> lead = std::nullopt;  ///< move_to_pose: boomerang lead in [0, 1]; unset: planned
  std::optional<StepDirection> direction = std::nullopt;
  StepSide side = StepSide::kLeft;            ///< swing_to_heading
  std::string_view name = {};  ///< follow: the path; command: the command; wait_until kEvent: the marker
  WaitKind wait = WaitKind::kTime;            ///< wait_until's condition
  double value = 0.0;      ///< wait_until: its condition's value; wait: the time, s
  StepUntil until = StepUntil::kAll;          ///< parallel
  std::size_t first_branch = 0;  ///< parallel: its branches are RoutineData::branches[first_branch, + branch_count)
  std::size_t branch_count = 0;
  std::optional<double> timeout = std::nullopt, max_speed = std::nullopt, min_speed = std::nullopt,
                        early_exit_range = std::nullopt, settle_error = std::nullopt,
                        settle_heading_error = std::nullopt,  ///< rad: move_to_point, move_to_pose
                        settle_time = std::nullopt, stop_speed = std::nullopt, stop_time = std::nullopt;
};

/** One branch of a parallel step: RoutineData::steps[first_step, first_step + step_count). */
struct BranchData {
  std::size_t first_step = 0, step_count = 0;
};

/** A route's routine: its top-level steps are steps[0, step_count); branch steps follow them. */
struct RoutineData {
  std::size_t step_count = 0;
  std::span<const StepData> steps = {};
  std::span<const BranchData> branches = {};
  /** The routine's start pose (m, m, rad; the robot's heading): the route's start or its first follow's start. */
  PoseData start = {};

  /** True when the route has a routine section. */
  constexpr bool empty() const { return steps.empty(); }
  /** The top-level steps. */
  constexpr std::span<const StepData> top() const { return steps.first(step_count); }
  /** The steps of branch b of a parallel step. */
  constexpr std::span<const StepData> branch(const StepData& step, std::size_t b) const {
    const BranchData& data = branches[step.first_branch + b];
    return steps.subspan(data.first_step, data.step_count);
  }
};

/** A whole route. */
struct RouteData {
  std::string_view source;  ///< the route file it was exported from
  std::span<const PathData> paths;
  RobotData robot = {};
  RoutineData routine = {};                       ///< empty without a routine section
  std::span<const std::string_view> commands = {};  ///< the named commands the robot code registers

  /** The path called name. @throws InvalidArgument naming it when there is none. */
  const PathData& path(std::string_view name) const {
    for (const PathData& p : paths) {
      if (p.name == name) return p;
    }
    throw_invalid_message("route has no path named \"" + std::string(name) + "\"");
  }
};

/** The tread::Path of data, built as `tread plan` builds it. @throws InvalidArgument from the builder. */
inline Path build_path(const PathData& data) {
  switch (data.builder) {
    case Builder::kQuintic: {
      QuinticParams params;
      if (data.spacing) params.spacing = *data.spacing;
      if (data.tolerance) params.tolerance = *data.tolerance;
      params.tangent_scales.assign(data.tangent_scales.begin(), data.tangent_scales.end());
      params.tangent_lengths.assign(data.tangent_lengths.begin(), data.tangent_lengths.end());
      params.interior = data.interior;
      params.reversed = data.reversed;
      std::vector<Pose2> poses;
      poses.reserve(data.waypoints.size());
      for (const PoseData& p : data.waypoints) poses.push_back({p.x, p.y, p.heading});
      return Path::quintic(poses, params);
    }
    case Builder::kBezier: {
      BezierParams params;
      if (data.spacing) params.spacing = *data.spacing;
      if (data.tolerance) params.tolerance = *data.tolerance;
      params.reversed = data.reversed;
      std::vector<Vec2> points;
      points.reserve(data.points.size());
      for (const PointData& p : data.points) points.push_back({p.x, p.y});
      return Path::bezier(points, params);
    }
    case Builder::kSmoothed:
    default: {
      SmoothingParams params;
      if (data.spacing) params.spacing = *data.spacing;
      if (data.tolerance) params.tolerance = *data.tolerance;
      if (data.weight_data) params.weight_data = *data.weight_data;
      if (data.weight_smooth) params.weight_smooth = *data.weight_smooth;
      if (data.max_iterations) params.max_iterations = *data.max_iterations;
      std::vector<Vec2> points;
      points.reserve(data.points.size());
      for (const PointData& p : data.points) points.push_back({p.x, p.y});
      return Path::smoothed(points, params).with_reversed(data.reversed);
    }
  }
}

/** The tread::Constraints of data. */
inline Constraints constraints(const PathData& data) {
  const ConstraintsData& c = data.constraints;
  Constraints out{.max_velocity = c.max_velocity,
                  .max_acceleration = c.max_acceleration,
                  .max_deceleration = c.max_deceleration,
                  .max_centripetal_acceleration = c.max_centripetal_acceleration,
                  .max_angular_velocity = c.max_angular_velocity,
                  .track_width = c.track_width,
                  .max_wheel_speed = c.max_wheel_speed,
                  .max_wheel_acceleration = c.max_wheel_acceleration,
                  .max_jerk = c.max_jerk,
                  .start_velocity = c.start_velocity,
                  .end_velocity = c.end_velocity};
  for (const ZoneData& z : c.velocity_zones) out.velocity_zones.push_back({z.start, z.end, z.max_velocity});
  return out;
}

/** The time-optimal trajectory of data along path (build_path(data)). @throws InvalidArgument. */
inline Trajectory plan(const PathData& data, const Path& path) { return Trajectory::generate(path, constraints(data)); }

/** The marker schedule of data on trajectory (plan(data, ...)). @throws InvalidArgument naming the marker. */
inline EventMarkerSchedule marker_schedule(const PathData& data, const Trajectory& trajectory) {
  std::vector<EventMarker> markers;
  markers.reserve(data.markers.size());
  for (const MarkerData& m : data.markers) markers.push_back({std::string(m.name), m.anchor, m.value});
  return EventMarkerSchedule(std::move(markers), trajectory);
}

namespace detail {

// The options every motion step shares (speeds, chaining, exit conditions), where the step gives them.
template <class Options>
void shared_options(Options& o, const StepData& s) {
  if (s.max_speed) o.max_speed = *s.max_speed;
  if (s.min_speed) o.min_speed = *s.min_speed;
  if (s.early_exit_range) o.early_exit_range = *s.early_exit_range;
  if (s.settle_error) o.settle_error = *s.settle_error;
  if (s.settle_time) o.settle_time = *s.settle_time;
  if (s.stop_speed) o.stop_speed = *s.stop_speed;
  if (s.stop_time) o.stop_time = *s.stop_time;
  o.timeout = s.timeout;
}

inline TurnOptions turn_options(const StepData& s) {
  TurnOptions o;
  if (s.direction) {
    o.direction = *s.direction == StepDirection::kClockwise          ? TurnDirection::clockwise
                  : *s.direction == StepDirection::kCounterClockwise ? TurnDirection::counter_clockwise
                                                                     : TurnDirection::shortest;
  }
  if (s.forwards) o.forwards = *s.forwards;
  shared_options(o, s);
  return o;
}

inline DriveOptions drive_options(const StepData& s) {
  DriveOptions o;
  o.heading = s.heading;
  shared_options(o, s);
  return o;
}

inline MoveOptions move_options(const StepData& s) {
  MoveOptions o;
  if (s.forwards) o.forwards = *s.forwards;
  o.lead = s.lead;
  if (s.settle_heading_error) o.settle_heading_error = *s.settle_heading_error;
  shared_options(o, s);
  return o;
}

inline WaitUntil wait_condition(const StepData& s) {
  switch (s.wait) {
    case WaitKind::kDistance: return {.distance = s.value};
    case WaitKind::kFraction: return {.fraction = s.value};
    case WaitKind::kEvent: return {.event = std::string(s.name)};
    case WaitKind::kTime:
    default: return {.time = s.value};
  }
}

inline Routine build_steps(const RouteData& route, std::span<const StepData> steps) {
  Routine routine;
  for (const StepData& s : steps) {
    switch (s.kind) {
      case StepKind::kTurnToHeading: routine.turn_to_heading(s.heading.value_or(0.0), turn_options(s)); break;
      case StepKind::kTurnToPoint: routine.turn_to_point({s.x, s.y}, turn_options(s)); break;
      case StepKind::kSwingToHeading:
        routine.swing_to_heading(s.heading.value_or(0.0), s.side == StepSide::kLeft ? SwingSide::left : SwingSide::right,
                                 turn_options(s));
        break;
      case StepKind::kDriveDistance: routine.drive_distance(s.distance, drive_options(s)); break;
      case StepKind::kFollow: {
        const PathData& data = route.path(s.name);
        Path path = build_path(data);
        Trajectory trajectory = plan(data, path);
        std::vector<EventMarker> markers;
        for (const MarkerData& m : data.markers) markers.push_back({std::string(m.name), m.anchor, m.value});
        routine.follow(std::move(path), std::move(trajectory), {s.timeout, s.early_exit_range.value_or(0.0)},
                       std::move(markers));
        break;
      }
      case StepKind::kWaitUntil: routine.wait_until(wait_condition(s)); break;
      case StepKind::kWaitUntilDone: routine.wait_until_done(); break;
      case StepKind::kWait: routine.wait(s.value); break;
      case StepKind::kCommand: routine.command(std::string(s.name)); break;
      case StepKind::kParallel: {
        std::vector<Routine> branches;
        for (std::size_t b = 0; b < s.branch_count; ++b) branches.push_back(build_steps(route, route.routine.branch(s, b)));
        routine.parallel(std::move(branches), s.until == StepUntil::kAny     ? ParallelUntil::any
                                              : s.until == StepUntil::kFirst ? ParallelUntil::first
                                                                             : ParallelUntil::all);
        break;
      }
      case StepKind::kCancelAll: routine.cancel_all(); break;
      case StepKind::kMoveToPoint: routine.move_to_point(s.x, s.y, move_options(s)); break;
      case StepKind::kMoveToPose: routine.move_to_pose(s.x, s.y, s.heading.value_or(0.0), move_options(s)); break;
    }
  }
  return routine;
}

}  // namespace detail

/**
 * The tread::Routine of route's routine section: one builder call per step with its options (the
 * routine contract; docs/formats.md, "Routines"); each follow step's path built and planned as
 * build_path and plan do, with its markers. Run it with a RoutineRunner, starting the chassis at
 * route.routine.start. @throws InvalidArgument from a builder call or a path, or for a route
 * without a routine.
 */
inline Routine build_routine(const RouteData& route) {
  if (route.routine.empty()) throw_invalid_message("route has no routine section");
  return detail::build_steps(route, route.routine.top());
}

}  // namespace tread::route
