#include "tread/control/gain_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {

GainSchedule::GainSchedule(std::vector<GainScheduleEntry> entries) : entries_(std::move(entries)) {
  if (entries_.empty()) throw_invalid("schedule size", ">= 1", 0.0);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const std::string name = "schedule[" + std::to_string(i) + "].";
    require_range(name + "key", entries_[i].key, range::kScheduleKey);
    if (i > 0 && !(entries_[i].key > entries_[i - 1].key)) {
      throw_invalid(name + "key",
                    "finite and > " + format_number(entries_[i - 1].key) + " (the previous key)",
                    entries_[i].key);
    }
    validate_gains(entries_[i].gains, name.c_str());
  }
}

PidGains GainSchedule::gains_at(double x) const noexcept {
  const GainScheduleEntry& first = entries_.front();
  const GainScheduleEntry& last = entries_.back();
  if (!(x > first.key)) return first.gains;  // also NaN
  if (x >= last.key) return last.gains;
  // First row with key > x; x lies in [upper - 1, upper).
  auto upper = std::upper_bound(entries_.begin(), entries_.end(), x,
                                [](double value, const GainScheduleEntry& e) { return value < e.key; });
  const GainScheduleEntry& hi = *upper;
  const GainScheduleEntry& lo = *(upper - 1);
  const double t = (x - lo.key) / (hi.key - lo.key);
  auto lerp = [t](double a, double b) { return a + t * (b - a); };
  return {.kp = lerp(lo.gains.kp, hi.gains.kp),
          .ki = lerp(lo.gains.ki, hi.gains.ki),
          .kd = lerp(lo.gains.kd, hi.gains.kd),
          .kf = lerp(lo.gains.kf, hi.gains.kf)};
}

}  // namespace tread
