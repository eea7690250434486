#include "tread/pursuit/ramsete.hpp"

#include <cmath>

#include "tread/error.hpp"

namespace tread {

void RamseteConfig::validate() const {
  require_positive("b", b);
  if (!(std::isfinite(zeta) && zeta > 0.0 && zeta < 1.0)) throw_invalid("zeta", "finite and in (0, 1)", zeta);
}

Ramsete::Ramsete(const RamseteConfig& config) : config_(config) { config_.validate(); }

ChassisSpeeds Ramsete::calculate(const Pose2& pose, const Pose2& pose_ref, double velocity_ref,
                                 double angular_velocity_ref) const noexcept {
  const Pose2 e = pose_ref.relative_to(pose);
  const double b = config_.b;
  const double k = 2.0 * config_.zeta *
                   std::sqrt(angular_velocity_ref * angular_velocity_ref + b * velocity_ref * velocity_ref);
  // sin(x)/x with its series near 0, where the quotient loses every digit.
  const double sinc = std::abs(e.heading) < 1e-9 ? 1.0 - e.heading * e.heading / 6.0
                                                 : std::sin(e.heading) / e.heading;
  return {velocity_ref * std::cos(e.heading) + k * e.x,
          angular_velocity_ref + k * e.heading + b * velocity_ref * sinc * e.y};
}

}  // namespace tread
