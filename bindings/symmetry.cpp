// Alliance symmetry (tread/geometry/field.hpp): FieldSize, and mirrored()/flipped() added to the
// Pose2, Path and Trajectory classes that geometry.cpp, path.cpp and trajectory.cpp registered
// (kept here so the symmetry binds in one place; bind_symmetry runs after those three).
#include <nanobind/nanobind.h>
#include <nanobind/operators.h>
#include <nanobind/stl/string.h>

#include "bindings.hpp"
#include "tread/error.hpp"
#include "tread/geometry/field.hpp"
#include "tread/geometry/pose2.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

constexpr const char* kMirroredDoc =
    "On the other alliance's side of a mirrored field (FRC 2024-style): reflected about the\n"
    "centre line x = field.length / 2, (x, y, heading) -> (length - x, y, pi - heading);\n"
    "curvature changes sign. ValueError for a field size that is not finite and > 0.";
constexpr const char* kFlippedDoc =
    "On the other alliance's side of a rotationally symmetric field (FRC 2025-style): rotated\n"
    "180 degrees about the field's centre point, (x, y, heading) -> (length - x, width - y,\n"
    "heading + pi); curvature is kept. ValueError for a field size that is not finite and > 0.";

/** Adds mirrored(field) and flipped(field) to the already registered class of T. */
template <class T>
void add_symmetry_methods(const char* note) {
  const nb::handle cls = nb::type<T>();
  static const std::string mirrored_doc = std::string(kMirroredDoc) + note;
  static const std::string flipped_doc = std::string(kFlippedDoc) + note;
  nb::cpp_function_def([](const T& self, const FieldSize& field) { return self.mirrored(field); },
                       nb::scope(cls), nb::name("mirrored"), nb::is_method(), "field"_a,
                       mirrored_doc.c_str());
  nb::cpp_function_def([](const T& self, const FieldSize& field) { return self.flipped(field); },
                       nb::scope(cls), nb::name("flipped"), nb::is_method(), "field"_a,
                       flipped_doc.c_str());
}

}  // namespace

void bind_symmetry(nb::module_& m) {
  nb::class_<FieldSize>(m, "FieldSize",
                        "Field dimensions for alliance symmetry, meters: length along x, width along y,\n"
                        "origin in a corner (FRC's blue-alliance origin).\n\n"
                        ">>> field = tread.FieldSize(16.54, 8.07)\n"
                        ">>> red = path.mirrored(field)   # or path.flipped(field)")
      .def("__init__",
           [](FieldSize* self, double length, double width) {
             const FieldSize field{length, width};
             field.validate();
             new (self) FieldSize(field);
           },
           "length"_a, "width"_a, "length, width: meters, finite and > 0 (ValueError otherwise).")
      .def_ro("length", &FieldSize::length, "meters, along x")
      .def_ro("width", &FieldSize::width, "meters, along y")
      .def(nb::self == nb::self)
      .def("__repr__", [](const FieldSize& f) {
        return "FieldSize(length=" + format_number(f.length) + ", width=" + format_number(f.width) + ")";
      });

  add_symmetry_methods<Pose2>("");
  add_symmetry_methods<Path>("\nReturns a new Path: s, the knots and the reversed flag are kept.");
  add_symmetry_methods<Trajectory>(
      "\nReturns a new Trajectory: its timing is kept exactly (t, s, velocity, acceleration).");
}

}  // namespace tread::bindings
