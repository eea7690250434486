#include "tread/pursuit/lookahead.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {

void LookaheadConfig::validate(std::string_view prefix) const {
  const std::string p(prefix);
  require_range(p + "distance", distance, range::kLength);
  require_range(p + "speed_gain", speed_gain, range::kGain);
  require_range(p + "error_gain", error_gain, range::kGain);
  require_range(p + "min_distance", min_distance, range::kLength);
  if (!(max_distance <= range::kLength.max && max_distance >= min_distance)) {
    throw_invalid(p + "max_distance", "<= 1e+06 and >= min_distance (" + format_number(min_distance) + ")",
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
