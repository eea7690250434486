#pragma once
/** @file Angle helpers. All angles in radians. */
#include <numbers>

namespace tread {

inline constexpr double kPi = std::numbers::pi;

/**
 * Wraps an angle to (-π, π].
 * @param angle radians, any finite value.
 * @return the equivalent angle in (-π, π]; NaN stays NaN.
 * @code
 * tread::wrap_angle(3 * tread::kPi / 2);  // -π/2
 * @endcode
 */
inline double wrap_angle(double angle) noexcept;

/** Signed smallest difference target - current, wrapped to (-π, π]. */
inline double angle_difference(double target, double current) noexcept;

namespace detail {
/** wrap_angle() for an angle outside (-π, π] (exact, by remainder()). */
double wrap_angle_slow(double angle) noexcept;
}  // namespace detail

// Inline: most angles are already in range, and remainder() costs ~20 ns (it is per sample in
// the path and trajectory builders).
inline double wrap_angle(double angle) noexcept {
  return angle > -kPi && angle <= kPi ? angle : detail::wrap_angle_slow(angle);
}

inline double angle_difference(double target, double current) noexcept {
  return wrap_angle(target - current);
}

/** Degrees to radians. */
constexpr double deg_to_rad(double degrees) noexcept { return degrees * kPi / 180.0; }
/** Radians to degrees. */
constexpr double rad_to_deg(double radians) noexcept { return radians * 180.0 / kPi; }
/** Inches to meters (exact: 1 in = 0.0254 m). */
constexpr double in_to_m(double inches) noexcept { return inches * 0.0254; }
/** Meters to inches. */
constexpr double m_to_in(double meters) noexcept { return meters / 0.0254; }

/**
 * Compass degrees, as LemLib, EZ-Template and the V5 IMU give a heading (0 = +y, clockwise
 * positive), to tread's heading (radians counter-clockwise from +x, in (-π, π]): 90 - degrees,
 * wrapped, in radians. Any number of whole turns is accepted; non-finite input gives NaN.
 * @code
 * tread::compass_deg_to_rad(0.0);    // π/2 (facing +y)
 * tread::compass_deg_to_rad(90.0);   // 0   (facing +x)
 * tread::compass_deg_to_rad(270.0);  // π   (facing -x)
 * @endcode
 */
double compass_deg_to_rad(double compass_degrees) noexcept;
/**
 * tread's heading (radians, counter-clockwise from +x) to compass degrees in [0, 360)
 * (0 = +y, clockwise positive); the inverse of compass_deg_to_rad(). Non-finite input gives NaN.
 */
double rad_to_compass_deg(double heading) noexcept;

}  // namespace tread
