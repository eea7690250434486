#pragma once
/**
 * @file
 * The linear time-varying unicycle controller (LTV): an LQR on the unicycle model linearized
 * about the reference speed, with its gains precomputed in a table over that speed. Implemented
 * to WPILib's published equations (its LTVUnicycleController: the same model, weights, table and
 * interpolation), so that a comparison with tread's pursuit is a comparison of control laws, not
 * of implementations; tests/python/test_pursuit_wpilib.py checks the outputs agree within 1e-9.
 * docs/pursuit.md, "Reference trackers", gives the equations.
 */
#include <array>
#include <cstddef>
#include <vector>

#include "tread/geometry/pose2.hpp"
#include "tread/kinematics/differential_kinematics.hpp"

namespace tread {

/**
 * Settings of an LtvUnicycle, validated when it is built. The defaults are WPILib's.
 *
 * The LQR weights are Bryson's rule: Q = diag(1/q²), R = diag(1/r²), with q the largest
 * tolerable error of each state and r the largest tolerable correction of each input.
 * @code
 * tread::LtvUnicycleConfig config{.dt = 0.01};           // WPILib's default tolerances
 * tread::LtvUnicycleConfig stiff{.max_error_y = 0.05, .dt = 0.01, .max_velocity = 4.0};
 * @endcode
 */
struct LtvUnicycleConfig {
  double max_error_x = 0.0625;      ///< along-track error tolerance, m, finite and > 0
  double max_error_y = 0.125;       ///< cross-track error tolerance, m, finite and > 0
  double max_error_heading = 2.0;   ///< heading error tolerance, rad, finite and > 0
  double max_velocity_effort = 1.0; ///< forward speed correction tolerance, m/s, finite and > 0
  double max_angular_effort = 2.0;  ///< angular velocity correction tolerance, rad/s, finite and > 0
  /** Controller period the model is discretized at, s, finite and > 0. */
  double dt = 0.02;
  /** The gain table spans reference speeds [-max_velocity, max_velocity), m/s, in (0, 15). */
  double max_velocity = 9.0;

  /** @throws InvalidArgument naming the first bad field. */
  void validate() const;
};

/**
 * LTV unicycle feedback around a reference pose and speed.
 *
 * With the pose error e = (pose_ref in the robot's frame) = (e_x, e_y, e_θ):
 *
 *     v = v_ref + K(v_ref)[0] · e,   ω = ω_ref + K(v_ref)[1] · e
 *
 * K(v) is the discrete LQR gain of the error dynamics ẋ = A x + B u, A = [[0,0,0],[0,0,v],[0,0,0]],
 * B = [[1,0],[0,0],[0,1]], discretized at dt with a zero-order hold. K is computed at
 * v = -max_velocity, -max_velocity + 0.01, ... (m/s) when built (|v| < 1e-4 uses v = 1e-4: the
 * model cannot steer at rest) and interpolated linearly between entries; beyond the table the
 * end entries are used. calculate() allocates nothing and does not depend on the table's size
 * (the entry is found from the speed directly).
 * @code
 * tread::LtvUnicycle ltv({.dt = 0.01});
 * tread::ChassisSpeeds cmd = ltv.calculate(robot_pose, reference.pose, reference.velocity,
 *                                          reference.angular_velocity);
 * @endcode
 */
class LtvUnicycle {
 public:
  /** Gains of one entry: row-major 2 × 3 (v row, then ω row; columns e_x, e_y, e_θ). */
  using Gain = std::array<double, 6>;

  /** Builds the gain table (solves one discrete algebraic Riccati equation per entry). @throws InvalidArgument. */
  explicit LtvUnicycle(const LtvUnicycleConfig& config);

  /**
   * @param pose the robot's pose (m, m, rad).
   * @param pose_ref the reference pose.
   * @param velocity_ref reference forward speed, m/s (also selects the gain).
   * @param angular_velocity_ref reference angular velocity, rad/s.
   * @return the commanded chassis speed.
   */
  ChassisSpeeds calculate(const Pose2& pose, const Pose2& pose_ref, double velocity_ref,
                          double angular_velocity_ref) const noexcept;
  /** The interpolated gain at reference speed velocity_ref, m/s. */
  Gain gain(double velocity_ref) const noexcept;
  /** The table's reference speeds, m/s (ascending). */
  const std::vector<double>& table_speeds() const noexcept { return speeds_; }
  const LtvUnicycleConfig& config() const noexcept { return config_; }

 private:
  LtvUnicycleConfig config_;
  std::vector<double> speeds_;
  std::vector<Gain> gains_;
};

/**
 * Solves the discrete algebraic Riccati equation S = AᵀSA − AᵀSB (R + BᵀSB)⁻¹ BᵀSA + Q for a
 * 3-state, 2-input system (structured doubling), and returns the LQR gain
 * K = (R + BᵀSB)⁻¹ BᵀSA, row-major 2 × 3. Used to build LtvUnicycle's table; exposed for tests.
 * @param a row-major 3 × 3. @param b row-major 3 × 2. @param q, r diagonals (> 0).
 */
LtvUnicycle::Gain lqr_gain_3x2(const std::array<double, 9>& a, const std::array<double, 6>& b,
                               const std::array<double, 3>& q, const std::array<double, 2>& r);

}  // namespace tread
