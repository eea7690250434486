// The chassis layer: driver control (tread/chassis/driver_control.hpp).
#include <nanobind/nanobind.h>
#include <nanobind/operators.h>
#include <nanobind/stl/string.h>

#include <string>

#include "bindings.hpp"
#include "pursuit_support.hpp"  // enum_from: an enum from its value or its name
#include "tread/chassis/driver_control.hpp"
#include "tread/error.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

const char* shape_name(CurveShape shape) {
  switch (shape) {
    case CurveShape::linear: return "linear";
    case CurveShape::power: return "power";
    case CurveShape::exponential: return "exponential";
  }
  return "unknown";
}

CurveShape shape_from(nb::handle value) {
  return enum_from<CurveShape>(value, "shape",
                               {{"linear", CurveShape::linear},
                                {"power", CurveShape::power},
                                {"exponential", CurveShape::exponential}});
}

std::string repr_curve(const InputCurve& c) {
  std::string out = std::string("InputCurve.") + shape_name(c.shape) + "(";
  if (c.shape == CurveShape::power) out += "exponent=" + format_number(c.exponent) + ", ";
  if (c.shape == CurveShape::exponential) out += "gain=" + format_number(c.gain) + ", ";
  return out + "deadband=" + format_number(c.deadband) + ", min_output=" + format_number(c.min_output) + ")";
}

void bind_curves(nb::module_& m) {
  nb::enum_<CurveShape>(m, "CurveShape", "The shape of an InputCurve.")
      .value("linear", CurveShape::linear, "the rescaled stick as it is")
      .value("power", CurveShape::power, "r ** exponent (2: WPILib's squared inputs)")
      .value("exponential", CurveShape::exponential, "r * gain ** (|u| - 1): LemLib's ExpoDriveCurve");

  nb::class_<InputCurve>(
      m, "InputCurve",
      "How one joystick axis becomes a command: a deadband (the output is rescaled so it is\n"
      "continuous past it), then a curve. Build one with InputCurve.linear, .power, .exponential\n"
      "or .lemlib; DriverControl validates it.\n\n"
      ">>> squared = tread.InputCurve.power(2.0, deadband=0.05)\n"
      ">>> ported = tread.InputCurve.lemlib(3, 10, 1.019)   # LemLib's ExpoDriveCurve numbers")
      .def("__init__",
           [](InputCurve* self, nb::handle shape, double deadband, double min_output, double exponent,
              double gain) {
             new (self) InputCurve{shape_from(shape), deadband, min_output, exponent, gain};
           },
           "shape"_a = "linear", "deadband"_a = 0.0, "min_output"_a = 0.0, "exponent"_a = 2.0,
           "gain"_a = 1.0,
           "The C++ aggregate's fields by name; shape is a CurveShape or its name.")
      .def_static("linear", &InputCurve::linear, "deadband"_a = 0.0, "min_output"_a = 0.0,
                  "The stick rescaled past deadband (fractions of full stick, [0, 1)).")
      .def_static("power", &InputCurve::power, "exponent"_a, "deadband"_a = 0.0, "min_output"_a = 0.0,
                  "r ** exponent past deadband (exponent >= 1).")
      .def_static("exponential", &InputCurve::exponential, "gain"_a, "deadband"_a = 0.0,
                  "min_output"_a = 0.0, "r * gain ** (|input| - 1) past deadband (gain >= 1).")
      .def_static("lemlib", &InputCurve::lemlib, "deadband"_a, "min_output"_a, "curve"_a,
                  "LemLib's ExpoDriveCurve(deadband, minOutput, curve) in its joystick counts of 127,\n"
                  "normalized (ValueError for numbers LemLib's curve cannot take).")
      .def_ro("shape", &InputCurve::shape)
      .def_ro("deadband", &InputCurve::deadband, "fraction of full stick")
      .def_ro("min_output", &InputCurve::min_output, "output just past the deadband")
      .def_ro("exponent", &InputCurve::exponent, "power curve's exponent")
      .def_ro("gain", &InputCurve::gain, "exponential curve's gain")
      .def(nb::self == nb::self)
      .def("__repr__", &repr_curve);
}

}  // namespace

void bind_chassis(nb::module_& m) {
  bind_curves(m);

  nb::enum_<DriverInputFault>(m, "DriverInputFault", nb::is_flag(), nb::is_arithmetic(),
                              "What was wrong with a driver-control call's joystick inputs (a bit set).")
      .value("none", DriverInputFault::none, "every input was finite and in [-1, 1]")
      .value("non_finite", DriverInputFault::non_finite, "an input was NaN or infinite (read as 0)")
      .value("out_of_range", DriverInputFault::out_of_range,
             "an input was finite but outside [-1, 1] (clamped)");

  nb::class_<DriveCommand>(m, "DriveCommand",
                           "Normalized wheel commands, each finite and in [-1, 1], and the input faults.")
      .def_ro("left", &DriveCommand::left, "left side, fraction of full, forward positive")
      .def_ro("right", &DriveCommand::right, "right side, fraction of full, forward positive")
      .def_ro("faults", &DriveCommand::faults, "what was wrong with the inputs, if anything")
      .def_prop_ro("ok", &DriveCommand::ok, "True when every input was usable as given")
      .def(nb::self == nb::self)
      .def("__iter__", [](const DriveCommand& c) { return nb::iter(nb::make_tuple(c.left, c.right)); })
      .def("__repr__", [](const DriveCommand& c) {
        return "DriveCommand(left=" + format_number(c.left) + ", right=" + format_number(c.right) +
               ", ok=" + (c.ok() ? "True" : "False") + ")";
      });

  nb::class_<DriverControl>(
      m, "DriverControl",
      "Tank, arcade and curvature drive: joystick axes in [-1, 1] to left/right commands in\n"
      "[-1, 1], desaturated so the ratio of the sides is kept. A positive turn turns\n"
      "counter-clockwise (left): pass a stick pushed right as a negative turn. Calls never raise\n"
      "and never return NaN: a non-finite input reads as 0, an out-of-range one is clamped, and\n"
      "both are flagged in DriveCommand.faults.\n\n"
      ">>> driver = tread.DriverControl(throttle=tread.InputCurve.lemlib(3, 10, 1.019))\n"
      ">>> command = driver.arcade(0.8, -0.2)   # forward, turning right\n"
      ">>> command.left, command.right")
      .def("__init__",
           [](DriverControl* self, const InputCurve& throttle, const InputCurve& turn) {
             new (self) DriverControl(DriverControlParams{throttle, turn});
           },
           "throttle"_a = InputCurve{}, "turn"_a = InputCurve{},
           "throttle: the forward axis (and both tank sticks); turn: the turn axis. ValueError\n"
           "naming the field (e.g. 'turn.deadband') for a curve outside its rules.")
      .def("tank", &DriverControl::tank, "left"_a, "right"_a, "Each stick drives its side.")
      .def("arcade", &DriverControl::arcade, "throttle"_a, "turn"_a,
           "left = throttle - turn, right = throttle + turn (after the curves), desaturated.")
      .def("curvature", &DriverControl::curvature, "throttle"_a, "turn"_a, "quick_turn"_a = false,
           "Curvature drive (WPILib's): turn sets the arc's curvature, so the robot turns faster\n"
           "the faster it drives; quick_turn=True turns in place (mixes as arcade).")
      .def("shape_throttle", &DriverControl::shape_throttle, "input"_a,
           "The throttle axis after the deadband and curve.")
      .def("shape_turn", &DriverControl::shape_turn, "input"_a, "The turn axis after the deadband and curve.")
      .def_prop_ro("throttle", [](const DriverControl& d) { return d.params().throttle; })
      .def_prop_ro("turn", [](const DriverControl& d) { return d.params().turn; });
}

}  // namespace tread::bindings
