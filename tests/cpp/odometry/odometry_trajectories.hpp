#pragma once
// Analytic robot motions for the odometry tests: body-frame velocities with closed-form integrals
// (so exact wheel distances follow from the geometry, odometry.md eq. 1-2) and the exact field
// pose, in closed form for constant twists and by high-order quadrature in long double otherwise.
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "tread/geometry/angle.hpp"
#include "tread/geometry/pose2.hpp"

namespace tread::testing {

/**
 * A motion given by its body-frame velocities. forward(t), lateral(t) and rotation(t) are the
 * integrals from 0 of vx, vy and ω (m, m, rad); vx, vy are needed only for the quadrature.
 */
struct BodyMotion {
  Pose2 start;
  std::function<long double(long double)> vx;
  std::function<long double(long double)> vy;
  std::function<long double(long double)> forward;
  std::function<long double(long double)> lateral;
  std::function<long double(long double)> rotation;
};

/** Cumulative travel of a parallel wheel at lateral offset o (eq. 1): forward - o · rotation. */
inline double parallel_wheel(const BodyMotion& m, double offset, double t, double at_start = 0.0) {
  const long double tl = t;
  return static_cast<double>(at_start + m.forward(tl) - offset * m.rotation(tl));
}

/** Cumulative travel of a perpendicular wheel at longitudinal offset f (eq. 2). */
inline double perpendicular_wheel(const BodyMotion& m, double offset, double t,
                                  double at_start = 0.0) {
  const long double tl = t;
  return static_cast<double>(at_start + m.lateral(tl) + offset * m.rotation(tl));
}

/** Constant body twist (vx, vy, ω): a circle (or a line), traveled at constant speed. */
inline BodyMotion constant_twist(Pose2 start, double vx, double vy, double omega) {
  const long double a = vx, b = vy, w = omega;
  return {start,
          [a](long double) { return a; },
          [b](long double) { return b; },
          [a](long double t) { return a * t; },
          [b](long double t) { return b * t; },
          [w](long double t) { return w * t; }};
}

/** A smooth S-curve with varying speed and sideways slip: every rate changes continuously. */
inline BodyMotion smooth_s_curve(Pose2 start) {
  constexpr long double pi = std::numbers::pi_v<long double>;
  const long double v0 = 0.8L, v1 = 0.4L, T = 3.0L;    // speed 0.8 + 0.4 sin(πt/T) m/s
  const long double A = 1.2L, P = 4.0L;                // heading swing ±1.2 rad, period 4 s
  const long double B = 0.05L, Q = 2.5L;               // sideways drift 5 cm/s
  return {start,
          [=](long double t) { return v0 + v1 * std::sin(pi * t / T); },
          [=](long double t) { return B * std::cos(2 * pi * t / Q); },
          [=](long double t) { return v0 * t + v1 * T / pi * (1 - std::cos(pi * t / T)); },
          [=](long double t) { return B * Q / (2 * pi) * std::sin(2 * pi * t / Q); },
          [=](long double t) { return A * std::sin(2 * pi * t / P); }};
}

/**
 * The exact field pose at each of the times 0, dt, 2 dt, ..., n dt: closed-form headings, and
 * positions by 5-point Gauss-Legendre quadrature of R(θ(t)) (vx, vy) on 8 panels per tick, in
 * long double (error far below 1e-12 m for these smooth motions).
 */
inline std::vector<Pose2> exact_poses(const BodyMotion& m, double dt, int n) {
  static constexpr std::array<long double, 5> node{
      0.0L, -0.538469310105683091036L, 0.538469310105683091036L, -0.906179845938663992798L,
      0.906179845938663992798L};
  static constexpr std::array<long double, 5> weight{
      0.568888888888888888889L, 0.478628670499366468041L, 0.478628670499366468041L,
      0.236926885056189087514L, 0.236926885056189087514L};
  constexpr int kPanels = 8;
  std::vector<Pose2> poses;
  long double x = m.start.x, y = m.start.y;
  const long double h0 = m.start.heading;
  poses.push_back(m.start);
  for (int k = 0; k < n; ++k) {
    for (int panel = 0; panel < kPanels; ++panel) {
      const long double a = (k + static_cast<long double>(panel) / kPanels) * dt;
      const long double half = 0.5L * dt / kPanels;
      for (std::size_t i = 0; i < node.size(); ++i) {
        const long double t = a + half * (1 + node[i]);
        const long double th = h0 + m.rotation(t);
        const long double u = m.vx(t), v = m.vy(t);
        x += half * weight[i] * (u * std::cos(th) - v * std::sin(th));
        y += half * weight[i] * (u * std::sin(th) + v * std::cos(th));
      }
    }
    const long double t_end = (k + 1) * static_cast<long double>(dt);
    poses.push_back(Pose2::make(static_cast<double>(x), static_cast<double>(y),
                                static_cast<double>(h0 + m.rotation(t_end))));
  }
  return poses;
}

/** Position error (m) between two poses. */
inline double position_error(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

/** Heading error (rad) between two poses, wrapped. */
inline double heading_error(const Pose2& a, const Pose2& b) {
  return std::abs(angle_difference(a.heading, b.heading));
}

}  // namespace tread::testing
