// Python face of the trajectory layer: tread.Constraints, tread.VelocityZone, tread.Trajectory.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/operators.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert_support.hpp"
#include "tread/error.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/constraints.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

using Array = nb::ndarray<nb::numpy, double>;
using Times = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;

constexpr double kInf = Constraints::kNoLimit;

/** Float64 C-contiguous copy of any array-like. */
Times as_float_array(nb::handle values) {
  nb::object numpy = nb::module_::import_("numpy");
  nb::object array = numpy.attr("asarray")(values, "dtype"_a = numpy.attr("float64"), "order"_a = "C");
  return nb::cast<Times>(array);
}

/** Velocity zones from VelocityZone objects or (start_distance, end_distance, max_velocity) tuples. */
std::vector<VelocityZone> to_zones(nb::handle zones) {
  std::vector<VelocityZone> out;
  if (zones.is_none()) return out;
  std::size_t index = 0;
  for (nb::handle item : zones) {
    VelocityZone zone;
    if (nb::try_cast(item, zone)) {
      out.push_back(zone);
    } else {
      const std::string name = "velocity_zones[" + std::to_string(index) + "]";
      if (!is_sequence(item) || nb::len(item) != 3) {
        throw_type(name, "a VelocityZone or a (start_distance, end_distance, max_velocity) tuple", item);
      }
      out.push_back({to_double(item[0], name + "[0]"), to_double(item[1], name + "[1]"),
                     to_double(item[2], name + "[2]")});
    }
    ++index;
  }
  return out;
}

std::string zone_repr(const VelocityZone& z) {
  return "VelocityZone(start_distance=" + format_number(z.start_distance) +
         ", end_distance=" + format_number(z.end_distance) +
         ", max_velocity=" + format_number(z.max_velocity) + ")";
}

std::string constraints_repr(const Constraints& c) {
  std::string out = "Constraints(max_velocity=" + format_number(c.max_velocity) +
                    ", max_acceleration=" + format_number(c.max_acceleration);
  const auto add = [&out](const char* name, double value, double unset) {
    if (value != unset) out += std::string(", ") + name + "=" + format_number(value);
  };
  if (c.max_deceleration) add("max_deceleration", *c.max_deceleration, -1.0);
  add("max_centripetal_acceleration", c.max_centripetal_acceleration, kInf);
  add("max_angular_velocity", c.max_angular_velocity, kInf);
  add("track_width", c.track_width, 0.0);
  add("max_wheel_speed", c.max_wheel_speed, kInf);
  add("max_wheel_acceleration", c.max_wheel_acceleration, kInf);
  add("max_jerk", c.max_jerk, kInf);
  add("start_velocity", c.start_velocity, 0.0);
  add("end_velocity", c.end_velocity, 0.0);
  if (!c.velocity_zones.empty()) {
    out += ", velocity_zones=[";
    for (std::size_t i = 0; i < c.velocity_zones.size(); ++i) {
      out += (i ? ", " : "") + zone_repr(c.velocity_zones[i]);
    }
    out += "]";
  }
  if (c.reversed) out += ", reversed=True";
  return out + ")";
}

// The columns of sample_many, in order, with their readers.
struct Column {
  const char* name;
  double (*get)(const TrajectoryState&);
};
constexpr std::array<Column, 14> kColumns{{
    {"t", [](const TrajectoryState& s) { return s.t; }},
    {"s", [](const TrajectoryState& s) { return s.s; }},
    {"x", [](const TrajectoryState& s) { return s.pose.x; }},
    {"y", [](const TrajectoryState& s) { return s.pose.y; }},
    {"heading", [](const TrajectoryState& s) { return s.pose.heading; }},
    {"velocity", [](const TrajectoryState& s) { return s.velocity; }},
    {"angular_velocity", [](const TrajectoryState& s) { return s.angular_velocity; }},
    {"acceleration", [](const TrajectoryState& s) { return s.acceleration; }},
    {"jerk", [](const TrajectoryState& s) { return s.jerk; }},
    {"curvature", [](const TrajectoryState& s) { return s.curvature; }},
    {"left_velocity", [](const TrajectoryState& s) { return s.left_velocity; }},
    {"right_velocity", [](const TrajectoryState& s) { return s.right_velocity; }},
    {"left_acceleration", [](const TrajectoryState& s) { return s.left_acceleration; }},
    {"right_acceleration", [](const TrajectoryState& s) { return s.right_acceleration; }},
}};

/** Samples at every time of t (any shape); a dict of float64 arrays shaped like t. */
nb::dict sample_many(const Trajectory& trajectory, nb::handle t) {
  const Times times = as_float_array(t);
  std::vector<std::size_t> shape(times.ndim());
  std::size_t count = 1;
  for (std::size_t i = 0; i < times.ndim(); ++i) {
    shape[i] = times.shape(i);
    count *= shape[i];
  }
  // One buffer holds every column; each array is a view that keeps it alive.
  const std::size_t columns = kColumns.size();
  auto buffer = std::make_unique<double[]>(columns * (count == 0 ? 1 : count));
  double* data = buffer.get();
  nb::capsule owner(buffer.release(), [](void* p) noexcept { delete[] static_cast<double*>(p); });
  const double* in = times.data();
  {
    nb::gil_scoped_release release;
    for (std::size_t i = 0; i < count; ++i) {
      const TrajectoryState state = trajectory.sample(in[i]);
      for (std::size_t c = 0; c < columns; ++c) data[c * count + i] = kColumns[c].get(state);
    }
  }
  nb::dict out;
  for (std::size_t c = 0; c < columns; ++c) {
    out[kColumns[c].name] = Array(data + c * count, shape.size(), shape.data(), owner);
  }
  return out;
}

std::vector<Trajectory> to_trajectories(nb::handle parts) {
  std::vector<Trajectory> out;
  std::size_t index = 0;
  for (nb::handle item : parts) {
    out.push_back(to_object<Trajectory>(item, "parts[" + std::to_string(index) + "]", "a tread.Trajectory"));
    ++index;
  }
  return out;
}

}  // namespace

void bind_trajectory(nb::module_& m) {
  nb::class_<VelocityZone>(m, "VelocityZone",
                           "A speed limit (m/s) over the arc-length range [start_distance, end_distance] (m).")
      .def(nb::init<double, double, double>(), "start_distance"_a, "end_distance"_a, "max_velocity"_a)
      .def_rw("start_distance", &VelocityZone::start_distance, "meters, >= 0")
      .def_rw("end_distance", &VelocityZone::end_distance, "meters, > start_distance (clamped to the path length)")
      .def_rw("max_velocity", &VelocityZone::max_velocity, "m/s, > 0")
      .def(nb::self == nb::self)
      .def("__iter__", [](const VelocityZone& z) {
        return nb::iter(nb::make_tuple(z.start_distance, z.end_distance, z.max_velocity));
      })
      .def("__repr__", &zone_repr);

  const Constraints d{};
  nb::class_<Constraints>(
      m, "Constraints",
      "Limits of a trajectory, SI units; a limit left at inf is not applied. max_velocity and "
      "max_acceleration are required. Speeds (start_velocity, end_velocity, zones) are magnitudes.")
      .def("__init__",
           [](Constraints* self, double max_velocity, double max_acceleration,
              std::optional<double> max_deceleration, double max_centripetal_acceleration,
              double max_angular_velocity, double track_width, double max_wheel_speed,
              double max_wheel_acceleration, double max_jerk, double start_velocity, double end_velocity,
              nb::handle velocity_zones, bool reversed) {
             new (self) Constraints{.max_velocity = max_velocity,
                                    .max_acceleration = max_acceleration,
                                    .max_deceleration = max_deceleration,
                                    .max_centripetal_acceleration = max_centripetal_acceleration,
                                    .max_angular_velocity = max_angular_velocity,
                                    .track_width = track_width,
                                    .max_wheel_speed = max_wheel_speed,
                                    .max_wheel_acceleration = max_wheel_acceleration,
                                    .max_jerk = max_jerk,
                                    .start_velocity = start_velocity,
                                    .end_velocity = end_velocity,
                                    .velocity_zones = to_zones(velocity_zones),
                                    .reversed = reversed};
             self->validate();
           },
           nb::kw_only(), "max_velocity"_a, "max_acceleration"_a, "max_deceleration"_a = nb::none(),
           "max_centripetal_acceleration"_a = kInf, "max_angular_velocity"_a = kInf,
           "track_width"_a = d.track_width, "max_wheel_speed"_a = kInf, "max_wheel_acceleration"_a = kInf,
           "max_jerk"_a = kInf, "start_velocity"_a = d.start_velocity, "end_velocity"_a = d.end_velocity,
           "velocity_zones"_a = nb::none(), "reversed"_a = d.reversed,
           "Keyword arguments named after the fields; validated at once (ValueError names the field).")
      .def_rw("max_velocity", &Constraints::max_velocity, "m/s")
      .def_rw("max_acceleration", &Constraints::max_acceleration, "m/s^2")
      .def_rw("max_deceleration", &Constraints::max_deceleration, "m/s^2, None: max_acceleration")
      .def_rw("max_centripetal_acceleration", &Constraints::max_centripetal_acceleration, "m/s^2")
      .def_rw("max_angular_velocity", &Constraints::max_angular_velocity, "rad/s")
      .def_rw("track_width", &Constraints::track_width, "m, 0: no wheels modelled")
      .def_rw("max_wheel_speed", &Constraints::max_wheel_speed, "m/s")
      .def_rw("max_wheel_acceleration", &Constraints::max_wheel_acceleration, "m/s^2")
      .def_rw("max_jerk", &Constraints::max_jerk, "m/s^3")
      .def_rw("start_velocity", &Constraints::start_velocity, "m/s, >= 0")
      .def_rw("end_velocity", &Constraints::end_velocity, "m/s, >= 0")
      .def_prop_rw(
          "velocity_zones", [](const Constraints& c) { return c.velocity_zones; },
          [](Constraints& c, nb::handle zones) { c.velocity_zones = to_zones(zones); },
          "list of VelocityZone (a copy; assign a new list to change it)")
      .def_rw("reversed", &Constraints::reversed, "drive the path backwards")
      .def("validate", &Constraints::validate, "Raise ValueError naming the first invalid field.")
      .def(nb::self == nb::self)
      .def("__repr__", &constraints_repr);

  nb::class_<TrajectoryState>(
      m, "TrajectoryState",
      "State of a trajectory at one time (WPILib signs: velocity < 0 when reversed, heading is the "
      "robot's, angular_velocity == velocity * curvature).")
      .def_ro("t", &TrajectoryState::t, "s")
      .def_ro("s", &TrajectoryState::s, "arc length travelled, m")
      .def_ro("pose", &TrajectoryState::pose)
      .def_prop_ro("x", [](const TrajectoryState& s) { return s.pose.x; }, "m")
      .def_prop_ro("y", [](const TrajectoryState& s) { return s.pose.y; }, "m")
      .def_prop_ro("heading", [](const TrajectoryState& s) { return s.pose.heading; }, "rad")
      .def_ro("velocity", &TrajectoryState::velocity, "m/s")
      .def_ro("angular_velocity", &TrajectoryState::angular_velocity, "rad/s")
      .def_ro("acceleration", &TrajectoryState::acceleration, "m/s^2")
      .def_ro("jerk", &TrajectoryState::jerk, "m/s^3")
      .def_ro("curvature", &TrajectoryState::curvature, "robot-frame curvature, 1/m")
      .def_ro("left_velocity", &TrajectoryState::left_velocity, "m/s")
      .def_ro("right_velocity", &TrajectoryState::right_velocity, "m/s")
      .def_ro("left_acceleration", &TrajectoryState::left_acceleration, "m/s^2")
      .def_ro("right_acceleration", &TrajectoryState::right_acceleration, "m/s^2")
      .def(nb::self == nb::self)
      .def("__repr__", [](const TrajectoryState& s) {
        return "TrajectoryState(t=" + format_number(s.t) + ", s=" + format_number(s.s) +
               ", x=" + format_number(s.pose.x) + ", y=" + format_number(s.pose.y) +
               ", heading=" + format_number(s.pose.heading) + ", velocity=" + format_number(s.velocity) +
               ", acceleration=" + format_number(s.acceleration) + ", curvature=" + format_number(s.curvature) + ")";
      });

  nb::class_<Trajectory>(
      m, "Trajectory",
      "A time-optimal, constraint-exact time parameterization of a Path. Build with "
      "Trajectory.generate(path, constraints); sample(t) clamps to [0, duration].")
      .def_static(
          "generate",
          [](const Path& path, const Constraints& constraints) {
            nb::gil_scoped_release release;
            return Trajectory::generate(path, constraints);
          },
          "path"_a, "constraints"_a,
          "Time-parameterize path under constraints. ValueError names an infeasible constraint, "
          "the distance along the path and the waypoint segment.")
      .def_static(
          "join", [](nb::handle parts) { return Trajectory::join(to_trajectories(parts)); }, "parts"_a,
          "Motion chaining: the trajectories one after another. Each must start where the previous "
          "ends with the same velocity (generate it with start_velocity = the previous end_velocity).")
      .def_static(
          "from_samples",
          [](std::vector<double> t, std::vector<double> x, std::vector<double> y, std::vector<double> heading,
             std::vector<double> velocity, double track_width) {
            const std::size_t n = t.size();
            if (x.size() != n || y.size() != n || heading.size() != n || velocity.size() != n) {
              throw_invalid_message("t, x, y, heading and velocity must have the same length, got " +
                                    std::to_string(n) + ", " + std::to_string(x.size()) + ", " +
                                    std::to_string(y.size()) + ", " + std::to_string(heading.size()) + ", " +
                                    std::to_string(velocity.size()));
            }
            std::vector<TimedSample> samples(n);
            for (std::size_t i = 0; i < n; ++i) samples[i] = {t[i], Pose2::make(x[i], y[i], heading[i]), velocity[i]};
            return Trajectory::from_samples(samples, track_width);
          },
          "t"_a, "x"_a, "y"_a, "heading"_a, "velocity"_a, "track_width"_a = 0.0,
          "A trajectory exact at timed samples (s, m, m, rad of the robot, m/s signed): sample(t_i) "
          "gives each sample's pose and velocity. It stops at every sign change of the velocity "
          "(interpolated between samples) and joins one-direction parts there.")
      .def("then", &Trajectory::then, "next"_a, "Trajectory.join([self, next]).")
      .def_prop_ro("duration", &Trajectory::duration, "total time, s")
      .def_prop_ro("length", &Trajectory::length, "total arc length, m")
      .def_prop_ro("jerk_free_duration", &Trajectory::jerk_free_duration,
                   "time of the same request without max_jerk (the jerk-free optimum), s")
      .def_prop_ro("size", &Trajectory::size, "number of stored polynomial pieces")
      .def_prop_ro("start_state", &Trajectory::start_state)
      .def_prop_ro("end_state", &Trajectory::end_state)
      .def("sample", nb::overload_cast<double>(&Trajectory::sample, nb::const_), "t"_a, "The state at time t (s), clamped to [0, duration].")
      .def("sample_many", &sample_many, "t"_a,
           "Sample at every time in t (array-like, s). Returns a dict of float64 arrays shaped like t: "
           "t, s, x, y, heading, velocity, angular_velocity, acceleration, jerk, curvature, "
           "left_velocity, right_velocity, left_acceleration, right_acceleration.")
      .def("time_at_distance", nb::overload_cast<double>(&Trajectory::time_at_distance, nb::const_), "s"_a,
           "The first time (s) the robot has travelled arc length s (m), clamped to [0, length].")
      .def(
          "times_at_distances",
          [](const Trajectory& trajectory, nb::handle s) {
            const Times distances = as_float_array(s);
            std::vector<std::size_t> shape(distances.ndim());
            std::size_t count = 1;
            for (std::size_t i = 0; i < distances.ndim(); ++i) {
              shape[i] = distances.shape(i);
              count *= shape[i];
            }
            auto buffer = std::make_unique<double[]>(count == 0 ? 1 : count);
            double* data = buffer.get();
            nb::capsule owner(buffer.release(), [](void* p) noexcept { delete[] static_cast<double*>(p); });
            for (std::size_t i = 0; i < count; ++i) data[i] = trajectory.time_at_distance(distances.data()[i]);
            return Array(data, shape.size(), shape.data(), owner);
          },
          "s"_a, "time_at_distance for every arc length in s (array-like, m); float64 array shaped like s.")
      .def("__repr__", [](const Trajectory& t) {
        return "Trajectory(duration=" + format_number(t.duration()) + ", length=" + format_number(t.length()) + ")";
      });
}

}  // namespace tread::bindings
