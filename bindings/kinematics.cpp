#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/operators.h>
#include <nanobind/stl/string.h>

#include <string>

#include "bindings.hpp"
#include "control_arrays.hpp"
#include "tread/error.hpp"
#include "tread/kinematics/differential_kinematics.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {

namespace {

/** Applies a (double, double) -> pair-like map elementwise to two arrays. */
template <class Map>
nb::tuple map_pairs(const char* a_name, const InArray& a, const char* b_name, const InArray& b,
                    Map map) {
  require_same_length(a_name, a, b_name, b);
  const std::size_t n = a.shape(0);
  auto [first, first_data] = new_array(n);
  auto [second, second_data] = new_array(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto [x, y] = map(a(k), b(k));
    first_data[k] = x;
    second_data[k] = y;
  }
  return nb::make_tuple(first, second);
}

}  // namespace

void bind_kinematics(nb::module_& m) {
  using DK = DifferentialKinematics;

  nb::class_<ChassisSpeeds>(m, "ChassisSpeeds", "Forward velocity v (m/s) and angular velocity omega (rad/s, CCW).")
      .def(nb::init<double, double>(), "v"_a = 0.0, "omega"_a = 0.0)
      .def_rw("v", &ChassisSpeeds::v, "m/s")
      .def_rw("omega", &ChassisSpeeds::omega, "rad/s")
      .def(nb::self == nb::self)
      .def("__iter__", [](const ChassisSpeeds& c) { return nb::iter(nb::make_tuple(c.v, c.omega)); })
      .def("__repr__", [](const ChassisSpeeds& c) {
        return "ChassisSpeeds(v=" + format_number(c.v) + ", omega=" + format_number(c.omega) + ")";
      });

  nb::class_<WheelSpeeds>(m, "WheelSpeeds", "Left and right wheel speeds, m/s.")
      .def(nb::init<double, double>(), "left"_a = 0.0, "right"_a = 0.0)
      .def_rw("left", &WheelSpeeds::left, "m/s")
      .def_rw("right", &WheelSpeeds::right, "m/s")
      .def(nb::self == nb::self)
      .def("__iter__", [](const WheelSpeeds& w) { return nb::iter(nb::make_tuple(w.left, w.right)); })
      .def("__repr__", [](const WheelSpeeds& w) {
        return "WheelSpeeds(left=" + format_number(w.left) + ", right=" + format_number(w.right) + ")";
      });

  nb::class_<DK>(m, "DifferentialKinematics",
                 "(v, omega) <-> (left, right) wheel speeds for a track width (m); desaturation.")
      .def(nb::init<double>(), "track_width"_a)
      .def_prop_ro("track_width", &DK::track_width, "meters")
      .def("to_wheel_speeds", nb::overload_cast<double, double>(&DK::to_wheel_speeds, nb::const_),
           "v"_a, "omega"_a, "WheelSpeeds for v (m/s) and omega (rad/s).")
      .def("to_wheel_speeds", nb::overload_cast<const ChassisSpeeds&>(&DK::to_wheel_speeds, nb::const_),
           "chassis"_a)
      .def(
          "to_wheel_speeds",
          [](const DK& k, const InArray& v, const InArray& omega) {
            return map_pairs("v", v, "omega", omega, [&](double a, double b) {
              const WheelSpeeds w = k.to_wheel_speeds(a, b);
              return std::pair{w.left, w.right};
            });
          },
          "v"_a, "omega"_a, "Bulk form: float64 arrays in, (left, right) arrays out.")
      .def("to_chassis_speeds",
           nb::overload_cast<double, double>(&DK::to_chassis_speeds, nb::const_), "left"_a,
           "right"_a, "ChassisSpeeds for left and right wheel speeds (m/s).")
      .def("to_chassis_speeds",
           nb::overload_cast<const WheelSpeeds&>(&DK::to_chassis_speeds, nb::const_), "wheels"_a)
      .def(
          "to_chassis_speeds",
          [](const DK& k, const InArray& left, const InArray& right) {
            return map_pairs("left", left, "right", right, [&](double a, double b) {
              const ChassisSpeeds c = k.to_chassis_speeds(a, b);
              return std::pair{c.v, c.omega};
            });
          },
          "left"_a, "right"_a, "Bulk form: float64 arrays in, (v, omega) arrays out.")
      .def_static("desaturate", &DK::desaturate, "wheels"_a, "max_wheel_speed"_a,
                  "Scale both wheels so neither exceeds max_wheel_speed, keeping the curvature. "
                  "Non-finite input gives WheelSpeeds(0, 0).")
      .def_static(
          "desaturate",
          [](const InArray& left, const InArray& right, double max_wheel_speed) {
            return map_pairs("left", left, "right", right, [&](double a, double b) {
              const WheelSpeeds w = DK::desaturate({a, b}, max_wheel_speed);
              return std::pair{w.left, w.right};
            });
          },
          "left"_a, "right"_a, "max_wheel_speed"_a, "Bulk form; returns (left, right) arrays.")
      .def_static("desaturate_angular_priority", &DK::desaturate_angular_priority, "wheels"_a,
                  "max_wheel_speed"_a,
                  "Keep the turn, cut the forward speed until both wheels fit (the curvature "
                  "changes).")
      .def_static(
          "desaturate_angular_priority",
          [](const InArray& left, const InArray& right, double max_wheel_speed) {
            return map_pairs("left", left, "right", right, [&](double a, double b) {
              const WheelSpeeds w = DK::desaturate_angular_priority({a, b}, max_wheel_speed);
              return std::pair{w.left, w.right};
            });
          },
          "left"_a, "right"_a, "max_wheel_speed"_a, "Bulk form; returns (left, right) arrays.");
}

}  // namespace tread::bindings
