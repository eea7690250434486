#pragma once
// Helpers shared by the pursuit and follow bindings: poses from Python values, keyword
// construction of config structs from a field table, and enum-or-name attributes.
#include <nanobind/nanobind.h>

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "convert_support.hpp"
#include "tread/error.hpp"
#include "tread/geometry/pose2.hpp"
#include "tread/pursuit/pure_pursuit.hpp"

namespace tread::bindings {

/** A tread.Pose2 or an (x, y, heading) sequence of numbers; anything else is a TypeError. */
inline Pose2 to_pose2(nanobind::handle value, const char* name = "pose") {
  namespace nb = nanobind;
  if (nb::isinstance<Pose2>(value)) return nb::cast<Pose2>(value);
  if (!is_sequence(value) || nb::len(value) != 3) throw_type(name, "a tread.Pose2 or (x, y, heading)", value);
  const std::string field(name);
  return Pose2::make(to_double(value[0], field + ".x"), to_double(value[1], field + ".y"),
                     to_double(value[2], field + ".heading"));
}

/** One double field of a config struct: its Python name, member and doc (with units). */
template <class T>
struct DoubleField {
  const char* name;
  double T::*member;
  const char* doc;
};

/** An enum value from the enum itself or its name ("pure"); ValueError names the choices. */
template <class E>
E enum_from(nanobind::handle value, const char* field, std::span<const std::pair<const char*, E>> names) {
  namespace nb = nanobind;
  if (nb::isinstance<E>(value)) return nb::cast<E>(value);
  std::string choices;
  for (const auto& [n, e] : names) choices += std::string(choices.empty() ? "" : ", ") + "'" + n + "'";
  if (!nb::isinstance<nb::str>(value)) throw_type(field, "a name (" + choices + ") or the enum", value);
  {
    const std::string text = nb::cast<std::string>(value);
    for (const auto& [n, e] : names) {
      if (text == n) return e;
    }
  }
  throw_invalid_message(std::string(field) + " must be one of " + choices + ", got " + short_repr(value));
}

template <class E>
E enum_from(nanobind::handle value, const char* field, std::initializer_list<std::pair<const char*, E>> names) {
  return enum_from<E>(value, field, std::span<const std::pair<const char*, E>>(names.begin(), names.size()));
}

inline SteeringLaw steering_from(nanobind::handle value) {
  return enum_from<SteeringLaw>(value, "steering",
                                {{"pure", SteeringLaw::pure}, {"feedforward", SteeringLaw::feedforward}});
}
inline PursuitTiming timing_from(nanobind::handle value) {
  return enum_from<PursuitTiming>(value, "timing",
                                  {{"spatial", PursuitTiming::spatial}, {"temporal", PursuitTiming::temporal}});
}

/** The double fields of PurePursuitConfig, in declaration order. */
inline constexpr DoubleField<PurePursuitConfig> kPursuitFields[] = {
    {"track_width", &PurePursuitConfig::track_width, "m, between the wheel contact lines, > 0"},
    {"time_lead", &PurePursuitConfig::time_lead, "s, the drive's response lag (dt/2 is always added)"},
    {"along_track_gain", &PurePursuitConfig::along_track_gain, "1/s, temporal catch-up per m behind"},
    {"search_window", &PurePursuitConfig::search_window, "m of path searched per tick"},
    {"recovery_distance", &PurePursuitConfig::recovery_distance, "m; farther triggers the recovery window"},
    {"recovery_window", &PurePursuitConfig::recovery_window, "m of path searched either side of the progress when off the path"},
    {"max_deviation", &PurePursuitConfig::max_deviation, "m; farther stops with PursuitFault.off_path"},
    {"max_wheel_speed", &PurePursuitConfig::max_wheel_speed, "m/s (inf: none)"},
    {"max_angular_velocity", &PurePursuitConfig::max_angular_velocity, "rad/s (inf: none)"},
    {"max_lateral_acceleration", &PurePursuitConfig::max_lateral_acceleration, "m/s^2 (inf: none)"},
    {"max_velocity_rate", &PurePursuitConfig::max_velocity_rate, "m/s^2 rate limit on the speed (inf: none)"},
    {"position_tolerance", &PurePursuitConfig::position_tolerance, "m along the final tangent"},
    {"lateral_tolerance", &PurePursuitConfig::lateral_tolerance, "m beside the goal"},
    {"settle_distance", &PurePursuitConfig::settle_distance, "m of path from the goal where settling may start"},
    {"settle_gain", &PurePursuitConfig::settle_gain, "1/s, settling speed per m to the goal"},
    {"settle_deceleration", &PurePursuitConfig::settle_deceleration, "m/s^2 of the final approach"},
    {"max_settle_speed", &PurePursuitConfig::max_settle_speed, "m/s"},
    {"heading_tolerance", &PurePursuitConfig::heading_tolerance, "rad"},
    {"heading_gain", &PurePursuitConfig::heading_gain, "1/s, turn rate per rad of heading error"},
    {"max_settle_angular_velocity", &PurePursuitConfig::max_settle_angular_velocity, "rad/s"},
    {"settle_time", &PurePursuitConfig::settle_time, "s a tolerance must hold"},
    {"stop_speed", &PurePursuitConfig::stop_speed, "m/s; slower for stop_time while settling: done"},
    {"stop_time", &PurePursuitConfig::stop_time, "s"},
    {"settle_timeout", &PurePursuitConfig::settle_timeout, "s allowed after the trajectory's duration"},
};

/** A LookaheadConfig, or a dict of its fields applied over base. */
inline LookaheadConfig lookahead_from(nanobind::handle value, LookaheadConfig base) {
  namespace nb = nanobind;
  if (!nb::isinstance<nb::dict>(value)) {
    return to_object<LookaheadConfig>(value, "lookahead", "a tread.LookaheadConfig or a dict of its fields");
  }
  for (auto [key, v] : nb::borrow<nb::dict>(value)) {
    const std::string name = key_name(key, "lookahead");
    const double x = to_double(v, "lookahead." + name);
    if (name == "distance") base.distance = x;
    else if (name == "speed_gain") base.speed_gain = x;
    else if (name == "error_gain") base.error_gain = x;
    else if (name == "min_distance") base.min_distance = x;
    else if (name == "max_distance") base.max_distance = x;
    else throw_invalid_message("lookahead has no field '" + name + "'");
  }
  return base;
}

/**
 * Sets one PurePursuitConfig field from a Python value; false if the name is not a field.
 * prefix names the struct in messages ("PurePursuitConfig." or "pursuit.").
 */
inline bool set_pursuit_field(PurePursuitConfig& c, std::string_view name, nanobind::handle value,
                              std::string_view prefix = "PurePursuitConfig.") {
  const std::string field = std::string(prefix) + std::string(name);
  for (const auto& f : kPursuitFields) {
    if (name == f.name) {
      c.*(f.member) = to_double(value, field);
      return true;
    }
  }
  if (name == "lookahead") c.lookahead = lookahead_from(value, c.lookahead);
  else if (name == "steering") c.steering = steering_from(value);
  else if (name == "timing") c.timing = timing_from(value);
  else if (name == "settle_heading") c.settle_heading = to_bool(value, field);
  else if (name == "max_rejected_ticks") c.max_rejected_ticks = to_count<std::uint32_t>(value, field);
  else return false;
  return true;
}

/** Keyword construction, attributes, validate() and repr for PurePursuitConfig. */
inline void define_pursuit_config(nanobind::class_<PurePursuitConfig>& cls) {
  namespace nb = nanobind;
  using namespace nb::literals;
  cls.def("__init__", [](PurePursuitConfig* self, const nb::kwargs& kwargs) {
    PurePursuitConfig c;
    for (auto [key, value] : kwargs) {
      const std::string name = key_name(key, "PurePursuitConfig");
      if (!set_pursuit_field(c, name, value)) {
        throw nb::type_error(("PurePursuitConfig() got an unexpected keyword argument '" + name + "'").c_str());
      }
    }
    new (self) PurePursuitConfig(c);
  });
  for (const auto& f : kPursuitFields) cls.def_rw(f.name, f.member, f.doc);
  cls.def_rw("lookahead", &PurePursuitConfig::lookahead, "LookaheadConfig")
      .def_prop_rw("steering", [](const PurePursuitConfig& c) { return c.steering; },
                   [](PurePursuitConfig& c, nb::handle v) { c.steering = steering_from(v); },
                   "SteeringLaw (or 'pure' / 'feedforward')")
      .def_prop_rw("timing", [](const PurePursuitConfig& c) { return c.timing; },
                   [](PurePursuitConfig& c, nb::handle v) { c.timing = timing_from(v); },
                   "PursuitTiming (or 'spatial' / 'temporal')")
      .def_rw("settle_heading", &PurePursuitConfig::settle_heading, "also settle the goal heading")
      .def_rw("max_rejected_ticks", &PurePursuitConfig::max_rejected_ticks,
              "bad ticks in a row before PursuitFault.invalid_input")
      .def("validate", [](const PurePursuitConfig& c) { c.validate(); },
           "Raise ValueError naming the first invalid field.")
      .def("__repr__", [](const PurePursuitConfig& c) {
        std::string text = "PurePursuitConfig(";
        for (const auto& f : kPursuitFields) text += std::string(f.name) + "=" + format_number(c.*(f.member)) + ", ";
        text += "steering=" + std::string(c.steering == SteeringLaw::pure ? "'pure'" : "'feedforward'");
        text += ", timing=" + std::string(c.timing == PursuitTiming::spatial ? "'spatial'" : "'temporal'");
        text += ", settle_heading=" + std::string(c.settle_heading ? "True" : "False") + ")";
        return text;
      });
}

}  // namespace tread::bindings
