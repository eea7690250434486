#include "tread/control/pid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/tick.hpp"

namespace tread {

namespace {

bool is_finite(double x) noexcept { return std::isfinite(x); }

/** x wrapped to (-period/2, period/2]; period 0 leaves x unchanged. */
double wrap_to_period(double x, double period) noexcept {
  if (period == 0.0) return x;
  double wrapped = std::remainder(x, period);  // exact, in [-period/2, period/2]
  if (wrapped <= -0.5 * period) wrapped += period;
  return wrapped;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

void validate_limits(const PidConfig& c) {
  require_range_or("output_min", c.output_min, range::kOutput, -kInf, "no limit");
  require_range_or("output_max", c.output_max, range::kOutput, kInf, "no limit");
  if (!(c.output_max > c.output_min)) {
    throw_invalid("output_max", "> output_min (" + format_number(c.output_min) + ")", c.output_max);
  }
  require_limit("max_output_rate", c.max_output_rate);
}

void validate_integral(const PidConfig& c) {
  switch (c.anti_windup) {
    case AntiWindup::none:
    case AntiWindup::clamping:
    case AntiWindup::back_calculation:
    case AntiWindup::unwind:
      break;
    default:
      throw_invalid("anti_windup", "a listed AntiWindup mode", static_cast<double>(c.anti_windup));
  }
  if (c.tracking_time) require_range("tracking_time", *c.tracking_time, range::kPositiveTime);
  require_range("unwind_tolerance", c.unwind_tolerance, range::kMagnitude);
  require_range_or("integral_zone", c.integral_zone, range::kPositiveMagnitude, kInf, "none");
  require_range_or("max_integral", c.max_integral, range::kMagnitude, kInf, "none");
}

void validate_derivative(const PidConfig& c) {
  if (c.derivative_on != DerivativeOn::measurement && c.derivative_on != DerivativeOn::error) {
    throw_invalid("derivative_on", "a listed DerivativeOn value", static_cast<double>(c.derivative_on));
  }
  require_range("derivative_filter_time", c.derivative_filter_time, range::kTime);
  require_range_or("derivative_filter_n", c.derivative_filter_n, range::kFilterRatio, 0.0, "unused");
  if (c.derivative_filter_time > 0.0 && c.derivative_filter_n > 0.0) {
    throw_invalid("derivative_filter_n", "0 when derivative_filter_time is set",
                  c.derivative_filter_n);
  }
}

void validate_setpoint_handling(const PidConfig& c) {
  require_range("setpoint_weight_p", c.setpoint_weight_p, range::kWeight);
  require_range("setpoint_weight_d", c.setpoint_weight_d, range::kWeight);
  require_range_or("continuous_period", c.continuous_period, range::kPositiveMagnitude, 0.0,
                   "not continuous");
  if (c.continuous_period > 0.0) {
    if (c.setpoint_weight_p != 1.0) {
      throw_invalid("setpoint_weight_p", "1 when continuous_period is set", c.setpoint_weight_p);
    }
    if (c.derivative_on == DerivativeOn::error && c.setpoint_weight_d != 1.0) {
      throw_invalid("setpoint_weight_d", "1 when continuous_period is set", c.setpoint_weight_d);
    }
  }
}

void validate_config(const PidConfig& c) {
  validate_limits(c);
  validate_integral(c);
  validate_derivative(c);
  validate_setpoint_handling(c);
}

/** Td = kd/kp is needed for derivative_filter_n; it does not exist without P. */
void validate_filter_n(const PidConfig& c, const PidGains& g, const std::string& prefix) {
  // Tf = kd / (kp N) must stay finite: kp is at least the smallest positive gain.
  if (c.derivative_filter_n > 0.0 && g.kd > 0.0 && !(g.kp >= range::kPositiveGain.min)) {
    throw_invalid(prefix + "kp",
                  ">= " + format_number(range::kPositiveGain.min) + " when derivative_filter_n is set and kd > 0",
                  g.kp);
  }
}

}  // namespace

Pid::Pid(const PidGains& gains, const PidConfig& config) : config_(config), gains_(gains) {
  validate_gains(gains);
  validate_config(config_);
  validate_filter_n(config_, gains_, "");
  reset();
}

Pid Pid::series(const SeriesGains& gains, const PidConfig& config) {
  return Pid(to_parallel(gains), config);
}

Pid::Pid(GainSchedule schedule, const PidConfig& config)
    : config_(config), schedule_(std::move(schedule)) {
  validate_config(config_);
  const auto entries = schedule_->entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    validate_filter_n(config_, entries[i].gains, "schedule[" + std::to_string(i) + "].");
  }
  gains_ = entries.front().gains;
  reset();
}

double Pid::initial_output() const noexcept {
  return std::clamp(0.0, config_.output_min, config_.output_max);
}

void Pid::reset() noexcept {
  integral_ = 0.0;
  derivative_ = 0.0;
  previous_signal_ = 0.0;
  has_previous_ = false;
  terms_ = PidTerms{};
  terms_.output = initial_output();
}

double Pid::limit(double u, double dt) const noexcept {
  double limited = std::clamp(u, config_.output_min, config_.output_max);
  if (!std::isinf(config_.max_output_rate)) {
    const double step = config_.max_output_rate * dt;
    limited = std::clamp(limited, terms_.output - step, terms_.output + step);
  }
  return limited;
}

double Pid::update(double setpoint, double measurement, double dt) noexcept {
  return update(setpoint, measurement, dt, PidInputs{});
}

double Pid::update(double setpoint, double measurement, double dt,
                   const PidInputs& inputs) noexcept {
  // tick.hpp: a dt outside [kMinDt, kMaxDt] or a reading beyond kMaxReading is rejected; an
  // absurd measurement would otherwise leave a huge derivative in the filter for many ticks.
  const bool scheduled_ok =
      !inputs.scheduling_variable || plausible_reading(*inputs.scheduling_variable);
  if (!(plausible_reading(setpoint) && plausible_reading(measurement) && valid_dt(dt) &&
        plausible_reading(inputs.feedforward) && scheduled_ok)) {
    terms_.fault = true;
    return terms_.output;
  }
  PidGains g = gains_;
  if (schedule_ && inputs.scheduling_variable) g = schedule_->gains_at(*inputs.scheduling_variable);

  const double period = config_.continuous_period;
  const bool continuous = period > 0.0;
  const double error = wrap_to_period(setpoint - measurement, period);

  // P on b*r - y (b is 1 for continuous input, where the wrapped error is used).
  const double p = g.kp * (continuous ? error
                                      : config_.setpoint_weight_p * setpoint - measurement);

  // D: Tf dD/dt + D = kd ds/dt with s = -y or c*r - y, backward Euler.
  double signal;
  if (config_.derivative_on == DerivativeOn::measurement) {
    signal = -measurement;
  } else {
    signal = continuous ? error : config_.setpoint_weight_d * setpoint - measurement;
  }
  const double delta = has_previous_ ? wrap_to_period(signal - previous_signal_, period) : 0.0;
  double filter_time = config_.derivative_filter_time;
  if (config_.derivative_filter_n > 0.0 && g.kd > 0.0) {
    filter_time = g.kd / (g.kp * config_.derivative_filter_n);
  }
  const double d = (filter_time * derivative_ + g.kd * delta) / (filter_time + dt);

  const double f = g.kf * setpoint + inputs.feedforward;

  // I, kept as the term (ki already applied).
  double integral = integral_;
  const bool conditional = config_.anti_windup == AntiWindup::clamping ||
                           config_.anti_windup == AntiWindup::unwind;
  if (std::abs(error) > config_.integral_zone) {
    integral = 0.0;
  } else {
    if (config_.anti_windup == AntiWindup::unwind &&
        (std::abs(error) <= config_.unwind_tolerance || integral * error < 0.0)) {
      integral = 0.0;
    }
    const double advanced =
        std::clamp(integral + g.ki * error * dt, -config_.max_integral, config_.max_integral);
    if (conditional) {
      // Integrate unless the output saturates and this error would push it further in.
      const double trial = p + advanced + d + f;
      const double over = trial - limit(trial, dt);
      if (!(over != 0.0 && over * error > 0.0 && g.ki > 0.0)) integral = advanced;
    } else {
      integral = advanced;
    }
  }

  const double unlimited = p + integral + d + f;
  const double output = limit(unlimited, dt);
  if (config_.anti_windup == AntiWindup::back_calculation && g.ki > 0.0) {
    double tracking_time;
    if (config_.tracking_time) {
      tracking_time = *config_.tracking_time;
    } else if (g.kd > 0.0) {
      tracking_time = std::sqrt(g.kd / g.ki);  // sqrt(Ti * Td)
    } else {
      tracking_time = g.kp / g.ki;  // Ti
    }
    const double gain = tracking_time > dt ? dt / tracking_time : 1.0;
    integral = std::clamp(integral + gain * (output - unlimited), -config_.max_integral,
                          config_.max_integral);
  }

  // Overflow on absurd (but finite) inputs must not leak out: hold instead.
  if (!(is_finite(output) && is_finite(integral) && is_finite(d) && is_finite(signal))) {
    terms_.fault = true;
    return terms_.output;
  }

  gains_ = g;
  integral_ = integral;
  derivative_ = d;
  previous_signal_ = signal;
  has_previous_ = true;
  terms_ = PidTerms{.p = p,
                    .i = integral,
                    .d = d,
                    .f = f,
                    .output = output,
                    .error = error,
                    .saturated = output != unlimited,
                    .fault = false};
  return output;
}

}  // namespace tread
