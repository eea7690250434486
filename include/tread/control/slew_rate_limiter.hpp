#pragma once
/** @file SlewRateLimiter: bounds how fast a command may change. */

namespace tread {

/**
 * Limits the rate of change of a value (a drive command, a voltage) to max_rate per second.
 * @code
 * tread::SlewRateLimiter ramp{24.0};            // at most 24 V/s
 * double volts = ramp.update(12.0, 0.01);       // 0.24 V on the first tick
 * @endcode
 */
class SlewRateLimiter {
 public:
  /**
   * @param max_rate largest change per second, units/s, in [1e-6, 1e6] or inf (no limit).
   * @param initial_value the starting value, finite.
   * @throws InvalidArgument "max_rate must be in [1e-06, 1e+06] or inf (no limit), got 0", "initial_value must be finite, got nan".
   */
  explicit SlewRateLimiter(double max_rate, double initial_value = 0.0);
  /**
   * Moves toward target by at most max_rate*dt.
   * @param dt seconds, kMinDt to kMaxDt (tread/tick.hpp).
   * @return the new value; unchanged (and rejected() set) when target is not finite or dt is
   *         outside its range.
   */
  double update(double target, double dt) noexcept;
  /** The last update's input was rejected and the value held. */
  bool rejected() const noexcept { return rejected_; }
  /** Jumps to value (ignored unless finite). */
  void reset(double value = 0.0) noexcept;
  double value() const noexcept { return value_; }
  double max_rate() const noexcept { return max_rate_; }

 private:
  double max_rate_;
  double value_;
  bool rejected_ = false;
};

}  // namespace tread
