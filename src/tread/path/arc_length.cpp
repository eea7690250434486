#include "tread/path/arc_length.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/geometry/angle.hpp"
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
  /** |r'| at u0 and at u1 (in one pass for a quintic spline: QuinticHermiteSpline::speeds()). */
  void pair(double u0, double u1, double& speed0, double& speed1) const noexcept {
    if constexpr (std::is_same_v<Curve, QuinticHermiteSpline>) {
      curve->speeds(segment, u0, u1, speed0, speed1);
    } else {
      speed0 = curve->speed(segment, u0);
      speed1 = curve->speed(segment, u1);
    }
  }
};

constexpr double kNode1 = 0.5384693101056830910363144, kNode2 = 0.9061798459386639927976269;

/**
 * |r'| at the 5 Gauss-Legendre nodes of one step, in order along it (u = mid - half kNode2,
 * mid - half kNode1, mid, mid + half kNode1, mid + half kNode2), kept so that the step's midpoint
 * arc length can be estimated without new evaluations (eq. A4).
 */
using NodeSpeeds = std::array<double, 5>;

/**
 * The fixed 5-point Gauss-Legendre rule on [a, b] (exact for polynomials of degree 9), given |r'|
 * at its middle node; the speeds at its nodes land in kept.
 */
template <class Curve>
double gauss_legendre_5(const Speed<Curve>& f, double a, double b, double middle_speed, NodeSpeeds& kept) {
  constexpr double kWeight0 = 0.5688888888888888888888889, kWeight1 = 0.4786286704993664680412915,
                   kWeight2 = 0.2369268850561890875142640;
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  f.pair(mid - half * kNode2, mid + half * kNode2, kept[0], kept[4]);
  f.pair(mid - half * kNode1, mid + half * kNode1, kept[1], kept[3]);
  kept[2] = middle_speed;
  return half * (kWeight0 * kept[2] + kWeight1 * (kept[1] + kept[3]) + kWeight2 * (kept[0] + kept[4]));
}

/**
 * True when a fixed rule's node speeds say |r'| is smooth enough across the step for the rule to
 * be at rounding (docs/paths.md, eq. A5): the speed's change between the outer nodes (first) and
 * its bend there (second: the outer pair's sum less the inner pair's, or twice the middle), each
 * relative to the speed inside, are small. A near-cusp, where |r'| dips toward 0 within a step,
 * fails the second, a step beside one (|r'| changing fast) the first.
 */
bool smooth_speed(double first, double second, double inside, double first_limit, double second_limit) noexcept {
  return std::abs(first) <= first_limit * inside && std::abs(second) <= second_limit * inside;
}

/** The 8-point rule on [a, b], as gauss_legendre_8(), and whether its nodes pass smooth_speed(). */
template <class Curve>
double gauss_legendre_8_checked(const Speed<Curve>& f, double a, double b, bool& smooth) {
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  double sum = 0.0;
  double inner = 0.0, outer = 0.0, outer_change = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double node = half * detail::kGaussLegendre8Nodes[i];
    double below = 0.0, above = 0.0;
    f.pair(mid - node, mid + node, below, above);
    sum += detail::kGaussLegendre8Weights[i] * (below + above);
    if (i == 0) inner = below + above;
    if (i == 3) {
      outer = below + above;
      outer_change = above - below;
    }
  }
  smooth = smooth_speed(outer_change, outer - inner, 0.5 * inner, 0.45, 5.4e-2);
  return sum * half;
}

/** A segment's length to a few digits: gauss_legendre_8() on each half (its nodes in pairs, the same sums). */
template <class Curve>
double rough_length(const Speed<Curve>& speed) {
  bool smooth = false;
  return gauss_legendre_8_checked(speed, 0.0, 0.5, smooth) + gauss_legendre_8_checked(speed, 0.5, 1.0, smooth);
}

/**
 * ∫_a^b |r'| du over one sampling step: on steps up to 1/32 of a segment the 5-point rule, up to
 * 1/8 the 8-point rule, where their nodes show |r'| smooth (eq. A5; measured over the oracle
 * sweep's 2,000 paths: at most 3.6e-12 relative from the exact length with the 5-point rule,
 * 5.9e-14 with the 8-point); else, and on longer steps, the adaptive rule (1e-13 relative).
 * kept: the 5-point rule's node speeds, kept[0] < 0 when another rule decided. middle: when
 * given, receives r and its derivatives at the step's middle (which the 5-point rule takes as
 * a node, and the sampler checks the step at).
 */
template <class Curve>
double step_length(const Speed<Curve>& speed, double a, double b, NodeSpeeds* kept = nullptr,
                   CurveDerivatives* middle = nullptr) {
  NodeSpeeds unused;
  NodeSpeeds& v = kept != nullptr ? *kept : unused;
  if (middle != nullptr) *middle = speed.curve->evaluate(speed.segment, 0.5 * (a + b));
  if (b - a <= 1.0 / 32.0) {
    // |r'| at the middle as Speed computes it: sqrt of the squared norm of the same r'.
    const double middle_speed =
        middle != nullptr ? std::sqrt(middle->d1.squared_norm()) : speed(0.5 * (a + b));
    const double length = gauss_legendre_5(speed, a, b, middle_speed, v);
    if (smooth_speed(v[4] - v[0], v[0] - 2.0 * v[2] + v[4], v[2], 0.2, 1.28e-2)) return length;
  }
  v[0] = -1.0;  // none kept
  if (b - a <= 1.0 / 8.0) {
    bool smooth = false;
    const double length = gauss_legendre_8_checked(speed, a, b, smooth);
    if (smooth) return length;
  }
  return integrate_gauss_legendre(speed, a, b);
}

/**
 * The arc length over the first half of a step, estimated from speeds already known: |r'| at
 * the step's ends and at its Gauss-Legendre nodes (7 points, u even in [0, 1] across the step).
 * The integral over [0, 1/2] of the polynomial through all 7 (degree 6), and `error`, its
 * difference from the one through 5 of them (degree 4), which bounds how far it may be from the
 * quadrature of the half (eq. A4). du: the step's length in u.
 */
double estimate_first_half(double start, const NodeSpeeds& v, double end, double du, double& error) noexcept {
  // ∫_0^{1/2} of each Lagrange basis polynomial (nodes 0, (1 - kNode2)/2, (1 - kNode1)/2, 1/2,
  // (1 + kNode1)/2, (1 + kNode2)/2, 1; then 0, (1 - kNode2)/2, 1/2, (1 + kNode2)/2, 1).
  constexpr double kW7[7] = {1.5625e-02, 9.0728641327685544126779860e-02, 2.6977366323965218386504716e-01,
                             1.4222222222222222209886411e-01, -3.0459327989968976169166126e-02,
                             2.7734801200409005261793283e-02, -1.5625e-02};
  constexpr double kW5[5] = {-3.2753313135712225356854788e-01, 6.1264211685292635500843517e-01,
                             2.5214755791414006358408528e-01, -1.5867967034472049703275331e-01,
                             1.2142312693477634588656855e-01};
  const double fine = kW7[0] * start + kW7[1] * v[0] + kW7[2] * v[1] + kW7[3] * v[2] + kW7[4] * v[3] +
                      kW7[5] * v[4] + kW7[6] * end;
  const double coarse = kW5[0] * start + kW5[1] * v[0] + kW5[2] * v[2] + kW5[3] * v[4] + kW5[4] * end;
  error = std::abs(fine - coarse) * du;
  return fine * du;
}

}  // namespace

namespace {

/** κ and dκ/ds of curve_geometry() (docs/derivations/quintic_hermite.md, eq. 12-13), heading left as it is; returns |r'|. */
double set_curvature(const CurveDerivatives& d, CurveGeometry& g) noexcept {
  const double speed_squared = d.d1.squared_norm();
  const double speed = std::sqrt(speed_squared);
  const double cross12 = d.d1.cross(d.d2);
  const double cross13 = d.d1.cross(d.d3);
  const double dot12 = d.d1.dot(d.d2);
  g.curvature = cross12 / (speed_squared * speed);
  g.dcurvature = (cross13 * speed_squared - 3.0 * cross12 * dot12) / (speed_squared * speed_squared * speed_squared);
  return speed;
}

}  // namespace

CurveGeometry curve_geometry(const CurveDerivatives& d) noexcept {
  CurveGeometry g;
  g.heading = std::atan2(d.d1.y, d.d1.x);
  set_curvature(d, g);
  return g;
}

double arc_length(const ParametricCurve& curve, std::size_t segment, double u0, double u1) {
  return integrate_gauss_legendre(Speed<ParametricCurve>{&curve, segment}, u0, u1);
}

namespace {

// Accuracy goals of the sampling besides the caller's position tolerance and
// kPathCurvatureTolerance (docs/paths.md, "Adaptive sampling"): the Path's heading between
// samples (cubic Hermite on heading and κ), checked against the curve at each step's middle.
constexpr double kHeadingTolerance = 1e-5;  // rad
// tan(kHeadingTolerance -+ 1e-12): the quick heading test's band where rounding could decide.
constexpr double kTanBelow = 9.999999000333333e-06;
constexpr double kTanAbove = 1.0000001000333333e-05;
constexpr int kMaxDepth = 40;               // halvings of one initial step
// Steps this short are not halved again on a segment with a stalled end, m: next to a control
// point on its anchor the curvature grows like s^(-1/2) toward the stalled end, so its goal
// cannot be met there by any step.
constexpr double kMinStep = 1e-6;
// Elsewhere the curvature is bounded (the cusp check keeps |r'| >= 1e-3 x the segment's length),
// and a near-cusp spike of radius r needs steps of about r / 10 to meet its goals: steps are
// halved down to this, m, which stays above the trajectory's node snap (1e-9 m).
constexpr double kMinSmoothStep = 1e-8;
// Where two segments meet at a kink or a curvature jump, the step that holds the jump, m.
constexpr double kJointStep = 1e-6;

/**
 * atan t for |t| <= 1/8 by its series t - t³/3 + t⁵/5 - ... to t^17 (Horner in t²): the next
 * term is below t / 3e17, so the error is below 3e-18 relative.
 */
double small_atan(double t) noexcept {
  const double t2 = t * t;
  return t * (1.0 + t2 * (-1.0 / 3 + t2 * (1.0 / 5 + t2 * (-1.0 / 7 + t2 * (1.0 / 9 + t2 * (-1.0 / 11 +
             t2 * (1.0 / 13 + t2 * (-1.0 / 15 + t2 * (1.0 / 17)))))))));
}

/** sin and cos of one angle. */
struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
};

/**
 * sin x and cos x for |x| <= 0.5 by their Taylor series to x^13 and x^14 (Horner in x²): the
 * next terms are below 3e-17 at 0.5.
 */
[[gnu::always_inline]] inline SinCos small_sin_cos(double x) noexcept {
  // Both series on two lanes at once (sin's in the first, its missing x^16 coefficient 0, so
  // that each lane is the scalar Horner sum exactly): sin x = x (1 - x²/6 + ...), cos x = 1 - x²/2 + ...
  static constexpr detail::Lanes kSeries[8] = {
      {1.0, 1.0},
      {-1.0 / 6, -1.0 / 2},
      {1.0 / 120, 1.0 / 24},
      {-1.0 / 5040, -1.0 / 720},
      {1.0 / 362880, 1.0 / 40320},
      {-1.0 / 39916800, -1.0 / 3628800},
      {1.0 / 6227020800.0, 1.0 / 479001600},
      {0.0, -1.0 / 87178291200.0}};
  const double x2 = x * x;
  const detail::Lanes sums = detail::horner(kSeries, detail::Lanes{x2, x2});
  return {x * sums[0], sums[1]};
}

/** |r'(a)| |r'(m)| times the cosine (along) and the sine (across) of an angle. */
struct TurnedOffset {
  double along = 0.0;
  double across = 0.0;
};

/**
 * The angle from the tangent from, turned by rise, to the tangent to, as atan2(across, along):
 * from rotated by rise against to, with rise's sine and cosine by small_sin_cos() (|rise| <= 0.5).
 */
[[gnu::always_inline]] inline TurnedOffset turned_offset(Vec2 from, Vec2 to, double rise) noexcept {
  const SinCos r = small_sin_cos(rise);
  const double cross = from.cross(to);
  const double dot = from.dot(to);
  return {dot * r.cos + cross * r.sin, cross * r.cos - dot * r.sin};
}

/** One sample candidate: parameter, arc length and the curve's state there. */
struct Node {
  double u = 0.0;
  double s = 0.0;
  Vec2 position;
  Vec2 d1;  // dr/du here
  double speed = 0.0;  // |dr/du| here (0 at a stalled end)
  double stretch = 0.0;  // (d|dr/du|/du) / |dr/du| here, per unit u (0 at a stalled end)
  CurveGeometry g;
  bool stalled = false;        // |r'| vanishes here (a control point on its anchor)
  bool heading_known = true;   // g.heading is set (a step's middle gets it only when needed)

  /** Sets g.heading = atan2(r'), as curve_geometry() does, if it is not set yet. */
  void know_heading() noexcept {
    if (!heading_known) {
      g.heading = std::atan2(d1.y, d1.x);
      heading_known = true;
    }
  }

  /**
   * Sets g.heading, if it is not set yet, as a's heading plus the angle from r'(a) to r' here:
   * small_atan(cross / dot) where that is below 1/8 (almost every step; the sum's rounding is
   * below 4.5e-16 rad a step), else atan2 as above.
   * A segment's start takes atan2, so that the sum's rounding adds up over one segment at most.
   */
  void know_heading_from(const Node& a) noexcept {
    if (heading_known) return;
    const double cross = a.d1.cross(d1);
    const double dot = a.d1.dot(d1);
    if (a.heading_known && !a.stalled && !stalled && dot > 0.0 && std::abs(cross) <= 0.125 * dot) {
      const double turn = small_atan(cross / dot);
      double h = a.g.heading + turn;
      if (h > kPi) h -= 2.0 * kPi;
      if (!(h > -kPi)) h += 2.0 * kPi;
      g.heading = h;
      heading_known = true;
      return;
    }
    know_heading();
  }
};

// Arc length, as a fraction of the segment's, over which a stalled end is taken as one step.
constexpr double kStallZone = 1e-4;

// The parameter distance from a stalled end that covers stall_zone meters of arc: near such an
// end s ~ |r''| t² / 2.
double stall_parameter(double bend, double stall_zone) noexcept {
  return bend > 0.0 ? std::sqrt(2.0 * stall_zone / bend) : 1e-7;
}

// A zero-length control handle stops the parameterization at a segment end. The heading
// converges there (taken a hair inside); the curvature in general grows like s^(-1/2)
// (|r'| ~ t, r' x r'' ~ t², t the parameter distance): the curve's last stall_zone meters are
// one step, and the curvature is taken at its far side, t = sqrt(2 stall_zone / |r''|), with a
// zero slope. (Out of line: node_at() is in the inner loop, a stalled end is rare.)
template <class Curve>
[[gnu::noinline]] CurveGeometry stalled_geometry(const Curve& curve, std::size_t k, double u, const CurveDerivatives& d,
                                                 double stall_zone) noexcept {
  const double inside = u < 0.5 ? 1.0 : -1.0;
  CurveGeometry g = curve_geometry(curve.evaluate(k, u + inside * 1e-7));
  const double t = std::clamp(stall_parameter(std::sqrt(d.d2.squared_norm()), stall_zone), 1e-7, 0.01);
  g.curvature = curve_geometry(curve.evaluate(k, u + inside * t)).curvature;
  g.dcurvature = 0.0;
  return g;
}

// The node at parameter u and arc length s, from the curve's derivatives d there. with_heading
// false leaves the heading to Node::know_heading() (a step's middle needs it only when the step
// is split, or when the quick heading test of close_enough() cannot decide). kMiddle: a step's
// middle, whose checks read its curvature but not dκ/ds (nor the stretch): both are left 0, and
// emit() sets dκ/ds from the same derivatives when the middle becomes a sample.
template <bool kMiddle = false, class Curve>
[[gnu::always_inline]] inline Node node_at(const Curve& curve, std::size_t k, double u, const CurveDerivatives& d,
                                           double s, double stall, double stall_zone,
                                           bool with_heading = true) noexcept {
  Node n;
  n.u = u;
  n.s = s;
  n.position = d.position;
  n.d1 = d.d1;
  n.stalled = !(d.d1.squared_norm() > stall * stall);
  if (!n.stalled) {
    if constexpr (kMiddle) {
      const double speed_squared = d.d1.squared_norm();
      n.speed = std::sqrt(speed_squared);
      n.g.curvature = d.d1.cross(d.d2) / (speed_squared * n.speed);  // as set_curvature()
      n.heading_known = false;
      return n;
    }
    n.speed = set_curvature(d, n.g);
    n.stretch = d.d1.dot(d.d2) / d.d1.squared_norm();
    n.heading_known = false;
    if (with_heading) n.know_heading();
    return n;
  }
  n.g = stalled_geometry(curve, k, u, d, stall_zone);
  return n;
}

/** node_at() with the curve evaluated at u. */
template <class Curve>
[[gnu::always_inline]] inline Node node_at(const Curve& curve, std::size_t k, double u, double s, double stall, double stall_zone,
             bool with_heading = true) noexcept {
  return node_at(curve, k, u, curve.evaluate(k, u), s, stall, stall_zone, with_heading);
}

/** One output sample, as the sampler collects them (one append each; the arrays come at the end). */
struct SampleRow {
  double s, x, y, heading, curvature, dcurvature;
};

/** What the sampler needs besides the curve: limits and the output. */
struct Sampler {
  double spacing = 0.0;
  double tolerance = 0.0;
  double stall = 0.0;       // |r'| below this is a stalled end, m per unit u
  double stall_zone = 0.0;  // the step at a stalled end, m
  double min_step = kMinStep;  // emit() halves no step shorter, m (kMinStep, kMinSmoothStep)
  std::vector<SampleRow>* out = nullptr;
  // The last accepted step's length and its larger error of heading and curvature at its middle,
  // as a fraction of each goal (A2, A3): both shrink like the step's fourth power, which
  // predicted_step() uses for the next step. 0: none known.
  mutable double quartic_ds = 0.0;
  mutable double quartic_ratio = 0.0;

  [[gnu::always_inline]] void put(const Node& n) const {
    out->push_back({n.s, n.position.x, n.position.y, n.g.heading, n.g.curvature, n.g.dcurvature});
  }

  /**
   * True when the Path's interpolation between a and b (linear position, cubic Hermite heading
   * and curvature) is within the goals at the curve's point m between them (eq. A1-A3).
   */
  static bool close_enough(const Node& a, Node& m, const Node& b, double spacing, double tolerance,
                           double& ratio) noexcept {
    const double ds = b.s - a.s;
    if (!(ds <= spacing * (1.0 + 1e-12))) return false;
    const double f = (m.s - a.s) / ds;
    const Vec2 chord = a.position + (b.position - a.position) * f;
    if (!((chord - m.position).squared_norm() <= tolerance * tolerance)) return false;
    const HermiteBasis basis(ds, f);
    const double turn = angle_difference(b.g.heading, a.g.heading);
    const double rise = basis(0.0, a.g.curvature, turn, b.g.curvature).value;  // heading change a -> m
    double tangent = 0.0;
    const int quick = heading_within(a, m, rise, tangent);
    if (quick < 0) {
      m.know_heading();
      tangent = std::abs(angle_difference(m.g.heading, a.g.heading + rise));
      if (!(tangent <= kHeadingTolerance)) return false;
    } else if (quick == 0) {
      return false;
    }
    const double k = basis(a.g.curvature, a.g.dcurvature, b.g.curvature, b.g.dcurvature).value;
    const double goal = kPathCurvatureTolerance * (1.0 + std::abs(m.g.curvature));
    ratio = std::max(tangent / kHeadingTolerance, std::abs(k - m.g.curvature) / goal);
    return std::abs(k - m.g.curvature) <= goal;
  }

  /**
   * True when close_enough() would be true for every arc length of m within slack of m.s (eq.
   * A4): each goal holds with room for how far a shift of m.s by slack can move the Path's
   * interpolation at m (the chord by at most slack, the heading and the curvature by their
   * slopes times slack, doubled). False says nothing: the caller then decides as before.
   */
  static bool surely_close(const Node& a, const Node& m, const Node& b, double spacing, double tolerance,
                           double slack, double& ratio) noexcept {
    const double ds = b.s - a.s;
    if (!(ds <= spacing * (1.0 + 1e-12)) || a.stalled || m.stalled || b.stalled) return false;
    const double f = (m.s - a.s) / ds;
    const Vec2 chord = a.position + (b.position - a.position) * f;
    const double room = tolerance - 2.0 * slack;
    if (!(room > 0.0 && (chord - m.position).squared_norm() <= room * room)) return false;
    const HermiteBasis basis(ds, f);
    const double turn = angle_difference(b.g.heading, a.g.heading);
    const CubicAt rise = basis(0.0, a.g.curvature, turn, b.g.curvature);  // heading change a -> m
    // The angle from r'(a) rotated by rise to r'(m) is atan2(across, along), at most
    // |across| / along (as in heading_within()); 1e-12 rad of room for rounding.
    if (!(std::abs(rise.value) <= 0.5)) return false;
    const TurnedOffset offset = turned_offset(a.d1, m.d1, rise.value);
    const double along = offset.along;
    const double across = offset.across;
    const double heading_room = kHeadingTolerance - 1e-12 - 2.0 * std::abs(rise.slope) * slack;
    if (!(along > 0.0 && std::abs(across) <= heading_room * along)) return false;
    const CubicAt k = basis(a.g.curvature, a.g.dcurvature, b.g.curvature, b.g.dcurvature);
    const double goal = kPathCurvatureTolerance * (1.0 + std::abs(m.g.curvature));
    const double curvature_room = goal * (1.0 - 1e-9) - 2.0 * std::abs(k.slope) * slack;
    ratio = std::max(std::abs(across) / (along * kHeadingTolerance), std::abs(k.value - m.g.curvature) / goal);
    return std::abs(k.value - m.g.curvature) <= curvature_room;
  }

  /**
   * The heading goal (A2) without m's atan2: 1 when the curve's heading at m is within
   * kHeadingTolerance of a's heading + rise, 0 when it is not, -1 when this test cannot tell (a
   * stalled end, a large rise, or within 1e-12 rad of the tolerance, where rounding could decide;
   * the caller then takes atan2 as before, so the decision is always the one atan2 gives).
   * The angle from r'(a) to r'(m), minus rise, is atan2(across, along) of turned_offset().
   */
  static int heading_within(const Node& a, const Node& m, double rise, double& tangent) noexcept {
    if (m.heading_known || a.stalled || m.stalled || !(std::abs(rise) <= 0.5)) return -1;
    const TurnedOffset offset = turned_offset(a.d1, m.d1, rise);
    const double along = offset.along;
    const double across = offset.across;
    tangent = std::abs(across) / along;
    if (along > 0.0 && std::abs(across) <= kTanBelow * along) return 1;
    if (!(along > 0.0) || std::abs(across) >= kTanAbove * along) return 0;
    return -1;
  }

  /**
   * Emits the samples after a up to and including b, halving the step in u until it is close
   * enough. kept: |r'| at the Gauss-Legendre nodes of the step, when its length came from them.
   * middle: r and its derivatives at the step's middle, when step_length() took them.
   */
  template <class Curve>
  void emit(const Curve& curve, std::size_t k, const Node& a, const Node& b, int depth, const NodeSpeeds* kept,
            const CurveDerivatives* middle) const {
    const bool at_stall = (a.stalled || b.stalled) && b.s - a.s <= 2.0 * stall_zone;
    if (depth >= kMaxDepth || b.s - a.s <= min_step || at_stall) {
      quartic_ratio = 0.0;
      put(b);
      return;
    }
    const double um = 0.5 * (a.u + b.u);
    CurveDerivatives evaluated;
    if (middle == nullptr) evaluated = curve.evaluate(k, um);
    const CurveDerivatives& dm = middle != nullptr ? *middle : evaluated;
    Node m = node_at<true>(curve, k, um, dm, 0.0, stall, stall_zone, false);
    if (kept != nullptr && m.speed == (*kept)[2]) {
      // Most steps pass at once: decide with the midpoint's arc length estimated from the speeds
      // already known, when the decision cannot depend on its estimated error (eq. A4: an
      // estimate, not a proven bound).
      double error = 0.0;
      const double estimate = estimate_first_half(a.speed, *kept, b.speed, b.u - a.u, error);
      const double slack = 4.0 * error + 1e-12 * (b.s - a.s);
      m.s = a.s + estimate;
      double ratio = 0.0;
      if (m.s > a.s && m.s < b.s && surely_close(a, m, b, spacing, tolerance, slack, ratio)) {
        quartic_ds = b.s - a.s;
        quartic_ratio = ratio;
        put(b);
        return;
      }
    }
    check_halves(curve, k, a, m, b, dm, depth);
  }

  /**
   * emit() after the quick check (eq. A4) did not keep the step a -> b: the middle m's arc length
   * by quadrature decides, else both halves are emitted. dm: the curve's derivatives at m.
   * (Out of line, so that the quick path stays small.)
   */
  template <class Curve>
  [[gnu::noinline]] void check_halves(const Curve& curve, std::size_t k, const Node& a, Node& m, const Node& b,
                                      const CurveDerivatives& dm, int depth) const {
    const Speed<Curve> speed{&curve, k};
    const double um = m.u;
    NodeSpeeds left_kept;
    const double left = step_length(speed, a.u, um, &left_kept);
    double sm = a.s + left;
    if (!(sm > a.s && sm < b.s)) {
      // The quadrature of the half disagrees with the whole's (only near a stalled end or a
      // near-cusp): split b's arc length in the ratio of both halves, so s stays increasing.
      const double right = step_length(speed, um, b.u);
      sm = left > 0.0 && right > 0.0 ? a.s + (b.s - a.s) * left / (left + right) : 0.5 * (a.s + b.s);
    }
    m.s = sm;
    double ratio = 0.0;
    if (close_enough(a, m, b, spacing, tolerance, ratio)) {
      quartic_ds = b.s - a.s;
      quartic_ratio = ratio;
      put(b);
      return;
    }
    m.know_heading_from(a);  // m ends and starts the halves
    if (!m.stalled) {
      // dκ/ds from the derivatives the middle was built from (set_curvature(), as for any sample).
      CurveGeometry full;
      set_curvature(dm, full);
      m.g.dcurvature = full.dcurvature;
    }
    // The halves' arc lengths: the midpoint's from a, and b's end kept as it was.
    emit(curve, k, a, m, depth + 1, left_kept[0] >= 0.0 && sm == a.s + left ? &left_kept : nullptr, nullptr);
    emit(curve, k, m, b, depth + 1, nullptr, nullptr);
  }
};

// The fraction of the spacing a predicted step aims at, and of the position goal's length: the
// prediction's error (the speed's change beyond linear over the step, the curvature's over it)
// stays below the rest, so that emit() seldom has to halve a step.
constexpr double kSpacingFill = 0.985;
constexpr double kToleranceFill = 0.95;
constexpr double kQuarticFill = 0.6;
// A segment's last step takes up to this many predicted steps' length in u rather than leave a sliver.
constexpr double kEndStretch = 1.02;

/**
 * The parameter length of the step from a: arc length min(spacing, the length whose chord stays
 * within the tolerance, sagitta |κ| Δs² / 8, at the larger |κ| of a and of a's slope half a
 * spacing on, the heading and curvature goals' length from the last step's error), less the fills
 * above; in u from s(u) ~ v du + v' du² / 2 at a. (One pass, few divisions and square roots: the
 * next step's evaluations wait for it.)
 */
double predicted_step(const Node& a, const Sampler& sampler) noexcept {
  // The spacing's and the position goal's length (never below the shortest step emit() halves to).
  // The curvature at a, then at a's slope half that length on where it is larger.
  double base = kSpacingFill * sampler.spacing;
  const double fit = kToleranceFill * kToleranceFill * 8.0 * sampler.tolerance;
  const double k0 = std::abs(a.g.curvature);
  if (k0 * base * base > fit) base = std::sqrt(fit / k0);
  const double bend = std::abs(a.g.curvature + 0.5 * base * a.g.dcurvature);
  if (bend * base * base > fit) base = std::sqrt(fit / bend);
  base = std::max(base, kMinStep);
  double ds = base;
  if (sampler.quartic_ratio > 0.0) {
    // The heading and curvature goals: the last step's error scaled by the fourth power of the
    // length. Never below the last step (an error that does not shrink with the step, e.g. at
    // rounding, would otherwise shrink the steps geometrically, toward a limit short of the
    // segment's end), nor below base / 8 (emit() halves from there, as it did from even steps).
    const double grow = std::sqrt(std::sqrt(kQuarticFill / sampler.quartic_ratio));
    ds = std::min(base, std::max(sampler.quartic_ds * std::max(grow, 1.0), 0.125 * base));
  }
  const double du = ds / a.speed;
  return du * std::clamp(1.0 - 0.5 * du * a.stretch, 0.5, 1.5);
}

/** The end of the step from a: predicted_step(), up to the segment's end without leaving a sliver. */
double next_parameter(const Node& a, const Sampler& sampler) noexcept {
  const double u = a.u + predicted_step(a, sampler);
  // One step to the end when it is about as far as the predicted one, else two even ones.
  if (u >= 1.0 - 1e-12 || (1.0 - a.u) <= kEndStretch * (u - a.u)) return 1.0;
  if (1.0 - u < u - a.u) return a.u + 0.5 * (1.0 - a.u);
  return u;
}

template <class Curve>
Path resample(const Curve& curve, double spacing, bool reversed, double tolerance) {
  require_positive("spacing", spacing);
  if (!(tolerance >= kMinPathTolerance && tolerance < std::numeric_limits<double>::infinity())) {
    throw_invalid("tolerance", "finite and >= 1e-9 m", tolerance);
  }
  const std::size_t segments = curve.segment_count();
  // Segment lengths to a few digits (two 8-point rules) for the step counts; the samples' arc
  // lengths come from the quadrature of each step.
  std::vector<double> segment_length(segments);
  std::vector<double> knot_s(segments + 1, 0.0);
  double total = 0.0;
  for (std::size_t k = 0; k < segments; ++k) {
    const Speed<Curve> speed{&curve, k};
    segment_length[k] = rough_length(speed);
    total += segment_length[k];
  }
  // Bounded memory: at most kMaxPathSamples samples from the spacing (ranges.hpp).
  constexpr double kMax = static_cast<double>(range::kMaxPathSamples);
  if (!(total / spacing <= kMax)) {
    throw_invalid("spacing", "at least length / " + format_number(kMax) + " = " + format_number(total / kMax) + " m",
                  spacing);
  }

  // Initial steps even in u, enough that the fastest part of each segment (|r'| at 9 points,
  // +10 %) takes steps of at most spacing, then halved as needed.
  std::vector<std::size_t> initial_steps(segments);
  std::size_t expected = 2 * segments + 8;
  for (std::size_t k = 0; k < segments; ++k) {
    const Speed<Curve> speed{&curve, k};
    double fastest = 0.0;
    for (int q = 0; q < 8; q += 2) {
      double first = 0.0, second = 0.0;
      speed.pair(q / 8.0, (q + 1) / 8.0, first, second);
      fastest = std::max(std::max(fastest, first), second);
    }
    fastest = std::max(fastest, speed(1.0));
    initial_steps[k] = static_cast<std::size_t>(
        std::clamp(std::ceil(1.1 * fastest / spacing), 1.0, std::ceil(4.0 * segment_length[k] / spacing) + 1.0));
    expected += initial_steps[k];
  }
  std::vector<SampleRow> rows;
  rows.reserve(expected + expected / 2);  // room for the halved steps of bends
  Sampler sampler{spacing, tolerance, 0.0, 0.0, kMinStep, &rows};
  for (std::size_t k = 0; k < segments; ++k) {
    sampler.stall = 1e-9 * std::max(segment_length[k], 1e-300);
    sampler.stall_zone = kStallZone * segment_length[k];
    const Speed<Curve> speed{&curve, k};
    const std::size_t steps = initial_steps[k];
    Node a = node_at(curve, k, 0.0, knot_s[k], sampler.stall, sampler.stall_zone);
    if (k == 0) {
      sampler.put(a);
    } else if (std::abs(angle_difference(a.g.heading, rows.back().heading)) > kHeadingTolerance ||
               std::abs(a.g.curvature - rows.back().curvature) >
                   kPathCurvatureTolerance * (1.0 + std::abs(a.g.curvature))) {
      // A kink or a curvature jump at the joint (a Bezier chain is only G1 where its handles are
      // collinear): the stored joint keeps the previous segment's end, and this segment's start
      // follows kJointStep later (a stalled start: its stall zone), so the jump is confined to
      // that step, not smeared over a whole adaptive one.
      const double du = !a.stalled ? kJointStep / speed(0.0)
                                   : stall_parameter(std::sqrt(curve.evaluate(k, 0.0).d2.squared_norm()),
                                                     sampler.stall_zone);
      const double u0 = std::min(du, 0.5 / static_cast<double>(steps));
      a = node_at(curve, k, u0, knot_s[k] + step_length(speed, 0.0, u0), sampler.stall, sampler.stall_zone);
      sampler.put(a);
    }
    // Steps predicted from the curve at their start (predicted_step()), halved by emit() as
    // needed. A segment with a stalled end (the curvature grows without bound toward it) takes
    // its initial steps even in u instead, halved by emit() down to the end's stall zone, as the
    // prediction would crowd samples there.
    const bool even = a.stalled || !(speed(1.0) > sampler.stall);
    sampler.min_step = even ? kMinStep : kMinSmoothStep;
    const double u_first = a.u;
    const auto even_step = [&](std::size_t j) {
      return j == steps ? 1.0 : u_first + (1.0 - u_first) * static_cast<double>(j) / static_cast<double>(steps);
    };
    double u = even ? even_step(1) : next_parameter(a, sampler);
    for (std::size_t j = 1; even ? j <= steps : a.u < 1.0; ++j) {
      NodeSpeeds kept;
      CurveDerivatives middle;
      const double s = a.s + step_length(speed, a.u, u, &kept, &middle);
      Node b = node_at(curve, k, u, s, sampler.stall, sampler.stall_zone, false);
      if (even) {
        b.know_heading();
      } else {
        b.know_heading_from(a);
      }
      // The step after b, predicted before this one is checked: its evaluations then need not
      // wait for emit() (it takes the error of the step before this one).
      if (u < 1.0) u = even ? even_step(j + 1) : next_parameter(b, sampler);
      sampler.emit(curve, k, a, b, 0, kept[0] >= 0.0 ? &kept : nullptr, &middle);
      a = b;
    }
    if (even) sampler.quartic_ratio = 0.0;
    knot_s[k + 1] = a.s;
  }
  PathSamples out;
  const std::size_t n = rows.size();
  for (std::vector<double>* v : {&out.s, &out.x, &out.y, &out.heading, &out.curvature, &out.dcurvature}) {
    v->resize(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const SampleRow& r = rows[i];
    out.s[i] = r.s;
    out.x[i] = r.x;
    out.y[i] = r.y;
    out.heading[i] = r.heading;
    out.curvature[i] = r.curvature;
    out.dcurvature[i] = r.dcurvature;
  }
  return Path::from_samples(std::move(out), std::move(knot_s), reversed, kPathCurvatureTolerance);
}

}  // namespace

Path curve_to_path(const ParametricCurve& curve, double spacing, bool reversed, double tolerance) {
  return resample(curve, spacing, reversed, tolerance);
}

Path curve_to_path(const QuinticHermiteSpline& curve, double spacing, bool reversed, double tolerance) {
  return resample(curve, spacing, reversed, tolerance);
}

namespace {

// The cusp scan (docs/paths.md, "Cusps"): |r'| at kScan + 1 points per segment; a local minimum
// below kSuspect × the segment's length is refined by golden-section search. A minimum the scan
// could miss between points would need |r'| to change by kSuspect L within 1/(2 kScan) of u.
constexpr int kScan = 128;
constexpr double kSuspect = 0.25;
constexpr double kCusp = 1e-3;

/**
 * True when the polynomial with the Bernstein coefficients b (degree 8, on an interval) is at
 * least target on the whole interval: the smallest coefficient is a lower bound of it, and
 * halving the interval (de Casteljau) tightens the bound, up to depth more times. A sufficient
 * test only: false says nothing. Each halving only averages coefficients, so its rounding stays
 * far below the caller's allowance.
 */
bool bernstein_at_least(const std::array<double, 9>& b, double target, int depth) noexcept {
  bool all = true;
  for (const double v : b) all = all && v >= target;
  if (all) return true;
  // The polynomial's values at the interval's ends are b_0 and b_8: below target there, no
  // halving can prove the bound.
  if (depth == 0 || !(b[0] >= target && b[8] >= target)) return false;
  std::array<double, 9> left{}, right{};
  std::array<double, 9> work = b;
  for (std::size_t level = 0; level < 9; ++level) {
    left[level] = work[0];
    right[8 - level] = work[8 - level];
    for (std::size_t i = 0; i + level < 8; ++i) work[i] = 0.5 * (work[i] + work[i + 1]);
  }
  return bernstein_at_least(left, target, depth - 1) && bernstein_at_least(right, target, depth - 1);
}

/**
 * True when |r'(u)| >= least on the whole of [0, 1] for a curve whose r' has the monomial
 * coefficients d1 (degree 4): |r'|² is a polynomial of degree 8, and the smallest of its
 * Bernstein coefficients on [0, 1] or, where that does not prove it, on its halves and their
 * halves (bernstein_at_least(), 3 times), less a bound on their rounding, is a lower bound of it.
 * A sufficient test only: false says nothing.
 */
bool speed_at_least(const std::array<Vec2, 5>& d1, double least) noexcept {
  constexpr int kDegree = 8;
  std::array<double, kDegree + 1> p{};  // |r'|² = sum p_i u^i
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 4; ++j) p[static_cast<std::size_t>(i + j)] += d1[static_cast<std::size_t>(i)].dot(d1[static_cast<std::size_t>(j)]);
  }
  // b_j = sum_{i <= j} C(j, i) / C(8, i) p_i; the factors C(j, i) / C(8, i), at compile time.
  static constexpr std::array<std::array<double, kDegree + 1>, kDegree + 1> kToBernstein = [] {
    constexpr double kBinomial8[kDegree + 1] = {1, 8, 28, 56, 70, 56, 28, 8, 1};
    std::array<std::array<double, kDegree + 1>, kDegree + 1> factors{};
    double row[kDegree + 1] = {1, 0, 0, 0, 0, 0, 0, 0, 0};  // C(j, i), updated row by row
    for (int j = 0; j <= kDegree; ++j) {
      if (j > 0) {
        for (int i = j; i > 0; --i) row[i] += row[i - 1];
      }
      for (int i = 0; i <= j; ++i) factors[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = row[i] / kBinomial8[i];
    }
    return factors;
  }();
  double scale = 0.0;
  for (const double v : p) scale += std::abs(v);
  const double target = least * least + 1e-12 * scale;
  std::array<double, kDegree + 1> bernstein{};
  for (std::size_t j = 0; j < bernstein.size(); ++j) {
    double b = 0.0;
    for (std::size_t i = 0; i <= j; ++i) b += kToBernstein[j][i] * p[i];
    bernstein[j] = b;
  }
  return bernstein_at_least(bernstein, target, 3);
}

/** The speed bound of speed_at_least() for a quintic segment; none for other curves. */
template <class Curve>
bool segment_speed_at_least(const Curve& curve, std::size_t k, double least) noexcept {
  if constexpr (std::is_same_v<Curve, QuinticHermiteSpline>) {
    const std::array<Vec2, 6>& c = curve.coefficients(k);
    return speed_at_least({c[1], c[2] * 2.0, c[3] * 3.0, c[4] * 4.0, c[5] * 5.0}, least);
  } else {
    return false;
  }
}

template <class Curve>
void scan_cusps(const Curve& curve) {
  for (std::size_t k = 0; k < curve.segment_count(); ++k) {
    const Speed<Curve> speed{&curve, k};
    const double length = rough_length(speed);
    const double threshold = kCusp * length;
    // |r'| above kSuspect x length everywhere: the scan below would find no suspect minimum
    // (its points lie on the curve too), so it is skipped, with the same outcome.
    if (segment_speed_at_least(curve, k, kSuspect * length * (1.0 + 1e-9))) continue;
    double worst = std::numeric_limits<double>::infinity();
    double worst_u = 0.0;
    std::array<double, kScan + 1> scanned;  // |r'| at i / kScan
    for (int i = 0; i < kScan; i += 2) {
      speed.pair(static_cast<double>(i) / kScan, static_cast<double>(i + 1) / kScan, scanned[static_cast<std::size_t>(i)],
                 scanned[static_cast<std::size_t>(i + 1)]);
    }
    scanned[kScan] = speed(1.0);
    double previous = scanned[0];
    double current = scanned[1];
    for (int i = 1; i < kScan; ++i) {
      const double u = static_cast<double>(i) / kScan;
      const double next = scanned[static_cast<std::size_t>(i + 1)];
      if (current <= previous && current <= next && current < kSuspect * length) {
        // Golden-section refinement of the local minimum in [u - 1/kScan, u + 1/kScan].
        double a = u - 1.0 / kScan;
        double b = u + 1.0 / kScan;
        constexpr double kGolden = 0.6180339887498949;
        double c = b - kGolden * (b - a);
        double d = a + kGolden * (b - a);
        double fc = speed(c);
        double fd = speed(d);
        for (int it = 0; it < 40; ++it) {
          if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - kGolden * (b - a);
            fc = speed(c);
          } else {
            a = c;
            c = d;
            fc = fd;
            d = a + kGolden * (b - a);
            fd = speed(d);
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
    if (!(worst >= threshold)) {
      throw_invalid("spline speed |dr/du|",
                    ">= 1e-3 x segment length; the segment from this waypoint has a cusp near u = " +
                        format_number(std::round(worst_u * 1000.0) / 1000.0),
                    worst, k);
    }
  }
}

}  // namespace

void require_no_cusp(const ParametricCurve& curve) { scan_cusps(curve); }

void require_no_cusp(const QuinticHermiteSpline& curve) { scan_cusps(curve); }

}  // namespace tread
