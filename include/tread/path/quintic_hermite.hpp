#pragma once
/**
 * @file
 * Quintic Hermite splines through poses, curvature-continuous at every interior waypoint.
 *
 * Each segment joins two poses with the heading of each as its tangent. First derivatives are
 * fixed (WPILib's magnitude: 1.2 × chord per segment, eq. 3 of
 * docs/derivations/quintic_hermite.md); the second derivatives at interior waypoints minimize
 * ∫|r'''|² over the whole spline in the chord-length parameter (a tridiagonal solve, eq. 9), which
 * makes the spline C² in that parameter, so curvature is continuous at every waypoint (eq. 11).
 * The ends have zero second derivative. For two poses the result is exactly WPILib's
 * quintic spline. QuinticInterior::kWpilib sets the interior second derivatives to zero instead,
 * as WPILib does for any number of waypoints.
 */
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "tread/geometry/pose2.hpp"
#include "tread/path/arc_length.hpp"
#include "tread/path/params.hpp"
#include "tread/path/path.hpp"

namespace tread {

/**
 * A chain of quintic Hermite segments through poses.
 * @code
 * auto spline = tread::QuinticHermiteSpline::through({{0, 0, 0}, {2, 1, 0.5}, {4, 0, 0}});
 * tread::Path path = spline.to_path();
 * @endcode
 */
class QuinticHermiteSpline final : public ParametricCurve {
 public:
  /**
   * The curvature-continuous spline through poses (heading = direction of travel).
   * @param poses at least 2, finite, consecutive positions at least 1e-6 m apart.
   * @param tangent_scales empty (1.2 everywhere) or one finite value > 0 per pose (QuinticParams).
   * @throws InvalidArgument naming the parameter, the value and the waypoint index; also when a
   *         segment has a cusp (|dr/du| ≈ 0, e.g. a pose facing back toward the previous one).
   */
  static QuinticHermiteSpline through(const std::vector<Pose2>& poses,
                                      const std::vector<double>& tangent_scales = {});
  /**
   * The spline through poses with the interior convention and tangents of params (its
   * tangent_scales, interior and tangent_lengths; spacing, tolerance and reversed are not used).
   * @code
   * // WPILib's / PathWeaver's spline: zero second derivatives at interior waypoints.
   * tread::QuinticParams params;
   * params.interior = tread::QuinticInterior::kWpilib;
   * auto spline = tread::QuinticHermiteSpline::through({{0, 0, 0}, {2, 1, 0.5}, {4, 0, 0}}, params);
   * @endcode
   * @throws InvalidArgument as through(poses, tangent_scales); also for tangent_lengths of the
   *         wrong size, not finite and > 0, given with tangent_scales or with interior kC2.
   */
  static QuinticHermiteSpline through(const std::vector<Pose2>& poses, const QuinticParams& params);

  std::size_t segment_count() const noexcept override;
  /**
   * Position and derivatives with respect to u on segment k (u in [0, 1]).
   * @pre segment < segment_count() and u in [0, 1] (unchecked: this runs in the sampler's inner
   *      loop; a segment past the end reads out of bounds). The Python face checks both.
   */
  CurveDerivatives evaluate(std::size_t segment, double u) const noexcept override;
  /** |dr/du| on segment k at u, meters per unit u (Horner on the derivative's coefficients). @pre as evaluate(). */
  double speed(std::size_t segment, double u) const noexcept override;

  /**
   * The second derivative chosen at waypoint k, with respect to the chord-length parameter, 1/m.
   * @pre k <= segment_count() (one per waypoint; unchecked). The Python face checks it.
   */
  Vec2 knot_second_derivative(std::size_t k) const noexcept;

  /**
   * The monomial coefficients c_0..c_5 of segment k (k < segment_count()): r(u) = Σ c_j u^j for
   * u in [0, 1], meters. Read-only; the exact curve, for checks independent of the Path's samples.
   */
  const std::array<Vec2, 6>& coefficients(std::size_t k) const noexcept { return segments_[k]; }

  /**
   * Samples the spline adaptively (curve_to_path()): steps of at most spacing meters of arc
   * length, the polyline within tolerance meters of the curve.
   * @throws InvalidArgument if spacing is not finite and > 0, or tolerance not finite and >= 1e-9.
   */
  Path to_path(double spacing = kDefaultPathSpacing, bool reversed = false,
               double tolerance = kDefaultPathTolerance) const;

 private:
  /** Monomial coefficients c_0..c_5 of r(u) = Σ c_j u^j on one segment. */
  using Coefficients = std::array<Vec2, 6>;
  std::vector<Coefficients> segments_;
  /** Coefficients of r', r'', r''' (j c_j, j (j-1) c_j, ...), so evaluate() is plain Horner. */
  struct DerivativeCoefficients {
    std::array<Vec2, 5> d1;
    std::array<Vec2, 4> d2;
    std::array<Vec2, 3> d3;
  };
  std::vector<DerivativeCoefficients> derivatives_;
  std::vector<Vec2> knot_second_;  // d²r/dt² at each waypoint, t = chord-length parameter
};

// Inline so that resampling, which calls them per quadrature node, compiles to plain Horner.
inline CurveDerivatives QuinticHermiteSpline::evaluate(std::size_t segment, double u) const noexcept {
  const Coefficients& c = segments_[segment];
  CurveDerivatives d;
  d.position = c[0] + (c[1] + (c[2] + (c[3] + (c[4] + c[5] * u) * u) * u) * u) * u;
  const DerivativeCoefficients& dc = derivatives_[segment];
  d.d1 = dc.d1[0] + (dc.d1[1] + (dc.d1[2] + (dc.d1[3] + dc.d1[4] * u) * u) * u) * u;
  d.d2 = dc.d2[0] + (dc.d2[1] + (dc.d2[2] + dc.d2[3] * u) * u) * u;
  d.d3 = dc.d3[0] + (dc.d3[1] + dc.d3[2] * u) * u;
  return d;
}

inline double QuinticHermiteSpline::speed(std::size_t segment, double u) const noexcept {
  const std::array<Vec2, 5>& c = derivatives_[segment].d1;
  const double x = c[0].x + (c[1].x + (c[2].x + (c[3].x + c[4].x * u) * u) * u) * u;
  const double y = c[0].y + (c[1].y + (c[2].y + (c[3].y + c[4].y * u) * u) * u) * u;
  return std::sqrt(x * x + y * y);
}

}  // namespace tread
