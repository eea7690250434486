#include "tread/motion/follow_path.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "tread/geometry/angle.hpp"
#include "tread/ranges.hpp"

namespace tread {

void FollowPathOptions::validate() const {
  FollowOptions{timeout, early_exit_range}.validate();
  require_range("start_tolerance", start_tolerance, Range{1e-6, 1.0});
  approach.validate();
}

FollowPathMotion::FollowPathMotion(Path path, Constraints constraints, const FollowPathOptions& options)
    : path_(std::move(path)), constraints_(std::move(constraints)), options_(detail::validated(options)) {
  // A track width of 0 takes the chassis's at start; the other fields are checked now, with a
  // stand-in width for the rules that need one.
  Constraints check = constraints_;
  if (check.track_width == 0.0) check.track_width = 1.0;
  check.validate();
}

bool FollowPathMotion::start(const MotionState& state, const MotionContext& context) noexcept {
  follow_.reset();
  approached_ = false;
  try {
    Constraints limits = constraints_;
    // The chassis's drive where the route leaves it open: its track width, and a wheel
    // acceleration bound so the wheel targets never step at a curvature jump (eq. A1).
    if (limits.track_width == 0.0) limits.track_width = context.track_width;
    if (!std::isfinite(limits.max_wheel_acceleration)) limits.max_wheel_acceleration = context.plan_wheel_acceleration;
    const PathSample first = path_.sample(0);
    const bool reversed = path_.reversed() || limits.reversed;
    const double travel = reversed ? -state.velocity : state.velocity;  // along the path's direction
    const FollowOptions follow_options{options_.timeout, options_.early_exit_range};
    if (distance(state.pose.translation(), first.point()) <= options_.start_tolerance) {
      limits.start_velocity = std::clamp(travel, 0.0, limits.max_velocity);
      Trajectory trajectory = Trajectory::generate(path_, limits);
      follow_.emplace(tread::follow(path_, std::move(trajectory), context.pursuit, follow_options));
    } else {
      ApproachPlan plan = plan_approach(path_, state.pose, state.velocity, limits, options_.approach);
      approached_ = true;
      follow_.emplace(tread::follow(std::move(plan.path), std::move(plan.trajectory), context.pursuit, follow_options));
    }
  } catch (...) {  // no plan (beyond the declared bound, facing away, infeasible): MotionExit::fault
    follow_.reset();
    return false;
  }
  return follow_->start(state, context);
}

MotionCommand FollowPathMotion::update(const MotionInput& input) noexcept {
  if (!follow_) return MotionCommand{.exit = MotionExit::fault};
  return follow_->update(input);
}

FollowPathMotion follow_path(Path path, Constraints constraints, const FollowPathOptions& options) {
  return FollowPathMotion(std::move(path), std::move(constraints), options);
}

}  // namespace tread
