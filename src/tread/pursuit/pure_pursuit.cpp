#include "tread/pursuit/pure_pursuit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/tick.hpp"
#include "tread/geometry/angle.hpp"

namespace tread {
namespace {

const PurePursuitConfig& validated(const PurePursuitConfig& config) {
  config.validate();
  return config;
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Finite and within kMaxReading (tick.hpp): a pose a billion metres away is a corrupt estimate.
bool plausible(const Pose2& pose) noexcept {
  return plausible_reading(pose.x) && plausible_reading(pose.y) && plausible_reading(pose.heading);
}

// sign(x) * min(gain |x|, sqrt(2 accel |x|), max): a linear approach near zero that is never
// steeper than a constant-deceleration stop, 0 inside the deadband.
double approach(double x, double gain, double accel, double max, double deadband) noexcept {
  const double m = std::abs(x);
  if (m <= deadband) return 0.0;
  const double mag = std::min({gain * m, std::sqrt(2.0 * accel * m), max});
  return x < 0.0 ? -mag : mag;
}

// The plan's peaks (speed, wheel speed, tangential and wheel acceleration) on a fine grid of its
// states: the limits a catch-up keeps to (eq. 6b). Construction time only.
std::array<double, 4> plan_peaks(const Trajectory& trajectory) {
  constexpr int kSamples = 4096;
  std::array<double, 4> peak{};
  std::size_t hint = 0;
  for (int k = 0; k <= kSamples; ++k) {
    const TrajectoryState st = trajectory.sample(trajectory.duration() * k / kSamples, hint);
    peak[0] = std::max(peak[0], std::abs(st.velocity));
    peak[1] = std::max({peak[1], std::abs(st.left_velocity), std::abs(st.right_velocity)});
    peak[2] = std::max(peak[2], std::abs(st.acceleration));
    peak[3] = std::max({peak[3], std::abs(st.left_acceleration), std::abs(st.right_acceleration)});
  }
  return peak;
}

}  // namespace

void PurePursuitConfig::validate(std::string_view prefix) const {
  const std::string p(prefix);
  // Ranges, not signs (include/tread/ranges.hpp): a denormal gain or a 1e300 distance passes
  // "> 0" and overflows the tick's arithmetic.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  require_range(p + "track_width", track_width, range::kTrackWidth);
  lookahead.validate(p + "lookahead.");
  require_range(p + "time_lead", time_lead, range::kTime);
  require_range(p + "along_track_gain", along_track_gain, range::kGain);
  require_range(p + "search_window", search_window, range::kLength);
  require_range_or(p + "recovery_distance", recovery_distance, range::kLength, kInf,
                   "never search the recovery window");
  require_range(p + "recovery_window", recovery_window, range::kLength);
  require_range_or(p + "max_deviation", max_deviation, range::kLength, kInf, "never");
  if (max_rejected_ticks < 1) {
    throw_invalid(p + "max_rejected_ticks", ">= 1", static_cast<double>(max_rejected_ticks));
  }
  require_limit(p + "max_wheel_speed", max_wheel_speed);
  require_limit(p + "max_angular_velocity", max_angular_velocity);
  require_limit(p + "max_lateral_acceleration", max_lateral_acceleration);
  require_limit(p + "max_velocity_rate", max_velocity_rate);
  require_range(p + "position_tolerance", position_tolerance, range::kLength);
  require_range(p + "lateral_tolerance", lateral_tolerance, range::kLength);
  require_range(p + "settle_distance", settle_distance, range::kLength);
  require_range(p + "settle_gain", settle_gain, range::kPositiveGain);
  require_range(p + "settle_deceleration", settle_deceleration, range::kLimit);
  require_range(p + "max_settle_speed", max_settle_speed, range::kLimit);
  require_range(p + "heading_tolerance", heading_tolerance, range::kLength);
  require_range(p + "heading_gain", heading_gain, range::kPositiveGain);
  require_range(p + "max_settle_angular_velocity", max_settle_angular_velocity, range::kLimit);
  require_range(p + "settle_time", settle_time, range::kTime);
  require_range(p + "stop_speed", stop_speed, range::kSpeed);
  require_range(p + "stop_time", stop_time, range::kTime);
  require_range(p + "settle_timeout", settle_timeout, range::kPositiveTime);
}

PurePursuit::PurePursuit(Path path, const Constraints& constraints, const PurePursuitConfig& config)
    : PurePursuit(path, Trajectory::generate(path, constraints), config) {}

PurePursuit::PurePursuit(Trajectory trajectory, const PurePursuitConfig& config)
    : PurePursuit(path_from_trajectory(trajectory), trajectory, config) {}

PurePursuit::PurePursuit(Path path, Trajectory trajectory, const PurePursuitConfig& config)
    : path_(std::move(path)),
      trajectory_(std::move(trajectory)),
      config_(validated(config)),
      kinematics_(config_.track_width),
      cursor_(config_.search_window, config_.recovery_distance, config_.recovery_window),
      speed_limiter_(config_.max_velocity_rate),
      position_exit_(1.0, config_.settle_time),
      heading_exit_(config_.heading_tolerance, config_.settle_time),
      stop_exit_(config_.stop_speed, config_.stop_time) {
  const double length = path_.length();
  if (!(std::abs(trajectory_.length() - length) <= 1e-6 * std::max(1.0, length))) {
    throw_invalid("trajectory.length()", "equal to path.length() (" + format_number(length) + ")",
                  trajectory_.length());
  }
  const TrajectoryState start = trajectory_.start_state();
  const PathSample first = path_.sample(0);
  const double offset = distance(start.pose.translation(), first.point());
  if (!(offset <= 1e-6 * std::max(1.0, length))) {
    throw_invalid("trajectory start distance from the path's start", "<= 1e-6 m (generate the "
                  "trajectory from this path)", offset);
  }
  const bool reversed = std::abs(angle_difference(start.pose.heading, first.heading)) > kPi / 2;
  if (path_.reversed() && !reversed) {
    throw_invalid_message("trajectory must drive the reversed path backwards (generate it from "
                          "this path)");
  }
  sign_ = reversed ? -1.0 : 1.0;
  const TrajectoryState end = trajectory_.end_state();
  goal_ = end.pose;
  const PathSample last = path_.sample(path_.size() - 1);
  end_tangent_ = {std::cos(last.heading), std::sin(last.heading)};
  start_speed_ = std::abs(start.velocity);
  end_speed_ = std::abs(end.velocity);
  const std::array<double, 4> peak = plan_peaks(trajectory_);
  plan_peak_speed_ = peak[0];
  plan_peak_wheel_speed_ = peak[1];
  // A plan that never accelerates (a constant-speed leg) gives no rate to catch up with: the
  // settle law's deceleration stands in.
  plan_acceleration_ = peak[2] > 0.0 ? peak[2] : config_.settle_deceleration;
  plan_wheel_acceleration_ = peak[3] > 0.0 ? peak[3] : plan_acceleration_;
  reset();
}

void PurePursuit::reset() noexcept {
  cursor_.reset();
  speed_limiter_.reset(start_speed_);
  position_exit_.reset();
  heading_exit_.reset();
  stop_exit_.reset();
  time_ = 0.0;
  delay_ = 0.0;
  clock_hint_ = reference_hint_ = position_hint_ = distance_hint_ = ahead_hint_ = 0;
  started_ = false;
  last_speed_ = start_speed_;
  rejected_ = 0;
  position_settled_ = false;
  output_ = PursuitOutput{};
  output_.closest = path_.sample(0);
  output_.reference_velocity = sign_ * start_speed_;
}

void PurePursuit::finish(ExitReason reason) noexcept {
  output_.state = PursuitState::done;
  output_.done = true;
  output_.exit_reason = reason;
  output_.v = output_.omega = output_.acceleration = output_.angular_acceleration = 0.0;
  output_.left_velocity = output_.right_velocity = 0.0;
  output_.left_acceleration = output_.right_acceleration = 0.0;
}

void PurePursuit::stop(PursuitFault fault) noexcept {
  if (output_.done) return;
  finish(ExitReason::fault);
  output_.state = PursuitState::fault;
  output_.fault = fault;
}

double PurePursuit::catch_up_speed(const CatchUpInput& in, double& planned_acceleration,
                                   std::optional<double> measured_speed, double dt) const noexcept {
  const double planned_speed = in.planned_speed;
  const double along_track_error = in.along_track_error;
  // Catch up (or wait) at a speed from which the robot can still stop on schedule (eq. 6) ...
  const double catch_up = approach(along_track_error, config_.along_track_gain, config_.settle_deceleration,
                                   kInfinity, 0.0);
  // ... within the plan's limits (eq. 6b): its peak speed, its peak wheel speed on this curvature,
  // and its speed at the robot's place (a plan braking for a bend or the goal ahead is faster
  // there than on its schedule, and no faster is safe),
  const double wheel_factor = 1.0 + std::abs(in.curvature) * config_.track_width / 2.0;
  const double cap = std::min({plan_peak_speed_, plan_peak_wheel_speed_ / wheel_factor, in.place_speed});
  double speed = std::max(0.0, planned_speed + catch_up);
  if (catch_up > 0.0) speed = std::min(speed, std::max(planned_speed, cap));
  // ... rising no faster than its acceleration: from the last command, or, for a robot held back
  // (more than settle_distance behind), from its measured speed: the rest of the plan is re-timed
  // from the measured state, so a robot let go after a hold speeds up at the plan's rate.
  // On schedule (within settle_distance) only the surplus over the plan's own speed is limited:
  // the plan's speed is within its limits already.
  const double rate = std::min(plan_acceleration_, plan_wheel_acceleration_ / wheel_factor);
  double base = std::abs(last_speed_);
  double floor = planned_speed;
  if (along_track_error > config_.settle_distance && measured_speed && std::isfinite(*measured_speed)) {
    base = std::min(base, std::abs(*measured_speed));
    floor = 0.0;
  }
  const double ramp = std::max(base + rate * dt, floor);
  if (catch_up > 0.0 && speed > ramp) {
    speed = ramp;
    if (ramp > floor) planned_acceleration = rate;  // virtual frame: speeding up along the travel
  }
  return speed;
}

PursuitOutput PurePursuit::update(const Pose2& pose, double dt,
                                  std::optional<double> measured_speed) noexcept {
  if (output_.done) {
    output_.input_rejected = false;
    return output_;
  }
  // tick.hpp: one absurd dt must neither jump the clock past the timeout nor divide by ~0.
  if (!plausible(pose) || !valid_dt(dt)) {
    output_.input_rejected = true;
    if (++rejected_ > config_.max_rejected_ticks) stop(PursuitFault::invalid_input);
    return output_;
  }
  rejected_ = 0;
  // The first tick is at time 0 (the motion starts now); each later one is dt after the last.
  if (started_) time_ += dt;
  started_ = true;

  PursuitOutput out;
  out.time = time_;
  out.state = output_.state;
  // The virtual robot faces the direction of travel (docs/pursuit.md, "Reverse driving").
  const Pose2 robot = sign_ > 0.0 ? pose : Pose2::make(pose.x, pose.y, pose.heading + kPi);
  const Vec2 position = pose.translation();

  const CursorClosest found = cursor_.closest(path_, position);
  const PathSample& closest = found.closest.sample;
  out.closest = closest;
  out.closest_index = found.closest.index;
  out.visited_segments = found.visited_segments;
  out.recovery_search = found.recovery_search;
  out.cross_track_error = found.closest.cross_track_error;
  out.heading_error = angle_difference(closest.heading, robot.heading);
  out.distance_to_goal = distance(goal_.translation(), position);
  // Re-timing (eq. 6b): a robot more than kMaxLag behind its schedule (held, pushed back) moves
  // the schedule instead of racing it: the rest of the plan runs from where the robot is, up to
  // the plan's duration of delay in all (a robot stuck for longer still times out).
  const double position_time = trajectory_.time_at_distance(closest.s, distance_hint_);
  if (config_.timing == PursuitTiming::temporal) {
    constexpr double kMaxLag = 0.25;  // s
    const double lag = time_ - delay_ - position_time;
    if (lag > kMaxLag) delay_ = std::min(delay_ + (lag - kMaxLag), trajectory_.duration());
  }
  const double schedule_time = time_ - delay_;
  out.along_track_error = trajectory_.sample(schedule_time, clock_hint_).s - closest.s;
  const double along_to_goal = (goal_.translation() - position).dot(end_tangent_);
  // Past the goal along the final tangent, with the closest point on the last stretch of path (a
  // path whose end passes near its start must not end at the start).
  const bool passed_goal =
      along_to_goal <= 0.0 && closest.s >= path_.length() - config_.search_window;
  const double duration = trajectory_.duration();

  if (!(std::abs(out.cross_track_error) <= config_.max_deviation)) {
    output_ = out;
    stop(PursuitFault::off_path);
    return output_;
  }
  if (schedule_time > duration + config_.settle_timeout) {
    output_ = out;
    finish(ExitReason::timeout);
    return output_;
  }

  // The planned speed (eq. 5 spatial, eq. 6 temporal), in the direction of travel.
  // The command holds until the next tick: its middle is dt/2 ahead (eq. 5).
  const double lead = config_.time_lead + 0.5 * dt;
  const double reference_time =
      config_.timing == PursuitTiming::spatial ? position_time + lead : schedule_time + lead;
  const TrajectoryState reference = trajectory_.sample(reference_time, reference_hint_);
  double planned_speed = std::abs(reference.velocity);
  double planned_acceleration = sign_ * reference.acceleration;
  if (config_.timing == PursuitTiming::spatial) {
    // The command moves along the plan at the robot's pace, not the clock's: its rate of change
    // is the plan's acceleration times (robot speed / planned speed here) (eq. 5). Without this a
    // robot slower than the plan is told to brake while it is barely moving, and stalls.
    const double planned_here = std::abs(trajectory_.sample(position_time, position_hint_).velocity);
    const double robot_speed = measured_speed && std::isfinite(*measured_speed)
                                   ? std::abs(*measured_speed)
                                   : std::abs(last_speed_);
    if (planned_here > 1e-3) planned_acceleration *= std::clamp(robot_speed / planned_here, 0.0, 2.0);
  }
  if (config_.timing == PursuitTiming::temporal) {
    // Off the path (beyond recovery_distance) the robot drives back by pursuit alone, not along
    // the path there: the caps of the catch-up that belong to the robot's place on the path (its
    // curvature, its planned speed) hold only on the path.
    const bool on_path = std::abs(out.cross_track_error) <= config_.recovery_distance;
    const double place_speed =
        on_path ? std::abs(trajectory_.sample(position_time + lead, position_hint_).velocity) : kInfinity;
    planned_speed = catch_up_speed({.planned_speed = planned_speed,
                                    .along_track_error = out.along_track_error,
                                    .curvature = on_path ? closest.curvature : 0.0,
                                    .place_speed = place_speed},
                                   planned_acceleration, measured_speed, dt);
  }
  out.reference_time = std::min(reference_time, duration);
  out.reference_velocity = reference.velocity;

  if (out.state == PursuitState::following) {
    // The plan is over near the goal; a robot still far behind keeps following (catching up).
    const double remaining = path_.length() - closest.s;
    const bool near_goal = remaining <= config_.settle_distance;
    // Spatial timing can stall short of the goal (the plan's speed there tends to 0 while its
    // deceleration does not): it hands over once the settle law would drive at least as fast.
    const bool settle_faster =
        near_goal && approach(remaining, config_.settle_gain, config_.settle_deceleration,
                              config_.max_settle_speed, 0.0) >= planned_speed;
    const bool over = (config_.timing == PursuitTiming::spatial
                           ? position_time >= duration - lead || settle_faster
                           : schedule_time >= duration && near_goal) ||
                      passed_goal;
    if (over && end_speed_ > 1e-9 && passed_goal) {
      output_ = out;
      finish(ExitReason::error_within_tolerance);
      return output_;
    }
    if (over && end_speed_ <= 1e-9) out.state = PursuitState::settling;
  }
  const bool following = out.state == PursuitState::following;

  // Lookahead (eq. 2) and steering (eq. 1, 3).
  const double speed_for_lookahead = following ? planned_speed : 0.0;
  out.lookahead_distance =
      lookahead_distance(config_.lookahead, speed_for_lookahead, out.cross_track_error);
  const LookaheadPoint target =
      cursor_.lookahead(path_, position, out.lookahead_distance, closest.s);
  out.lookahead_point = target.point;
  out.lookahead_s = target.s;
  out.lookahead_source = target.source;
  const PathSample ahead = extended_sample(path_, closest.s + speed_for_lookahead * lead, ahead_hint_);
  // Off the path (farther than recovery_distance from its progress point) the robot steers back
  // to the path by pursuit alone: the planned curvature belongs to the path, not to the way back
  // to it (docs/pursuit.md, "Progress").
  const bool off_path = !(std::abs(out.cross_track_error) <= config_.recovery_distance);
  const double reference_curvature = following && !off_path ? ahead.curvature : 0.0;
  const double pursuit_curvature = arc_curvature(robot, target.point);
  double kappa = pursuit_curvature;
  if (config_.steering == SteeringLaw::feedforward && !off_path) {
    kappa = reference_curvature + pursuit_curvature - arc_curvature(closest.pose(), target.point);
  }

  double v = 0.0;       // virtual-frame speed command
  double omega = 0.0;
  double a = 0.0;
  double alpha = 0.0;
  bool turn_in_place = false;
  if (following) {
    v = planned_speed;
  } else {
    // Settling: close the distance along the final tangent, then (if asked) the heading.
    const double speed_now = measured_speed && std::isfinite(*measured_speed)
                                 ? std::abs(*measured_speed)
                                 : std::abs(last_speed_);
    // Normalized goal error: <= 1 when both the along and the lateral offset are within tolerance.
    const double lateral = end_tangent_.cross(position - goal_.translation());
    const double goal_error = std::max(std::abs(along_to_goal) / config_.position_tolerance,
                                       std::abs(lateral) / config_.lateral_tolerance);
    // Arrived: within tolerance, and slow enough to stay there (at most the settle law's speed
    // at the tolerance's edge).
    const bool slow = std::max(speed_now, std::abs(last_speed_)) <=
                      config_.settle_gain * config_.position_tolerance + 1e-12;
    const bool position_ok = position_exit_.update(slow ? goal_error : kInfinity, dt);
    if (position_ok) position_settled_ = true;
    if (config_.settle_heading && position_settled_) {
      turn_in_place = true;
      const double heading_error = angle_difference(goal_.heading, pose.heading);
      omega = approach(heading_error, config_.heading_gain, 4.0 * config_.max_settle_angular_velocity,
                       config_.max_settle_angular_velocity, 0.25 * config_.heading_tolerance);
      if (heading_exit_.update(heading_error, dt)) {
        output_ = out;
        finish(ExitReason::error_within_tolerance);
        return output_;
      }
    } else {
      v = approach(along_to_goal, config_.settle_gain, config_.settle_deceleration,
                   config_.max_settle_speed, 0.25 * config_.position_tolerance);
      // The settle law never speeds up faster than the plan did (a robot that arrives late and
      // slow is not kicked toward the goal).
      if (v > 0.0) v = std::min(v, std::max(last_speed_, 0.0) + plan_acceleration_ * dt);
      if (!config_.settle_heading && position_ok) {
        output_ = out;
        finish(ExitReason::error_within_tolerance);
        return output_;
      }
    }
    const double wheel_speed = std::max(speed_now, std::abs(omega) * config_.track_width / 2.0);
    if (stop_exit_.update(wheel_speed, dt)) {
      output_ = out;
      finish(ExitReason::speed_below_threshold);
      return output_;
    }
    if (v < 0.0) kappa = 0.0;  // a short reverse to undo an overshoot goes straight back
  }

  // Corners are slowed, not cut: the speed is cut so that |v κ| and |v² κ| fit (eq. 7).
  const double wanted = v;
  if (!turn_in_place) {
    const double k = std::abs(kappa);
    if (k > 0.0) {
      v = std::clamp(v, -config_.max_angular_velocity / k, config_.max_angular_velocity / k);
      const double lateral = std::sqrt(config_.max_lateral_acceleration / k);
      v = std::clamp(v, -lateral, lateral);
    }
  }
  v = speed_limiter_.update(v, dt);
  if (!turn_in_place) omega = v * kappa;
  // Wheel-speed limit: both wheels scaled, the arc kept.
  const WheelSpeeds wheels = DifferentialKinematics::desaturate(
      kinematics_.to_wheel_speeds(sign_ * v, omega), config_.max_wheel_speed);
  const ChassisSpeeds chassis = kinematics_.to_chassis_speeds(wheels);
  const double v_applied = sign_ * chassis.v;
  speed_limiter_.reset(v_applied);  // the rate limit continues from what was commanded
  out.limited = std::abs(v_applied) < std::abs(wanted) - 1e-12;
  if (following) {
    a = out.limited ? (v_applied - last_speed_) / dt : planned_acceleration;
    // The planned curvature's rate only while on the path (off it, the plan's curvature is not
    // fed forward either, and its rate would command an angular acceleration the arc lacks).
    const double reference_dcurvature = off_path ? 0.0 : ahead.dcurvature;
    alpha = a * reference_curvature + v_applied * v_applied * reference_dcurvature;
  } else if (!turn_in_place) {
    // The settle law's own deceleration, so that wheel loops with a kA feedforward follow it.
    a = (v_applied - last_speed_) / dt;
  }
  last_speed_ = v_applied;

  const double half = config_.track_width / 2.0;
  out.v = chassis.v;
  out.omega = chassis.omega;
  out.acceleration = sign_ * a;
  out.angular_acceleration = alpha;
  out.left_velocity = wheels.left;
  out.right_velocity = wheels.right;
  out.left_acceleration = out.acceleration - alpha * half;
  out.right_acceleration = out.acceleration + alpha * half;
  out.curvature = sign_ * kappa;
  out.reference_curvature = sign_ * reference_curvature;
  output_ = out;
  return output_;
}

}  // namespace tread
