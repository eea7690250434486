#include "tread/follow/wheel_drive.hpp"

#include <algorithm>
#include <cmath>

namespace tread {

WheelDrive::WheelDrive(const DifferentialFeedforwardConfig& feedforward, const PidGains& gains,
                       const PidConfig& config, double battery_voltage)
    : feedforward_(feedforward), left_pid_(gains, config), right_pid_(gains, config), battery_voltage_(battery_voltage) {}

WheelDriveOutput WheelDrive::update(double left_target, double right_target, double left_acceleration,
                                    double right_acceleration, double left_measured, double right_measured,
                                    double dt) noexcept {
  WheelDriveOutput out;
  out.feedforward = feedforward_.calculate_wheels(left_target, right_target, left_acceleration, right_acceleration);
  const double left = left_pid_.update(left_target, left_measured, dt, {.feedforward = out.feedforward.left});
  const double right = right_pid_.update(right_target, right_measured, dt, {.feedforward = out.feedforward.right});
  out.left_pid = left_pid_.terms();
  out.right_pid = right_pid_.terms();
  // Never a NaN, never more than the battery.
  const auto safe = [&](double volts) noexcept {
    if (!std::isfinite(volts)) {
      out.voltage_limited = true;
      return 0.0;
    }
    if (std::abs(volts) > battery_voltage_) out.voltage_limited = true;
    return std::clamp(volts, -battery_voltage_, battery_voltage_);
  };
  out.left_voltage = safe(left);
  out.right_voltage = safe(right);
  return out;
}

WheelDriveOutput WheelDrive::stop() noexcept {
  left_pid_.reset();
  right_pid_.reset();
  return {};
}

}  // namespace tread
