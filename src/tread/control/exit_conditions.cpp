#include "tread/control/exit_conditions.hpp"

#include <cmath>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/tick.hpp"

namespace tread {

namespace {
// Sums of dt drift by an ulp or so; a millionth of a millisecond is far below any tick.
constexpr double kTimeSlack = 1e-9;
}  // namespace

ErrorExit::ErrorExit(double tolerance, double duration) : tolerance_(tolerance), duration_(duration) {
  require_range("tolerance", tolerance, range::kMagnitude);
  require_range("duration", duration, range::kTime);
}

bool ErrorExit::update(double error, double dt) noexcept {
  rejected_ = !valid_dt(dt);
  if (!rejected_) {
    if (std::abs(error) <= tolerance_) {  // false for NaN
      // The first tick within starts the clock; each later one extends it by its dt.
      time_ = within_ ? time_ + dt : 0.0;
      within_ = true;
    } else {
      within_ = false;
      time_ = 0.0;
    }
  }
  return within_ && time_ >= duration_ - kTimeSlack;
}

void ErrorExit::reset() noexcept {
  time_ = 0.0;
  within_ = false;
  rejected_ = false;
}

SpeedExit::SpeedExit(double max_speed, double duration)
    : below_((require_range("max_speed", max_speed, range::kSpeed), max_speed), duration) {}

bool SpeedExit::update(double speed, double dt) noexcept { return below_.update(speed, dt); }

void SpeedExit::reset() noexcept { below_.reset(); }

TimeoutExit::TimeoutExit(double timeout) : timeout_(timeout) { require_range("timeout", timeout, range::kPositiveTime); }

bool TimeoutExit::update(double dt) noexcept {
  rejected_ = !valid_dt(dt);
  if (!rejected_) elapsed_ += dt;
  return elapsed_ >= timeout_ - kTimeSlack;
}

ExitConditions::ExitConditions(std::optional<ErrorExit> error, std::optional<SpeedExit> speed,
                               std::optional<TimeoutExit> timeout)
    : error_(error), speed_(speed), timeout_(timeout) {
  if (!error_ && !speed_ && !timeout_) {
    throw_invalid_message("ExitConditions needs at least one of error, speed or timeout");
  }
}

ExitReason ExitConditions::update(double error, double speed, double dt) noexcept {
  rejected_ = !valid_dt(dt);
  // Every condition sees every tick, so their clocks stay true even after one fires.
  const bool error_done = error_ && error_->update(error, dt);
  const bool speed_done = speed_ && speed_->update(speed, dt);
  const bool timed_out = timeout_ && timeout_->update(dt);
  if (reason_ == ExitReason::none) {
    if (error_done) {
      reason_ = ExitReason::error_within_tolerance;
    } else if (speed_done) {
      reason_ = ExitReason::speed_below_threshold;
    } else if (timed_out) {
      reason_ = ExitReason::timeout;
    }
  }
  return reason_;
}

void ExitConditions::reset() noexcept {
  if (error_) error_->reset();
  if (speed_) speed_->reset();
  if (timeout_) timeout_->reset();
  reason_ = ExitReason::none;
  rejected_ = false;
}

}  // namespace tread
