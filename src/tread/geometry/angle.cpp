#include "tread/geometry/angle.hpp"

#include <cmath>

namespace tread {

double detail::wrap_angle_slow(double angle) noexcept {
  // remainder() is exact and lands in [-π, π]; move the closed end to +π.
  double wrapped = std::remainder(angle, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

double compass_deg_to_rad(double compass_degrees) noexcept {
  // Wrapped in degrees first, so whole-degree headings (the named ones) convert exactly.
  double degrees = std::remainder(90.0 - compass_degrees, 360.0);  // [-180, 180], NaN if not finite
  if (degrees <= -180.0) degrees += 360.0;
  return degrees == 180.0 ? kPi : deg_to_rad(degrees);
}

double rad_to_compass_deg(double heading) noexcept {
  double degrees = std::fmod(90.0 - rad_to_deg(heading), 360.0);  // (-360, 360), NaN if not finite
  if (degrees < 0.0) degrees += 360.0;
  if (degrees >= 360.0) degrees = 0.0;  // a tiny negative value rounds up to 360
  return degrees + 0.0;                 // never -0
}

}  // namespace tread
