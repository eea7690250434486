#pragma once
/**
 * @file
 * Driver control: joystick axes to normalized left/right wheel commands, by tank, arcade or
 * curvature drive, with a deadband and an input curve on each axis (docs/routines.md, "Porting
 * and driver control").
 *
 * Every input and output is normalized: a joystick axis in [-1, 1] (a VEX controller's -127..127
 * divided by 127, an FRC joystick's axis as it is) and a wheel command in [-1, 1] (a fraction of
 * full power or full speed: multiply by 12 V, by 127, or by the top wheel speed). Turning follows
 * tread's frame: a positive turn input turns counter-clockwise (left). A stick pushed right reads
 * positive on both VEX and FRC controllers, so pass its negation as the turn.
 */
#include <cstdint>

namespace tread {

/** The shape of an input curve (InputCurve::shape). */
enum class CurveShape : std::uint8_t {
  linear,       ///< the rescaled stick as it is
  power,        ///< r^exponent: 2 is WPILib's "squared inputs"
  exponential,  ///< r * gain^(|input| - 1): LemLib's ExpoDriveCurve (docs/routines.md, eq. D2)
};

/**
 * How one joystick axis becomes a command: a deadband, then a curve. With u the input and
 * r = (|u| - deadband) / (1 - deadband) the stick rescaled past the deadband (0 at its edge, 1 at
 * full stick), the output is
 *
 *     0                                          when |u| <= deadband
 *     sign(u) (min_output + (1 - min_output) c(r))  otherwise, with
 *     c(r) = r, r^exponent, or r gain^(|u| - 1)  for linear, power, exponential.
 *
 * Full stick gives full output; the output rises monotonically. With min_output = 0 the output is
 * continuous at the deadband's edge; min_output > 0 is a deliberate step there (the least command
 * that moves the robot, as LemLib's minOutput).
 * @code
 * tread::InputCurve squared = tread::InputCurve::power(2.0, 0.05);
 * tread::InputCurve ported = tread::InputCurve::lemlib(3, 10, 1.019);  // LemLib's numbers
 * @endcode
 */
struct InputCurve {
  CurveShape shape = CurveShape::linear;
  double deadband = 0.0;    ///< fraction of full stick, [0, 1): |input| <= deadband gives 0
  double min_output = 0.0;  ///< output just past the deadband, fraction of full, [0, 1)
  double exponent = 2.0;    ///< power curve's exponent, finite and >= 1 (used by power only)
  double gain = 1.0;        ///< exponential curve's gain, finite and >= 1; 1 is linear (exponential only)

  /** The rescaled stick past deadband (shape linear). */
  static InputCurve linear(double deadband = 0.0, double min_output = 0.0) noexcept;
  /** r^exponent past deadband (shape power). */
  static InputCurve power(double exponent, double deadband = 0.0, double min_output = 0.0) noexcept;
  /** r gain^(|u| - 1) past deadband (shape exponential). */
  static InputCurve exponential(double gain, double deadband = 0.0, double min_output = 0.0) noexcept;
  /**
   * LemLib's ExpoDriveCurve(deadband, minOutput, curve) with its own numbers, in joystick counts
   * of 127: the same curve, normalized (deadband / 127, min_output / 127, gain = curve^127).
   * @param deadband counts, [0, 127). @param min_output counts, [0, 127). @param curve finite
   *        and >= 1 (1 is linear; LemLib's example uses 1.019).
   * @throws InvalidArgument naming LemLib's parameter, e.g. "curve must be finite and >= 1, got 0.9".
   */
  static InputCurve lemlib(double deadband, double min_output, double curve);

  /**
   * Checks every field against its rule.
   * @param name the parameter name used in the message ("throttle", "turn").
   * @throws InvalidArgument e.g. "throttle.deadband must be finite and in [0, 1), got 1".
   */
  void validate(const char* name) const;
  constexpr bool operator==(const InputCurve&) const = default;
};

/** Settings of a DriverControl: one curve per axis. */
struct DriverControlParams {
  InputCurve throttle{};  ///< the forward axis of arcade and curvature drive, and both sticks of tank drive
  InputCurve turn{};      ///< the turn axis of arcade and curvature drive
  constexpr bool operator==(const DriverControlParams&) const = default;
};

/**
 * What was wrong with a call's joystick inputs, as a bit set (combine with |, test with
 * has_fault()). A non-finite input is read as 0 (stick released); an out-of-range one is clamped
 * to [-1, 1]; the command is computed from what remains.
 */
enum class DriverInputFault : std::uint8_t {
  none = 0,               ///< every input was finite and in [-1, 1]
  non_finite = 1U << 0U,  ///< an input was NaN or infinite (read as 0)
  out_of_range = 1U << 1U,  ///< an input was finite but outside [-1, 1] (clamped)
};

/** The union of two fault sets. */
constexpr DriverInputFault operator|(DriverInputFault a, DriverInputFault b) noexcept {
  return static_cast<DriverInputFault>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
/** The intersection of two fault sets. */
constexpr DriverInputFault operator&(DriverInputFault a, DriverInputFault b) noexcept {
  return static_cast<DriverInputFault>(static_cast<std::uint8_t>(a) & static_cast<std::uint8_t>(b));
}
/** Adds the faults of b to a. */
constexpr DriverInputFault& operator|=(DriverInputFault& a, DriverInputFault b) noexcept {
  return a = a | b;
}
/** True when faults contains every bit of flag (and flag is not none). */
constexpr bool has_fault(DriverInputFault faults, DriverInputFault flag) noexcept {
  return flag != DriverInputFault::none && (faults & flag) == flag;
}

/** Normalized wheel commands: each finite and in [-1, 1]. */
struct DriveCommand {
  double left = 0.0;   ///< left side, fraction of full, forward positive
  double right = 0.0;  ///< right side, fraction of full, forward positive
  DriverInputFault faults = DriverInputFault::none;  ///< what was wrong with the inputs, if anything

  /** True when every input was usable as given. */
  constexpr bool ok() const noexcept { return faults == DriverInputFault::none; }
  constexpr bool operator==(const DriveCommand&) const = default;
};

/**
 * Tank, arcade and curvature drive for a differential drive (docs/routines.md, eq. D3-D5).
 *
 * Each call shapes its axes (InputCurve), mixes them into left/right commands, and if a side
 * exceeds 1 scales both sides by the same factor, so the ratio of the sides (the arc the robot
 * drives) is kept. The calls are noexcept, allocate nothing, keep no state, and never return
 * NaN: bad inputs are read as described by DriverInputFault and flagged in the result.
 * @code
 * tread::DriverControl driver({.throttle = tread::InputCurve::lemlib(3, 10, 1.019),
 *                              .turn = tread::InputCurve::lemlib(3, 10, 1.019)});
 * // In opcontrol, every 10 ms (VEX: axes / 127; a stick pushed right turns clockwise):
 * tread::DriveCommand command = driver.arcade(forward_axis, -turn_axis);
 * left_motors.move_voltage(12000 * command.left);
 * right_motors.move_voltage(12000 * command.right);
 * @endcode
 */
class DriverControl {
 public:
  /**
   * @param params the curves of both axes.
   * @throws InvalidArgument naming the field, e.g. "turn.gain must be finite and >= 1, got 0.5".
   */
  explicit DriverControl(const DriverControlParams& params = {});

  /**
   * Tank drive: each stick drives its side (both through the throttle curve).
   * @param left left stick, [-1, 1], forward positive. @param right right stick, [-1, 1].
   */
  DriveCommand tank(double left, double right) const noexcept;

  /**
   * Arcade drive: left = throttle - turn, right = throttle + turn (after the curves), then
   * desaturated. The turn rate does not depend on the throttle: full turn spins in place.
   * @param throttle forward, [-1, 1]. @param turn counter-clockwise positive, [-1, 1].
   */
  DriveCommand arcade(double throttle, double turn) const noexcept;

  /**
   * Curvature drive (WPILib's DifferentialDrive curvature drive): the turn input sets the
   * curvature of the arc, not the turn rate, so the robot turns faster the faster it drives:
   * left = throttle - |throttle| turn, right = throttle + |throttle| turn. At zero throttle the
   * robot does not turn unless quick_turn is set, which mixes as arcade drive (turn in place).
   * @param throttle forward, [-1, 1]. @param turn counter-clockwise positive, [-1, 1].
   * @param quick_turn true to turn in place (usually a held button, or |throttle| small).
   */
  DriveCommand curvature(double throttle, double turn, bool quick_turn = false) const noexcept;

  /** The throttle axis after sanitizing, the deadband and the curve: in [-1, 1]. */
  double shape_throttle(double input) const noexcept;
  /** The turn axis after sanitizing, the deadband and the curve: in [-1, 1]. */
  double shape_turn(double input) const noexcept;

  const DriverControlParams& params() const noexcept { return params_; }

 private:
  DriverControlParams params_;
};

}  // namespace tread
