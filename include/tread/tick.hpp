#pragma once
/**
 * @file
 * The one definition of what a per-tick object accepts as a tick: the range of dt and the largest
 * reading magnitude. Pid, SlewRateLimiter, the exit conditions, EncoderOdometry,
 * TrackingWheelOdometry, PurePursuit, Follower and DrivetrainSim all check their inputs with
 * these helpers; an input outside is rejected (the last good state is held and a fault flag set),
 * never thrown on (docs/api.md, "Tick inputs").
 */

namespace tread {

/**
 * Shortest tick accepted, s. No control loop runs faster than 1 MHz; below this a finite
 * difference (v / dt, the derivative of a Pid) amplifies rounding into nonsense or infinity.
 */
inline constexpr double kMinDt = 1e-6;

/**
 * Longest tick accepted, s. A control loop that has not run for a second is not controlling:
 * integrating one such tick would move a motion's clock past its timeout in one step, or
 * extrapolate a speed over metres. The tick is rejected instead, and the next good one picks up.
 */
inline constexpr double kMaxDt = 1.0;

/**
 * Largest magnitude of a reading a per-tick object accepts, in the reading's own units (m, rad,
 * m/s, or whatever a Pid measures). Nothing physical in a robot program comes near 1e9 (a
 * billion metres, radians, or encoder ticks); a larger finite value is a corrupt reading, and
 * integrating it would lose every digit of precision the estimate had.
 */
inline constexpr double kMaxReading = 1e9;

/** True when dt is a usable tick: finite and kMinDt <= dt <= kMaxDt (false for NaN). */
constexpr bool valid_dt(double dt) noexcept { return dt >= kMinDt && dt <= kMaxDt; }

/** True when |value| <= kMaxReading (false for NaN and infinities). */
constexpr bool plausible_reading(double value) noexcept {
  return value >= -kMaxReading && value <= kMaxReading;
}

}  // namespace tread
