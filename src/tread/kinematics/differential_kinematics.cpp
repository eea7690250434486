#include "tread/kinematics/differential_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {

namespace {
bool usable(const WheelSpeeds& w, double max_wheel_speed) noexcept {
  return std::isfinite(w.left) && std::isfinite(w.right) && max_wheel_speed > 0.0;
}
}  // namespace

DifferentialKinematics::DifferentialKinematics(double track_width) : track_width_(track_width) {
  require_range("track_width", track_width, range::kTrackWidth);
}

WheelSpeeds DifferentialKinematics::to_wheel_speeds(const ChassisSpeeds& chassis) const noexcept {
  const double turn = 0.5 * chassis.omega * track_width_;
  return {chassis.v - turn, chassis.v + turn};
}

ChassisSpeeds DifferentialKinematics::to_chassis_speeds(const WheelSpeeds& wheels) const noexcept {
  return {0.5 * (wheels.left + wheels.right), (wheels.right - wheels.left) / track_width_};
}

WheelSpeeds DifferentialKinematics::desaturate(const WheelSpeeds& wheels,
                                               double max_wheel_speed) noexcept {
  if (!usable(wheels, max_wheel_speed)) return {};
  const double largest = std::max(std::abs(wheels.left), std::abs(wheels.right));
  if (largest <= max_wheel_speed) return wheels;
  const double scale = max_wheel_speed / largest;
  // The larger wheel lands exactly on the limit rather than a rounding error above it.
  WheelSpeeds out{wheels.left * scale, wheels.right * scale};
  if (std::abs(wheels.left) == largest) out.left = std::copysign(max_wheel_speed, wheels.left);
  if (std::abs(wheels.right) == largest) out.right = std::copysign(max_wheel_speed, wheels.right);
  return out;
}

WheelSpeeds DifferentialKinematics::desaturate_angular_priority(const WheelSpeeds& wheels,
                                                                double max_wheel_speed) noexcept {
  if (!usable(wheels, max_wheel_speed)) return {};
  if (std::max(std::abs(wheels.left), std::abs(wheels.right)) <= max_wheel_speed) return wheels;
  double forward = 0.5 * (wheels.left + wheels.right);
  double turn = 0.5 * (wheels.right - wheels.left);
  if (std::abs(turn) >= max_wheel_speed) {
    turn = std::copysign(max_wheel_speed, turn);
    forward = 0.0;
  } else {
    const double room = max_wheel_speed - std::abs(turn);
    forward = std::clamp(forward, -room, room);
  }
  return {forward - turn, forward + turn};
}

}  // namespace tread
