#include "tread/motion/move_to.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "tread/pursuit/trajectory_path.hpp"
#include "tread/ranges.hpp"

namespace tread {
namespace {

// A step's own clocks never end it: the move's timeout does (sub-motions get this one).
constexpr double kNoStepTimeout = 1e6;

// The time of a trapezoid over length at top speed and acceleration, s (the boomerang's estimate).
double trapezoid_time(double length, double top, double acceleration) noexcept {
  if (length <= 0.0) return 0.0;
  if (length >= top * top / acceleration) return length / top + top / acceleration;
  return 2.0 * std::sqrt(length / acceleration);
}

bool ends_the_move(MotionExit exit) noexcept {
  return exit == MotionExit::fault || exit == MotionExit::timeout || exit == MotionExit::cancelled;
}

}  // namespace

MotionExitOptions MoveOptions::exit_options() const noexcept { return exit_options_of(*this); }

void MoveOptions::validate() const {
  validate_profiled_options(max_speed, exit_options());
  if (lead) require_range("lead", *lead, Range{0.0, 1.0});
  require_range("settle_heading_error", settle_heading_error, Range{1e-6, kPi});
  require_range("settle_error", settle_error, range::kLength);
}

MoveToMotion::MoveToMotion(const Pose2& target, bool with_heading, const MoveOptions& options)
    : target_(target), with_heading_(with_heading), options_(detail::validated(options)),
      exits_(options.exit_options()) {
  require_range("x", target.x, range::kCoordinate);
  require_range("y", target.y, range::kCoordinate);
  if (with_heading) require_range("heading", target.heading, range::kHeading);
  if (!with_heading && options.lead) throw_invalid_message("lead is for move_to_pose only, not move_to_point");
  target_.heading = wrap_angle(target.heading);
}

bool MoveToMotion::start(const MotionState& state, const MotionContext& context) noexcept {
  context_ = context;
  plan_ = {};
  steps_.clear();
  current_ = 0;
  step_start_ = 0.0;
  try {
    return options_.lead ? start_boomerang(state) : start_planned(state);
  } catch (...) {  // a plan that cannot be made ends the motion (MotionExit::fault), never a throw at tick time
    steps_.clear();
    return false;
  }
}

bool MoveToMotion::start_planned(const MotionState& state) {
  Constraints limits;
  limits.max_velocity = std::min(options_.max_speed, context_.max_wheel_speed);
  limits.max_acceleration = context_.max_wheel_acceleration;
  limits.track_width = context_.track_width;
  limits.max_wheel_speed = context_.max_wheel_speed;
  // Without a wheel acceleration limit the wheel-speed targets step at a curvature jump; the
  // chassis's comes from the motor model (ChassisConfig::plan_wheel_acceleration, eq. A1).
  limits.max_wheel_acceleration = context_.plan_wheel_acceleration;
  limits.end_velocity = std::min(options_.min_speed, limits.max_velocity);
  const PlanToPoseOptions plan_options{.direction = options_.forwards ? PlanDirection::forward : PlanDirection::backward};
  plan_ = with_heading_ ? plan_to_pose(state.pose, state.velocity, target_, limits, plan_options)
                        : plan_to_point(state.pose, state.velocity, target_.translation(), limits, plan_options);
  steps_.reserve(plan_.steps.size());
  duration_ = 0.0;
  for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
    const PlanStep& step = plan_.steps[i];
    const bool last = i + 1 == plan_.steps.size();
    if (step.kind == PlanStepKind::drive) {
      PurePursuitConfig pursuit = context_.pursuit;
      if (last) {  // the last drive settles onto the target with the move's exit conditions
        pursuit.position_tolerance = options_.settle_error;
        pursuit.lateral_tolerance = options_.settle_error;
        pursuit.settle_heading = with_heading_;
        pursuit.heading_tolerance = options_.settle_heading_error;
        pursuit.settle_time = options_.settle_time;
        pursuit.stop_speed = options_.stop_speed;
        pursuit.stop_time = options_.stop_time;
      }
      pursuit.settle_timeout = kNoStepTimeout;
      const Trajectory& trajectory = *step.trajectory;
      duration_ += trajectory.duration();
      steps_.emplace_back(tread::follow(path_from_trajectory(trajectory), trajectory, pursuit,
                                        {.timeout = kNoStepTimeout,
                                         .early_exit_range = last && options_.min_speed > 0.0 ? options_.early_exit_range : 0.0}));
    } else {
      TurnOptions turn{.timeout = kNoStepTimeout};
      if (last) {
        turn.settle_error = options_.settle_heading_error;
        turn.settle_time = options_.settle_time;
      }
      TurnMotion motion = turn_to_heading(step.end.heading, turn);
      // Its duration, from the plan's pose at rest (the turn is replanned from the measured state).
      TurnMotion probe = motion;
      if (probe.start({.pose = step.start}, context_)) duration_ += probe.planned_duration();
      steps_.emplace_back(std::move(motion));
    }
  }
  timeout_ = options_.timeout.value_or(duration_ + 2.0);
  if (steps_.empty()) return true;
  return std::visit([&](Motion& m) { return m.start(state, context_); }, steps_.front());
}

bool MoveToMotion::start_boomerang(const MotionState& state) {
  distance_pid_.emplace(context_.distance_pid, PidConfig{});
  heading_pid_.emplace(context_.heading_pid, PidConfig{});
  close_ = false;
  last_v_ = state.velocity;
  // No plan: the expected time is a trapezoid over the chord lengthened by the lead's detour.
  const double chord = distance(state.pose.translation(), target_.translation());
  const double top = std::min(options_.max_speed, context_.max_wheel_speed);
  duration_ = trapezoid_time(chord * (1.0 + *options_.lead), top, context_.max_wheel_acceleration);
  timeout_ = options_.timeout.value_or(duration_ + 2.0);
  exits_.reset(duration_);
  return true;
}

MotionCommand MoveToMotion::update(const MotionInput& input) noexcept {
  MotionCommand out = options_.lead ? update_boomerang(input) : update_planned(input);
  out.remaining = distance(target_.translation(), input.state.pose.translation());
  if (out.exit == MotionExit::none && input.time >= timeout_) out.exit = MotionExit::timeout;
  return out;
}

MotionCommand MoveToMotion::run_step(const MotionInput& input) noexcept {
  MotionInput local = input;
  local.time = input.time - step_start_;
  return std::visit([&](Motion& m) { return m.update(local); }, steps_[current_]);
}

MotionCommand MoveToMotion::update_planned(const MotionInput& input) noexcept {
  MotionCommand out;
  if (steps_.empty()) {  // already there
    out.exit = MotionExit::settled;
    return out;
  }
  for (;;) {
    out = run_step(input);
    if (out.exit == MotionExit::none || ends_the_move(out.exit)) return out;
    if (current_ + 1 == steps_.size()) break;
    // The step is over (settled, stopped or chained): the next one starts from the measured
    // state and gives this tick's command.
    ++current_;
    step_start_ = input.time - input.dt;
    if (!std::visit([&](Motion& m) { return m.start(input.state, context_); }, steps_[current_])) {
      out = MotionCommand{.exit = MotionExit::fault};
      return out;
    }
  }
  // The last step's end is the move's; a chain that passed its goal still hands over at speed.
  if (options_.min_speed > 0.0 && std::holds_alternative<FollowMotion>(steps_.back())) out.exit = MotionExit::chained;
  return out;
}

MotionCommand MoveToMotion::update_boomerang(const MotionInput& input) noexcept {
  const Pose2& pose = input.state.pose;
  const Vec2 position = pose.translation();
  const double to_target = distance(position, target_.translation());
  if (to_target < kBoomerangCloseDistance) close_ = true;
  const Vec2 carrot = close_ ? target_.translation() : boomerang_carrot(position, target_, *options_.lead);
  const Vec2 to_carrot = carrot - position;
  const double travel = options_.forwards ? 0.0 : kPi;  // the robot's heading against its direction of travel
  const double facing = wrap_angle(pose.heading + travel);
  const double carrot_error = to_carrot.norm() > 1e-9 ? angle_difference(std::atan2(to_carrot.y, to_carrot.x), facing) : 0.0;
  // Far out, drive at the carrot's distance in the direction it lies (ahead or behind); close in,
  // only its component along the heading, so the robot does not circle the target (LemLib's rule).
  const double cosine = std::cos(carrot_error);
  const double along = to_carrot.norm() * (close_ ? cosine : (cosine >= 0.0 ? 1.0 : -1.0));
  const double heading_error = close_ ? angle_difference(target_.heading, pose.heading) : carrot_error;
  const double direction = options_.forwards ? 1.0 : -1.0;
  const double top = std::min(options_.max_speed, context_.max_wheel_speed);
  const double a = context_.max_wheel_acceleration;
  double speed = distance_pid_->update(along, 0.0, input.dt);  // m/s toward the carrot, along the travel
  speed = std::clamp(speed, -top, top);
  speed = std::clamp(speed, -std::sqrt(2.0 * a * to_target), std::sqrt(2.0 * a * to_target));  // can stop in time
  if (options_.min_speed > 0.0 && !close_) speed = std::max(speed, options_.min_speed);
  double v = direction * speed;
  v = std::clamp(v, last_v_ - a * input.dt, last_v_ + a * input.dt);  // within the wheel acceleration
  double omega = heading_pid_->update(0.0, -heading_error, input.dt);
  // The turn has priority at the wheel limit: the forward speed gives way (LemLib's overturn rule).
  const double half = context_.track_width / 2.0;
  const double max_wheel = context_.max_wheel_speed;
  omega = std::clamp(omega, -max_wheel / half, max_wheel / half);
  const double room = max_wheel - std::abs(omega) * half;
  v = std::clamp(v, -room, room);
  const double acceleration = (v - last_v_) / input.dt;
  last_v_ = v;
  MotionCommand out;
  out.left_velocity = v - omega * half;
  out.right_velocity = v + omega * half;
  out.left_acceleration = acceleration;
  out.right_acceleration = acceleration;
  // One error for the settle band: the distance, or the heading error scaled to it for a pose.
  const double heading_left = with_heading_ ? std::abs(angle_difference(target_.heading, pose.heading)) : 0.0;
  const double error = exits_.options().chains()
                           ? to_target
                           : std::max(to_target, heading_left / options_.settle_heading_error * options_.settle_error);
  // No plan ends: the bands count from the start (a chain hands over within early_exit_range only).
  out.exit = exits_.update(error, input.state.velocity, !exits_.options().chains(), input.time, input.dt);
  if (out.exit == MotionExit::timeout) out.exit = MotionExit::none;  // the move's own timeout decides
  return out;
}

MoveToMotion move_to_point(Vec2 point, const MoveOptions& options) {
  return MoveToMotion(Pose2::make(point.x, point.y, 0.0), false, options);
}

MoveToMotion move_to_pose(const Pose2& pose, const MoveOptions& options) { return MoveToMotion(pose, true, options); }

}  // namespace tread
