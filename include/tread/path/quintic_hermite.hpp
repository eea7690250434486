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

namespace detail {
#if defined(__GNUC__)
/**
 * Two doubles in one vector register (SSE2 on x86-64; the compiler splits it where there is
 * none): a spline's x and y, or one coordinate at two parameters. Each lane is computed as
 * plain double arithmetic would, so results are bit for bit those of the scalar code.
 */
typedef double Lanes __attribute__((vector_size(16)));
#else
/** Two doubles, lane by lane (compilers without GCC's vector extensions). */
struct alignas(16) Lanes {
  double x = 0.0, y = 0.0;
  constexpr double operator[](int i) const noexcept { return i == 0 ? x : y; }
  friend constexpr Lanes operator+(Lanes a, Lanes b) noexcept { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Lanes operator*(Lanes a, Lanes b) noexcept { return {a.x * b.x, a.y * b.y}; }
};
#endif

/** The sum of c_j w^j by Horner's rule, c_0 + (c_1 + (... + c_{N-1} w) w) w, lane by lane. */
template <std::size_t N>
inline Lanes horner(const Lanes (&c)[N], Lanes w) noexcept {
  Lanes p = c[N - 2] + c[N - 1] * w;
  for (std::size_t j = N - 2; j-- > 0;) p = c[j] + p * w;
  return p;
}
}  // namespace detail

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
   * speed() at two parameters of segment k at once (the same values), meters per unit u.
   * @pre as evaluate(), for u0 and u1.
   */
  void speeds(std::size_t segment, double u0, double u1, double& speed0, double& speed1) const noexcept;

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
  /**
   * One segment's coefficients as evaluate() and speed() read them, two lanes at a time: r, r',
   * r'' and r''' as (x, y) (r' = sum of j c_j u^(j-1), ...), and r' once more as (x, x) and
   * (y, y) for speeds at two parameters.
   */
  struct alignas(16) Horner {
    detail::Lanes position[6];
    detail::Lanes d1[5];
    detail::Lanes d2[4];
    detail::Lanes d3[3];
    detail::Lanes d1x[5];
    detail::Lanes d1y[5];
  };
  std::vector<Horner> horner_;
  std::vector<Vec2> knot_second_;  // d²r/dt² at each waypoint, t = chord-length parameter
};

// Inline so that resampling, which calls them per quadrature node, compiles to plain Horner.
inline CurveDerivatives QuinticHermiteSpline::evaluate(std::size_t segment, double u) const noexcept {
  const Horner& h = horner_[segment];
  const detail::Lanes w = {u, u};
  const detail::Lanes p = detail::horner(h.position, w);
  const detail::Lanes d1 = detail::horner(h.d1, w);
  const detail::Lanes d2 = detail::horner(h.d2, w);
  const detail::Lanes d3 = detail::horner(h.d3, w);
  return {{p[0], p[1]}, {d1[0], d1[1]}, {d2[0], d2[1]}, {d3[0], d3[1]}};
}

inline double QuinticHermiteSpline::speed(std::size_t segment, double u) const noexcept {
  const detail::Lanes d1 = detail::horner(horner_[segment].d1, detail::Lanes{u, u});
  return std::sqrt(d1[0] * d1[0] + d1[1] * d1[1]);
}

inline void QuinticHermiteSpline::speeds(std::size_t segment, double u0, double u1, double& speed0,
                                         double& speed1) const noexcept {
  const Horner& h = horner_[segment];
  const detail::Lanes w = {u0, u1};
  const detail::Lanes x = detail::horner(h.d1x, w);
  const detail::Lanes y = detail::horner(h.d1y, w);
  const detail::Lanes squared = x * x + y * y;
  speed0 = std::sqrt(squared[0]);
  speed1 = std::sqrt(squared[1]);
}

}  // namespace tread
