#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/operators.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/variant.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "convert_support.hpp"
#include "enum_names.hpp"
#include "control_arrays.hpp"
#include "tread/control/exit_conditions.hpp"
#include "tread/control/feedforward.hpp"
#include "tread/control/gain_schedule.hpp"
#include "tread/control/pid.hpp"
#include "tread/control/slew_rate_limiter.hpp"
#include "tread/error.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/** An enum given as its member or as its name ("clamping"). */
template <class Enum>
Enum enum_from(const std::variant<Enum, std::string>& value, const char* parameter,
               std::span<const std::pair<const char*, Enum>> names) {
  if (const Enum* member = std::get_if<Enum>(&value)) return *member;
  const std::string& text = std::get<std::string>(value);
  std::string listed;
  for (const auto& [name, member] : names) {
    if (text == name) return member;
    listed += listed.empty() ? name : std::string(", ") + name;
  }
  throw_invalid_message(std::string(parameter) + " must be one of " + listed + ", got '" + text +
                        "'");
}

AntiWindup anti_windup_from(const std::variant<AntiWindup, std::string>& value) {
  return enum_from<AntiWindup>(value, "anti_windup", kAntiWindupNames);
}

DerivativeOn derivative_on_from(const std::variant<DerivativeOn, std::string>& value) {
  return enum_from<DerivativeOn>(value, "derivative_on", kDerivativeOnNames);
}

std::string repr_gains(const PidGains& g) {
  return "PidGains(kp=" + format_number(g.kp) + ", ki=" + format_number(g.ki) +
         ", kd=" + format_number(g.kd) + ", kf=" + format_number(g.kf) + ")";
}

using AntiWindupArg = std::variant<AntiWindup, std::string>;
using DerivativeOnArg = std::variant<DerivativeOn, std::string>;

// The PidConfig keyword arguments, shared by Pid(), Pid.series() and Pid.scheduled().
#define TREAD_PID_CONFIG_PARAMS                                                             \
  double output_min, double output_max, AntiWindupArg anti_windup,                        \
      std::optional<double> tracking_time, double unwind_tolerance, double integral_zone,  \
      double max_integral, DerivativeOnArg derivative_on, double derivative_filter_time,   \
      double derivative_filter_n, double setpoint_weight_p, double setpoint_weight_d,      \
      double continuous_period, double max_output_rate
#define TREAD_PID_CONFIG_FORWARD                                                                \
  output_min, output_max, anti_windup, tracking_time, unwind_tolerance, integral_zone, max_integral,     \
      derivative_on, derivative_filter_time, derivative_filter_n, setpoint_weight_p,           \
      setpoint_weight_d, continuous_period, max_output_rate
#define TREAD_PID_CONFIG_ARGS                                                                   \
  nb::kw_only(), "output_min"_a = -kInf, "output_max"_a = kInf, "anti_windup"_a = AntiWindup::clamping, \
      "tracking_time"_a = nb::none(), "unwind_tolerance"_a = 0.0, "integral_zone"_a = kInf,    \
      "max_integral"_a = kInf, "derivative_on"_a = DerivativeOn::measurement,                               \
      "derivative_filter_time"_a = 0.0, "derivative_filter_n"_a = 0.0,                          \
      "setpoint_weight_p"_a = 1.0, "setpoint_weight_d"_a = 1.0, "continuous_period"_a = 0.0,    \
      "max_output_rate"_a = kInf

PidConfig make_config(TREAD_PID_CONFIG_PARAMS) {
  return PidConfig{.output_min = output_min,
                   .output_max = output_max,
                   .anti_windup = anti_windup_from(anti_windup),
                   .tracking_time = tracking_time,
                   .unwind_tolerance = unwind_tolerance,
                   .integral_zone = integral_zone,
                   .max_integral = max_integral,
                   .derivative_on = derivative_on_from(derivative_on),
                   .derivative_filter_time = derivative_filter_time,
                   .derivative_filter_n = derivative_filter_n,
                   .setpoint_weight_p = setpoint_weight_p,
                   .setpoint_weight_d = setpoint_weight_d,
                   .continuous_period = continuous_period,
                   .max_output_rate = max_output_rate};
}

#define TREAD_PID_CONFIG_DOC \
  "Keyword options (all validated; ValueError names the bad one):\n" \
  "  output_min, output_max: output range in [-1e6, 1e6], output_min < output_max (default unbounded).\n" \
  "  anti_windup: AntiWindup or 'none' | 'clamping' (default) | 'back_calculation' | 'unwind'.\n" \
  "  tracking_time: back-calculation Tt in s (default sqrt(Ti*Td), or Ti without D).\n" \
  "  unwind_tolerance: |error| at or under which unwind resets the integral.\n" \
  "  integral_zone: the integral is reset and held while |error| exceeds this.\n" \
  "  max_integral: largest |I term|, output units.\n" \
  "  derivative_on: DerivativeOn or 'measurement' (default, no kick) | 'error'.\n" \
  "  derivative_filter_time: low-pass time constant on D, s (0: none).\n" \
  "  derivative_filter_n: alternative filter, Tf = Td/N.\n" \
  "  setpoint_weight_p (b), setpoint_weight_d (c): setpoint weights in [0, 1].\n" \
  "  continuous_period: wrap the error to this period (2*pi for headings, 0: off).\n" \
  "  max_output_rate: slew limit on the output, units/s.\n" \
  "The accepted range of each option is in docs/reliability.md (ValueError outside it)."

std::string repr_terms(const PidTerms& t) {
  return "PidTerms(p=" + format_number(t.p) + ", i=" + format_number(t.i) +
         ", d=" + format_number(t.d) + ", f=" + format_number(t.f) +
         ", output=" + format_number(t.output) + ", error=" + format_number(t.error) +
         ", saturated=" + (t.saturated ? "True" : "False") +
         ", fault=" + (t.fault ? "True" : "False") + ")";
}

/** Runs a Pid over logged arrays; dt is a scalar or an array of the same length. */
nb::dict replay(Pid& pid, const InArray& setpoints, const InArray& measurements, nb::handle dt,
                std::optional<InArray> feedforward, std::optional<InArray> scheduling_variable) {
  require_same_length("setpoints", setpoints, "measurements", measurements);
  const std::size_t n = setpoints.shape(0);
  std::optional<InArray> dts;
  double dt_scalar = 0.0;
  if (nb::isinstance<nb::float_>(dt) || nb::isinstance<nb::int_>(dt)) {
    dt_scalar = to_double(dt, "dt");
  } else {
    InArray array;
    if (!nb::try_cast(dt, array)) throw_type("dt", "a number or a 1-D array of numbers", dt);
    dts = array;
    require_same_length("setpoints", setpoints, "dt", *dts);
  }
  if (feedforward) require_same_length("setpoints", setpoints, "feedforward", *feedforward);
  if (scheduling_variable) {
    require_same_length("setpoints", setpoints, "scheduling_variable", *scheduling_variable);
  }
  auto [p, p_data] = new_array(n);
  auto [i, i_data] = new_array(n);
  auto [d, d_data] = new_array(n);
  auto [f, f_data] = new_array(n);
  auto [out, out_data] = new_array(n);
  auto [err, err_data] = new_array(n);
  auto [sat, sat_data] = new_array<bool>(n);
  auto [fault, fault_data] = new_array<bool>(n);
  for (std::size_t k = 0; k < n; ++k) {
    PidInputs inputs;
    if (feedforward) inputs.feedforward = (*feedforward)(k);
    if (scheduling_variable) inputs.scheduling_variable = (*scheduling_variable)(k);
    pid.update(setpoints(k), measurements(k), dts ? (*dts)(k) : dt_scalar, inputs);
    const PidTerms& t = pid.terms();
    p_data[k] = t.p;
    i_data[k] = t.i;
    d_data[k] = t.d;
    f_data[k] = t.f;
    out_data[k] = t.output;
    err_data[k] = t.error;
    sat_data[k] = t.saturated;
    fault_data[k] = t.fault;
  }
  nb::dict result;
  result["p"] = p;
  result["i"] = i;
  result["d"] = d;
  result["f"] = f;
  result["output"] = out;
  result["error"] = err;
  result["saturated"] = sat;
  result["fault"] = fault;
  return result;
}

}  // namespace

void bind_control(nb::module_& m) {
  // ---- Enums -------------------------------------------------------------------------------
  nb::enum_<AntiWindup>(m, "AntiWindup", "How the Pid integral is kept from winding up.")
      .value("none", AntiWindup::none, "No protection.")
      .value("clamping", AntiWindup::clamping,
             "Conditional integration: hold the integral while the error pushes into a limit.")
      .value("back_calculation", AntiWindup::back_calculation,
             "Feed (u_applied - u_unlimited) / tracking_time back into the integral.")
      .value("unwind", AntiWindup::unwind,
             "Reset the integral when it opposes the error or |error| <= unwind_tolerance; "
             "integrate conditionally otherwise.");
  nb::enum_<DerivativeOn>(m, "DerivativeOn", "What the Pid derivative term differentiates.")
      .value("measurement", DerivativeOn::measurement, "-measurement: no setpoint kick.")
      .value("error", DerivativeOn::error, "c*setpoint - measurement.");
  nb::enum_<ExitReason>(m, "ExitReason", "Why a motion finished.")
      .value("none", ExitReason::none)
      .value("error_within_tolerance", ExitReason::error_within_tolerance)
      .value("speed_below_threshold", ExitReason::speed_below_threshold)
      .value("timeout", ExitReason::timeout)
      .value("fault", ExitReason::fault, "the motion stopped on a fault (see its PursuitFault)");

  // ---- Gains -------------------------------------------------------------------------------
  nb::class_<PidGains>(m, "PidGains",
                       "Parallel-form gains u = kp*e + ki*int(e) + kd*de/dt + kf*setpoint.")
      .def("__init__",
           [](PidGains* self, double kp, double ki, double kd, double kf) {
             new (self) PidGains{kp, ki, kd, kf};
           },
           "kp"_a = 0.0, "ki"_a = 0.0, "kd"_a = 0.0, "kf"_a = 0.0)
      .def_rw("kp", &PidGains::kp, "output / error")
      .def_rw("ki", &PidGains::ki, "output / (error * s)")
      .def_rw("kd", &PidGains::kd, "output * s / error")
      .def_rw("kf", &PidGains::kf, "output / setpoint")
      .def(nb::self == nb::self)
      .def("__repr__", &repr_gains);

  nb::class_<SeriesGains>(m, "SeriesGains",
                          "Series/interactive gains: kp = k, ki = k/ti, kd = k*td (ti=inf: no I).")
      .def("__init__",
           [](SeriesGains* self, double k, double ti, double td, double kf) {
             new (self) SeriesGains{k, ti, td, kf};
           },
           "k"_a = 0.0, "ti"_a = kInf, "td"_a = 0.0, "kf"_a = 0.0)
      .def_rw("k", &SeriesGains::k)
      .def_rw("ti", &SeriesGains::ti, "integral time, s")
      .def_rw("td", &SeriesGains::td, "derivative time, s")
      .def_rw("kf", &SeriesGains::kf)
      .def(nb::self == nb::self)
      .def("__repr__", [](const SeriesGains& g) {
        return "SeriesGains(k=" + format_number(g.k) + ", ti=" + format_number(g.ti) +
               ", td=" + format_number(g.td) + ", kf=" + format_number(g.kf) + ")";
      });

  m.def("to_parallel", &to_parallel, "gains"_a, "Series gains to parallel gains.");
  m.def("to_series", &to_series, "gains"_a,
        "Parallel gains to series gains (ValueError when kp = 0 but ki or kd is not).");

  nb::class_<GainSchedule>(m, "GainSchedule",
                           "PID gains interpolated linearly over a scheduling variable, clamped at "
                           "the table's ends.")
      .def("__init__",
           [](GainSchedule* self, const std::vector<std::pair<double, PidGains>>& entries) {
             std::vector<GainScheduleEntry> rows;
             rows.reserve(entries.size());
             for (const auto& [key, gains] : entries) rows.push_back({key, gains});
             new (self) GainSchedule(std::move(rows));
           },
           "entries"_a,
           "entries: a list of (key, PidGains), keys strictly increasing, gains >= 0.")
      .def("gains_at", &GainSchedule::gains_at, "x"_a, "The interpolated gains at x.")
      .def_prop_ro("entries",
                   [](const GainSchedule& s) {
                     std::vector<std::pair<double, PidGains>> out;
                     for (const auto& e : s.entries()) out.emplace_back(e.key, e.gains);
                     return out;
                   })
      .def("__len__", [](const GainSchedule& s) { return s.entries().size(); });

  // ---- Pid ---------------------------------------------------------------------------------
  nb::class_<PidTerms>(m, "PidTerms", "What the last Pid.update did: each term and the output.")
      .def_ro("p", &PidTerms::p, "proportional term")
      .def_ro("i", &PidTerms::i, "integral term after this tick")
      .def_ro("d", &PidTerms::d, "derivative term (filtered)")
      .def_ro("f", &PidTerms::f, "kf*setpoint + external feedforward")
      .def_ro("output", &PidTerms::output, "the returned output")
      .def_ro("error", &PidTerms::error, "setpoint - measurement (wrapped if continuous)")
      .def_ro("saturated", &PidTerms::saturated, "limits or slew changed the output")
      .def_ro("fault", &PidTerms::fault, "the last update was rejected and the output held")
      .def(nb::self == nb::self)
      .def("__repr__", &repr_terms);

  nb::class_<Pid>(m, "Pid",
                  "PID/PIDF controller with output limits, anti-windup, filtered derivative, "
                  "setpoint weights, continuous input, slew limit and gain scheduling.")
      .def(
          "__init__",
          [](Pid* self, double kp, double ki, double kd, double kf, TREAD_PID_CONFIG_PARAMS) {
            new (self) Pid(PidGains{kp, ki, kd, kf}, make_config(TREAD_PID_CONFIG_FORWARD));
          },
          "kp"_a = 0.0, "ki"_a = 0.0, "kd"_a = 0.0, "kf"_a = 0.0, TREAD_PID_CONFIG_ARGS,
          "A controller with parallel gains (all >= 0).\n" TREAD_PID_CONFIG_DOC)
      .def_static(
          "series",
          [](double k, double ti, double td, double kf, TREAD_PID_CONFIG_PARAMS) {
            return Pid::series(SeriesGains{k, ti, td, kf}, make_config(TREAD_PID_CONFIG_FORWARD));
          },
          "k"_a = 0.0, "ti"_a = kInf, "td"_a = 0.0, "kf"_a = 0.0, TREAD_PID_CONFIG_ARGS,
          "A controller with series gains: kp = k, ki = k/ti, kd = k*td.\n" TREAD_PID_CONFIG_DOC)
      .def_static(
          "scheduled",
          [](const GainSchedule& schedule, TREAD_PID_CONFIG_PARAMS) {
            return Pid(schedule, make_config(TREAD_PID_CONFIG_FORWARD));
          },
          "schedule"_a, TREAD_PID_CONFIG_ARGS,
          "A gain-scheduled controller; pass scheduling_variable to update().\n" TREAD_PID_CONFIG_DOC)
      .def(
          "update",
          [](Pid& pid, double setpoint, double measurement, double dt, double feedforward,
             std::optional<double> scheduling_variable) {
            return pid.update(setpoint, measurement, dt,
                              PidInputs{.feedforward = feedforward,
                                        .scheduling_variable = scheduling_variable});
          },
          "setpoint"_a, "measurement"_a, "dt"_a, "feedforward"_a = 0.0,
          "scheduling_variable"_a = nb::none(),
          "One tick; returns the output. A dt outside [MIN_DT, MAX_DT] or an input that is not "
          "finite or beyond MAX_READING holds the last output and sets terms.fault.")
      .def("replay", &replay, "setpoints"_a, "measurements"_a, "dt"_a,
           "feedforward"_a = nb::none(), "scheduling_variable"_a = nb::none(),
           "Runs update() over logged float64 arrays (dt a float or an array) and returns a dict "
           "of arrays: p, i, d, f, output, error (float64) and saturated, fault (bool).")
      .def("reset", &Pid::reset, "Forget the integral, derivative history and last output.")
      // Copies, so that a PidTerms kept by the caller does not change on the next update.
      .def_prop_ro("terms", [](const Pid& pid) { return pid.terms(); },
                   "PidTerms of the last update (a copy).")
      .def_prop_ro("gains", [](const Pid& pid) { return pid.gains(); },
                   "The gains the last update used (a copy).")
      .def_prop_ro("schedule", &Pid::schedule, "The GainSchedule, or None.")
      .def_prop_ro("output_min", [](const Pid& pid) { return pid.config().output_min; })
      .def_prop_ro("output_max", [](const Pid& pid) { return pid.config().output_max; })
      .def_prop_ro("anti_windup", [](const Pid& pid) { return pid.config().anti_windup; });

  // ---- Feedforward -------------------------------------------------------------------------
  nb::class_<MotorFeedforward>(m, "MotorFeedforward",
                               "V = ks*sign(v) + kv*v + ka*a; at |v| <= velocity_deadband the "
                               "sign of ks follows the acceleration.")
      .def(nb::init<double, double, double, double>(), "ks"_a = 0.0, "kv"_a = 0.0, "ka"_a = 0.0,
           "velocity_deadband"_a = 0.0)
      .def("calculate", &MotorFeedforward::calculate, "velocity"_a, "acceleration"_a = 0.0,
           "Volts for a velocity and acceleration (0 for non-finite input).")
      .def(
          "calculate",
          [](const MotorFeedforward& ff, const InArray& velocity, std::optional<InArray> acceleration) {
            if (acceleration) require_same_length("velocity", velocity, "acceleration", *acceleration);
            auto [out, data] = new_array(velocity.shape(0));
            for (std::size_t k = 0; k < velocity.shape(0); ++k) {
              data[k] = ff.calculate(velocity(k), acceleration ? (*acceleration)(k) : 0.0);
            }
            return out;
          },
          "velocity"_a, "acceleration"_a = nb::none(), "Bulk form over float64 arrays.")
      .def("max_velocity", &MotorFeedforward::max_velocity, "max_voltage"_a, "acceleration"_a)
      .def("max_acceleration", &MotorFeedforward::max_acceleration, "max_voltage"_a, "velocity"_a)
      .def_prop_ro("ks", &MotorFeedforward::ks)
      .def_prop_ro("kv", &MotorFeedforward::kv)
      .def_prop_ro("ka", &MotorFeedforward::ka)
      .def_prop_ro("velocity_deadband", &MotorFeedforward::velocity_deadband)
      .def("__repr__", [](const MotorFeedforward& ff) {
        return "MotorFeedforward(ks=" + format_number(ff.ks()) + ", kv=" + format_number(ff.kv()) +
               ", ka=" + format_number(ff.ka()) + ")";
      });

  nb::class_<WheelVoltages>(m, "WheelVoltages", "Left and right voltages, volts.")
      .def(nb::init<double, double>(), "left"_a = 0.0, "right"_a = 0.0)
      .def_rw("left", &WheelVoltages::left)
      .def_rw("right", &WheelVoltages::right)
      .def(nb::self == nb::self)
      .def("__iter__", [](const WheelVoltages& w) { return nb::iter(nb::make_tuple(w.left, w.right)); })
      .def("__repr__", [](const WheelVoltages& w) {
        return "WheelVoltages(left=" + format_number(w.left) + ", right=" + format_number(w.right) +
               ")";
      });

  nb::class_<DifferentialFeedforward>(
      m, "DifferentialFeedforward",
      "Side voltages of a differential drive: common mode kv_linear*v + ka_linear*a, "
      "differential mode kv_angular*omega + ka_angular*alpha, plus ks per side.")
      .def("__init__",
           [](DifferentialFeedforward* self, double track_width, double ks, double kv_linear,
              double ka_linear, double kv_angular, double ka_angular, double velocity_deadband) {
             new (self) DifferentialFeedforward({.ks = ks,
                                                 .kv_linear = kv_linear,
                                                 .ka_linear = ka_linear,
                                                 .kv_angular = kv_angular,
                                                 .ka_angular = ka_angular,
                                                 .track_width = track_width,
                                                 .velocity_deadband = velocity_deadband});
           },
           nb::kw_only(), "track_width"_a, "ks"_a = 0.0, "kv_linear"_a = 0.0, "ka_linear"_a = 0.0,
           "kv_angular"_a = 0.0, "ka_angular"_a = 0.0, "velocity_deadband"_a = 0.0)
      .def_static("from_wheel", &DifferentialFeedforward::from_wheel, "side"_a, "track_width"_a,
                  "Each side behaves as `side`; angular gains = linear gains * track_width/2.")
      .def("calculate", &DifferentialFeedforward::calculate, "v"_a, "omega"_a, "a"_a = 0.0,
           "alpha"_a = 0.0, "WheelVoltages for chassis v (m/s), omega (rad/s), a, alpha.")
      .def(
          "calculate",
          [](const DifferentialFeedforward& ff, const InArray& v, const InArray& omega,
             std::optional<InArray> a, std::optional<InArray> alpha) {
            require_same_length("v", v, "omega", omega);
            if (a) require_same_length("v", v, "a", *a);
            if (alpha) require_same_length("v", v, "alpha", *alpha);
            const std::size_t n = v.shape(0);
            auto [left, left_data] = new_array(n);
            auto [right, right_data] = new_array(n);
            for (std::size_t k = 0; k < n; ++k) {
              const WheelVoltages w =
                  ff.calculate(v(k), omega(k), a ? (*a)(k) : 0.0, alpha ? (*alpha)(k) : 0.0);
              left_data[k] = w.left;
              right_data[k] = w.right;
            }
            return nb::make_tuple(left, right);
          },
          "v"_a, "omega"_a, "a"_a = nb::none(), "alpha"_a = nb::none(),
          "Bulk form over float64 arrays; returns (left, right) arrays.")
      .def("calculate_wheels", &DifferentialFeedforward::calculate_wheels, "left_velocity"_a,
           "right_velocity"_a, "left_acceleration"_a = 0.0, "right_acceleration"_a = 0.0)
      .def_prop_ro("track_width",
                   [](const DifferentialFeedforward& ff) { return ff.config().track_width; });

  // ---- Exit conditions ---------------------------------------------------------------------
  nb::class_<ErrorExit>(m, "ErrorExit", "True once |error| <= tolerance has held for duration s.")
      .def(nb::init<double, double>(), "tolerance"_a, "duration"_a)
      .def("update", &ErrorExit::update, "error"_a, "dt"_a)
      .def("reset", &ErrorExit::reset)
      .def_prop_ro("rejected", &ErrorExit::rejected, "the last dt was outside [MIN_DT, MAX_DT]")
      .def_prop_ro("time_within", &ErrorExit::time_within)
      .def_prop_ro("tolerance", &ErrorExit::tolerance)
      .def_prop_ro("duration", &ErrorExit::duration);
  nb::class_<SpeedExit>(m, "SpeedExit", "True once |speed| <= max_speed has held for duration s.")
      .def(nb::init<double, double>(), "max_speed"_a, "duration"_a)
      .def("update", &SpeedExit::update, "speed"_a, "dt"_a)
      .def("reset", &SpeedExit::reset)
      .def_prop_ro("rejected", &SpeedExit::rejected, "the last dt was outside [MIN_DT, MAX_DT]")
      .def_prop_ro("time_below", &SpeedExit::time_below);
  nb::class_<TimeoutExit>(m, "TimeoutExit", "True once timeout seconds have elapsed.")
      .def(nb::init<double>(), "timeout"_a)
      .def("update", &TimeoutExit::update, "dt"_a)
      .def("reset", &TimeoutExit::reset)
      .def_prop_ro("rejected", &TimeoutExit::rejected, "the last dt was outside [MIN_DT, MAX_DT]")
      .def_prop_ro("elapsed", &TimeoutExit::elapsed)
      .def_prop_ro("timeout", &TimeoutExit::timeout);
  nb::class_<ExitConditions>(m, "ExitConditions",
                             "Ends a motion on the first of its conditions and reports which "
                             "(latched until reset).")
      .def(nb::init<std::optional<ErrorExit>, std::optional<SpeedExit>, std::optional<TimeoutExit>>(),
           "error"_a = nb::none(), "speed"_a = nb::none(), "timeout"_a = nb::none())
      .def("update", &ExitConditions::update, "error"_a, "speed"_a, "dt"_a,
           "One tick; returns the ExitReason (ExitReason.none while running).")
      .def("reset", &ExitConditions::reset)
      .def_prop_ro("rejected", &ExitConditions::rejected, "the last dt was outside [MIN_DT, MAX_DT]")
      .def_prop_ro("reason", &ExitConditions::reason)
      .def_prop_ro("done", &ExitConditions::done)
      .def_prop_ro("error_exit", [](const ExitConditions& e) { return e.error_exit(); },
                   "A copy of the ErrorExit (or None), with its clock.")
      .def_prop_ro("speed_exit", [](const ExitConditions& e) { return e.speed_exit(); })
      .def_prop_ro("timeout_exit", [](const ExitConditions& e) { return e.timeout_exit(); });

  nb::class_<SlewRateLimiter>(m, "SlewRateLimiter", "Limits a value's rate of change.")
      .def(nb::init<double, double>(), "max_rate"_a, "initial_value"_a = 0.0)
      .def("update", &SlewRateLimiter::update, "target"_a, "dt"_a)
      .def("reset", &SlewRateLimiter::reset, "value"_a = 0.0)
      .def_prop_ro("rejected", &SlewRateLimiter::rejected,
                   "the last update was rejected (target not finite, dt outside [MIN_DT, MAX_DT])")
      .def_prop_ro("value", &SlewRateLimiter::value)
      .def_prop_ro("max_rate", &SlewRateLimiter::max_rate);
}

#undef TREAD_PID_CONFIG_PARAMS
#undef TREAD_PID_CONFIG_FORWARD
#undef TREAD_PID_CONFIG_ARGS
#undef TREAD_PID_CONFIG_DOC

}  // namespace tread::bindings
