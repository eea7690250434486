#pragma once
/**
 * @file
 * The lookahead distance of pure pursuit: fixed, or adaptive to the planned speed and to the
 * tracking error (docs/pursuit.md, "Lookahead").
 */
#include <string_view>

namespace tread {

/**
 * How far ahead of the robot pure pursuit aims:
 *
 *     L = clamp(distance + speed_gain |v| + error_gain |e|, min_distance, max_distance)
 *
 * with v the planned speed (m/s) and e the cross-track error (m). With both gains 0 this is
 * fixed-lookahead pure pursuit. The lookahead sets the stiffness of the steering: the feedback
 * gains are 2/L² on the lateral error and 2/L on the heading error per meter driven
 * (docs/pursuit.md, eq. 3), so a short L corrects hard and oscillates with actuator lag, a long L
 * is smooth and cuts corners (unless the planned curvature is fed forward).
 * - speed_gain keeps the correction's time constant (L / v) from shrinking at speed, where the
 *   drive's lag would make a short lookahead oscillate;
 * - error_gain lengthens L when the robot is far off the path, so it rejoins at a shallow angle
 *   instead of driving straight at the path and overshooting it (the seed paper's adaptive
 *   pursuit).
 * @code
 * tread::LookaheadConfig fixed{.distance = 0.5};
 * tread::LookaheadConfig adaptive{.distance = 0.15, .speed_gain = 0.15, .error_gain = 1.0,
 *                                 .min_distance = 0.1, .max_distance = 1.0};
 * double l = tread::lookahead_distance(adaptive, 2.0, 0.05);  // 0.15 + 0.3 + 0.05 = 0.5 m
 * @endcode
 */
struct LookaheadConfig {
  /** Base lookahead, m, finite and > 0. */
  double distance = 0.3;
  /** Extra lookahead per m/s of planned speed, s, finite and >= 0. */
  double speed_gain = 0.0;
  /** Extra lookahead per meter of cross-track error (dimensionless), finite and >= 0. */
  double error_gain = 0.0;
  /** Shortest lookahead, m, finite and > 0. */
  double min_distance = 0.05;
  /** Longest lookahead, m, finite and >= min_distance. */
  double max_distance = 2.0;

  /**
   * Checks every field.
   * @param prefix put before each field name in messages, e.g. "lookahead." gives
   *        "lookahead.distance must be finite and > 0, got 0".
   * @throws InvalidArgument naming the first bad field.
   */
  void validate(std::string_view prefix = "lookahead.") const;

  constexpr bool operator==(const LookaheadConfig&) const = default;
};

/**
 * The lookahead distance for a speed and a cross-track error (the formula of LookaheadConfig).
 * @param config a validated config.
 * @param speed planned speed, m/s (its magnitude is used).
 * @param cross_track_error m (its magnitude is used).
 * @return m, in [min_distance, max_distance]; a non-finite speed or error counts as 0.
 */
double lookahead_distance(const LookaheadConfig& config, double speed,
                          double cross_track_error) noexcept;

}  // namespace tread
