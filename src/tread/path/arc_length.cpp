#include "tread/path/arc_length.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tread/error.hpp"

namespace tread {
namespace {

/** Speed |dr/du| of one segment. */
struct Speed {
  const ParametricCurve* curve;
  std::size_t segment;
  // sqrt of the squared norm, not hypot: this is the inner loop, and |r'| never over- or underflows.
  double operator()(double u) const noexcept { return std::sqrt(curve->evaluate(segment, u).d1.squared_norm()); }
};

/** The fixed 5-point Gauss-Legendre rule on [a, b] (exact for polynomials of degree 9). */
double gauss_legendre_5(const Speed& f, double a, double b) {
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
double step_length(const Speed& speed, double a, double b) {
  if (b - a <= 1.0 / 64.0) return gauss_legendre_5(speed, a, b);
  if (b - a <= 1.0 / 8.0) return gauss_legendre_8(speed, a, b);
  return integrate_gauss_legendre(speed, a, b);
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
  return integrate_gauss_legendre(Speed{&curve, segment}, u0, u1);
}

Path curve_to_path(const ParametricCurve& curve, double spacing, bool reversed) {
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
    v->reserve(steps + 1);
  }
  auto push = [&](double s, std::size_t segment, double u) {
    const CurveDerivatives d = curve.evaluate(segment, u);
    // A zero-length control handle stops the parameterization (not the curve) at a segment end:
    // take heading and curvature a hair inside, where they converge to the end's limit values.
    const bool stalled = !(d.d1.norm() > 1e-9 * std::max(segment_length[segment], 1e-300));
    const CurveGeometry g = curve_geometry(stalled ? curve.evaluate(segment, u < 0.5 ? u + 1e-7 : u - 1e-7) : d);
    out.s.push_back(s);
    out.x.push_back(d.position.x);
    out.y.push_back(d.position.y);
    out.heading.push_back(g.heading);
    out.curvature.push_back(g.curvature);
    out.dcurvature.push_back(g.dcurvature);
    return d;
  };

  const double tolerance = 1e-14 * std::max(1.0, total);  // arc-length residual accepted, m
  std::size_t k = 0;
  double u_prev = 0.0;      // parameter of the previous sample on segment k
  double sigma_prev = 0.0;  // its arc length from the start of segment k
  CurveDerivatives at_prev = push(0.0, 0, 0.0);
  for (std::size_t j = 1; j <= steps; ++j) {
    const double s = j == steps ? total : step * static_cast<double>(j);
    while (k + 1 < segments && s > knot_s[k + 1]) {
      ++k;
      u_prev = 0.0;
      sigma_prev = 0.0;
      at_prev = curve.evaluate(k, 0.0);
    }
    const double sigma = std::min(s - knot_s[k], segment_length[k]);
    double u = 1.0;
    if (j < steps && sigma < segment_length[k]) {
      // Solve f(u) = sigma_prev + ∫_{u_prev}^{u} |r'| - sigma = 0 by Newton (f' = |r'|), kept in
      // the bracket [lo, hi] by bisection. Start from the inverse series of s(u) at u_prev:
      // u ≈ u_prev + Δσ / v - v' Δσ² / (2 v³), v = |r'|, v' = r'·r'' / v.
      const Speed speed{&curve, k};
      double lo = u_prev;
      double hi = 1.0;
      const double v = at_prev.d1.norm();
      const double dv = at_prev.d1.dot(at_prev.d2) / v;
      const double ds = sigma - sigma_prev;
      u = u_prev + ds / v - dv * ds * ds / (2.0 * v * v * v);
      if (!(u > lo && u < hi)) u = 0.5 * (lo + hi);
      double f = sigma_prev + step_length(speed, u_prev, u) - sigma;  // residual at u
      bool reached = std::abs(f) <= tolerance;
      for (int iteration = 0; iteration < 60 && !reached; ++iteration) {
        if (f > 0.0) {
          hi = u;
        } else {
          lo = u;
        }
        double next = u - f / speed(u);
        if (!(next > lo && next < hi)) {
          next = 0.5 * (lo + hi);
        } else if (std::abs(f) <= 1e-9 * std::max(1.0, total)) {
          // Quadratic convergence: after this step the residual is ~ v' (f / v)² / 2, below
          // 1e-17 m, so no need to integrate again.
          u = next;
          f = 0.0;
          break;
        }
        if (next == u) break;
        u = next;
        f = sigma_prev + step_length(speed, u_prev, u) - sigma;
        reached = std::abs(f) <= tolerance;
      }
      // The arc length actually reached at u, so that residuals do not accumulate along the path.
      sigma_prev = sigma + f;
      u_prev = u;
    }
    at_prev = push(s, k, u);
  }
  return Path::from_samples(std::move(out), std::move(knot_s), reversed);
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
