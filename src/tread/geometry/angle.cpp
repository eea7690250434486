#include "tread/geometry/angle.hpp"

#include <cmath>

namespace tread {

double detail::wrap_angle_slow(double angle) noexcept {
  // remainder() is exact and lands in [-π, π]; move the closed end to +π.
  double wrapped = std::remainder(angle, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace tread
