#include "tread/path/arc_length.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tread/error.hpp"
#include "tread/path/quintic_hermite.hpp"

namespace tread {
namespace {

/** Speed |dr/du| of one segment (Curve: a final builder type, so the calls inline). */
template <class Curve>
struct Speed {
  const Curve* curve;
  std::size_t segment;
  // sqrt of the squared norm, not hypot: this is the inner loop, and |r'| never over- or underflows.
  double operator()(double u) const noexcept { return curve->speed(segment, u); }
};

/** The fixed 5-point Gauss-Legendre rule on [a, b] (exact for polynomials of degree 9). */
template <class Curve>
double gauss_legendre_5(const Speed<Curve>& f, double a, double b) {
  constexpr double kNode1 = 0.5384693101056830910363144, kNode2 = 0.9061798459386639927976269;
  constexpr double kWeight0 = 0.5688888888888888888888889, kWeight1 = 0.4786286704993664680412915,
                   kWeight2 = 0.2369268850561890875142640;
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  return half * (kWeight0 * f(mid) + kWeight1 * (f(mid - half * kNode1) + f(mid + half * kNode1)) +
                 kWeight2 * (f(mid - half * kNode2) + f(mid + half * kNode2)));
}

/**
 * ∫_a^b |r'| du over one resampling step. Steps are short in u (a 5 mm step is ~1/200 to 1/1000
 * of a segment), where a fixed rule's error (∝ (b - a)^11 for 5 points) is far below 1e-15 m on
 * these smooth integrands; longer steps use the 8-point rule, then the adaptive one.
 */
template <class Curve>
double step_length(const Speed<Curve>& speed, double a, double b) {
  if (b - a <= 1.0 / 64.0) return gauss_legendre_5(speed, a, b);
  if (b - a <= 1.0 / 8.0) return gauss_legendre_8(speed, a, b);
  return integrate_gauss_legendre(speed, a, b);
}

}  // namespace

namespace {

// The interpolant's start is accepted at most this many times the final tolerance off (eq. R3).
constexpr double kStartTolerance = 1e6;

/** u(s) and its first two arc-length derivatives at a node of a segment's table. */
struct InverseNode {
  double u = 0.0;      // segment parameter
  double s = 0.0;      // arc length from the segment start, m
  double du = 0.0;     // du/ds = 1 / v, 1/m (0 at a stalled node)
  double ddu = 0.0;    // d²u/ds² = -v' / v³, 1/m²
  double speed = 0.0;  // v = |r'(u)|, m
};

/**
 * One piece of the inverse table: on [s0, s1] either the quintic Hermite interpolant of u(s)
 * (eq. R2 of docs/paths.md, "Arc length and resampling"), or, where it could not be certified,
 * Newton's method on the integral.
 */
struct InversePiece {
  double u0 = 0.0, u1 = 1.0;  // parameter range
  double s0 = 0.0, s1 = 0.0;  // arc-length range from the segment start, m
  double inv_h = 0.0;         // 1 / (s1 - s0)
  std::array<double, 6> c{};  // u(s0 + t (s1 - s0)) = Σ c_j t^j
  bool newton = false;
};

template <class Curve>
InverseNode inverse_node(const Curve& curve, std::size_t k, double u, double s, double stall) {
  const CurveDerivatives d = curve.evaluate(k, u);
  InverseNode node;
  node.u = u;
  node.s = s;
  const double v2 = d.d1.squared_norm();
  node.speed = std::sqrt(v2);
  if (!(node.speed > stall)) return node;  // du stays 0: the piece falls back to Newton
  const double dv = d.d1.dot(d.d2) / node.speed;
  node.du = 1.0 / node.speed;
  node.ddu = -dv / (v2 * node.speed);
  return node;
}

double hermite_at(const InversePiece& p, double s) noexcept {
  const double t = (s - p.s0) * p.inv_h;
  const auto& c = p.c;
  return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
}

void fit_hermite(InversePiece& p, const InverseNode& a, const InverseNode& b) {
  // Quintic Hermite data on t in [0, 1]: values, first and second derivatives in t.
  const double h = b.s - a.s;
  p.s0 = a.s;
  p.s1 = b.s;
  p.u0 = a.u;
  p.u1 = b.u;
  p.inv_h = 1.0 / h;
  const double p0 = a.u, p1 = b.u;
  const double v0 = a.du * h, v1 = b.du * h;
  const double a0 = a.ddu * h * h, a1 = b.ddu * h * h;
  p.c = {p0,
         v0,
         a0 * 0.5,
         p0 * -10.0 + v0 * -6.0 + a0 * -1.5 + a1 * 0.5 + v1 * -4.0 + p1 * 10.0,
         p0 * 15.0 + v0 * 8.0 + a0 * 1.5 - a1 + v1 * 7.0 + p1 * -15.0,
         p0 * -6.0 + v0 * -3.0 + a0 * -0.5 + a1 * 0.5 + v1 * -3.0 + p1 * 6.0};
}

/**
 * Appends the pieces covering [a.u, b_u] of segment k. Each candidate is certified by comparing
 * the interpolant with the true parameter at the quarter points of its u range (s there from the
 * 8-point rule); a failing candidate is halved.
 */
template <class Curve>
void build_inverse(const Curve& curve, const Speed<Curve>& speed, std::size_t k, const InverseNode& a,
                   double b_u, double tolerance, double stall, int depth, std::vector<InversePiece>& out) {
  const double width = b_u - a.u;
  std::array<double, 5> us{}, ss{};
  us[0] = a.u;
  ss[0] = a.s;
  for (int q = 1; q <= 4; ++q) {
    us[static_cast<std::size_t>(q)] = q == 4 ? b_u : a.u + width * 0.25 * q;
    ss[static_cast<std::size_t>(q)] =
        ss[static_cast<std::size_t>(q - 1)] + gauss_legendre_8(speed, us[static_cast<std::size_t>(q - 1)], us[static_cast<std::size_t>(q)]);
  }
  const InverseNode b = inverse_node(curve, k, b_u, ss[4], stall);
  InversePiece piece;
  bool ok = a.du > 0.0 && b.du > 0.0;
  if (ok) {
    fit_hermite(piece, a, b);
    // One Newton step from a start E0 (as arc length) off lands within (|v'| / 2v²) E0² (eq. R3):
    // accept the interpolant as a start if that is below a quarter of the tolerance, taking twice
    // the larger |v'| / v² of the two ends.
    double ratio = std::max(std::abs(a.ddu) * a.speed, std::abs(b.ddu) * b.speed);
    std::array<double, 4> vq{};
    for (std::size_t q = 1; q <= 3; ++q) {
      const CurveDerivatives d = curve.evaluate(k, us[q]);
      vq[q] = std::sqrt(d.d1.squared_norm());
      ratio = std::max(ratio, std::abs(d.d1.dot(d.d2)) / (vq[q] * vq[q] * vq[q]));
    }
    const double start_tolerance =
        std::min(std::sqrt(0.25 * tolerance / std::max(ratio, 1e-300)), kStartTolerance * tolerance);
    for (std::size_t q = 1; q <= 3 && ok; ++q) {
      // The interpolant's parameter error, as arc length along the curve.
      ok = std::abs(hermite_at(piece, ss[q]) - us[q]) * vq[q] <= start_tolerance;
    }
  }
  if (!ok && depth < 12) {
    const InverseNode mid = inverse_node(curve, k, us[2], ss[2], stall);
    build_inverse(curve, speed, k, a, us[2], tolerance, stall, depth + 1, out);
    build_inverse(curve, speed, k, mid, b_u, tolerance, stall, depth + 1, out);
    return;
  }
  if (!ok) {
    piece = InversePiece{};
    piece.u0 = a.u;
    piece.u1 = b_u;
    piece.s0 = a.s;
    piece.s1 = ss[4];
    piece.newton = true;
  }
  out.push_back(piece);
}


/**
 * Solves s0 + ∫_{u0}^{u} |r'| = sigma on a piece the interpolant could not certify (a stalled
 * end): Newton's method (ds/du = |r'|) kept in the bracket [u0, u1] by bisection.
 */
template <class Curve>
double newton_inverse(const Speed<Curve>& speed, const InversePiece& p, double sigma, double tolerance, double total) {
  double lo = p.u0;
  double hi = p.u1;
  double u = p.s1 > p.s0 ? p.u0 + (p.u1 - p.u0) * (sigma - p.s0) / (p.s1 - p.s0) : 0.5 * (lo + hi);
  if (!(u > lo && u < hi)) u = 0.5 * (lo + hi);
  double f = p.s0 + step_length(speed, p.u0, u) - sigma;
  for (int iteration = 0; iteration < 100 && std::abs(f) > tolerance; ++iteration) {
    if (f > 0.0) {
      hi = u;
    } else {
      lo = u;
    }
    double next = u - f / speed(u);
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    } else if (std::abs(f) <= 1e-9 * std::max(1.0, total)) {
      return next;  // quadratic convergence: the next residual is far below the tolerance
    }
    if (next == u) break;
    u = next;
    f = p.s0 + step_length(speed, p.u0, u) - sigma;
  }
  return u;
}

}  // namespace

CurveGeometry curve_geometry(const CurveDerivatives& d) noexcept {
  // docs/derivations/quintic_hermite.md, eq. 12-13.
  const double speed_squared = d.d1.squared_norm();
  const double speed = std::sqrt(speed_squared);
  const double cross12 = d.d1.cross(d.d2);
  const double cross13 = d.d1.cross(d.d3);
  const double dot12 = d.d1.dot(d.d2);
  CurveGeometry g;
  g.heading = std::atan2(d.d1.y, d.d1.x);
  g.curvature = cross12 / (speed_squared * speed);
  g.dcurvature = (cross13 * speed_squared - 3.0 * cross12 * dot12) / (speed_squared * speed_squared * speed_squared);
  return g;
}

double arc_length(const ParametricCurve& curve, std::size_t segment, double u0, double u1) {
  return integrate_gauss_legendre(Speed<ParametricCurve>{&curve, segment}, u0, u1);
}

namespace {

template <class Curve>
Path resample(const Curve& curve, double spacing, bool reversed) {
  require_positive("spacing", spacing);
  const std::size_t segments = curve.segment_count();
  std::vector<double> segment_length(segments);
  std::vector<double> knot_s(segments + 1, 0.0);
  for (std::size_t k = 0; k < segments; ++k) {
    segment_length[k] = arc_length(curve, k);
    knot_s[k + 1] = knot_s[k] + segment_length[k];
  }
  const double total = knot_s.back();
  const double steps_real = std::ceil(total / spacing);
  if (!(steps_real < 1e8)) {
    throw_invalid("spacing", "at least length / 1e8 = " + format_number(total / 1e8) + " m", spacing);
  }
  const std::size_t steps = std::max<std::size_t>(1, static_cast<std::size_t>(steps_real));
  const double step = total / static_cast<double>(steps);

  PathSamples out;
  for (std::vector<double>* v : {&out.s, &out.x, &out.y, &out.heading, &out.curvature, &out.dcurvature}) {
    v->resize(steps + 1);
  }
  std::size_t count = 0;
  auto put = [&](double s, std::size_t segment, double u) {
    const CurveDerivatives d = curve.evaluate(segment, u);
    // A zero-length control handle stops the parameterization (not the curve) at a segment end:
    // take heading and curvature a hair inside, where they converge to the end's limit values.
    const double stall = 1e-9 * std::max(segment_length[segment], 1e-300);
    const bool stalled = !(d.d1.squared_norm() > stall * stall);
    const CurveGeometry g = curve_geometry(stalled ? curve.evaluate(segment, u < 0.5 ? u + 1e-7 : u - 1e-7) : d);
    out.s[count] = s;
    out.x[count] = d.position.x;
    out.y[count] = d.position.y;
    out.heading[count] = g.heading;
    out.curvature[count] = g.curvature;
    out.dcurvature[count] = g.dcurvature;
    ++count;
  };

  const double tolerance = 1e-14 * std::max(1.0, total);  // arc-length error accepted, m
  std::vector<InversePiece> pieces;
  std::size_t k = 0;
  std::size_t piece = 0;
  double u_prev = 0.0;      // parameter of the previous sample on segment k
  double sigma_prev = 0.0;  // its arc length from the start of segment k
  const auto build_segment = [&](std::size_t segment) {
    u_prev = 0.0;
    sigma_prev = 0.0;
    pieces.clear();
    piece = 0;
    const double stall = 1e-9 * std::max(segment_length[segment], 1e-300);
    const Speed<Curve> speed{&curve, segment};
    const InverseNode start = inverse_node(curve, segment, 0.0, 0.0, stall);
    build_inverse(curve, speed, segment, start, 1.0, tolerance, stall, 0, pieces);
  };
  build_segment(0);
  put(0.0, 0, 0.0);
  for (std::size_t j = 1; j <= steps; ++j) {
    const double s = j == steps ? total : step * static_cast<double>(j);
    while (k + 1 < segments && s > knot_s[k + 1]) build_segment(++k);
    const double sigma = std::min(s - knot_s[k], segment_length[k]);
    double u = 1.0;
    if (j < steps && sigma < segment_length[k]) {
      while (piece + 1 < pieces.size() && sigma > pieces[piece].s1) ++piece;
      const InversePiece& p = pieces[piece];
      const Speed<Curve> speed{&curve, k};
      if (!p.newton) {
        // The interpolant's start, then one Newton step on s(u) = sigma with the integral from
        // the previous sample (eq. R3).
        const double lo = std::max(p.u0, u_prev);
        const double guess = std::clamp(hermite_at(p, sigma), lo, p.u1);
        const double f = sigma_prev + step_length(speed, u_prev, guess) - sigma;
        u = std::clamp(guess - f / speed(guess), lo, p.u1);
      } else {
        u = newton_inverse(speed, p, sigma, tolerance, total);
      }
      u_prev = u;
      sigma_prev = sigma;
    }
    put(s, k, u);
  }
  return Path::from_samples(std::move(out), std::move(knot_s), reversed);
}

}  // namespace

Path curve_to_path(const ParametricCurve& curve, double spacing, bool reversed) {
  return resample(curve, spacing, reversed);
}

Path curve_to_path(const QuinticHermiteSpline& curve, double spacing, bool reversed) {
  return resample(curve, spacing, reversed);
}

void require_no_cusp(const ParametricCurve& curve) {
  constexpr int kScan = 256;
  constexpr double kRelative = 1e-3;
  for (std::size_t k = 0; k < curve.segment_count(); ++k) {
    auto speed_squared = [&](double u) { return curve.evaluate(k, u).d1.squared_norm(); };
    const double length = arc_length(curve, k);
    const double threshold = kRelative * length;
    double worst = std::numeric_limits<double>::infinity();
    double worst_u = 0.0;
    double previous = speed_squared(0.0);
    double current = speed_squared(1.0 / kScan);
    for (int i = 1; i <= kScan; ++i) {
      const double u = static_cast<double>(i) / kScan;
      const double next = i < kScan ? speed_squared(static_cast<double>(i + 1) / kScan) : current;
      if (current <= previous && current <= next) {
        // Golden-section refinement of the local minimum in [u - 1/kScan, u + 1/kScan].
        double a = std::max(0.0, u - 1.0 / kScan);
        double b = std::min(1.0, u + 1.0 / kScan);
        constexpr double kGolden = 0.6180339887498949;
        double c = b - kGolden * (b - a);
        double d = a + kGolden * (b - a);
        double fc = speed_squared(c);
        double fd = speed_squared(d);
        for (int it = 0; it < 40; ++it) {
          if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - kGolden * (b - a);
            fc = speed_squared(c);
          } else {
            a = c;
            c = d;
            fc = fd;
            d = a + kGolden * (b - a);
            fd = speed_squared(d);
          }
        }
        double refined = fc < fd ? fc : fd;
        double refined_u = fc < fd ? c : d;
        if (current < refined) {
          refined = current;
          refined_u = u;
        }
        // A minimum on a segment end (the speed falls monotonically to it, e.g. a control
        // point on its anchor) is a stalled parameterization, not a cusp: the curve stays regular.
        const bool interior = refined_u > 1e-6 && refined_u < 1.0 - 1e-6;
        if (interior && refined < worst) {
          worst = refined;
          worst_u = refined_u;
        }
      }
      previous = current;
      current = next;
    }
    const double min_speed = std::sqrt(worst);
    if (!(min_speed >= threshold)) {
      throw_invalid("spline speed |dr/du|",
                    ">= 1e-3 x segment length; the segment from this waypoint has a cusp near u = " +
                        format_number(std::round(worst_u * 1000.0) / 1000.0),
                    min_speed, k);
    }
  }
}

}  // namespace tread
