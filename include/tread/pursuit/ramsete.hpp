#pragma once
/**
 * @file
 * The Ramsete controller: nonlinear feedback around a reference pose and speed for a unicycle
 * (Samson's law in the form popularized by WPILib's RamseteController). Implemented to its
 * published equations so tread's pursuit can be compared with it in the same closed loop;
 * tests/python/test_pursuit_wpilib.py checks the outputs against WPILib's within 1e-9.
 */
#include "tread/geometry/pose2.hpp"
#include "tread/kinematics/differential_kinematics.hpp"

namespace tread {

/** Settings of a Ramsete controller (WPILib's defaults). */
struct RamseteConfig {
  /** Aggressiveness, rad²/m², finite and > 0 (larger: converges faster). */
  double b = 2.0;
  /** Damping, 1/rad, finite and in (0, 1). */
  double zeta = 0.7;

  /** @throws InvalidArgument naming the first bad field. */
  void validate() const;
};

/**
 * Ramsete feedback. With the pose error e = (pose_ref in the robot's frame) = (e_x, e_y, e_θ):
 *
 *     k = 2 ζ sqrt(ω_ref² + b v_ref²)
 *     v = v_ref cos(e_θ) + k e_x
 *     ω = ω_ref + k e_θ + b v_ref sinc(e_θ) e_y
 *
 * with sinc(x) = sin(x)/x (1 − x²/6 for |x| < 1e-9).
 * @code
 * tread::Ramsete ramsete({.b = 2.0, .zeta = 0.7});
 * tread::ChassisSpeeds cmd = ramsete.calculate(robot_pose, ref.pose, ref.velocity, ref.angular_velocity);
 * @endcode
 */
class Ramsete {
 public:
  /** @throws InvalidArgument for a bad config. */
  explicit Ramsete(const RamseteConfig& config = {});

  /**
   * @param pose the robot's pose (m, m, rad). @param pose_ref the reference pose.
   * @param velocity_ref m/s. @param angular_velocity_ref rad/s.
   */
  ChassisSpeeds calculate(const Pose2& pose, const Pose2& pose_ref, double velocity_ref,
                          double angular_velocity_ref) const noexcept;
  const RamseteConfig& config() const noexcept { return config_; }

 private:
  RamseteConfig config_;
};

}  // namespace tread
