#include "tread/control/pid_gains.hpp"

#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {

void validate_gains(const PidGains& gains, const char* prefix) {
  const std::string p(prefix);
  require_range(p + "kp", gains.kp, range::kGain);
  require_range(p + "ki", gains.ki, range::kGain);
  require_range(p + "kd", gains.kd, range::kGain);
  require_range(p + "kf", gains.kf, range::kGain);
}

namespace {
void validate_series(const SeriesGains& gains) {
  require_non_negative("k", gains.k);
  // ti = inf is the documented "no integral"; only NaN, zero and negatives are wrong.
  if (!(gains.ti > 0.0)) throw_invalid("ti", "> 0 (inf for no integral)", gains.ti);
  require_non_negative("td", gains.td);
  require_non_negative("kf", gains.kf);
}
}  // namespace

PidGains to_parallel(const SeriesGains& gains) {
  validate_series(gains);
  return {.kp = gains.k,
          .ki = std::isinf(gains.ti) ? 0.0 : gains.k / gains.ti,
          .kd = gains.k * gains.td,
          .kf = gains.kf};
}

SeriesGains to_series(const PidGains& gains) {
  validate_gains(gains);
  if (gains.kp == 0.0 && (gains.ki > 0.0 || gains.kd > 0.0)) {
    throw_invalid("kp", "> 0 to express ki or kd in series form", gains.kp);
  }
  return {.k = gains.kp,
          .ti = gains.ki == 0.0 ? std::numeric_limits<double>::infinity() : gains.kp / gains.ki,
          .td = gains.kp == 0.0 ? 0.0 : gains.kd / gains.kp,
          .kf = gains.kf};
}

}  // namespace tread
