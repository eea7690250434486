#pragma once
/**
 * @file
 * PID gains in the parallel and the series form, and the conversions between them.
 */
#include <limits>

namespace tread {

/**
 * Gains of the parallel (non-interactive) form u = kp*e + ki*∫e dt + kd*de/dt + kf*r.
 * All gains finite and in [0, 1e6] (include/tread/ranges.hpp). Units: output per error unit (kp), per error-unit-second (ki),
 * output-seconds per error unit (kd), output per setpoint unit (kf).
 */
struct PidGains {
  double kp = 0.0;  ///< proportional gain, output / error
  double ki = 0.0;  ///< integral gain, output / (error * s)
  double kd = 0.0;  ///< derivative gain, output * s / error
  double kf = 0.0;  ///< setpoint feedforward gain, output / setpoint
  constexpr bool operator==(const PidGains&) const = default;
};

/**
 * Gains of the seed paper's "series/interactive" form u = k * (e + (1/ti) ∫e dt + td de/dt)
 * (plus kf*r), that is kp = k, ki = k/ti, kd = k*td.
 *
 * Textbooks (Åström and Hägglund) call this the standard or ISA form; the classical interacting
 * form k'(1 + 1/(s ti'))(1 + s td') is a different parameterization and is not this struct.
 */
struct SeriesGains {
  double k = 0.0;                                         ///< overall gain, output / error, >= 0
  double ti = std::numeric_limits<double>::infinity();    ///< integral time, s, > 0; inf = no I
  double td = 0.0;                                        ///< derivative time, s, >= 0
  double kf = 0.0;                                        ///< setpoint feedforward, >= 0
  constexpr bool operator==(const SeriesGains&) const = default;
};

/**
 * Converts series gains to parallel gains: kp = k, ki = k/ti (0 when ti = inf), kd = k*td.
 * @throws InvalidArgument when a gain is negative or not finite, or ti is not > 0.
 */
PidGains to_parallel(const SeriesGains& gains);

/**
 * Converts parallel gains to series gains: k = kp, ti = kp/ki (inf when ki = 0), td = kd/kp.
 * @throws InvalidArgument when a gain is invalid, or kp = 0 while ki or kd is not (the series
 *   form cannot express an I or D term without P).
 */
SeriesGains to_series(const PidGains& gains);

/**
 * Throws unless every gain is finite and in [0, 1e6].
 * @param gains the gains to check.
 * @param prefix put before each field name in the message, e.g. "schedule[2]." gives
 *   "schedule[2].kp must be finite and in [0, 1e+06], got -1".
 * @throws InvalidArgument naming the first bad gain.
 */
void validate_gains(const PidGains& gains, const char* prefix = "");

}  // namespace tread
