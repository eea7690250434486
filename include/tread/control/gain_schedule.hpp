#pragma once
/**
 * @file
 * GainSchedule: PID gains interpolated over a scheduling variable (speed, distance to go...).
 */
#include <span>
#include <vector>

#include "tread/control/pid_gains.hpp"

namespace tread {

/** One row of a gain table: the gains that hold at one value of the scheduling variable. */
struct GainScheduleEntry {
  double key = 0.0;  ///< scheduling variable value, caller's units (m/s, m...), in [-1e6, 1e6]
  PidGains gains;    ///< the gains at key
  constexpr bool operator==(const GainScheduleEntry&) const = default;
};

/**
 * A table of PID gains over a scheduling variable, interpolated linearly between rows and
 * clamped at both ends. Validated and sized once at construction; gains_at() is noexcept and
 * allocates nothing.
 *
 * @code
 * // Softer gains at speed: kp falls from 4 at rest to 1.5 at 2 m/s and stays there above.
 * tread::GainSchedule schedule({{0.0, {.kp = 4.0, .kd = 0.2}}, {2.0, {.kp = 1.5, .kd = 0.1}}});
 * tread::PidGains at_one = schedule.gains_at(1.0);  // kp 2.75, kd 0.15
 * @endcode
 */
class GainSchedule {
 public:
  /**
   * @param entries at least one row, keys in [-1e6, 1e6] and strictly increasing, gains in [0, 1e6].
   * @throws InvalidArgument "schedule size must be >= 1, got 0",
   *   "schedule[1].key must be finite and > 2 (the previous key), got 1", or a bad gain as
   *   "schedule[1].ki must be finite and >= 0, got -1".
   */
  explicit GainSchedule(std::vector<GainScheduleEntry> entries);

  /**
   * The gains at scheduling value x: linear interpolation between the two rows around x, the
   * first or last row's gains outside the table. NaN gives the first row's gains.
   */
  PidGains gains_at(double x) const noexcept;

  /** The rows, in increasing key order. */
  std::span<const GainScheduleEntry> entries() const noexcept { return entries_; }

 private:
  std::vector<GainScheduleEntry> entries_;
};

}  // namespace tread
