#include <nanobind/nanobind.h>
#include <nanobind/operators.h>
#include <nanobind/stl/string.h>

#include <string>

#include "bindings.hpp"
#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/geometry/pose2.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {

void bind_geometry(nb::module_& m) {
  nb::class_<Vec2>(m, "Vec2", "A point or displacement in the plane, meters.")
      .def(nb::init<double, double>(), "x"_a = 0.0, "y"_a = 0.0)
      .def_rw("x", &Vec2::x, "meters")
      .def_rw("y", &Vec2::y, "meters")
      .def("norm", &Vec2::norm, "Euclidean length, meters.")
      .def("dot", &Vec2::dot, "other"_a)
      .def("cross", &Vec2::cross, "other"_a, "z of the 3-D cross product.")
      .def("rotated", &Vec2::rotated, "angle"_a, "This vector rotated counter-clockwise, radians.")
      .def(nb::self + nb::self)
      .def(nb::self - nb::self)
      .def(nb::self * double())
      .def(nb::self == nb::self)
      .def("__iter__", [](const Vec2& v) { return nb::iter(nb::make_tuple(v.x, v.y)); })
      .def("__repr__", [](const Vec2& v) {
        return "Vec2(x=" + format_number(v.x) + ", y=" + format_number(v.y) + ")";
      });

  nb::class_<Twist2>(m, "Twist2", "Body-frame displacement: forward dx, left dy (m), rotation dtheta (rad).")
      .def(nb::init<double, double, double>(), "dx"_a = 0.0, "dy"_a = 0.0, "dtheta"_a = 0.0)
      .def_rw("dx", &Twist2::dx)
      .def_rw("dy", &Twist2::dy)
      .def_rw("dtheta", &Twist2::dtheta)
      .def(nb::self == nb::self)
      .def("__repr__", [](const Twist2& t) {
        return "Twist2(dx=" + format_number(t.dx) + ", dy=" + format_number(t.dy) +
               ", dtheta=" + format_number(t.dtheta) + ")";
      });

  nb::class_<Pose2>(m, "Pose2",
                    "Position (m) and heading (rad, CCW from +x, wrapped to (-pi, pi]).")
      .def("__init__",
           [](Pose2* self, double x, double y, double heading) {
             new (self) Pose2(Pose2::make(x, y, heading));
           },
           "x"_a = 0.0, "y"_a = 0.0, "heading"_a = 0.0)
      .def_ro("x", &Pose2::x, "meters")
      .def_ro("y", &Pose2::y, "meters")
      .def_ro("heading", &Pose2::heading, "radians in (-pi, pi]")
      .def("translation", &Pose2::translation)
      .def("compose", &Pose2::compose, "other"_a, "This pose followed by other (in this frame).")
      .def("inverse", &Pose2::inverse)
      .def("relative_to", &Pose2::relative_to, "base"_a, "This pose in the frame of base.")
      .def("transform_point", [](const Pose2& p, double x, double y) { return p.transform_point({x, y}); },
           "x"_a, "y"_a, "A point in this pose's frame, in the world frame.")
      .def("inverse_transform_point",
           [](const Pose2& p, double x, double y) { return p.inverse_transform_point({x, y}); }, "x"_a,
           "y"_a, "A world point in this pose's frame.")
      .def("exp", &Pose2::exp, "twist"_a, "Follow twist (in this frame) along its arc.")
      .def("log", &Pose2::log, "end"_a, "The twist that takes this pose to end.")
      .def(nb::self == nb::self)
      .def("__iter__", [](const Pose2& p) { return nb::iter(nb::make_tuple(p.x, p.y, p.heading)); })
      .def("__repr__", [](const Pose2& p) {
        return "Pose2(x=" + format_number(p.x) + ", y=" + format_number(p.y) +
               ", heading=" + format_number(p.heading) + ")";
      });

  m.def("exp", [](const Twist2& t) { return tread::exp(t); }, "twist"_a, "SE(2) exponential.");
  m.def("log", [](const Pose2& p) { return tread::log(p); }, "pose"_a, "SE(2) logarithm.");
  m.def("wrap_angle", &wrap_angle, "angle"_a, "Wrap an angle (rad) to (-pi, pi].");
  m.def("angle_difference", &angle_difference, "target"_a, "current"_a,
        "target - current wrapped to (-pi, pi].");
  m.def("deg_to_rad", &deg_to_rad, "degrees"_a, "Degrees to radians.");
  m.def("rad_to_deg", &rad_to_deg, "radians"_a, "Radians to degrees.");
  m.def("in_to_m", &in_to_m, "inches"_a, "Inches to meters (1 in = 0.0254 m exactly).");
  m.def("m_to_in", &m_to_in, "meters"_a, "Meters to inches.");

  // ---- Compass degrees (LemLib, EZ-Template, the V5 IMU) -----------------------------------
  m.def("compass_deg_to_rad", &compass_deg_to_rad, "compass_degrees"_a,
        "Compass degrees (0 = +y, clockwise, as LemLib and the V5 IMU) to tread's heading:\n"
        "radians counter-clockwise from +x in (-pi, pi]. 0 -> pi/2, 90 -> 0, 180 -> -pi/2, 270 -> pi.");
  m.def("rad_to_compass_deg", &rad_to_compass_deg, "heading"_a,
        "tread's heading (rad, CCW from +x) to compass degrees in [0, 360) (0 = +y, clockwise).");
  nb::class_<CompassPose>(m, "CompassPose",
                          "A pose as LemLib writes it: x, y in inches, heading in compass degrees.")
      .def(nb::init<double, double, double>(), "x"_a = 0.0, "y"_a = 0.0, "heading"_a = 0.0)
      .def_rw("x", &CompassPose::x, "inches")
      .def_rw("y", &CompassPose::y, "inches")
      .def_rw("heading", &CompassPose::heading, "compass degrees in [0, 360)")
      .def(nb::self == nb::self)
      .def("__iter__", [](const CompassPose& p) { return nb::iter(nb::make_tuple(p.x, p.y, p.heading)); })
      .def("__repr__", [](const CompassPose& p) {
        return "CompassPose(x=" + format_number(p.x) + ", y=" + format_number(p.y) +
               ", heading=" + format_number(p.heading) + ")";
      });
  m.def("pose_from_compass", &pose_from_compass, "x_in"_a, "y_in"_a, "compass_degrees"_a,
        "A LemLib-style pose (inches, compass degrees) as a Pose2 (meters, radians CCW from +x).");
  m.def("to_compass_pose", &to_compass_pose, "pose"_a,
        "A Pose2 as a CompassPose (inches, compass degrees in [0, 360)).");
}

}  // namespace tread::bindings
