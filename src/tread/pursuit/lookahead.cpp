#include "tread/pursuit/lookahead.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tread/error.hpp"

namespace tread {

void LookaheadConfig::validate(std::string_view prefix) const {
  const std::string p(prefix);
  require_positive(p + "distance", distance);
  require_non_negative(p + "speed_gain", speed_gain);
  require_non_negative(p + "error_gain", error_gain);
  require_positive(p + "min_distance", min_distance);
  if (!(std::isfinite(max_distance) && max_distance >= min_distance)) {
    throw_invalid(p + "max_distance", "finite and >= min_distance (" + format_number(min_distance) + ")",
                  max_distance);
  }
}

double lookahead_distance(const LookaheadConfig& config, double speed,
                          double cross_track_error) noexcept {
  const double v = std::isfinite(speed) ? std::abs(speed) : 0.0;
  const double e = std::isfinite(cross_track_error) ? std::abs(cross_track_error) : 0.0;
  const double l = config.distance + config.speed_gain * v + config.error_gain * e;
  return std::clamp(l, config.min_distance, config.max_distance);
}

}  // namespace tread
