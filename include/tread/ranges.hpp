#pragma once
/**
 * @file
 * The accepted range of every construction-time physical parameter, in one table, and the one
 * check that applies it.
 *
 * A sign check (`x > 0`) lets 5e-324 and 1e300 through, and those give infinite or NaN results
 * downstream (a 1e-300 m/s speed limit, a 1e300 m wheel). The ranges below are wide enough for
 * any real robot, from a VEX micro-bot to a 150 kg FRC robot or a field vehicle, yet keep every
 * product and quotient the planners and the simulator form far from overflow and underflow, so
 * finite accepted input gives finite output. docs/reliability.md lists them per entry point.
 * The per-tick dt range (kMinDt, kMaxDt) lives with the per-tick objects in tread/tick.hpp.
 *
 * @code
 * tread::require_range("wheel_radius", params.wheel_radius, tread::range::kWheelRadius);
 * // "wheel_radius must be finite and in [0.001, 1], got 5e-324"
 * @endcode
 */
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "tread/error.hpp"

namespace tread {

/** A closed range [min, max] of accepted values, in the parameter's SI unit. */
struct Range {
  double min;
  double max;
};

/** The accepted ranges, one per kind of parameter. */
namespace range {
/** Any speed, acceleration, jerk or angular-rate limit (m/s, m/s², m/s³, rad/s, rad/s²). */
inline constexpr Range kLimit{1e-6, 1e6};
/** A speed or rate that may be zero (start/end velocity, stop speed), m/s or rad/s. */
inline constexpr Range kSpeed{0.0, 1e6};
/** A position coordinate (waypoints, poses, query points), m from the field origin. */
inline constexpr Range kCoordinate{-1e6, 1e6};
/** A heading given at construction (wrapped afterwards), rad. */
inline constexpr Range kHeading{-1e6, 1e6};
/** A positive length: tolerances, windows, lookahead, spacing, m. */
inline constexpr Range kLength{1e-6, 1e6};
/** A length that may be zero (time lead distance, offsets), m. */
inline constexpr Range kNonNegativeLength{0.0, 1e6};
/** A gain (1/s, V per m/s, ...) that may be zero. */
inline constexpr Range kGain{0.0, 1e6};
/** A positive gain. */
inline constexpr Range kPositiveGain{1e-6, 1e6};
/** A duration or time constant that may be zero, s. */
inline constexpr Range kTime{0.0, 1e6};
/** A positive duration or time constant, s. */
inline constexpr Range kPositiveTime{1e-6, 1e6};
/** Wheel radius, m: 1 mm to 1 m. */
inline constexpr Range kWheelRadius{1e-3, 1.0};
/** Track width (between the wheel contact lines), m: 1 cm to 10 m. */
inline constexpr Range kTrackWidth{1e-2, 10.0};
/** Robot mass, kg: 10 g to 10 t. */
inline constexpr Range kMass{1e-2, 1e4};
/** Yaw moment of inertia, kg·m². */
inline constexpr Range kMomentOfInertia{1e-6, 1e5};
/** Gear ratio, motor turns per wheel turn. */
inline constexpr Range kGearRatio{1e-2, 1e3};
/** Battery and motor nominal voltage, V. */
inline constexpr Range kVoltage{1.0, 1e3};
/** Motor stall torque, N·m. */
inline constexpr Range kMotorTorque{1e-4, 1e4};
/** Motor stall or limit current, A. */
inline constexpr Range kMotorCurrent{1e-3, 1e5};
/** Motor free speed, rad/s (about 10 rpm to 1,000,000 rpm). */
inline constexpr Range kMotorSpeed{1.0, 1e5};
/** Encoder resolution, ticks per wheel revolution (0, for an ideal encoder, is separate). */
inline constexpr Range kEncoderTicks{1.0, 1e9};
/** A friction or traction coefficient. */
inline constexpr Range kCoefficient{0.0, 10.0};
/** A noise standard deviation or drift (rad, rad/s), >= 0. */
inline constexpr Range kNoise{0.0, 1e3};
/** A mass-like resistance per side: viscous friction N·s/m, wheel inertia kg·m². */
inline constexpr Range kResistance{0.0, 1e5};
/** A controller output bound (output_min, output_max), output units (V, duty, ...). */
inline constexpr Range kOutput{-1e6, 1e6};
/**
 * A size in the quantity's own unit that may be zero: an error tolerance, an unwind tolerance,
 * the largest integral term (error or output units).
 */
inline constexpr Range kMagnitude{0.0, 1e6};
/** A positive size in the quantity's own unit: an integral zone, a continuous-input period. */
inline constexpr Range kPositiveMagnitude{1e-6, 1e6};
/** A setpoint weight (PID b and c), dimensionless. */
inline constexpr Range kWeight{0.0, 1.0};
/** The derivative filter ratio N (Tf = Td / N), dimensionless; 5 to 20 is typical. */
inline constexpr Range kFilterRatio{1e-3, 1e3};
/** A gain-schedule key (speed, distance, ... in the scheduling variable's unit). */
inline constexpr Range kScheduleKey{-1e6, 1e6};
/** A sensor's offset from the tracking centre (tracking wheels), m: within 10 m either way. */
inline constexpr Range kOffset{-10.0, 10.0};
/** The smallest spacing of two parallel tracking wheels, m (their offsets must differ by this). */
inline constexpr double kMinWheelSpacing = 1e-2;
/** Largest plausible rotation in one odometry tick, rad: a millionth of a radian to a full turn. */
inline constexpr Range kHeadingStep{1e-6, 6.283185307179586};
/** Records kept by a telemetry ring: 262144 (43 minutes at 100 Hz, about 150 MB on a host). */
inline constexpr std::size_t kMaxTelemetryCapacity = std::size_t{1} << 18;
/**
 * Ticks one run_closed_loop call may simulate: 500,000 (83 minutes at 100 Hz). Each tick keeps a
 * record of about 0.7 kB, so this bounds the run's memory to about 350 MB.
 */
inline constexpr std::size_t kMaxClosedLoopTicks = 500'000;
/** Samples path_from_trajectory may produce: 1,000,000 (about 56 MB). */
inline constexpr std::size_t kMaxPathSamples = 1'000'000;
/** Sweeps an iterative smoother may run (max_iterations). */
inline constexpr std::size_t kMaxIterations = 1'000'000;
}  // namespace range

/** "finite and in [min, max]" (the rule text of require_range's message). */
inline std::string range_rule(Range r) {
  return "finite and in [" + format_number(r.min) + ", " + format_number(r.max) + "]";
}

/**
 * Throws unless value is finite and in r.
 * @throws InvalidArgument "<parameter> must be finite and in [<min>, <max>], got <value>".
 */
inline void require_range(std::string_view parameter, double value, Range r,
                          std::optional<std::size_t> index = std::nullopt) {
  if (!(std::isfinite(value) && value >= r.min && value <= r.max)) {
    throw_invalid(parameter, range_rule(r), value, index);
  }
}

/**
 * Throws unless value is in r or equals also (a value with a meaning of its own: infinity for
 * "no limit", 0 for "ideal" or "inherit").
 * @param meaning what `also` stands for, in the message: "in [1e-06, 1e+06] or inf (no limit)".
 */
inline void require_range_or(std::string_view parameter, double value, Range r, double also,
                             std::string_view meaning, std::optional<std::size_t> index = std::nullopt) {
  if (value == also) return;
  if (!(std::isfinite(value) && value >= r.min && value <= r.max)) {
    throw_invalid(parameter,
                  "in [" + format_number(r.min) + ", " + format_number(r.max) + "] or " + format_number(also) +
                      " (" + std::string(meaning) + ")",
                  value, index);
  }
}

/** A limit that may be left at infinity: in range::kLimit or inf (no limit). */
inline void require_limit(std::string_view parameter, double value, std::optional<std::size_t> index = std::nullopt) {
  require_range_or(parameter, value, range::kLimit, std::numeric_limits<double>::infinity(), "no limit", index);
}

}  // namespace tread
