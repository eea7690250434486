#include "tread/control/slew_rate_limiter.hpp"

#include <algorithm>
#include <cmath>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/tick.hpp"

namespace tread {

SlewRateLimiter::SlewRateLimiter(double max_rate, double initial_value)
    : max_rate_(max_rate), value_(initial_value) {
  require_limit("max_rate", max_rate);
  require_finite("initial_value", initial_value);
}

double SlewRateLimiter::update(double target, double dt) noexcept {
  rejected_ = !(std::isfinite(target) && valid_dt(dt));
  if (rejected_) return value_;
  const double step = max_rate_ * dt;
  value_ = std::clamp(target, value_ - step, value_ + step);
  return value_;
}

void SlewRateLimiter::reset(double value) noexcept {
  if (std::isfinite(value)) value_ = value;
}

}  // namespace tread
