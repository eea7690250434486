#include "tread/pursuit/chassis_tracker.hpp"

#include <cmath>
#include <utility>

#include "tread/error.hpp"

namespace tread {

ChassisCommand PursuitTracker::update(const TrackerInput& input) noexcept {
  const PursuitOutput& out = pursuit_.update(input.pose, input.dt, input.measured_speed);
  return {.v = out.v,
          .omega = out.omega,
          .acceleration = out.acceleration,
          .angular_acceleration = out.angular_acceleration,
          .done = out.done};
}

void ReferenceTrackerConfig::validate() const {
  require_non_negative("time_lead", time_lead);
  require_non_negative("settle_time", settle_time);
}

namespace {

const Trajectory& checked(const Path& path, const Trajectory& trajectory) {
  if (std::abs(trajectory.length() - path.length()) > 1e-6 * std::max(1.0, path.length())) {
    throw_invalid("trajectory.length()", "equal to path.length() (" + format_number(path.length()) + ")",
                  trajectory.length());
  }
  return trajectory;
}

}  // namespace

ReferenceTracker::ReferenceTracker(Path path, Trajectory trajectory, Law law,
                                   const ReferenceTrackerConfig& config)
    : path_(std::move(path)),
      trajectory_(checked(path_, trajectory)),
      law_(std::move(law)),
      config_(config) {
  config_.validate();
  feedforward_ = trajectory_.start_state();
}

ReferenceTracker::ReferenceTracker(Trajectory trajectory, Law law, const ReferenceTrackerConfig& config)
    : ReferenceTracker(path_from_trajectory(trajectory), trajectory, std::move(law), config) {}

void ReferenceTracker::reset() noexcept {
  pose_hint_ = lead_hint_ = path_hint_ = 0;
  feedforward_ = trajectory_.start_state();
}

ChassisCommand ReferenceTracker::update(const TrackerInput& input) noexcept {
  const TrajectoryState at = trajectory_.sample(input.time, pose_hint_);
  feedforward_ = trajectory_.sample(input.time + config_.time_lead, lead_hint_);
  feedforward_.pose = at.pose;
  const TrajectoryState& ref = feedforward_;
  const ChassisSpeeds speeds = std::visit(
      [&](const auto& law) {
        return law.calculate(input.pose, ref.pose, ref.velocity, ref.angular_velocity);
      },
      law_);
  // ω = v κ (robot frame): dω/dt = a κ + v dκ/dt, and dκ/dt = (dκ/ds)(ds/dt) with ds/dt = |v|;
  // the robot-frame curvature of a reversed path is the path's negated.
  const double dkappa_ds = path_.sample_at_distance(ref.s, path_hint_).dcurvature;
  const double sign = path_.reversed() ? -1.0 : 1.0;
  const double alpha = ref.acceleration * ref.curvature + ref.velocity * std::abs(ref.velocity) * sign * dkappa_ds;
  return {.v = speeds.v,
          .omega = speeds.omega,
          .acceleration = ref.acceleration,
          .angular_acceleration = alpha,
          .done = input.time >= trajectory_.duration() + config_.settle_time};
}

}  // namespace tread
