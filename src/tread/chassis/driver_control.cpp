#include "tread/chassis/driver_control.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/kinematics/differential_kinematics.hpp"

namespace tread {
namespace {

// A VEX controller axis reads -127..127; LemLib's curve numbers are in those counts.
constexpr double kLemlibFullStick = 127.0;

void require_fraction(const std::string& parameter, double value) {
  if (!(std::isfinite(value) && value >= 0.0 && value < 1.0)) {
    throw_invalid(parameter, "finite and in [0, 1)", value);
  }
}

void require_at_least_one(const std::string& parameter, double value) {
  if (!(std::isfinite(value) && value >= 1.0)) throw_invalid(parameter, "finite and >= 1", value);
}

/** A joystick reading made usable: NaN and infinities read as 0, the rest clamped to [-1, 1]. */
double sanitize(double input, DriverInputFault& faults) noexcept {
  if (!std::isfinite(input)) {
    faults |= DriverInputFault::non_finite;
    return 0.0;
  }
  if (input > 1.0 || input < -1.0) {
    faults |= DriverInputFault::out_of_range;
    return std::clamp(input, -1.0, 1.0);
  }
  return input;
}

/** The curve of docs/routines.md, eq. D1-D2, for a sanitized input in [-1, 1]. */
double apply_curve(const InputCurve& curve, double input) noexcept {
  const double magnitude = std::abs(input);
  if (!(magnitude > curve.deadband)) return 0.0;
  const double rescaled = (magnitude - curve.deadband) / (1.0 - curve.deadband);  // (0, 1]
  double shaped = rescaled;
  switch (curve.shape) {
    case CurveShape::linear:
      break;
    case CurveShape::power:
      shaped = std::pow(rescaled, curve.exponent);
      break;
    case CurveShape::exponential:
      // LemLib's exponent runs on the raw stick, not the rescaled one (eq. D2).
      shaped = rescaled * std::pow(curve.gain, magnitude - 1.0);
      break;
  }
  // min_output + (1 - min_output) shaped, written so that full stick gives exactly 1.
  const double output = shaped + curve.min_output * (1.0 - shaped);
  return std::copysign(std::min(output, 1.0), input);
}

/** Sides scaled together until neither exceeds 1, so their ratio (the arc) is kept. */
DriveCommand desaturated(double left, double right, DriverInputFault faults) noexcept {
  const WheelSpeeds sides = DifferentialKinematics::desaturate({left, right}, 1.0);
  return {sides.left, sides.right, faults};
}

}  // namespace

InputCurve InputCurve::linear(double deadband, double min_output) noexcept {
  return {.shape = CurveShape::linear, .deadband = deadband, .min_output = min_output};
}

InputCurve InputCurve::power(double exponent, double deadband, double min_output) noexcept {
  return {.shape = CurveShape::power, .deadband = deadband, .min_output = min_output,
          .exponent = exponent};
}

InputCurve InputCurve::exponential(double gain, double deadband, double min_output) noexcept {
  return {.shape = CurveShape::exponential, .deadband = deadband, .min_output = min_output,
          .gain = gain};
}

InputCurve InputCurve::lemlib(double deadband, double min_output, double curve) {
  const std::string counts = "finite and in [0, 127) (joystick counts)";
  if (!(std::isfinite(deadband) && deadband >= 0.0 && deadband < kLemlibFullStick)) {
    throw_invalid("deadband", counts, deadband);
  }
  if (!(std::isfinite(min_output) && min_output >= 0.0 && min_output < kLemlibFullStick)) {
    throw_invalid("min_output", counts, min_output);
  }
  // LemLib's exponent is per joystick count: curve^(counts - 127) = (curve^127)^(|u| - 1).
  const double gain = std::pow(curve, kLemlibFullStick);
  if (!(std::isfinite(curve) && curve >= 1.0 && std::isfinite(gain))) {
    throw_invalid("curve", "finite and >= 1 (with curve^127 finite)", curve);
  }
  return exponential(gain, deadband / kLemlibFullStick, min_output / kLemlibFullStick);
}

void InputCurve::validate(const char* name) const {
  const std::string prefix = std::string(name) + ".";
  if (shape != CurveShape::linear && shape != CurveShape::power && shape != CurveShape::exponential) {
    throw_invalid(prefix + "shape", "linear, power or exponential", static_cast<double>(static_cast<int>(shape)));
  }
  require_fraction(prefix + "deadband", deadband);
  require_fraction(prefix + "min_output", min_output);
  require_at_least_one(prefix + "exponent", exponent);
  require_at_least_one(prefix + "gain", gain);
}

DriverControl::DriverControl(const DriverControlParams& params) : params_(params) {
  params_.throttle.validate("throttle");
  params_.turn.validate("turn");
}

double DriverControl::shape_throttle(double input) const noexcept {
  DriverInputFault ignored = DriverInputFault::none;
  return apply_curve(params_.throttle, sanitize(input, ignored));
}

double DriverControl::shape_turn(double input) const noexcept {
  DriverInputFault ignored = DriverInputFault::none;
  return apply_curve(params_.turn, sanitize(input, ignored));
}

DriveCommand DriverControl::tank(double left, double right) const noexcept {
  DriverInputFault faults = DriverInputFault::none;
  const double l = apply_curve(params_.throttle, sanitize(left, faults));
  const double r = apply_curve(params_.throttle, sanitize(right, faults));
  return {l, r, faults};
}

DriveCommand DriverControl::arcade(double throttle, double turn) const noexcept {
  DriverInputFault faults = DriverInputFault::none;
  const double forward = apply_curve(params_.throttle, sanitize(throttle, faults));
  const double rotation = apply_curve(params_.turn, sanitize(turn, faults));
  return desaturated(forward - rotation, forward + rotation, faults);  // eq. D4
}

DriveCommand DriverControl::curvature(double throttle, double turn, bool quick_turn) const noexcept {
  DriverInputFault faults = DriverInputFault::none;
  const double forward = apply_curve(params_.throttle, sanitize(throttle, faults));
  const double rotation = apply_curve(params_.turn, sanitize(turn, faults));
  // eq. D5: the turn input scales with the speed, so it sets the arc's curvature.
  const double turning = quick_turn ? rotation : std::abs(forward) * rotation;
  return desaturated(forward - turning, forward + turning, faults);
}

}  // namespace tread
