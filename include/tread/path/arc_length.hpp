#pragma once
/**
 * @file
 * Arc length of analytic curves and their adaptive sampling into a Path.
 *
 * The builders (quintic Hermite, cubic Bezier) describe a curve as segments r_k(u), u in [0, 1].
 * The arc length s(u) = ∫|r'(u)| du is integrated by Gauss-Legendre quadrature; samples are
 * placed where the Path's interpolation between them stays within a tolerance of the curve, so
 * every sample sits on the curve at its exact arc length (docs/paths.md, "Adaptive sampling").
 */
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "tread/geometry/vec2.hpp"
#include "tread/path/params.hpp"
#include "tread/path/path.hpp"

namespace tread {

/** Position and its first three derivatives with respect to a segment parameter u. */
struct CurveDerivatives {
  Vec2 position;  ///< r(u), meters
  Vec2 d1;        ///< dr/du, meters per unit u
  Vec2 d2;        ///< d²r/du², meters per unit u²
  Vec2 d3;        ///< d³r/du³, meters per unit u³
};

/** Heading, curvature and dcurvature/ds of a curve, from its derivatives (any parameter). */
struct CurveGeometry {
  double heading = 0.0;     ///< atan2(r'), radians in (-π, π]
  double curvature = 0.0;   ///< (r' × r'') / |r'|³, 1/m
  double dcurvature = 0.0;  ///< dκ/ds, 1/m²
};

/**
 * Analytic heading, curvature and dκ/ds (docs/derivations/quintic_hermite.md, eq. 12-13):
 * κ = (r' × r'') / |r'|³ and dκ/ds = [(r' × r''') |r'|² - 3 (r' × r'')(r' · r'')] / |r'|⁶.
 * @param d derivatives at one parameter value; |d.d1| must be > 0.
 */
CurveGeometry curve_geometry(const CurveDerivatives& d) noexcept;

/**
 * A curve made of segments r_k(u), u in [0, 1], joined end to start. Builders implement it;
 * arc_length() and curve_to_path() work on any implementation.
 */
class ParametricCurve {
 public:
  virtual ~ParametricCurve() = default;
  /** Number of segments (at least 1). */
  virtual std::size_t segment_count() const noexcept = 0;
  /** r and its derivatives on segment k at parameter u in [0, 1]. @pre segment < segment_count() (unchecked). */
  virtual CurveDerivatives evaluate(std::size_t segment, double u) const noexcept = 0;
  /** |dr/du| on segment k at u (meters per unit u); override where it is cheaper than evaluate(). */
  virtual double speed(std::size_t segment, double u) const noexcept {
    return std::sqrt(evaluate(segment, u).d1.squared_norm());
  }
};

/**
 * Adaptive Gauss-Legendre quadrature of f over [a, b]: an 8-point rule on the interval is
 * compared with the sum of the rule on both halves; halves are refined recursively until the two
 * agree within relative_tolerance of the running total (or a depth of 30 halvings).
 * @param f integrand, called with values in [a, b].
 * @param relative_tolerance target relative error (default 1e-13).
 * @return ∫_a^b f(u) du.
 * @code
 * double quarter = tread::integrate_gauss_legendre([](double u) { return std::sqrt(1 - u * u); }, 0, 1);
 * @endcode
 */
template <class F>
double integrate_gauss_legendre(F&& f, double a, double b, double relative_tolerance = 1e-13);

namespace detail {
/** The 8-point Gauss-Legendre rule's positive nodes on [-1, 1] and their weights. */
inline constexpr double kGaussLegendre8Nodes[4] = {0.1834346424956498049394761, 0.5255324099163289858177390,
                                                   0.7966664774136267395915539, 0.9602898564975362316835609};
inline constexpr double kGaussLegendre8Weights[4] = {0.3626837833783619829651504, 0.3137066458778872873379622,
                                                     0.2223810344533744705443560, 0.1012285362903762591525314};
}  // namespace detail

/** The fixed 8-point Gauss-Legendre rule on [a, b] (exact for polynomials of degree 15). */
template <class F>
double gauss_legendre_8(F&& f, double a, double b) {
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double node = half * detail::kGaussLegendre8Nodes[i];
    sum += detail::kGaussLegendre8Weights[i] * (f(mid - node) + f(mid + node));
  }
  return sum * half;
}

namespace detail {
// At most this many halvings per integral (each two 8-point rules): a bound on the work even where
// the tolerance cannot be met (a kink of |r'| at a cusp, denormal speeds, rounding).
inline constexpr int kAdaptiveBudget = 4096;

template <class F>
double integrate_adaptive(F& f, double a, double b, double whole, double tolerance, int depth, int& budget) {
  const double mid = 0.5 * (a + b);
  const double left = gauss_legendre_8(f, a, mid);
  const double right = gauss_legendre_8(f, mid, b);
  const double both = left + right;
  // Done at the tolerance, at rounding (the halved tolerance can fall below what doubles resolve),
  // at the depth limit or the budget's end, or on a value that is not finite (no halving makes
  // it finite). Without the last three, every interval could be halved to depth 30: 2^30 of them.
  const double gap = std::abs(both - whole);
  if (depth >= 30 || --budget <= 0 || gap <= tolerance || gap <= 1e-14 * std::abs(both) || !std::isfinite(both)) {
    return both;
  }
  const double first = integrate_adaptive(f, a, mid, left, 0.5 * tolerance, depth + 1, budget);
  return first + integrate_adaptive(f, mid, b, right, 0.5 * tolerance, depth + 1, budget);
}
}  // namespace detail

template <class F>
double integrate_gauss_legendre(F&& f, double a, double b, double relative_tolerance) {
  const double whole = gauss_legendre_8(f, a, b);
  // Relative to the magnitude of the estimate, with an absolute floor for integrals near 0.
  const double tolerance = relative_tolerance * std::max(std::abs(whole), 1e-300);
  int budget = detail::kAdaptiveBudget;
  return detail::integrate_adaptive(f, a, b, whole, tolerance, 0, budget);
}

/**
 * Arc length of segment k between parameters u0 and u1, by adaptive Gauss-Legendre on |r'(u)|.
 * @return meters (negative if u1 < u0).
 */
double arc_length(const ParametricCurve& curve, std::size_t segment, double u0 = 0.0, double u1 = 1.0);

/**
 * Samples a curve into a Path, adaptively (docs/paths.md, "Adaptive sampling").
 *
 * Each step is predicted from the curve at its start (at most `spacing`, shorter where the
 * curvature or the last step's heading and curvature errors ask; a segment with a stalled end
 * takes steps even in u); a step is halved (in u) until, at the curve's point in its
 * middle, the Path's interpolation is within every goal: position (linear) within `tolerance`
 * meters, heading (cubic Hermite with slopes κ) within 1e-5 rad, curvature (cubic Hermite with
 * slopes dκ/ds) within kPathCurvatureTolerance (1 + |κ|) 1/m, and the step at most `spacing`
 * long. Every sample lies on the curve at its arc length, with heading, curvature and dκ/ds
 * computed analytically there (stalled ends and joints with a jump: see the guide). knot_s
 * records the arc length of every segment joint (the waypoints), including 0 and L.
 * @param spacing largest arc-length step, meters, finite and > 0.
 * @param reversed the Path's reversed flag.
 * @param tolerance largest distance between polyline and curve, meters, finite and >= 1e-9.
 * @throws InvalidArgument if spacing or tolerance breaks its rule.
 */
Path curve_to_path(const ParametricCurve& curve, double spacing, bool reversed = false,
                   double tolerance = kDefaultPathTolerance);

class QuinticHermiteSpline;
/** curve_to_path() for a quintic spline, with its evaluations inlined (the same result). */
Path curve_to_path(const QuinticHermiteSpline& curve, double spacing, bool reversed = false,
                   double tolerance = kDefaultPathTolerance);

/**
 * Throws if a segment has a cusp: a local minimum of |r'(u)| inside (0, 1) below 1e-3 × (segment
 * length), found by scanning |r'| at 129 points per segment and refining each local minimum
 * below a quarter of the segment's length by golden-section search (a quintic segment whose |r'|
 * is provably above a quarter of its length, by the Bernstein coefficients of |r'|², skips the
 * scan: docs/paths.md, "Cusps"). A speed that falls to zero at a segment end (a Bezier control
 * point on its anchor, as real path.jerryio files contain) is not a cusp: the curve is regular
 * there and curve_to_path() takes its heading and curvature as the limit from inside.
 * @throws InvalidArgument "spline speed |dr/du| must be >= 1e-3 x segment length; the segment
 *         from this waypoint has a cusp near u = 0.778, got 1.9e-11 (waypoint 0)", naming the
 *         waypoint that starts the segment.
 */
void require_no_cusp(const ParametricCurve& curve);

/** require_no_cusp() for a quintic spline, with its evaluations inlined (the same result). */
void require_no_cusp(const QuinticHermiteSpline& curve);

}  // namespace tread
