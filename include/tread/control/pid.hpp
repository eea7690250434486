#pragma once
/**
 * @file
 * PID / PIDF feedback controller with output limits, anti-windup, a filtered derivative,
 * setpoint weighting, continuous (angle) input, an output slew limit and gain scheduling.
 *
 * The control law, per tick of length dt (seconds), with r the setpoint and y the measurement
 * (docs/tuning.md explains each part and how to tune it):
 *
 *     e  = r - y                          (wrapped to (-period/2, period/2] for continuous input)
 *     P  = kp * (b*r - y)                 (b = setpoint_weight_p; b = 1 is plain error)
 *     I += ki * e * dt                    (subject to the anti-windup mode and integral_zone)
 *     D  = filtered kd * d(c*r - y)/dt    (c = 0: on measurement, c = 1: on error)
 *     F  = kf * r + feedforward           (the PIDF term, plus an optional external input)
 *     u  = P + I + D + F, then clamped to [output_min, output_max] and slew-limited.
 *
 * I is kept as the integral *term* (already multiplied by ki), so a gain change from a schedule
 * never makes the output jump.
 */
#include <limits>
#include <optional>

#include "tread/control/gain_schedule.hpp"

namespace tread {

/**
 * How the integral term is kept from winding up while the output saturates.
 *
 * All modes work together with PidConfig::integral_zone and PidConfig::max_integral.
 */
enum class AntiWindup {
  /** No protection: the integral keeps accumulating while the output is saturated. */
  none,
  /**
   * Conditional integration: on a tick where the limited output differs from the unlimited
   * one and the error pushes further into that limit, the integral is not advanced.
   */
  clamping,
  /**
   * Back-calculation: the integral is fed (u_applied - u_unlimited) / tracking_time besides
   * ki * e, so it is pulled back while the output saturates. See PidConfig::tracking_time.
   */
  back_calculation,
  /**
   * The seed paper's "unwind": the integral is reset to zero whenever it pushes against the
   * current error (which happens right after the error changes sign) or |e| <= unwind_tolerance;
   * between resets it integrates conditionally as clamping does ("unwind ... using clamping").
   * Meant for point-to-point moves; do not use it where the integral must hold a steady bias
   * (gravity, friction in a velocity loop): every zero crossing throws that bias away.
   */
  unwind,
};

/** What the derivative term differentiates. */
enum class DerivativeOn {
  /**
   * -y: no derivative kick when the setpoint steps (the default). Same as error with c = 0.
   */
  measurement,
  /** c*r - y (c = PidConfig::setpoint_weight_d, 1 by default, which is the plain error). */
  error,
};

/** Every setting of a Pid except its gains. Defaults give a plain PID with no limits. */
struct PidConfig {
  /** Lowest output, output units: in [-1e6, 1e6] or -inf for none. Must be < output_max. */
  double output_min = -std::numeric_limits<double>::infinity();
  /** Highest output, output units: in [-1e6, 1e6] or inf for none. */
  double output_max = std::numeric_limits<double>::infinity();
  /** Integral anti-windup strategy. */
  AntiWindup anti_windup = AntiWindup::clamping;
  /**
   * Back-calculation tracking time constant Tt, seconds, in [1e-6, 1e6]. Unset: sqrt(Ti*Td) = sqrt(kd/ki)
   * when kd > 0, else Ti = kp/ki (Åström and Hägglund's rule of thumb), evaluated with the gains
   * of the tick. Per tick the correction is min(dt/Tt, 1) * (u_applied - u_unlimited), so a tiny
   * Tt (or kp = 0) moves the integral just enough to bring u back to the limit, never past it.
   */
  std::optional<double> tracking_time{};
  /** Error magnitude at or under which unwind resets the integral, error units, in [0, 1e6]. */
  double unwind_tolerance = 0.0;
  /**
   * Integral zone, error units, in [1e-6, 1e6]: while |e| > integral_zone the integral is reset to zero and
   * does not accumulate, so it only acts near the setpoint. inf (default) turns it off.
   */
  double integral_zone = std::numeric_limits<double>::infinity();
  /** Largest |I| term, output units, in [0, 1e6]; inf (default) for none. */
  double max_integral = std::numeric_limits<double>::infinity();
  /** Whether D acts on the measurement (no setpoint kick) or on the (weighted) error. */
  DerivativeOn derivative_on = DerivativeOn::measurement;
  /**
   * Time constant Tf of the first-order low-pass on the D term, seconds, in [0, 1e6] (0 = unfiltered).
   * The filtered term obeys Tf dD/dt + D = kd ds/dt, discretized with backward Euler so it is
   * stable for every dt.
   */
  double derivative_filter_time = 0.0;
  /**
   * Alternative to derivative_filter_time: Tf = Td/N = kd/(kp*N), in [1e-3, 1e3] or 0 (unused; 5 to 20 is
   * typical). Only one of the two may be set; needs kp >= 1e-6 wherever kd > 0.
   */
  double derivative_filter_n = 0.0;
  /** Setpoint weight b on P, in [0, 1]. Below 1 softens the response to setpoint steps. */
  double setpoint_weight_p = 1.0;
  /** Setpoint weight c on D when derivative_on == error, in [0, 1]. */
  double setpoint_weight_d = 1.0;
  /**
   * Period of a continuous (wrapping) input, measurement units, in [1e-6, 1e6] or 0 (default) = not
   * continuous, 2π for headings in radians. The error and the derivative's differences are
   * wrapped to (-period/2, period/2]. Setpoint weights must be 1 with continuous input.
   */
  double continuous_period = 0.0;
  /** Largest output change per second, output units / s, in [1e-6, 1e6]; inf (default) for none. */
  double max_output_rate = std::numeric_limits<double>::infinity();
};

/** Optional per-tick inputs besides setpoint, measurement and dt. */
struct PidInputs {
  /** Added to the output before limiting (e.g. a MotorFeedforward voltage), output units. */
  double feedforward = 0.0;
  /**
   * Value of the scheduling variable (speed, distance to go...) for a Pid built from a
   * GainSchedule. Unset: the gains of the last scheduled tick are kept (the first entry's gains
   * before any). Ignored without a schedule.
   */
  std::optional<double> scheduling_variable{};
};

/** What the last Pid::update did, for graphs and telemetry. */
struct PidTerms {
  double p = 0.0;          ///< proportional term, output units
  double i = 0.0;          ///< integral term after this tick's update, output units
  double d = 0.0;          ///< derivative term (filtered), output units
  double f = 0.0;          ///< kf * setpoint + external feedforward, output units
  double output = 0.0;     ///< the returned output after limits and slew, output units
  double error = 0.0;      ///< setpoint - measurement (wrapped for continuous input)
  bool saturated = false;  ///< the output limits or the slew limit changed this tick's output
  /**
   * The last update was rejected (dt outside [kMinDt, kMaxDt], an input non-finite or beyond
   * kMaxReading, or an overflow; tread/tick.hpp): the output was held.
   */
  bool fault = false;
  constexpr bool operator==(const PidTerms&) const = default;
};

/**
 * A PID/PIDF controller. Per-tick: update() is noexcept, allocates nothing and never returns NaN.
 *
 * @code
 * tread::Pid heading_pid({.kp = 2.0, .kd = 0.1},
 *                        {.output_min = -12.0, .output_max = 12.0,
 *                         .continuous_period = 2 * tread::kPi});
 * double volts = heading_pid.update(target_heading, imu_heading, 0.01);
 * double integral_term = heading_pid.terms().i;  // for a graph
 * @endcode
 */
class Pid {
 public:
  /**
   * A controller with fixed parallel gains.
   * @throws InvalidArgument naming the parameter and value for a negative or non-finite gain,
   *   output_max <= output_min, or any other invalid PidConfig field.
   */
  explicit Pid(const PidGains& gains, const PidConfig& config = {});
  /**
   * A controller with fixed series gains k, ti, td (converted with to_parallel; a named factory
   * so that `{.kf = 1}` is never ambiguous between the two gain structs).
   * @code
   * auto pid = tread::Pid::series({.k = 2.0, .ti = 0.5, .td = 0.05});  // kp 2, ki 4, kd 0.1
   * @endcode
   * @throws InvalidArgument as to_parallel() and the PidGains constructor.
   */
  static Pid series(const SeriesGains& gains, const PidConfig& config = {});
  /**
   * A gain-scheduled controller: each tick uses schedule.gains_at(inputs.scheduling_variable).
   * @throws InvalidArgument for an invalid PidConfig.
   */
  explicit Pid(GainSchedule schedule, const PidConfig& config = {});

  /**
   * One control tick.
   * @param setpoint target, measurement units, |setpoint| <= kMaxReading (1e9, tread/tick.hpp).
   * @param measurement current value, measurement units, |measurement| <= kMaxReading.
   * @param dt time since the last tick, seconds, kMinDt (1e-6) to kMaxDt (1).
   * @return the output, within [output_min, output_max]. When dt or an input is outside its
   *   range (NaN included) the previous output is returned unchanged, nothing else changes,
   *   and terms().fault is set.
   */
  double update(double setpoint, double measurement, double dt) noexcept;
  /** As above, with an external feedforward and/or a scheduling variable. */
  double update(double setpoint, double measurement, double dt, const PidInputs& inputs) noexcept;

  /** Forgets the integral, the derivative history, the filter and the last output. */
  void reset() noexcept;

  /** The terms of the last update (all zero before the first). */
  const PidTerms& terms() const noexcept { return terms_; }
  /** The gains used by the last update (for a schedule: the interpolated ones). */
  const PidGains& gains() const noexcept { return gains_; }
  /** The configuration, as validated at construction. */
  const PidConfig& config() const noexcept { return config_; }
  /** The gain schedule, when the controller has one. */
  const std::optional<GainSchedule>& schedule() const noexcept { return schedule_; }

 private:
  double limit(double u, double dt) const noexcept;
  double initial_output() const noexcept;

  PidConfig config_;
  std::optional<GainSchedule> schedule_;
  PidGains gains_;
  PidTerms terms_;
  double integral_ = 0.0;           // the I term, output units
  double derivative_ = 0.0;         // the filtered D term, output units
  double previous_signal_ = 0.0;    // the signal D differentiates, at the last tick
  bool has_previous_ = false;
};

}  // namespace tread
