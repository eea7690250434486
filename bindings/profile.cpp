#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/operators.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/list.h>
#include <nanobind/stl/optional.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert_support.hpp"
#include "tread/error.hpp"
#include "tread/profile/profile_state.hpp"
#include "tread/profile/scurve_profile.hpp"
#include "tread/profile/trapezoid_profile.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

using Array = nb::ndarray<nb::numpy, double>;

/** A tuple or list of `size` numbers -> their values; ValueError naming `name` otherwise. */
template <std::size_t N>
std::array<double, N> read_state(nb::handle value, const char* name, const char* fields) {
  std::array<double, N> out{};
  if (!is_sequence(value) || nb::len(value) != N) {
    throw_type(name, "a sequence of " + std::to_string(N) + " numbers (" + fields + ")", value);
  }
  for (std::size_t i = 0; i < N; ++i) out[i] = to_double(value[i], std::string(name) + "[" + std::to_string(i) + "]");
  return out;
}

/** (position, velocity[, acceleration]) -> ProfileState; acceleration defaults to 0. */
ProfileState read_scurve_state(nb::handle value, const char* name) {
  // Fast path for the common case, a tuple of floats: no Python-level indexing.
  if (PyTuple_Check(value.ptr()) && (PyTuple_GET_SIZE(value.ptr()) == 2 ||
                                     PyTuple_GET_SIZE(value.ptr()) == 3)) {
    const Py_ssize_t n = PyTuple_GET_SIZE(value.ptr());
    double out[3] = {0.0, 0.0, 0.0};
    for (Py_ssize_t i = 0; i < n; ++i) {
      PyObject* item = PyTuple_GET_ITEM(value.ptr(), i);
      out[i] = PyFloat_CheckExact(item) ? PyFloat_AS_DOUBLE(item)
                                        : to_double(item, std::string(name) + "[" + std::to_string(i) + "]");
    }
    return {out[0], out[1], out[2]};
  }
  if (!is_sequence(value) || (nb::len(value) != 2 && nb::len(value) != 3)) {
    throw_type(name, "a sequence of 2 or 3 numbers (position, velocity[, acceleration])", value);
  }
  const std::string field(name);
  ProfileState state;
  state.position = to_double(value[0], field + "[0]");
  state.velocity = to_double(value[1], field + "[1]");
  if (nb::len(value) == 3) state.acceleration = to_double(value[2], field + "[2]");
  return state;
}

/** Float64 copy of any array-like t, contiguous, with its shape. */
nb::ndarray<const double, nb::c_contig, nb::device::cpu> as_times(nb::handle t) {
  nb::object numpy = nb::module_::import_("numpy");
  nb::object array = numpy.attr("asarray")(t, "dtype"_a = numpy.attr("float64"), "order"_a = "C");
  return nb::cast<nb::ndarray<const double, nb::c_contig, nb::device::cpu>>(array);
}

/** A fresh float64 numpy array of the given shape, owning its buffer. */
struct OutputArray {
  double* data = nullptr;
  Array array;
  OutputArray(std::size_t count, const std::vector<std::size_t>& shape) {
    auto buffer = std::make_unique<double[]>(count == 0 ? 1 : count);
    data = buffer.get();
    nb::capsule owner(buffer.release(), [](void* p) noexcept { delete[] static_cast<double*>(p); });
    array = Array(data, shape.size(), shape.data(), owner);
  }
};

/** Samples profile at every t; returns {"t", "position", "velocity", "acceleration"[, "jerk"]}. */
template <typename Profile, bool kWithJerk>
nb::dict sample_many(const Profile& profile, nb::handle t) {
  auto times = as_times(t);
  std::vector<std::size_t> shape(times.ndim());
  for (std::size_t i = 0; i < times.ndim(); ++i) shape[i] = times.shape(i);
  const std::size_t count = times.size();
  OutputArray position(count, shape), velocity(count, shape), acceleration(count, shape);
  OutputArray jerk(kWithJerk ? count : 0, kWithJerk ? shape : std::vector<std::size_t>{0});
  const double* in = times.data();
  for (std::size_t i = 0; i < count; ++i) {
    const auto s = profile.sample(in[i]);
    position.data[i] = s.position;
    velocity.data[i] = s.velocity;
    acceleration.data[i] = s.acceleration;
    if constexpr (kWithJerk) jerk.data[i] = s.jerk;
  }
  nb::dict out;
  out["position"] = position.array;
  out["velocity"] = velocity.array;
  out["acceleration"] = acceleration.array;
  if constexpr (kWithJerk) out["jerk"] = jerk.array;
  return out;
}

/**
 * Bench-only: seconds per construction for each row of problems, the C++ cost without the
 * Python call. Rows are (p0, v0, a0, pf, vf, af, v_max, a_max, j_max) for the S-curve and
 * (p0, v0, pf, vf, v_max, a_max) for the trapezoid; the best of three batches of `repeats`.
 */
template <typename Build>
Array time_constructions(nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu> rows,
                         std::size_t width, int repeats, const Build& build) {
  if (rows.shape(1) != width) {
    throw InvalidArgument("problems must have " + std::to_string(width) + " columns");
  }
  if (repeats < 1 || repeats > 1'000'000) {
    throw_invalid("repeats", "in [1, 1000000]", static_cast<double>(repeats));
  }
  const std::size_t count = rows.shape(0);
  OutputArray out(count, {count});
  volatile double sink = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double* r = rows.data() + i * width;
    double best = 1e300;
    for (int batch = 0; batch < 3; ++batch) {
      const auto begin = std::chrono::steady_clock::now();
      for (int k = 0; k < repeats; ++k) sink = sink + build(r);
      const auto end = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double>(end - begin).count() / repeats);
    }
    out.data[i] = best;
  }
  return out.array;
}

}  // namespace

void bind_profile(nb::module_& m) {
  m.def("_bench_scurve", [](nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu> rows,
                            int repeats) {
    return time_constructions(rows, 9, repeats, [](const double* r) {
      return SCurveProfile({.max_velocity = r[6], .max_acceleration = r[7], .max_jerk = r[8]},
                           {r[0], r[1], r[2]}, {r[3], r[4], r[5]})
          .duration();
    });
  }, "problems"_a, "repeats"_a, "Bench only: C++ seconds per SCurveProfile construction.");
  m.def("_bench_trapezoid", [](nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu> rows,
                               int repeats) {
    return time_constructions(rows, 6, repeats, [](const double* r) {
      return TrapezoidProfile({.max_velocity = r[4], .max_acceleration = r[5]}, {r[0], r[1]},
                              {r[2], r[3]})
          .duration();
    });
  }, "problems"_a, "repeats"_a, "Bench only: C++ seconds per TrapezoidProfile construction.");

  nb::class_<ProfileState>(m, "ProfileState",
                           "State of a 1-D profile: position (m), velocity (m/s), acceleration (m/s^2).")
      .def(nb::init<double, double, double>(), "position"_a = 0.0, "velocity"_a = 0.0,
           "acceleration"_a = 0.0)
      .def_rw("position", &ProfileState::position, "meters")
      .def_rw("velocity", &ProfileState::velocity, "meters per second")
      .def_rw("acceleration", &ProfileState::acceleration, "meters per second squared")
      .def(nb::self == nb::self)
      .def("__iter__", [](const ProfileState& s) {
        return nb::iter(nb::make_tuple(s.position, s.velocity, s.acceleration));
      })
      .def("__repr__", [](const ProfileState& s) {
        return "ProfileState(position=" + format_number(s.position) +
               ", velocity=" + format_number(s.velocity) +
               ", acceleration=" + format_number(s.acceleration) + ")";
      });

  nb::class_<TrapezoidProfile>(
      m, "TrapezoidProfile",
      "Time-optimal 1-D profile with |v| <= max_velocity and |a| <= max_acceleration from "
      "start=(position, velocity) to goal=(position, velocity). Overshoots and comes back when "
      "the start is too fast to stop in time; brakes a start beyond max_velocity back into the "
      "limit first; clamps a goal velocity beyond it (goal_velocity_clamped).")
      .def("__init__",
           [](TrapezoidProfile* self, double max_velocity, double max_acceleration,
              nb::handle start, nb::handle goal) {
             const auto s = read_state<2>(start, "start", "position, velocity");
             const auto g = read_state<2>(goal, "goal", "position, velocity");
             new (self) TrapezoidProfile(
                 {.max_velocity = max_velocity, .max_acceleration = max_acceleration},
                 {.position = s[0], .velocity = s[1]}, {.position = g[0], .velocity = g[1]});
           },
           "max_velocity"_a, "max_acceleration"_a, "start"_a, "goal"_a,
           "Plan the profile; limits in m/s and m/s^2, start and goal as (m, m/s).")
      .def_prop_ro("duration", &TrapezoidProfile::duration, "Total time, seconds.")
      .def_prop_ro("max_velocity",
                   [](const TrapezoidProfile& p) { return p.constraints().max_velocity; })
      .def_prop_ro("max_acceleration",
                   [](const TrapezoidProfile& p) { return p.constraints().max_acceleration; })
      .def_prop_ro("start", [](const TrapezoidProfile& p) {
        return nb::make_tuple(p.start().position, p.start().velocity);
      })
      .def_prop_ro("goal", [](const TrapezoidProfile& p) {
        return nb::make_tuple(p.goal().position, p.goal().velocity);
      })
      .def_prop_ro("phase_durations", &TrapezoidProfile::phase_durations,
                   "Durations of the accelerate, cruise and decelerate phases, seconds.")
      .def_prop_ro("brake_duration", &TrapezoidProfile::brake_duration,
                   "Time spent braking a start beyond max_velocity back into the limit, seconds.")
      .def_prop_ro("goal_velocity_clamped", &TrapezoidProfile::goal_velocity_clamped,
                   "True when the requested goal velocity was beyond max_velocity; goal is the "
                   "clamped goal.")
      .def("time_left_until", &TrapezoidProfile::time_left_until, "position"_a,
           "Seconds from the start until the profile first reaches position (m), or None when "
           "it never does.")
      .def("sample", &TrapezoidProfile::sample, "t"_a,
           "State t seconds after the start; t is clamped to [0, duration].")
      .def("sample_many", &sample_many<TrapezoidProfile, false>, "t"_a,
           "Sample at every time in t (array-like, seconds). Returns a dict of float64 arrays "
           "shaped like t: position, velocity, acceleration.")
      .def("__repr__", [](const TrapezoidProfile& p) {
        return "TrapezoidProfile(duration=" + format_number(p.duration()) + ")";
      });

  nb::class_<SCurveState>(m, "SCurveState",
                          "State of a jerk-limited profile: position (m), velocity (m/s), "
                          "acceleration (m/s^2), jerk (m/s^3).")
      .def(nb::init<double, double, double, double>(), "position"_a = 0.0, "velocity"_a = 0.0,
           "acceleration"_a = 0.0, "jerk"_a = 0.0)
      .def_rw("position", &SCurveState::position, "meters")
      .def_rw("velocity", &SCurveState::velocity, "meters per second")
      .def_rw("acceleration", &SCurveState::acceleration, "meters per second squared")
      .def_rw("jerk", &SCurveState::jerk, "meters per second cubed")
      .def(nb::self == nb::self)
      .def("__iter__", [](const SCurveState& s) {
        return nb::iter(nb::make_tuple(s.position, s.velocity, s.acceleration, s.jerk));
      })
      .def("__repr__", [](const SCurveState& s) {
        return "SCurveState(position=" + format_number(s.position) +
               ", velocity=" + format_number(s.velocity) +
               ", acceleration=" + format_number(s.acceleration) +
               ", jerk=" + format_number(s.jerk) + ")";
      });

  nb::class_<SCurveProfile>(
      m, "SCurveProfile",
      "Time-optimal jerk-limited 1-D profile from start=(position, velocity, acceleration) to "
      "goal=(position, velocity, acceleration) with |v| <= max_velocity, |a| <= "
      "max_acceleration, |jerk| <= max_jerk. A start outside the limits is braked first.")
      .def("__init__",
           [](SCurveProfile* self, double max_velocity, double max_acceleration, double max_jerk,
              nb::handle start, nb::handle goal) {
             const ProfileState s = read_scurve_state(start, "start");
             const ProfileState g = read_scurve_state(goal, "goal");
             new (self) SCurveProfile({.max_velocity = max_velocity,
                                       .max_acceleration = max_acceleration,
                                       .max_jerk = max_jerk},
                                      s, g);
           },
           "max_velocity"_a, "max_acceleration"_a, "max_jerk"_a, "start"_a, "goal"_a,
           "Plan the profile; limits in m/s, m/s^2, m/s^3; start and goal as (m, m/s[, m/s^2]).")
      .def_prop_ro("duration", &SCurveProfile::duration, "Total time, seconds.")
      .def_prop_ro("brake_duration", &SCurveProfile::brake_duration,
                   "Time spent braking back into the limits first, seconds.")
      .def_prop_ro("max_velocity", [](const SCurveProfile& p) { return p.constraints().max_velocity; })
      .def_prop_ro("max_acceleration",
                   [](const SCurveProfile& p) { return p.constraints().max_acceleration; })
      .def_prop_ro("max_jerk", [](const SCurveProfile& p) { return p.constraints().max_jerk; })
      .def_prop_ro("start", [](const SCurveProfile& p) {
        return nb::make_tuple(p.start().position, p.start().velocity, p.start().acceleration);
      })
      .def_prop_ro("goal", [](const SCurveProfile& p) {
        return nb::make_tuple(p.goal().position, p.goal().velocity, p.goal().acceleration);
      })
      .def_prop_ro("segments", [](const SCurveProfile& p) {
        nb::list out;
        for (std::size_t i = 0; i < p.segment_count(); ++i) {
          const SCurveSegment& s = p.segment(i);
          out.append(nb::make_tuple(s.start_time, s.duration, s.jerk));
        }
        return out;
      }, "Constant-jerk pieces as (start_time s, duration s, jerk m/s^3).")
      .def("time_left_until", &SCurveProfile::time_left_until, "position"_a,
           "Seconds from the start until the profile first reaches position (m), or None when "
           "it never does.")
      .def("sample", &SCurveProfile::sample, "t"_a,
           "State t seconds after the start; t is clamped to [0, duration].")
      .def("sample_many", &sample_many<SCurveProfile, true>, "t"_a,
           "Sample at every time in t (array-like, seconds). Returns a dict of float64 arrays "
           "shaped like t: position, velocity, acceleration, jerk.")
      .def("__repr__", [](const SCurveProfile& p) {
        return "SCurveProfile(duration=" + format_number(p.duration()) + ")";
      });
}

}  // namespace tread::bindings
