#pragma once
/**
 * @file
 * Feedforward models: the voltage a motor (or a whole differential drive) needs to hold a
 * velocity and acceleration, from the DC motor model V = ks*sign(v) + kv*v + ka*a.
 *
 * Feedforward does most of a velocity loop's work; the Pid only corrects what the model misses
 * (docs/tuning.md, "Velocity loops: feedforward first").
 */

namespace tread {

/**
 * Feedforward of one motor or one side of a drive: V = ks*sign(v) + kv*v + ka*a.
 *
 * sign(v) has a deadband: while |v| <= velocity_deadband (default 0, that is v == 0 exactly),
 * the static-friction term takes the sign of the acceleration instead, so a mechanism at rest
 * that is told to accelerate gets ks in the direction it is about to move, and one at rest with
 * no acceleration gets 0 V.
 *
 * @code
 * tread::MotorFeedforward drive{0.5, 2.3, 0.4};   // V, V/(m/s), V/(m/s²)
 * double volts = drive.calculate(1.2, 0.5);       // 0.5 + 2.76 + 0.2 = 3.46 V
 * @endcode
 */
class MotorFeedforward {
 public:
  /**
   * @param ks static friction voltage, volts, in [0, 1e6].
   * @param kv velocity gain, volts per (unit/s), in [0, 1e6].
   * @param ka acceleration gain, volts per (unit/s²), in [0, 1e6].
   * @param velocity_deadband speeds at or under this are "at rest" for the sign of ks, unit/s,
   *   in [0, 1e6].
   * @throws InvalidArgument "kv must be finite and in [0, 1e+06], got -1" and so on.
   */
  MotorFeedforward(double ks, double kv, double ka, double velocity_deadband = 0.0);

  /**
   * The voltage for a velocity and acceleration.
   * @param velocity unit/s (m/s for a drive side, rad/s for a flywheel).
   * @param acceleration unit/s².
   * @return volts; 0 if an input is not finite (never NaN).
   */
  double calculate(double velocity, double acceleration = 0.0) const noexcept;

  /**
   * The highest velocity reachable with |V| <= max_voltage while accelerating at acceleration
   * (moving forward): (max_voltage - ks - ka*acceleration) / kv, at least 0.
   * @return unit/s; inf when kv = 0 and the voltage suffices, 0 when it does not or an input is
   *   not finite.
   */
  double max_velocity(double max_voltage, double acceleration) const noexcept;

  /**
   * The highest acceleration reachable with |V| <= max_voltage at velocity (moving forward):
   * (max_voltage - ks - kv*velocity) / ka.
   * @return unit/s²; inf when ka = 0 and the voltage suffices; may be negative (the voltage cannot
   *   even hold the velocity); 0 if an input is not finite.
   */
  double max_acceleration(double max_voltage, double velocity) const noexcept;

  double ks() const noexcept { return ks_; }  ///< volts
  double kv() const noexcept { return kv_; }  ///< volts per (unit/s)
  double ka() const noexcept { return ka_; }  ///< volts per (unit/s²)
  double velocity_deadband() const noexcept { return velocity_deadband_; }  ///< unit/s

 private:
  double ks_;
  double kv_;
  double ka_;
  double velocity_deadband_;
};

/** A left and a right voltage, volts. */
struct WheelVoltages {
  double left = 0.0;   ///< volts
  double right = 0.0;  ///< volts
  constexpr bool operator==(const WheelVoltages&) const = default;
};

/**
 * Gains of a differential drive's feedforward, characterized in two modes: driving straight
 * (both sides get the same voltage) and spinning in place (right +V, left -V).
 */
struct DifferentialFeedforwardConfig {
  double ks = 0.0;          ///< static friction per side, volts, in [0, 1e6]
  double kv_linear = 0.0;   ///< common-mode volts per (m/s), in [0, 1e6]
  double ka_linear = 0.0;   ///< common-mode volts per (m/s²), in [0, 1e6]
  double kv_angular = 0.0;  ///< differential volts per (rad/s), in [0, 1e6]
  double ka_angular = 0.0;  ///< differential volts per (rad/s²), in [0, 1e6]
  double track_width = 0.0; ///< distance between the left and right wheel contacts, m, in [0.01, 10]
  /** Side speeds at or under this count as at rest for the sign of ks, m/s, in [0, 1e6]. */
  double velocity_deadband = 0.0;
};

/**
 * Feedforward of a whole differential drive from the chassis velocity and acceleration.
 *
 * For a left-right symmetric drive the linear DC-motor model splits exactly into a common mode
 * (forward motion) and a differential mode (rotation), so with Vc = kv_linear*v + ka_linear*a
 * and Vd = kv_angular*ω + ka_angular*α:
 *
 *     left  = Vc - Vd + ks*sign(v - ω*w/2)
 *     right = Vc + Vd + ks*sign(v + ω*w/2)
 *
 * The angular gains differ from the linear ones scaled by w/2 because rotating also drives the
 * robot's moment of inertia and scrubs the wheels; characterize them separately, or start from
 * from_wheel() and refine.
 *
 * @code
 * tread::DifferentialFeedforward ff({.ks = 0.6, .kv_linear = 2.4, .ka_linear = 0.5,
 *                                    .kv_angular = 0.9, .ka_angular = 0.2,
 *                                    .track_width = 0.3});
 * tread::WheelVoltages volts = ff.calculate(1.0, 0.5);  // 1 m/s forward turning left
 * @endcode
 */
class DifferentialFeedforward {
 public:
  /** @throws InvalidArgument for a negative or non-finite gain or track_width outside [0.01, 10] (include/tread/ranges.hpp). */
  explicit DifferentialFeedforward(const DifferentialFeedforwardConfig& config);

  /**
   * A drive whose sides each behave as `side`, ignoring that rotation differs from translation:
   * kv_angular = kv*w/2, ka_angular = ka*w/2. A starting point for tuning.
   * @throws InvalidArgument when track_width is not in [0.01, 10].
   */
  static DifferentialFeedforward from_wheel(const MotorFeedforward& side, double track_width);

  /**
   * The side voltages for a chassis velocity and acceleration.
   * @param v forward velocity, m/s.  @param omega angular velocity, rad/s (CCW positive).
   * @param a forward acceleration, m/s².  @param alpha angular acceleration, rad/s².
   * @return volts per side; {0, 0} if an input is not finite.
   */
  WheelVoltages calculate(double v, double omega, double a = 0.0, double alpha = 0.0) const noexcept;

  /** The same from the side velocities (m/s) and accelerations (m/s²) instead of the chassis'. */
  WheelVoltages calculate_wheels(double left_velocity, double right_velocity,
                                 double left_acceleration = 0.0,
                                 double right_acceleration = 0.0) const noexcept;

  const DifferentialFeedforwardConfig& config() const noexcept { return config_; }

 private:
  double static_term(double side_velocity, double side_acceleration) const noexcept;
  DifferentialFeedforwardConfig config_;
};

}  // namespace tread
