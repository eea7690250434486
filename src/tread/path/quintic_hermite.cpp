#include "tread/path/quintic_hermite.hpp"

#include <array>
#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "validate.hpp"

namespace tread {

QuinticHermiteSpline QuinticHermiteSpline::through(const std::vector<Pose2>& poses,
                                                   const std::vector<double>& tangent_scales) {
  QuinticParams params;
  params.tangent_scales = tangent_scales;
  return through(poses, params);
}

QuinticHermiteSpline QuinticHermiteSpline::through(const std::vector<Pose2>& poses, const QuinticParams& params) {
  const std::vector<double>& tangent_scales = params.tangent_scales;
  const std::vector<double>& tangent_lengths = params.tangent_lengths;
  const bool wpilib = params.interior == QuinticInterior::kWpilib;
  const std::size_t n = poses.size();
  path_detail::require_waypoint_count(n);
  for (std::size_t k = 0; k < n; ++k) {
    path_detail::require_finite_point(poses[k].translation(), k);
    require_range("heading", poses[k].heading, range::kHeading, k);
  }
  if (!tangent_scales.empty() && tangent_scales.size() != n) {
    throw_invalid_message("tangent_scales must be empty or have one entry per waypoint (" +
                          std::to_string(n) + "), got " + std::to_string(tangent_scales.size()));
  }
  for (std::size_t k = 0; k < tangent_scales.size(); ++k) {
    require_range("tangent_scale", tangent_scales[k], range::kPositiveGain, k);
  }
  if (!tangent_lengths.empty()) {
    if (!wpilib) {
      throw_invalid_message("tangent_lengths needs interior wpilib (the c2 interior solve takes tangent_scales)");
    }
    if (!tangent_scales.empty()) throw_invalid_message("give tangent_scales or tangent_lengths, not both");
    if (tangent_lengths.size() != n) {
      throw_invalid_message("tangent_lengths must be empty or have one entry per waypoint (" + std::to_string(n) +
                            "), got " + std::to_string(tangent_lengths.size()));
    }
    for (std::size_t k = 0; k < n; ++k) require_positive("tangent_length", tangent_lengths[k], k);
  }
  for (std::size_t k = 1; k < n; ++k) {
    path_detail::require_distinct(poses[k - 1].translation(), poses[k].translation(), k);
  }

  // Knot data in the chord-length parameter t (docs/derivations/quintic_hermite.md, eq. 2-3).
  const std::size_t segments = n - 1;
  std::vector<Vec2> p(n), v(n);
  std::vector<double> h(segments);
  const auto scale_of = [&tangent_scales](std::size_t k) {
    return tangent_scales.empty() ? kDefaultTangentScale : tangent_scales[k];
  };
  for (std::size_t k = 0; k < n; ++k) {
    const double scale = scale_of(k);
    p[k] = poses[k].translation();
    v[k] = Vec2{std::cos(poses[k].heading), std::sin(poses[k].heading)} * scale;
  }
  for (std::size_t k = 0; k < segments; ++k) h[k] = distance(p[k], p[k + 1]);

  // Interior second derivatives a_1..a_{n-2}: the tridiagonal system of eq. 9, solved by the
  // Thomas algorithm (the matrix is strictly diagonally dominant, eq. 10, so no pivoting).
  std::vector<Vec2> a(n, Vec2{});  // a_0 = a_{n-1} = 0 (eq. 8); every a_k = 0 for kWpilib
  if (n > 2 && !wpilib) {
    const std::size_t m = n - 2;  // unknowns, row r holds knot k = r + 1
    std::vector<double> diag(m), upper(m);
    std::vector<Vec2> rhs(m);
    for (std::size_t r = 0; r < m; ++r) {
      const std::size_t k = r + 1;
      const double hl = h[k - 1];
      const double hr = h[k];
      diag[r] = 3.0 * (1.0 / hl + 1.0 / hr);
      upper[r] = -1.0 / hr;
      rhs[r] = (v[k - 1] * 8.0 + v[k] * 12.0) / (hl * hl) - (p[k] - p[k - 1]) * (20.0 / (hl * hl * hl)) -
               (v[k] * 12.0 + v[k + 1] * 8.0) / (hr * hr) + (p[k + 1] - p[k]) * (20.0 / (hr * hr * hr));
    }
    // Forward sweep; the sub-diagonal of row r is -1 / h[r] (= upper of row r - 1).
    for (std::size_t r = 1; r < m; ++r) {
      const double lower = -1.0 / h[r];
      const double factor = lower / diag[r - 1];
      diag[r] -= factor * upper[r - 1];
      rhs[r] -= rhs[r - 1] * factor;
    }
    a[m] = rhs[m - 1] / diag[m - 1];
    for (std::size_t r = m - 1; r-- > 0;) a[r + 1] = (rhs[r] - a[r + 2] * upper[r]) / diag[r];
  }

  QuinticHermiteSpline spline;
  spline.knot_second_ = a;
  spline.segments_.resize(segments);
  spline.horner_.resize(segments);
  for (std::size_t k = 0; k < segments; ++k) {
    // Hermite data with respect to u = t / h on this segment (eq. 4), then monomial coefficients
    // (eq. 5).
    const Vec2 p0 = p[k], p1 = p[k + 1];
    // WPILib's control vectors give |dr/du| directly, the same on both sides of a waypoint.
    const bool lengths = !tangent_lengths.empty();
    const Vec2 v0 = lengths ? v[k] * (tangent_lengths[k] / scale_of(k)) : v[k] * h[k];
    const Vec2 v1 = lengths ? v[k + 1] * (tangent_lengths[k + 1] / scale_of(k + 1)) : v[k + 1] * h[k];
    const Vec2 a0 = a[k] * (h[k] * h[k]), a1 = a[k + 1] * (h[k] * h[k]);
    Coefficients& c = spline.segments_[k];
    c[0] = p0;
    c[1] = v0;
    c[2] = a0 * 0.5;
    c[3] = p0 * -10.0 + v0 * -6.0 + a0 * -1.5 + a1 * 0.5 + v1 * -4.0 + p1 * 10.0;
    c[4] = p0 * 15.0 + v0 * 8.0 + a0 * 1.5 - a1 + v1 * 7.0 + p1 * -15.0;
    c[5] = p0 * -6.0 + v0 * -3.0 + a0 * -0.5 + a1 * 0.5 + v1 * -3.0 + p1 * 6.0;
    const std::array<Vec2, 5> d1 = {c[1], c[2] * 2.0, c[3] * 3.0, c[4] * 4.0, c[5] * 5.0};
    const std::array<Vec2, 4> d2 = {c[2] * 2.0, c[3] * 6.0, c[4] * 12.0, c[5] * 20.0};
    const std::array<Vec2, 3> d3 = {c[3] * 6.0, c[4] * 24.0, c[5] * 60.0};
    Horner& lanes = spline.horner_[k];
    for (std::size_t j = 0; j < 6; ++j) lanes.position[j] = detail::Lanes{c[j].x, c[j].y};
    for (std::size_t j = 0; j < 5; ++j) {
      lanes.d1[j] = detail::Lanes{d1[j].x, d1[j].y};
      lanes.d1x[j] = detail::Lanes{d1[j].x, d1[j].x};
      lanes.d1y[j] = detail::Lanes{d1[j].y, d1[j].y};
    }
    for (std::size_t j = 0; j < 4; ++j) lanes.d2[j] = detail::Lanes{d2[j].x, d2[j].y};
    for (std::size_t j = 0; j < 3; ++j) lanes.d3[j] = detail::Lanes{d3[j].x, d3[j].y};
  }
  require_no_cusp(spline);
  return spline;
}

std::size_t QuinticHermiteSpline::segment_count() const noexcept { return segments_.size(); }

Vec2 QuinticHermiteSpline::knot_second_derivative(std::size_t k) const noexcept {
  return knot_second_[k];
}

Path QuinticHermiteSpline::to_path(double spacing, bool reversed, double tolerance) const {
  return curve_to_path(*this, spacing, reversed, tolerance);
}

Path Path::quintic(const std::vector<Pose2>& poses, const QuinticParams& params) {
  require_positive("spacing", params.spacing);
  return QuinticHermiteSpline::through(poses, params).to_path(params.spacing, params.reversed, params.tolerance);
}

}  // namespace tread
