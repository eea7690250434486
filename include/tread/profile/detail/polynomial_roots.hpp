#pragma once
/**
 * @file
 * Real roots of polynomials of degree <= 4 inside an interval, without allocation. Used by the
 * S-curve solver (docs/derivations/scurve.md, section "Roots"); not part of the user API.
 *
 * Method: the roots of the derivative split the interval into pieces on which the polynomial
 * is monotone; each piece whose ends differ in sign holds exactly one root, found by Newton's
 * method kept inside the bracket by bisection. A critical point where the polynomial (almost)
 * touches zero is reported as a root too, so double roots are not lost to rounding.
 */
#include <array>
#include <cmath>
#include <cstddef>

namespace tread::detail {

/** Coefficients lowest power first: p(x) = c[0] + c[1] x + ... + c[4] x^4. */
using Polynomial = std::array<double, 5>;

/** Up to four roots, ascending; count says how many are valid. */
struct Roots {
  std::array<double, 4> values{};
  std::size_t count = 0;
  void push(double x) noexcept {
    if (count < values.size()) values[count++] = x;
  }
};

/** p(x) by Horner's rule for the first degree + 1 coefficients. */
inline double evaluate(const Polynomial& c, std::size_t degree, double x) noexcept {
  double value = c[degree];
  for (std::size_t k = degree; k-- > 0;) value = value * x + c[k];
  return value;
}

/** sum |c_k| |x|^k: the size of the terms, against which a value counts as zero. */
inline double magnitude(const Polynomial& c, std::size_t degree, double x) noexcept {
  const double ax = std::abs(x);
  double value = std::abs(c[degree]);
  for (std::size_t k = degree; k-- > 0;) value = value * ax + std::abs(c[k]);
  return value;
}

/** The root of monotone p in [lo, hi], given p(lo) and p(hi) of opposite signs. */
inline double bracketed_root(const Polynomial& c, std::size_t degree, double lo, double hi,
                             double f_lo) noexcept {
  double x = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double f = evaluate(c, degree, x);
    if (f == 0.0) return x;
    if ((f < 0.0) == (f_lo < 0.0)) {
      lo = x;
      f_lo = f;
    } else {
      hi = x;
    }
    double slope = c[degree] * static_cast<double>(degree);
    for (std::size_t k = degree - 1; k >= 1; --k) slope = slope * x + c[k] * static_cast<double>(k);
    double next = slope != 0.0 ? x - f / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 4.0 * 2.220446049250313e-16 * std::abs(x) || next == x) return next;
    x = next;
  }
  return x;
}

/**
 * The real roots of p (degree <= 4, coefficients lowest first) in [lo, hi], ascending.
 * Leading zero coefficients lower the degree. An identically zero p reports no roots.
 */
inline Roots roots_in(Polynomial c, std::size_t degree, double lo, double hi) noexcept {
  Roots roots;
  while (degree > 0 && c[degree] == 0.0) --degree;
  if (degree == 0 || !(lo <= hi)) return roots;
  // Normalize to a monic polynomial so tolerances below are scale free.
  const double lead = c[degree];
  for (std::size_t k = 0; k <= degree; ++k) c[k] /= lead;

  if (degree == 1) {
    const double x = -c[0];
    if (x >= lo && x <= hi) roots.push(x);
    return roots;
  }

  // Critical points (roots of p') inside (lo, hi) split it into monotone pieces.
  Polynomial derivative{};
  for (std::size_t k = 1; k <= degree; ++k) derivative[k - 1] = c[k] * static_cast<double>(k);
  std::array<double, 5> edges{};
  std::size_t edge_count = 0;
  edges[edge_count++] = lo;
  if (degree == 2) {
    const double x = -derivative[0] / derivative[1];
    if (x > lo && x < hi) edges[edge_count++] = x;
  } else {
    const Roots critical = roots_in(derivative, degree - 1, lo, hi);
    for (std::size_t i = 0; i < critical.count; ++i) {
      const double x = critical.values[i];
      if (x > edges[edge_count - 1] && x < hi) edges[edge_count++] = x;
    }
  }
  edges[edge_count++] = hi;

  constexpr double kTouch = 1e-13;  // relative size of a value that counts as zero
  double f_left = evaluate(c, degree, edges[0]);
  if (std::abs(f_left) <= kTouch * magnitude(c, degree, edges[0])) roots.push(edges[0]);
  for (std::size_t i = 1; i < edge_count; ++i) {
    const double left = edges[i - 1];
    const double right = edges[i];
    const double f_right = evaluate(c, degree, right);
    const bool right_is_zero = std::abs(f_right) <= kTouch * magnitude(c, degree, right);
    const bool left_is_zero = roots.count > 0 && roots.values[roots.count - 1] == left;
    if (!right_is_zero && !left_is_zero && (f_left < 0.0) != (f_right < 0.0)) {
      roots.push(bracketed_root(c, degree, left, right, f_left));
    }
    if (right_is_zero) roots.push(right);
    f_left = f_right;
  }
  return roots;
}

}  // namespace tread::detail
