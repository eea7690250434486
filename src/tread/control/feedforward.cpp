#include "tread/control/feedforward.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/** sign(v), or sign(a) while |v| <= deadband, or 0. */
double friction_sign(double velocity, double acceleration, double deadband) noexcept {
  const double x = std::abs(velocity) > deadband ? velocity : acceleration;
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

MotorFeedforward::MotorFeedforward(double ks, double kv, double ka, double velocity_deadband)
    : ks_(ks), kv_(kv), ka_(ka), velocity_deadband_(velocity_deadband) {
  require_range("ks", ks, range::kGain);
  require_range("kv", kv, range::kGain);
  require_range("ka", ka, range::kGain);
  require_range("velocity_deadband", velocity_deadband, range::kSpeed);
}

double MotorFeedforward::calculate(double velocity, double acceleration) const noexcept {
  if (!(std::isfinite(velocity) && std::isfinite(acceleration))) return 0.0;
  const double volts = ks_ * friction_sign(velocity, acceleration, velocity_deadband_) +
                       kv_ * velocity + ka_ * acceleration;
  return std::isfinite(volts) ? volts : 0.0;
}

double MotorFeedforward::max_velocity(double max_voltage, double acceleration) const noexcept {
  if (!(std::isfinite(max_voltage) && std::isfinite(acceleration))) return 0.0;
  const double spare = max_voltage - ks_ - ka_ * acceleration;
  if (!(spare > 0.0)) return 0.0;
  return kv_ > 0.0 ? spare / kv_ : kInf;
}

double MotorFeedforward::max_acceleration(double max_voltage, double velocity) const noexcept {
  if (!(std::isfinite(max_voltage) && std::isfinite(velocity))) return 0.0;
  const double spare = max_voltage - ks_ - kv_ * velocity;
  if (ka_ > 0.0) return spare / ka_;
  return spare >= 0.0 ? kInf : -kInf;
}

DifferentialFeedforward::DifferentialFeedforward(const DifferentialFeedforwardConfig& config)
    : config_(config) {
  require_range("ks", config.ks, range::kGain);
  require_range("kv_linear", config.kv_linear, range::kGain);
  require_range("ka_linear", config.ka_linear, range::kGain);
  require_range("kv_angular", config.kv_angular, range::kGain);
  require_range("ka_angular", config.ka_angular, range::kGain);
  require_range("track_width", config.track_width, range::kTrackWidth);
  require_range("velocity_deadband", config.velocity_deadband, range::kSpeed);
}

DifferentialFeedforward DifferentialFeedforward::from_wheel(const MotorFeedforward& side,
                                                            double track_width) {
  require_range("track_width", track_width, range::kTrackWidth);
  const double half = 0.5 * track_width;
  return DifferentialFeedforward({.ks = side.ks(),
                                  .kv_linear = side.kv(),
                                  .ka_linear = side.ka(),
                                  .kv_angular = side.kv() * half,
                                  .ka_angular = side.ka() * half,
                                  .track_width = track_width,
                                  .velocity_deadband = side.velocity_deadband()});
}

double DifferentialFeedforward::static_term(double side_velocity,
                                            double side_acceleration) const noexcept {
  return config_.ks * friction_sign(side_velocity, side_acceleration, config_.velocity_deadband);
}

WheelVoltages DifferentialFeedforward::calculate(double v, double omega, double a,
                                                 double alpha) const noexcept {
  if (!(std::isfinite(v) && std::isfinite(omega) && std::isfinite(a) && std::isfinite(alpha))) {
    return {};
  }
  const double half = 0.5 * config_.track_width;
  const double common = config_.kv_linear * v + config_.ka_linear * a;
  const double differential = config_.kv_angular * omega + config_.ka_angular * alpha;
  WheelVoltages out{
      .left = common - differential + static_term(v - omega * half, a - alpha * half),
      .right = common + differential + static_term(v + omega * half, a + alpha * half)};
  if (!(std::isfinite(out.left) && std::isfinite(out.right))) return {};
  return out;
}

WheelVoltages DifferentialFeedforward::calculate_wheels(double left_velocity,
                                                        double right_velocity,
                                                        double left_acceleration,
                                                        double right_acceleration) const noexcept {
  const double w = config_.track_width;
  return calculate(0.5 * (left_velocity + right_velocity), (right_velocity - left_velocity) / w,
                   0.5 * (left_acceleration + right_acceleration),
                   (right_acceleration - left_acceleration) / w);
}

}  // namespace tread
