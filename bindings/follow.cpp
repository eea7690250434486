// Python face of the follow layer: FollowerConfig, TelemetryRecord, Follower (tick by tick,
// telemetry as numpy arrays and CSV) and run_closed_loop (Follower + DrivetrainSim in C++).
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "enum_names.hpp"
#include "pursuit_support.hpp"
#include "tread/error.hpp"
#include "tread/follow/closed_loop.hpp"
#include "tread/follow/follower.hpp"
#include "tread/follow/telemetry.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

template <class T>
using Out = nb::ndarray<nb::numpy, T, nb::shape<-1>>;

template <class T>
std::pair<Out<T>, T*> new_array(std::size_t n) {
  T* data = new T[n == 0 ? 1 : n]();
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return {Out<T>(data, {n}, owner), data};
}

// One numpy array per telemetry column (float64, int64 or bool by its kind), in column order.
void add_columns(nb::dict& out, std::size_t n, const std::function<const TelemetryRecord&(std::size_t)>& at) {
  for (const TelemetryColumn& c : telemetry_columns()) {
    const std::string name(c.name);
    switch (c.kind) {
      case TelemetryKind::real: {
        auto [array, data] = new_array<double>(n);
        for (std::size_t i = 0; i < n; ++i) data[i] = c.get(at(i));
        out[name.c_str()] = array;
        break;
      }
      case TelemetryKind::integer: {
        auto [array, data] = new_array<std::int64_t>(n);
        for (std::size_t i = 0; i < n; ++i) data[i] = static_cast<std::int64_t>(c.get(at(i)));
        out[name.c_str()] = array;
        break;
      }
      case TelemetryKind::flag: {
        auto [array, data] = new_array<bool>(n);
        for (std::size_t i = 0; i < n; ++i) data[i] = c.get(at(i)) != 0.0;
        out[name.c_str()] = array;
        break;
      }
    }
  }
}

nb::dict telemetry_arrays(const TelemetryBuffer& log) {
  nb::dict out;
  add_columns(out, log.size(), [&](std::size_t i) -> const TelemetryRecord& { return log[i]; });
  return out;
}

nb::dict closed_loop_arrays(const std::vector<ClosedLoopSample>& samples) {
  nb::dict out;
  const std::size_t n = samples.size();
  add_columns(out, n, [&](std::size_t i) -> const TelemetryRecord& { return samples[i].telemetry; });
  const std::pair<const char*, double (*)(const ClosedLoopSample&)> truth[] = {
      {"true_x", [](const ClosedLoopSample& s) { return s.truth.pose.x; }},
      {"true_y", [](const ClosedLoopSample& s) { return s.truth.pose.y; }},
      {"true_heading", [](const ClosedLoopSample& s) { return s.truth.pose.heading; }},
      {"true_velocity", [](const ClosedLoopSample& s) { return s.truth.velocity; }},
      {"true_angular_velocity", [](const ClosedLoopSample& s) { return s.truth.angular_velocity; }},
      {"true_cross_track_error", [](const ClosedLoopSample& s) { return s.true_cross_track_error; }},
      {"sim_time", [](const ClosedLoopSample& s) { return s.truth.time; }},
  };
  for (const auto& [name, get] : truth) {
    auto [array, data] = new_array<double>(n);
    for (std::size_t i = 0; i < n; ++i) data[i] = get(samples[i]);
    out[name] = array;
  }
  return out;
}

void write_csv(const nb::dict& arrays, const std::string& path) {
  nb::module_::import_("tread.telemetry").attr("write_telemetry_csv")(arrays, path);
}

DifferentialFeedforwardConfig feedforward_from(nb::handle value) {
  if (nb::isinstance<DifferentialFeedforward>(value)) return nb::cast<DifferentialFeedforward&>(value).config();
  if (!nb::isinstance<nb::dict>(value)) {
    throw_type("feedforward", "a dict of DifferentialFeedforward keyword arguments (as tread.model_feedforward "
               "returns) or a tread.DifferentialFeedforward", value);
  }
  DifferentialFeedforwardConfig c;
  for (auto [key, v] : nb::borrow<nb::dict>(value)) {
    const std::string name = key_name(key, "feedforward");
    const double x = to_double(v, "feedforward." + name);
    if (name == "ks") c.ks = x;
    else if (name == "kv_linear") c.kv_linear = x;
    else if (name == "ka_linear") c.ka_linear = x;
    else if (name == "kv_angular") c.kv_angular = x;
    else if (name == "ka_angular") c.ka_angular = x;
    else if (name == "track_width") c.track_width = x;
    else if (name == "velocity_deadband") c.velocity_deadband = x;
    else throw_invalid_message("feedforward has no field '" + name + "'");
  }
  return c;
}

nb::dict feedforward_dict(const DifferentialFeedforwardConfig& c) {
  nb::dict d;
  d["ks"] = c.ks;
  d["kv_linear"] = c.kv_linear;
  d["ka_linear"] = c.ka_linear;
  d["kv_angular"] = c.kv_angular;
  d["ka_angular"] = c.ka_angular;
  d["track_width"] = c.track_width;
  d["velocity_deadband"] = c.velocity_deadband;
  return d;
}

EncoderOdometryConfig odometry_from(nb::handle value, const EncoderOdometryConfig& base) {
  if (nb::isinstance<EncoderOdometryConfig>(value)) return nb::cast<EncoderOdometryConfig>(value);
  if (!nb::isinstance<nb::dict>(value)) {
    throw_type("odometry", "a dict (max_wheel_step, max_heading_step, velocity_time_constant, "
               "acceleration_time_constant, track_width)", value);
  }
  EncoderOdometryConfig c = base;
  for (auto [key, v] : nb::borrow<nb::dict>(value)) {
    const std::string name = key_name(key, "odometry");
    const double x = to_double(v, "odometry." + name);
    if (name == "track_width") c.track_width = x;
    else if (name == "max_wheel_step") c.max_wheel_step = x;
    else if (name == "max_heading_step") c.max_heading_step = x;
    else if (name == "velocity_time_constant") c.velocity_time_constant = x;
    else if (name == "acceleration_time_constant") c.acceleration_time_constant = x;
    else throw_invalid_message("odometry has no field '" + name + "'");
  }
  return c;
}

PidGains gains_from(nb::handle value) {
  if (nb::isinstance<PidGains>(value)) return nb::cast<PidGains>(value);
  if (!nb::isinstance<nb::dict>(value)) throw_type("wheel_pid", "a tread.PidGains or a dict", value);
  PidGains g;
  for (auto [key, v] : nb::borrow<nb::dict>(value)) {
    const std::string name = key_name(key, "wheel_pid");
    const double x = to_double(v, "wheel_pid." + name);
    if (name == "kp") g.kp = x;
    else if (name == "ki") g.ki = x;
    else if (name == "kd") g.kd = x;
    else if (name == "kf") g.kf = x;
    else throw_invalid_message("wheel_pid has no field '" + name + "'");
  }
  return g;
}

// The wheel loops' PidConfig as a dict of tread.Pid()'s keyword options.
constexpr DoubleField<PidConfig> kWheelPidFields[] = {
    {"output_min", &PidConfig::output_min, ""},
    {"output_max", &PidConfig::output_max, ""},
    {"unwind_tolerance", &PidConfig::unwind_tolerance, ""},
    {"integral_zone", &PidConfig::integral_zone, ""},
    {"max_integral", &PidConfig::max_integral, ""},
    {"derivative_filter_time", &PidConfig::derivative_filter_time, ""},
    {"derivative_filter_n", &PidConfig::derivative_filter_n, ""},
    {"setpoint_weight_p", &PidConfig::setpoint_weight_p, ""},
    {"setpoint_weight_d", &PidConfig::setpoint_weight_d, ""},
    {"continuous_period", &PidConfig::continuous_period, ""},
    {"max_output_rate", &PidConfig::max_output_rate, ""},
};

PidConfig pid_config_from(nb::handle value, PidConfig c) {
  if (!nb::isinstance<nb::dict>(value)) {
    throw_type("wheel_pid_config", "a dict of tread.Pid keyword options (output_min, anti_windup, "
               "tracking_time, integral_zone, ...)", value);
  }
  for (auto [key, v] : nb::borrow<nb::dict>(value)) {
    const std::string name = key_name(key, "wheel_pid_config");
    if (name == "anti_windup") {
      c.anti_windup = enum_from<AntiWindup>(v, "wheel_pid_config.anti_windup", kAntiWindupNames);
    } else if (name == "derivative_on") {
      c.derivative_on = enum_from<DerivativeOn>(v, "wheel_pid_config.derivative_on", kDerivativeOnNames);
    } else if (name == "tracking_time") {
      c.tracking_time = v.is_none() ? std::nullopt : std::optional<double>(to_double(v, "wheel_pid_config.tracking_time"));
    } else {
      bool found = false;
      for (const auto& field : kWheelPidFields) {
        if (name == field.name) {
          c.*field.member = to_double(v, "wheel_pid_config." + name);
          found = true;
        }
      }
      if (!found) throw_invalid_message("wheel_pid_config has no field '" + name + "'");
    }
  }
  return c;
}

nb::dict pid_config_dict(const PidConfig& c) {
  nb::dict d;
  for (const auto& [name, e] : kAntiWindupNames) {
    if (e == c.anti_windup) d["anti_windup"] = name;
  }
  if (c.tracking_time) {
    d["tracking_time"] = *c.tracking_time;
  } else {
    d["tracking_time"] = nb::none();
  }
  for (const auto& [name, e] : kDerivativeOnNames) {
    if (e == c.derivative_on) d["derivative_on"] = name;
  }
  for (const auto& field : kWheelPidFields) d[field.name] = c.*field.member;
  return d;
}

bool set_follower_field(FollowerConfig& c, const std::string& name, nb::handle value) {
  const std::string field = "FollowerConfig." + name;
  if (name == "track_width") c.track_width = to_double(value, field);
  else if (name == "pursuit") {
    if (nb::isinstance<nb::dict>(value)) {
      for (auto [key, v] : nb::borrow<nb::dict>(value)) {
        const std::string sub = key_name(key, "pursuit");
        if (!set_pursuit_field(c.pursuit, sub, v, "pursuit.")) throw_invalid_message("pursuit has no field '" + sub + "'");
      }
    } else {
      c.pursuit = to_object<PurePursuitConfig>(value, "pursuit", "a tread.PurePursuitConfig or a dict of its fields");
    }
  } else if (name == "odometry") c.odometry = odometry_from(value, c.odometry);
  else if (name == "feedforward") c.feedforward = feedforward_from(value);
  else if (name == "wheel_pid") c.wheel_pid = gains_from(value);
  else if (name == "wheel_pid_config") c.wheel_pid_config = pid_config_from(value, c.wheel_pid_config);
  else if (name == "battery_voltage") c.battery_voltage = to_double(value, field);
  else if (name == "wheel_velocity_time_constant") c.wheel_velocity_time_constant = to_double(value, field);
  else if (name == "max_rejected_readings") c.max_rejected_readings = to_count<std::uint32_t>(value, field);
  else if (name == "max_wheel_speed_reading") c.max_wheel_speed_reading = to_double(value, field);
  else if (name == "telemetry_capacity") c.telemetry_capacity = to_count<std::size_t>(value, field);
  else return false;
  return true;
}

FollowerReadings readings(double left, double right, std::optional<double> heading,
                          std::optional<double> left_velocity, std::optional<double> right_velocity) {
  return FollowerReadings{left, right, heading, left_velocity, right_velocity};
}

std::optional<Pose2> optional_pose(nb::handle pose) {
  if (pose.is_none()) return std::nullopt;
  return to_pose2(pose, "initial_pose");
}

}  // namespace

void bind_follow(nb::module_& m) {
  nb::class_<FollowerConfig>(
      m, "FollowerConfig",
      "Settings of a Follower. Keyword arguments (and attributes): track_width (m, required);\n"
      "pursuit (PurePursuitConfig or a dict of its fields); odometry (dict: max_wheel_step,\n"
      "max_heading_step, velocity_time_constant, acceleration_time_constant); feedforward (a dict\n"
      "like tread.model_feedforward(params) returns, or a DifferentialFeedforward); wheel_pid\n"
      "(PidGains or dict, V per m/s of wheel speed error); wheel_pid_config (dict of tread.Pid's\n"
      "keyword options: output_min, output_max, anti_windup, tracking_time, integral_zone, ...; infinite\n"
      "output limits become +-battery_voltage); battery_voltage (V);\n"
      "wheel_velocity_time_constant (s); max_wheel_speed_reading (m/s, 0: from the robot);\n"
      "max_rejected_readings; telemetry_capacity.\n\n"
      ">>> config = tread.FollowerConfig(track_width=0.56, feedforward=tread.model_feedforward(params),\n"
      "...                               wheel_pid=tread.PidGains(kp=2.0))\n"
      ">>> config.pursuit.max_wheel_speed = 3.0")
      .def("__init__",
           [](FollowerConfig* self, const nb::kwargs& kwargs) {
             FollowerConfig c;
             for (auto [key, value] : kwargs) {
               const std::string name = key_name(key, "FollowerConfig");
               if (!set_follower_field(c, name, value)) {
                 throw nb::type_error(("FollowerConfig() got an unexpected keyword argument '" + name + "'").c_str());
               }
             }
             new (self) FollowerConfig(c);
           })
      .def_rw("track_width", &FollowerConfig::track_width, "m")
      .def_rw("pursuit", &FollowerConfig::pursuit, "PurePursuitConfig (edit in place)")
      .def_prop_rw("odometry", [](const FollowerConfig& c) { return c.odometry; },
                   [](FollowerConfig& c, nb::handle v) { c.odometry = odometry_from(v, c.odometry); },
                   "EncoderOdometryConfig (set with a dict)")
      .def_prop_rw("feedforward", [](const FollowerConfig& c) { return feedforward_dict(c.feedforward); },
                   [](FollowerConfig& c, nb::handle v) { c.feedforward = feedforward_from(v); },
                   "dict of the motor model gains (set with a dict or a DifferentialFeedforward)")
      .def_prop_rw("wheel_pid", [](const FollowerConfig& c) { return c.wheel_pid; },
                   [](FollowerConfig& c, nb::handle v) { c.wheel_pid = gains_from(v); }, "PidGains")
      .def_prop_rw("wheel_pid_config", [](const FollowerConfig& c) { return pid_config_dict(c.wheel_pid_config); },
                   [](FollowerConfig& c, nb::handle v) { c.wheel_pid_config = pid_config_from(v, c.wheel_pid_config); },
                   "dict of the wheel loops' Pid options (set with a dict of any of them)")
      .def_rw("battery_voltage", &FollowerConfig::battery_voltage, "V")
      .def_rw("wheel_velocity_time_constant", &FollowerConfig::wheel_velocity_time_constant, "s")
      .def_rw("max_rejected_readings", &FollowerConfig::max_rejected_readings)
      .def_rw("max_wheel_speed_reading", &FollowerConfig::max_wheel_speed_reading,
              "m/s; a faster (or non-finite) wheel-speed reading is rejected; 0: from the robot")
      .def_rw("telemetry_capacity", &FollowerConfig::telemetry_capacity, "records kept")
      .def("validate", &FollowerConfig::validate, "Raise ValueError naming the first invalid field.");

  auto record = nb::class_<TelemetryRecord>(
      m, "TelemetryRecord",
      "One Follower tick: every column of telemetry_columns() as an attribute, plus odometry\n"
      "(OdometryOutput), pursuit (PursuitOutput), left_pid and right_pid (PidTerms).");
  for (const TelemetryColumn& c : telemetry_columns()) {
    const auto get = c.get;
    const char* name = c.name.data();  // the table's names are NUL-terminated literals
    switch (c.kind) {
      case TelemetryKind::real:
        record.def_prop_ro(name, [get](const TelemetryRecord& r) { return get(r); });
        break;
      case TelemetryKind::integer:
        record.def_prop_ro(name, [get](const TelemetryRecord& r) { return static_cast<std::int64_t>(get(r)); });
        break;
      case TelemetryKind::flag:
        record.def_prop_ro(name, [get](const TelemetryRecord& r) { return get(r) != 0.0; });
        break;
    }
  }
  record.def_ro("odometry", &TelemetryRecord::odometry)
      .def_ro("pursuit", &TelemetryRecord::pursuit)
      .def_ro("left_pid", &TelemetryRecord::left_pid)
      .def_ro("right_pid", &TelemetryRecord::right_pid)
      .def("__repr__", [](const TelemetryRecord& r) {
        return "TelemetryRecord(time=" + format_number(r.pursuit.time) +
               ", left_voltage=" + format_number(r.left_voltage) +
               ", right_voltage=" + format_number(r.right_voltage) +
               ", cross_track_error=" + format_number(r.pursuit.cross_track_error) + ")";
      });

  m.def("telemetry_columns", [] {
    std::vector<std::string> names;
    for (const TelemetryColumn& c : telemetry_columns()) names.emplace_back(c.name);
    return names;
  }, "Names of the telemetry columns, in order (the keys of Follower.telemetry()).");

  nb::class_<Follower>(
      m, "Follower",
      "The per-tick pipeline: readings -> odometry -> pure pursuit -> wheel PIDF + feedforward ->\n"
      "voltages (clamped to the battery, never NaN), with telemetry.\n\n"
      ">>> follower = tread.Follower(path, trajectory, config)      # or Follower(trajectory, config)\n"
      ">>> tick = follower.update(left_m, right_m, dt=0.01, heading=imu_rad)\n"
      ">>> tick.left_voltage, tick.right_voltage, follower.done, follower.exit_reason\n"
      ">>> arrays = follower.telemetry()                              # dict of numpy arrays")
      .def("__init__",
           [](Follower* self, Path path, Trajectory trajectory, const FollowerConfig& config,
              nb::handle initial_pose, double left_distance, double right_distance,
              std::optional<double> heading) {
             new (self) Follower(std::move(path), std::move(trajectory), config, optional_pose(initial_pose),
                                 FollowerReadings{left_distance, right_distance, heading});
           },
           "path"_a, "trajectory"_a, "config"_a, "initial_pose"_a = nb::none(), "left_distance"_a = 0.0,
           "right_distance"_a = 0.0, "heading"_a = nb::none(),
           "initial_pose: tread.Pose2 or (x, y, heading), default the trajectory's start; "
           "left/right_distance and heading: the readings at that pose.")
      .def("__init__",
           [](Follower* self, Path path, const Constraints& constraints, const FollowerConfig& config,
              nb::handle initial_pose, double left_distance, double right_distance,
              std::optional<double> heading) {
             new (self) Follower(std::move(path), constraints, config, optional_pose(initial_pose),
                                 FollowerReadings{left_distance, right_distance, heading});
           },
           "path"_a, "constraints"_a, "config"_a, "initial_pose"_a = nb::none(), "left_distance"_a = 0.0,
           "right_distance"_a = 0.0, "heading"_a = nb::none(), "Plans the trajectory from constraints.")
      .def("__init__",
           [](Follower* self, Trajectory trajectory, const FollowerConfig& config, nb::handle initial_pose,
              double left_distance, double right_distance, std::optional<double> heading) {
             new (self) Follower(std::move(trajectory), config, optional_pose(initial_pose),
                                 FollowerReadings{left_distance, right_distance, heading});
           },
           "trajectory"_a, "config"_a, "initial_pose"_a = nb::none(), "left_distance"_a = 0.0,
           "right_distance"_a = 0.0, "heading"_a = nb::none(),
           "Follows a trajectory alone (its path from path_from_trajectory).")
      .def("update",
           [](Follower& f, double left_distance, double right_distance, double dt,
              std::optional<double> heading, std::optional<double> left_velocity,
              std::optional<double> right_velocity) {
             return f.update(readings(left_distance, right_distance, heading, left_velocity, right_velocity), dt);
           },
           "left_distance"_a, "right_distance"_a, "dt"_a, "heading"_a = nb::none(),
           "left_velocity"_a = nb::none(), "right_velocity"_a = nb::none(),
           "One tick: encoder distances (m), dt (s), optional IMU heading (rad) and wheel speeds "
           "(m/s) -> TelemetryRecord (a copy). Bad readings are rejected and flagged, never raised.")
      .def("update_from_sensors",
           [](Follower& f, const SensorReadings& s, double dt, bool use_imu, bool use_wheel_velocity) {
             return f.update(readings(s.left_distance, s.right_distance,
                                      use_imu ? std::optional<double>(s.heading) : std::nullopt,
                                      use_wheel_velocity ? std::optional<double>(s.left_velocity) : std::nullopt,
                                      use_wheel_velocity ? std::optional<double>(s.right_velocity) : std::nullopt),
                             dt);
           },
           "sensors"_a, "dt"_a, "use_imu"_a = true, "use_wheel_velocity"_a = true,
           "One tick from a DrivetrainSim step's SensorReadings.")
      .def("set_pose", [](Follower& f, nb::handle pose) { return f.set_pose(to_pose2(pose)); }, "pose"_a,
           "Correct the pose estimate (a vision fix); False if not finite.")
      .def("stop", &Follower::stop, "fault"_a, "Stop now with a fault (0 V from the next tick).")
      .def("telemetry", [](const Follower& f) { return telemetry_arrays(f.telemetry()); },
           "The kept records as a dict of numpy arrays (float64; int64 for indices, counts and "
           "enums; bool for flags), keys in telemetry_columns() order, oldest first.")
      .def("write_telemetry_csv",
           [](const Follower& f, const std::string& path) { write_csv(telemetry_arrays(f.telemetry()), path); },
           "path"_a, "Write telemetry() to a CSV file atomically (tread.io.atomic_write_text).")
      .def_prop_ro("telemetry_size", [](const Follower& f) { return f.telemetry().size(); })
      .def_prop_ro("telemetry_dropped", [](const Follower& f) { return f.telemetry().dropped(); },
                   "records overwritten because the ring was full")
      .def_prop_ro("last", &Follower::last, "the last TelemetryRecord")
      .def_prop_ro("done", &Follower::done)
      .def_prop_ro("state", &Follower::state)
      .def_prop_ro("exit_reason", &Follower::exit_reason)
      .def_prop_ro("fault", &Follower::fault)
      .def_prop_ro("pose", [](const Follower& f) { return f.odometry().pose(); }, "the pose estimate")
      .def_prop_ro("goal", [](const Follower& f) { return f.pursuit().goal(); })
      .def_prop_ro("pursuit", &Follower::pursuit, nb::rv_policy::reference_internal)
      .def_prop_ro("path", &Follower::path)
      .def_prop_ro("trajectory", &Follower::trajectory)
      .def_prop_ro("config", &Follower::config, "the validated config (track widths filled in)");

  m.def(
      "run_closed_loop",
      [](Follower& follower, DrivetrainSim& sim, double dt, double max_time, bool use_imu,
         bool use_wheel_velocity, double settle_after_done, double rest_speed) {
        const ClosedLoopOptions options{use_imu, use_wheel_velocity, settle_after_done, rest_speed};
        std::vector<ClosedLoopSample> samples;
        {
          nb::gil_scoped_release release;
          samples = run_closed_loop(follower, sim, dt, max_time, options);
        }
        return closed_loop_arrays(samples);
      },
      "follower"_a, "sim"_a, "dt"_a, "max_time"_a, nb::kw_only(), "use_imu"_a = true,
      "use_wheel_velocity"_a = true, "settle_after_done"_a = 1.0, "rest_speed"_a = 0.01,
      "Run follower on sim every dt s in C++ until done and at rest (or max_time). Returns a dict\n"
      "of numpy arrays, one entry per tick: every telemetry column, and the truth true_x, true_y,\n"
      "true_heading, true_velocity, true_angular_velocity, true_cross_track_error, sim_time.");

  m.def("write_telemetry_csv", &write_csv, "arrays"_a, "path"_a,
        "Write a dict of equal-length arrays (Follower.telemetry(), run_closed_loop()) as CSV, atomically.");
}

}  // namespace tread::bindings
