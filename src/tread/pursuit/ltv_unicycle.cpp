#include "tread/pursuit/ltv_unicycle.hpp"

#include <cmath>

#include "tread/error.hpp"

namespace tread {
namespace {

using Mat3 = std::array<double, 9>;  // row-major 3 × 3

constexpr double kTableStep = 0.01;   // m/s between table entries
constexpr double kSlowest = 1e-4;     // m/s: the model at rest cannot steer (no DARE solution)

Mat3 mul(const Mat3& a, const Mat3& b) noexcept {
  Mat3 c{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}

Mat3 transpose(const Mat3& a) noexcept {
  Mat3 t{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) t[3 * i + j] = a[3 * j + i];
  return t;
}

Mat3 add(const Mat3& a, const Mat3& b) noexcept {
  Mat3 c{};
  for (std::size_t i = 0; i < 9; ++i) c[i] = a[i] + b[i];
  return c;
}

// Inverse by cofactors; the matrices inverted here are I + G H with G, H positive semidefinite,
// whose eigenvalues are all >= 1, so the determinant is far from 0.
Mat3 inverse(const Mat3& m) noexcept {
  const double c00 = m[4] * m[8] - m[5] * m[7];
  const double c01 = m[5] * m[6] - m[3] * m[8];
  const double c02 = m[3] * m[7] - m[4] * m[6];
  const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  return {c00 / det,
          (m[2] * m[7] - m[1] * m[8]) / det,
          (m[1] * m[5] - m[2] * m[4]) / det,
          c01 / det,
          (m[0] * m[8] - m[2] * m[6]) / det,
          (m[2] * m[3] - m[0] * m[5]) / det,
          c02 / det,
          (m[1] * m[6] - m[0] * m[7]) / det,
          (m[0] * m[4] - m[1] * m[3]) / det};
}

double max_abs_difference(const Mat3& a, const Mat3& b) noexcept {
  double d = 0.0;
  double scale = 0.0;
  for (std::size_t i = 0; i < 9; ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(a[i]));
  }
  return d / scale;
}

// The stabilizing solution S of the DARE by the structured doubling algorithm:
//   A₀ = A, G₀ = B R⁻¹ Bᵀ, H₀ = Q;  W = I + G H;
//   A' = A W⁻¹ A,  G' = G + A W⁻¹ G Aᵀ,  H' = H + Aᵀ H W⁻¹ A,  and H → S quadratically.
Mat3 solve_dare(const Mat3& a, const std::array<double, 6>& b, const std::array<double, 3>& q,
                const std::array<double, 2>& r) {
  Mat3 g{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      g[3 * i + j] = b[2 * i] * b[2 * j] / r[0] + b[2 * i + 1] * b[2 * j + 1] / r[1];
  Mat3 h{q[0], 0.0, 0.0, 0.0, q[1], 0.0, 0.0, 0.0, q[2]};
  Mat3 ak = a;
  const Mat3 identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (std::size_t iteration = 0; iteration < 100; ++iteration) {
    const Mat3 w_inv = inverse(add(identity, mul(g, h)));
    const Mat3 v1 = mul(w_inv, ak);
    const Mat3 v2 = mul(w_inv, g);
    const Mat3 ak_t = transpose(ak);
    const Mat3 next_h = add(h, mul(ak_t, mul(h, v1)));
    g = add(g, mul(ak, mul(v2, ak_t)));
    ak = mul(ak, v1);
    const double change = max_abs_difference(next_h, h);
    h = next_h;
    if (change < 1e-15) break;
  }
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j) h[3 * i + j] = h[3 * j + i] = 0.5 * (h[3 * i + j] + h[3 * j + i]);
  return h;
}

}  // namespace

LtvUnicycle::Gain lqr_gain_3x2(const std::array<double, 9>& a, const std::array<double, 6>& b,
                               const std::array<double, 3>& q, const std::array<double, 2>& r) {
  const Mat3 s = solve_dare(a, b, q, r);
  // BᵀS (2 × 3), then BᵀSB + R (2 × 2) and BᵀSA (2 × 3).
  std::array<double, 6> bts{};
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) bts[3 * i + j] += b[2 * k + i] * s[3 * k + j];
  std::array<double, 4> m{r[0], 0.0, 0.0, r[1]};
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j)
      for (std::size_t k = 0; k < 3; ++k) m[2 * i + j] += bts[3 * i + k] * b[2 * k + j];
  std::array<double, 6> btsa{};
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) btsa[3 * i + j] += bts[3 * i + k] * a[3 * k + j];
  const double det = m[0] * m[3] - m[1] * m[2];
  LtvUnicycle::Gain k{};
  for (std::size_t j = 0; j < 3; ++j) {
    k[j] = (m[3] * btsa[j] - m[1] * btsa[3 + j]) / det;
    k[3 + j] = (m[0] * btsa[3 + j] - m[2] * btsa[j]) / det;
  }
  return k;
}

void LtvUnicycleConfig::validate() const {
  require_positive("max_error_x", max_error_x);
  require_positive("max_error_y", max_error_y);
  require_positive("max_error_heading", max_error_heading);
  require_positive("max_velocity_effort", max_velocity_effort);
  require_positive("max_angular_effort", max_angular_effort);
  require_positive("dt", dt);
  if (!(std::isfinite(max_velocity) && max_velocity > 0.0 && max_velocity < 15.0)) {
    throw_invalid("max_velocity", "finite and in (0, 15)", max_velocity);
  }
}

LtvUnicycle::LtvUnicycle(const LtvUnicycleConfig& config) : config_(config) {
  config_.validate();
  const auto inv_sq = [](double x) { return 1.0 / (x * x); };  // Bryson's rule
  const std::array<double, 3> q{inv_sq(config_.max_error_x), inv_sq(config_.max_error_y),
                                inv_sq(config_.max_error_heading)};
  const std::array<double, 2> r{inv_sq(config_.max_velocity_effort), inv_sq(config_.max_angular_effort)};
  const double dt = config_.dt;
  // Entries at -max, -max + step, ... accumulated as a sum (the table's keys are exactly the
  // reference implementation's, so interpolation weights match too).
  for (double v = -config_.max_velocity; v < config_.max_velocity; v += kTableStep) {
    const double model_v = std::abs(v) < kSlowest ? kSlowest : v;
    // A = v e_y e_θᵀ is nilpotent (A² = 0), so the zero-order hold is exact in two terms:
    // A_d = I + A dt, B_d = B dt + A B dt²/2.
    const std::array<double, 9> a_d{1, 0, 0, 0, 1, model_v * dt, 0, 0, 1};
    const std::array<double, 6> b_d{dt, 0, 0, model_v * dt * dt / 2.0, 0, dt};
    speeds_.push_back(v);
    gains_.push_back(lqr_gain_3x2(a_d, b_d, q, r));
  }
}

LtvUnicycle::Gain LtvUnicycle::gain(double velocity_ref) const noexcept {
  const std::size_t n = speeds_.size();
  if (!(velocity_ref > speeds_.front())) return gains_.front();
  if (velocity_ref >= speeds_.back()) return gains_.back();
  // The entry at or below velocity_ref, from the even spacing, then corrected for rounding.
  auto i = static_cast<std::size_t>((velocity_ref - speeds_.front()) / kTableStep);
  if (i > n - 2) i = n - 2;
  while (i > 0 && speeds_[i] > velocity_ref) --i;
  while (i + 2 < n && speeds_[i + 1] <= velocity_ref) ++i;
  const double lo = speeds_[i];
  const double hi = speeds_[i + 1];
  if (velocity_ref == lo) return gains_[i];
  const double delta = (velocity_ref - lo) / (hi - lo);
  Gain k{};
  for (std::size_t j = 0; j < 6; ++j) k[j] = delta * gains_[i + 1][j] + (1.0 - delta) * gains_[i][j];
  return k;
}

ChassisSpeeds LtvUnicycle::calculate(const Pose2& pose, const Pose2& pose_ref, double velocity_ref,
                                     double angular_velocity_ref) const noexcept {
  const Pose2 e = pose_ref.relative_to(pose);
  const Gain k = gain(velocity_ref);
  return {velocity_ref + k[0] * e.x + k[1] * e.y + k[2] * e.heading,
          angular_velocity_ref + k[3] * e.x + k[4] * e.y + k[5] * e.heading};
}

}  // namespace tread
