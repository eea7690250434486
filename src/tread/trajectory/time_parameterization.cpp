// Time-optimal, exact time parameterization on an arc-length grid.
// Equation numbers refer to docs/derivations/time_parameterization.md.
#include "time_parameterization.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"

namespace tread::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative slack on the feasibility checks of start and end velocity (rounding of v² only).
constexpr double kFeasibilityTolerance = 1e-12;
// Split points closer than this to an existing sample are snapped to it, meters.
constexpr double kSnap = 1e-9;
// The builder's curvature error e vanishes with its slope at both ends of a path step (the
// samples carry the curve's exact κ and dκ/ds), so over a short step it is the bump
// e = κ''''/24 s²(Δs - s)², whose height the builder keeps below its goal (half of `model`) and
// whose slope is at most 3.08 / Δs times that height: 2 model / Δs bounds it (eq. 11b).
constexpr double kSlopeFactor = 2.0;
// How many times the builder's curvature goal the trajectory keeps in reserve (eq. 11): the goal
// is checked at each step's middle only (inside near-cusp spikes too: the sampler halves their
// steps down to 1e-8 m, docs/paths.md).
constexpr double kBuilderReserve = 2.0;
// The longest step the builders put after a joint (1 µm, or a stalled end's zone), m.
constexpr double kJointStepMax = 1e-3;
// A segment whose nodes both sit at their bounds, each within this share of the segment's own
// chord, is not refined inside (eq. 13a): the chord would lift the speed by a second-order gap.
constexpr double kChordGap = 1e-3;


// ---- Velocity limits as chords under convex curves (eq. 9-11) --------------------------------

// The tangent at a segment's middle is used while p |Δh| / 2h stays below this (eq. 10a); beyond,
// the tangent at the larger-h end, which keeps the lowest bound exact.
constexpr double kMidTangent = 0.2;

// A limit u <= C / h(σ)^p with h linear and positive on the segment (eq. 9). The chord through
// (0, start) and (1, end) is a tangent of the convex C / h^p: at the middle where h changes
// little (eq. 10a), else at the end where h is larger (eq. 10); either lies below the curve on the
// whole segment.
struct Chord {
  double start = kInf;
  double end = kInf;
};

// (p a template argument, so that the hot loop of segment_bounds() inlines it.)
template <int p>
inline Chord chord(double c, double h0, double h1) noexcept {
  if (!(c < kInf)) return {};
  const double hmax = std::max(h0, h1);
  if (hmax <= 0.0) return {};
  const double mid = 0.5 * (h0 + h1);
  const double r = std::abs(h1 - h0) / (2.0 * mid);
  const double mp = p == 1 ? mid : mid * mid;
  if (p * r <= kMidTangent) {
    // The tangent at the middle (eq. 10a): within p(p+1)/2 r² of the curve at both ends.
    const double at_mid = c / mp;
    return h1 >= h0 ? Chord{at_mid * (1.0 + p * r), at_mid * (1.0 - p * r)}
                    : Chord{at_mid * (1.0 - p * r), at_mid * (1.0 + p * r)};
  }
  const double hp = p == 1 ? hmax : hmax * hmax;
  const double at_max = c / hp;
  const double other = c * (hmax + p * std::abs(h1 - h0)) / (hp * hmax);  // eq. 10
  return h1 >= h0 ? Chord{other, at_max} : Chord{at_max, other};
}

// |κ| at both ends of a segment, inflated by the curvature margin (eq. 11); when κ changes sign
// inside the segment |κ| is not linear, so both ends take the maximum.
// A joint step (eq. 11c) takes the larger end at both ends too: the curve there has the far
// end's curvature from its very start.
inline std::pair<double, double> abs_curvature(double k0, double k1, double margin, bool joint) noexcept {
  if (k0 * k1 < 0.0 || joint) {
    const double m = std::max(std::abs(k0), std::abs(k1)) + margin;
    return {m, m};
  }
  return {std::abs(k0) + margin, std::abs(k1) + margin};
}

// The joint-step record of grid segment j (eq. 11c, 12d), or nullptr.
const Grid::JointCurve* joint_curve(const Grid& g, std::size_t j) noexcept {
  if (g.joint[j] == 0) return nullptr;
  const auto it = std::upper_bound(g.joint_curves.begin(), g.joint_curves.end(), j,
                                   [](std::size_t x, const Grid::JointCurve& r) { return x < r.first; });
  if (it == g.joint_curves.begin() || j >= std::prev(it)->last) return nullptr;
  return &*std::prev(it);
}

// |κ| at both ends of grid segment j (eq. 11, 11c): on a joint step also the curve's own |κ|
// there, which a piece of the step next to its start does not have in the path's cubic.
inline std::pair<double, double> segment_curvature(const Grid& g, std::size_t j) noexcept {
  const bool joint = g.joint[j] != 0;
  auto [h0, h1] = abs_curvature(g.curvature(j), g.curvature(j + 1), g.margin[j], joint);
  if (!joint) return {h0, h1};
  if (const Grid::JointCurve* r = joint_curve(g, j)) {
    h0 = std::max(h0, r->reach);
    h1 = std::max(h1, r->reach);
  }
  return {h0, h1};
}

struct SegmentLimits {
  Chord max_velocity, zone, centripetal, angular, wheel_speed;
  int zone_index = -1;
  Chord min() const noexcept {
    Chord out;
    for (const Chord& ch : {max_velocity, zone, centripetal, angular, wheel_speed}) {
      out.start = std::min(out.start, ch.start);
      out.end = std::min(out.end, ch.end);
    }
    return out;
  }
};

// Every velocity limit of segment j (diagnostics recompute this; the hot loop inlines the min).
SegmentLimits limits_of_segment(const Grid& g, const Constraints& c, std::size_t j) {
  SegmentLimits out;
  const auto [h0, h1] = segment_curvature(g, j);
  out.max_velocity = {c.max_velocity * c.max_velocity, c.max_velocity * c.max_velocity};
  out.centripetal = chord<1>(c.max_centripetal_acceleration, h0, h1);
  out.angular = chord<2>(c.max_angular_velocity * c.max_angular_velocity, h0, h1);
  const double half = c.track_width / 2.0;
  out.wheel_speed = chord<2>(c.max_wheel_speed * c.max_wheel_speed, 1.0 + h0 * half, 1.0 + h1 * half);
  const double mid = 0.5 * (g.s(j) + g.s(j + 1));
  for (std::size_t z = 0; z < c.velocity_zones.size(); ++z) {
    const VelocityZone& zone = c.velocity_zones[z];
    if (mid >= zone.start_distance && mid <= zone.end_distance) {
      const double u = zone.max_velocity * zone.max_velocity;
      if (u < out.zone.start) {
        out.zone = {u, u};
        out.zone_index = static_cast<int>(z);
      }
    }
  }
  return out;
}

// ---- Diagnostics -----------------------------------------------------------------------------

std::string rounded(double x) { return format_number(std::round(x * 1e4) / 1e4); }
std::string rounded_down(double x) { return format_number(std::floor(x * 1e4) / 1e4); }

std::string where(const Path& path, double s) {
  std::string out = "at distance " + rounded(s) + " m";
  if (path.knot_s().size() >= 2) {
    out += " in waypoint segment " + std::to_string(path.segment_at_distance(s));
  }
  return out;
}

// The name of the limit that bounds node i, and its bound on u.
std::pair<std::string, double> binding_limit(const SolveInput& in, std::size_t i) {
  const Grid& g = *in.grid;
  const Constraints& c = *in.constraints;
  if (!in.hold.empty() && in.hold[i] == LimitKind::jerk_hold) {
    return {"the speed held for the jerk ramp (max_jerk)", in.node_bound[i]};
  }
  std::string best_name = "max_velocity";
  double best = kInf;
  const auto consider = [&](const std::string& name, double u) {
    if (u < best) {
      best = u;
      best_name = name;
    }
  };
  const auto consider_segment = [&](std::size_t j, bool at_start) {
    const SegmentLimits lim = limits_of_segment(g, c, j);
    const auto pick = [at_start](const Chord& ch) { return at_start ? ch.start : ch.end; };
    consider("max_velocity", pick(lim.max_velocity));
    if (lim.zone_index >= 0) {
      consider("velocity_zones[" + std::to_string(lim.zone_index) + "].max_velocity", pick(lim.zone));
    }
    consider("max_centripetal_acceleration", pick(lim.centripetal));
    consider("max_angular_velocity", pick(lim.angular));
    consider("max_wheel_speed", pick(lim.wheel_speed));
  };
  if (i > 0) consider_segment(i - 1, false);
  if (i + 1 < g.size()) consider_segment(i, true);
  if (in.node_bound[i] < best) return {"the jerk-limited speed limit (max_jerk)", in.node_bound[i]};
  return {"the " + best_name + " limit", best};
}

// ---- The passes (eq. 5-8, 12-13) -------------------------------------------------------------

struct Line {
  double a, b, c;  // a u0 + b u1 <= c on one segment
};

// Share of the speed² reachable from rest that every node keeps reachable (eq. 13b).
constexpr double kContinuation = 0.25;

// Rows per segment: 2 tangential (eq. 6) and 16 for the wheels (eq. 12a).
constexpr std::size_t kMaxRows = 18;
using Rows = std::array<Line, kMaxRows>;

// The rows of segment j: tangential acceleration (eq. 6) and, when enabled, the wheel
// acceleration of both wheels at both ends (eq. 12, 12a). Returns the number of rows.
std::size_t segment_rows(const SolveInput& in, std::size_t j, double accel, double decel, Rows& rows) {
  const Grid& g = *in.grid;
  const double ds = g.s(j + 1) - g.s(j);
  rows[0] = {-1.0, 1.0, 2.0 * accel * ds};
  rows[1] = {1.0, -1.0, 2.0 * decel * ds};
  std::size_t n = 2;
  if (!in.wheel_acceleration_rows) return n;
  const Constraints& c = *in.constraints;
  const double half = c.track_width / 2.0;
  // At each end e the wheel acceleration a c_e ∓ u_e κ'_e w/2 with the node's κ_e and κ'_e is
  // linear in (u0, u1); inside, the curve's leaves the line through the end values by at most
  // (|a| wcurve + u wslope) w/2 (eq. 12b): |a| = |u1 - u0| / (2 ds), taken with both signs, and
  // u <= u0 + u1 (eq. 12a). At u0 = u1 = 0 every row holds.
  const double spread = g.wslope[j] * half;
  const double lift = g.wcurve[j] * half / (2.0 * ds);
  const double limit = c.max_wheel_acceleration;
  // κ and dκ/ds at both ends: the nodes' (the path's interpolation), or on a joint step the
  // curve's at the sample that ends it (eq. 12d).
  std::array<double, 2> k{g.points[j].curvature, g.points[j + 1].curvature};
  std::array<double, 2> dk{g.points[j].dcurvature, g.points[j + 1].dcurvature};
  if (const Grid::JointCurve* r = joint_curve(g, j)) {
    k = {r->curvature, r->curvature};
    dk = {r->dcurvature, r->dcurvature};
  }
  for (const double side : {-1.0, 1.0}) {
    for (std::size_t e = 0; e < 2; ++e) {
      const double ce = 1.0 + side * k[e] * half;
      const double q = side * dk[e] * half;
      const double alpha = -ce / (2.0 * ds) + (e == 0 ? q : 0.0);
      const double beta = ce / (2.0 * ds) + (e == 1 ? q : 0.0);
      for (const double sign : {-1.0, 1.0}) {
        rows[n++] = {alpha + spread + sign * lift, beta + spread - sign * lift, limit};
        rows[n++] = {-alpha + spread + sign * lift, -beta + spread - sign * lift, limit};
      }
    }
  }
  return n;
}

// Largest u0 >= 0 such that some u1 in [low1, h1] satisfies every row (Fourier-Motzkin, eq. 13).
double controllable_max(std::span<const Line> rows, double h1, double low1, double bound) noexcept {
  std::array<std::pair<double, double>, kMaxRows + 1> upper{};
  std::array<std::pair<double, double>, kMaxRows + 1> lower{};
  std::size_t nu = 0;
  std::size_t nl = 0;
  upper[nu++] = {h1, 0.0};
  lower[nl++] = {low1, 0.0};
  double best = bound;
  for (const Line& r : rows) {
    if (r.b > 0.0) {
      upper[nu++] = {r.c / r.b, -r.a / r.b};
    } else if (r.b < 0.0) {
      lower[nl++] = {r.c / r.b, -r.a / r.b};
    } else if (r.a > 0.0) {
      best = std::min(best, r.c / r.a);
    }
  }
  for (std::size_t p = 0; p < nl; ++p) {
    for (std::size_t q = 0; q < nu; ++q) {
      const double coef = lower[p].second - upper[q].second;
      if (coef > 0.0) best = std::min(best, (upper[q].first - lower[p].first) / coef);
    }
  }
  return std::max(best, 0.0);
}

// Largest u1 in [0, h1] reachable from u0 under every row.
double reachable_max(std::span<const Line> rows, double u0, double h1) noexcept {
  double hi = h1;
  double lo = 0.0;
  for (const Line& r : rows) {
    if (r.b > 0.0) {
      hi = std::min(hi, (r.c - r.a * u0) / r.b);
    } else if (r.b < 0.0) {
      lo = std::max(lo, (r.c - r.a * u0) / r.b);
    }
  }
  return std::min(hi >= lo ? hi : lo, h1);  // lo > hi only by rounding
}

}  // namespace

void add_times(const Grid& g, Plan& plan) {
  const std::size_t n = g.size();
  plan.t.resize(n);
  plan.a.resize(n - 1);
  double t = 0.0;
  plan.t[0] = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double ds = g.s(j + 1) - g.s(j);
    const double dt = 2.0 * ds / (plan.v[j] + plan.v[j + 1]);  // eq. 4
    plan.a[j] = (plan.v[j + 1] - plan.v[j]) / dt;
    t += dt;
    plan.t[j + 1] = t;
  }
}

namespace {

// The path's interpolation on one of its segments [s0, s0 + ds] (Path::sample_at_distance):
// position linear, heading and curvature cubic Hermite (eq. 1).
struct PathPiece {
  double s0 = 0.0, ds = 0.0;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  double heading0 = 0.0, turn = 0.0;  // heading at the start and its change over the piece
  double k0 = 0.0, k1 = 0.0, dk0 = 0.0, dk1 = 0.0;
  double second0 = 0.0, second1 = 0.0;  // d²κ/ds² of the cubic at both ends (eq. 11)

  PathPiece(double s_0, double s_1, double x_0, double y_0, double x_1, double y_1, double h0, double h1,
            double c0, double c1, double d0, double d1) noexcept
      : s0(s_0), ds(s_1 - s_0), x0(x_0), y0(y_0), x1(x_1), y1(y_1), heading0(h0),
        turn(angle_difference(h1, h0)), k0(c0), k1(c1), dk0(d0), dk1(d1) {
    const double inv = 1.0 / (ds * ds);
    second0 = (-6.0 * (k0 - k1) - ds * (4.0 * dk0 + 2.0 * dk1)) * inv;
    second1 = (6.0 * (k0 - k1) + ds * (2.0 * dk0 + 4.0 * dk1)) * inv;
  }
  // The curvature (slopes dκ/ds) and the heading (slopes κ) as Path::sample_at_distance has them.
  Trajectory::GridPoint at(double f) const noexcept {
    const HermiteBasis basis(ds, f);
    const CubicAt k = basis(k0, dk0, k1, dk1);
    const CubicAt h = basis(0.0, k0, turn, k1);
    return {s0 + ds * f, x0 + (x1 - x0) * f, y0 + (y1 - y0) * f, wrap_angle(heading0 + h.value),
            k.value, h.slope, k.slope};
  }
  // A zero of the curvature between fractions lo and hi, where it changes sign (from the sign of
  // k_lo at lo): Newton's method on the cubic's power form, kept inside the bracket by bisection,
  // to the last bit of f (the node placed there takes the path's own interpolation, and what its
  // curvature is moved by to make it 0 counts in the margins, eq. 11).
  double curvature_zero(double lo, double hi, double k_lo) const noexcept {
    const double c1 = ds * dk0;
    const double c2 = 3.0 * (k1 - k0) - ds * (2.0 * dk0 + dk1);
    const double c3 = 2.0 * (k0 - k1) + ds * (dk0 + dk1);
    double f = 0.5 * (lo + hi);
    for (int it = 0; it < 128; ++it) {
      const double value = k0 + f * (c1 + f * (c2 + f * c3));
      if (value == 0.0) break;
      (value * k_lo > 0.0 ? lo : hi) = f;
      double next = f - value / (c1 + f * (2.0 * c2 + 3.0 * f * c3));
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next == f || !(next > lo && next < hi)) break;  // converged, or the bracket is two neighbours
      f = next;
    }
    return f;
  }
  // d²κ/ds² of the cubic, linear in f.
  double second(double f) const noexcept { return second0 + (second1 - second0) * f; }
};

// The path's arrays, read once.
struct PathArrays {
  std::span<const double> s, x, y, heading, curvature, dcurvature;
  double tolerance = 0.0;  // the builder's curvature goal (Path::curvature_tolerance)
  explicit PathArrays(const Path& p) noexcept
      : s(p.s()), x(p.x()), y(p.y()), heading(p.heading()), curvature(p.curvature()), dcurvature(p.dcurvature()),
        tolerance(p.curvature_tolerance()) {}
  PathPiece piece(std::size_t i) const noexcept {
    return {s[i], s[i + 1], x[i], y[i], x[i + 1], y[i + 1], heading[i], heading[i + 1],
            curvature[i], curvature[i + 1], dcurvature[i], dcurvature[i + 1]};
  }
};

// How far |κ| of the path's cubic may rise above the chord of its node values ka, kb over a grid
// segment of length d, where d²κ/ds² runs linearly from k2a to k2b (eq. 11): the cubic minus the
// chord is -∫ G κ'' with a Green's function G >= 0 of integral <= d²/8, so only the part of κ''
// that bends |κ| down (concave) lifts |κ| above the chord, unless the curve can cross zero.
inline double curvature_margin(double ka, double kb, double k2a, double k2b, double d) noexcept {
  const double bound = d * d / 8.0;
  const double concave = std::max({0.0, -k2a, -k2b}) * bound;  // lifts κ above the chord
  const double convex = std::max({0.0, k2a, k2b}) * bound;     // drops κ below it
  if (ka >= 0.0 && kb >= 0.0) return std::min(ka, kb) >= convex ? concave : std::max(concave, convex);
  if (ka <= 0.0 && kb <= 0.0) return -std::max(ka, kb) >= concave ? convex : std::max(concave, convex);
  return std::max(concave, convex);
}

// A bound on |d²κ/ds²| of the curve on joint step i (eq. 12d): the step is the start of the next
// waypoint segment, whose curve the next path step's cubic follows within the builder's bump
// (its second derivative at most 16 times its height over the step's length squared), extended
// back over the joint step by the cubic's third derivative. Negative where the joint step is its
// whole waypoint segment (no next step of the same curve): its rows then keep eq. 12b's margins.
double joint_curve_bend(const PathArrays& arrays, std::span<const double> knots, std::size_t knot, std::size_t i) noexcept {
  if (i + 2 >= arrays.s.size() || (knot + 1 < knots.size() && knots[knot + 1] < arrays.s[i + 2] - kSnap)) return -1.0;
  const PathPiece here = arrays.piece(i);
  const PathPiece next = arrays.piece(i + 1);
  const double model = kBuilderReserve * arrays.tolerance * (1.0 + std::max(std::abs(next.k0), std::abs(next.k1)));
  const double third = std::abs(next.second1 - next.second0) / next.ds;
  return std::max(std::abs(next.second0), std::abs(next.second1)) + third * here.ds + 16.0 * model / (next.ds * next.ds);
}

// What the cubic of path segment p says of its curvature over the segment, for the grid's steps
// (eq. 14a, 14c) and the undivided-segment rule (eq. 14d).
struct CurvatureBounds {
  double k2;     // |d²κ/ds²| at most (it is linear over the segment), 1/m³
  double sag;    // how far |κ| can leave the larger or smaller end value, d² k2 / 8, 1/m
  double k_hi;   // |κ| at most, 1/m
  double k_lo;   // the smaller end's |κ| less the sag, at least 0 (the sign is not looked at), 1/m
  double slope;  // |dκ/ds| at most, 1/m²
  explicit CurvatureBounds(const PathPiece& p) noexcept
      : k2(std::max(std::abs(p.second0), std::abs(p.second1))),
        sag(p.ds * p.ds * k2 / 8.0),
        k_hi(std::max(std::abs(p.k0), std::abs(p.k1)) + sag),
        k_lo(std::max(std::min(std::abs(p.k0), std::abs(p.k1)) - sag, 0.0)),
        slope(std::max(std::abs(p.dk0), std::abs(p.dk1)) + p.ds * k2 / 2.0) {}
};

// The step for a limit C / h^power with h = base + scale |κ| on path segment p, binding where |κ|
// exceeds `binds` (b: p's curvature bounds): the step keeps its chord and margin losses below
// kGridLoss (eq. 14a). The square roots are taken only when the segment must be divided.
template <int power>
inline void limit_step(const PathPiece& p, const CurvatureBounds& b, double binds, double base, double scale,
                       double& step) noexcept {
  if (!(b.k_hi > binds)) return;
  const double h = base + scale * std::max(b.k_lo, binds);
  // Mid-point tangent (eq. 10a): loss p(p+1)/2 r² at the ends, r = |Δh| / 2h, so the step is
  // 2 sqrt(loss / (p(p+1)/2)) h / (scale |dκ/ds|).
  const double chord_sq = 8.0 * kGridLoss / (power * (power + 1)) * h * h;
  const double along = scale * b.slope;
  // Compared at most at the segment's length: a step the segment fits in needs no square root.
  const double fits = std::min(step, p.ds);
  if (along * along * fits * fits > chord_sq) step = std::sqrt(chord_sq) / along;
  // Margin: p d² |κ''| scale / 8 <= loss h, with only the bend that lifts |κ| (eq. 11).
  const double bend = p.k0 >= 0.0 && p.k1 >= 0.0   ? std::max({0.0, -p.second0, -p.second1})
                      : p.k0 <= 0.0 && p.k1 <= 0.0 ? std::max({0.0, p.second0, p.second1})
                                                   : b.k2;
  const double margin_sq = 8.0 * kGridLoss * h / (power * scale * bend);
  const double fits_too = std::min(step, p.ds);
  if (bend > 0.0 && fits_too * fits_too > margin_sq) step = std::sqrt(margin_sq);
}

// The step on a path segment that keeps the chord and margin losses of every limit that can bind
// there below kGridLoss (eq. 14a).
double grid_step(const PathPiece& p, const Constraints& c, double max_spacing, bool wheel_refinement,
                 WheelGrid wheel) noexcept {
  const CurvatureBounds b(p);
  const double u_max = c.max_velocity * c.max_velocity;
  double step = max_spacing;
  if (wheel_refinement && std::isfinite(c.max_wheel_acceleration) && c.track_width > 0.0) {
    // The wheel rows (eq. 12) give one acceleration to both ends of a segment; they can bind where
    // the wheel acceleration at full acceleration and speed exceeds the limit. There a row
    // a (1 ∓ κ w/2) ∓ u κ' w/2 changes over a step d at constant a by d (a |κ'| + 2a |κ'| + u |κ''|) w/2
    // (u' = 2a): the factors 1 ∓ κ w/2 and the u κ' term's growth of u, 3 d |κ'| w/2 together, are
    // kept below wheel.loss of 1 + |κ| w/2, and its κ' change d |κ''| below wheel.loss of κ' (eq. 14c).
    const double half = c.track_width / 2.0;
    const double reach = std::max(c.max_acceleration, c.deceleration()) * (1.0 + b.k_hi * half) + u_max * b.slope * half;
    if (reach > c.max_wheel_acceleration) {
      const double change = wheel.growth * b.slope * half;
      if (change * step > wheel.loss * (1.0 + b.k_lo * half)) step = wheel.loss * (1.0 + b.k_lo * half) / change;
      const double floor = c.max_wheel_acceleration / (u_max * half);  // |κ'| below which u κ' w/2 cannot bind
      const double scale = std::max(floor, std::min(std::abs(p.dk0), std::abs(p.dk1)));
      if (b.k2 * step > wheel.loss * scale) step = wheel.loss * scale / b.k2;
    }
  }
  if (std::isfinite(c.max_centripetal_acceleration)) {
    limit_step<1>(p, b, c.max_centripetal_acceleration / u_max, 0.0, 1.0, step);
  }
  if (std::isfinite(c.max_angular_velocity)) limit_step<2>(p, b, c.max_angular_velocity / c.max_velocity, 0.0, 1.0, step);
  if (std::isfinite(c.max_wheel_speed) && c.track_width > 0.0) {
    const double half = c.track_width / 2.0;
    limit_step<2>(p, b, (c.max_wheel_speed / c.max_velocity - 1.0) / half, 1.0, half, step);
  }
  return step;
}

// A lower bound on every chord bound (eq. 10, 10a) that any division of the non-joint path
// segment p can give (eq. 14d). On a grid segment h is at most H: |κ|'s bound on the path segment
// plus the largest margin of eq. 11 there (the cubic's bend over the whole segment, the builder's
// term) and what a zero node is moved by (rounding: 1e-12 of the curvature's scale is far above
// it). The tangent at the end with the larger h (eq. 10) is at least C / H^p at both ends; the
// tangent at the middle (eq. 10a) misses C / h_max^p at the larger-h end by the factor
// (1 - r)(1 + r) for p = 1 and (1 - 2r)(1 + r)² for p = 2, with r = |Δh| / 2 h_mid at most
// scale |dκ/ds| Δs / 2 h_lo and at most kMidTangent / p; both factors fall with r.
double lowest_chord(const PathPiece& p, const Constraints& c, double model) noexcept {
  const CurvatureBounds b(p);
  const double k_lo = p.k0 * p.k1 > 0.0 ? b.k_lo : 0.0;  // |κ| at least (0 where the curvature can change sign)
  const double h = b.k_hi + b.sag + model * (1.0 + b.k_hi) + 1e-12 * (1.0 + b.k_hi + p.ds * b.slope);
  const double change = b.slope * p.ds / 2.0;  // |Δh| / 2 at most, per unit of scale
  double lowest = kInf;
  if (std::isfinite(c.max_centripetal_acceleration)) {
    const double r = change < kMidTangent * k_lo ? change / k_lo : kMidTangent;
    lowest = std::min(lowest, c.max_centripetal_acceleration / h * ((1.0 - r) * (1.0 + r)));
  }
  if (std::isfinite(c.max_angular_velocity)) {
    const double r = change < kMidTangent / 2.0 * k_lo ? change / k_lo : kMidTangent / 2.0;
    lowest = std::min(lowest, c.max_angular_velocity * c.max_angular_velocity / (h * h) * ((1.0 - 2.0 * r) * (1.0 + r) * (1.0 + r)));
  }
  if (std::isfinite(c.max_wheel_speed)) {
    const double half = c.track_width / 2.0;
    const double wheel = 1.0 + h * half;
    const double r = std::min(half * change / (1.0 + half * k_lo), kMidTangent / 2.0);
    lowest = std::min(lowest, c.max_wheel_speed * c.max_wheel_speed / (wheel * wheel) * ((1.0 - 2.0 * r) * (1.0 + r) * (1.0 + r)));
  }
  return lowest;
}

// What a grid segment's wheel rows need besides its nodes (eq. 11b, 12b, 12d).
struct WheelTerms {
  double d;           // the grid segment's length, m
  double bend;        // |d²κ/ds²| of the cubic on it at most, 1/m³
  double moved;       // what its nodes' curvatures were moved by to make them 0, 1/m
  double builder;     // the builder's curvature reserve (eq. 11), 1/m
  double jump;        // a joint step's curvature jump, else 0, 1/m
  double third;       // |d³κ/ds³| of the path step's cubic, 1/m⁴
  double joint_bend;  // K of eq. 12d on a joint step with a next step, else negative
};

void add_wheel_margins(Grid& g, const PathPiece& piece, const WheelTerms& w) {
  const double d = w.d;
  // Both sides (eq. 11b): the cubic's bend either way, the moved zero, the builder's curve.
  g.wmargin.push_back(d * d / 8.0 * w.bend + w.moved + w.builder + w.jump);
  // The slope: the cubic's, the moved zero spread over the segment, and the builder's curve,
  // whose slope error on a path step of length piece.ds is at most kSlopeFactor model / ds.
  g.dmargin.push_back(d * w.bend + w.moved / d + kSlopeFactor * w.builder / piece.ds);
  // The wheel rows take κ and dκ/ds at the nodes (eq. 12b): the cubic's wheel acceleration
  // f = a (1 ∓ κ w/2) ∓ u κ' w/2 has f'' = ∓ (5 a κ'' + u κ''') w/2 (u' = 2a), so it leaves
  // the line through its end values by at most d²/8 of that; the builder's curve, a moved
  // zero and a joint step's jump add their curvature and slope errors. On a joint step the
  // rows take the curve's κ_1, κ'_1 at the step's end instead (eq. 12d): what the curve
  // leaves them by, Taylor's bound with K = joint_bend.
  if (w.joint_bend >= 0.0) {
    g.wcurve.push_back(std::abs(piece.dk1) * piece.ds + w.joint_bend * piece.ds * piece.ds / 2.0 + w.moved + w.builder);
    g.wslope.push_back(w.joint_bend * piece.ds);
    return;
  }
  g.wcurve.push_back(0.625 * d * d * w.bend + w.moved + w.builder + w.jump);
  g.wslope.push_back(d * d / 8.0 * w.third + kSlopeFactor * w.builder / piece.ds);
}

}  // namespace

std::vector<double> segment_peaks(const Path& path, const Constraints& c) {
  const std::span<const double> s = path.s();
  const std::span<const double> kappa = path.curvature();
  const std::size_t n = s.size();
  const double u_max = c.max_velocity * c.max_velocity;
  const double lateral = c.max_centripetal_acceleration;
  const double omega2 = c.max_angular_velocity * c.max_angular_velocity;
  const double wheel2 = c.max_wheel_speed * c.max_wheel_speed;
  const double half = c.track_width / 2.0;
  const double accel = c.max_acceleration;
  const double decel = c.deceleration();
  // Backward (eq. 7) under the limits of eq. 2 at each sample (zones left out: a relaxation only
  // raises the bound), then forward (eq. 8).
  std::vector<double> u(n);
  u[n - 1] = c.end_velocity * c.end_velocity;
  for (std::size_t i = n - 1; i-- > 0;) {
    const double k = std::abs(kappa[i]);
    const double wheel = 1.0 + k * half;
    double limit = std::min(u_max, u[i + 1] + 2.0 * decel * (s[i + 1] - s[i]));
    if (lateral < kInf) limit = std::min(limit, lateral / k);
    if (omega2 < kInf) limit = std::min(limit, omega2 / (k * k));
    if (wheel2 < kInf) limit = std::min(limit, wheel2 / (wheel * wheel));
    u[i] = limit;
  }
  const double tol = 1.0 + kFeasibilityTolerance;
  const double u_start = c.start_velocity * c.start_velocity;
  if (!(u_start <= u[0] * tol)) return {};
  u[0] = u_start;
  for (std::size_t i = 0; i + 1 < n; ++i) u[i + 1] = std::min(u[i + 1], u[i] + 2.0 * accel * (s[i + 1] - s[i]));
  if (!(u[n - 1] * tol >= c.end_velocity * c.end_velocity)) return {};
  // The peak of min(u_i + 2 a x, u_{i+1} + 2 d (Δs - x)) over the segment, in place.
  const double share = 1.0 / (accel + decel);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    u[i] = std::min(u_max, (decel * u[i] + accel * u[i + 1] + 2.0 * accel * decel * (s[i + 1] - s[i])) * share);
  }
  u.pop_back();
  return u;
}

void sort_unique_splits(std::vector<double>& splits) {
  std::sort(splits.begin(), splits.end());
  // Zones often share a boundary: two nodes at one arc length would make a zero-length segment.
  const auto last = std::unique(splits.begin(), splits.end(), [](double a, double b) { return b - a <= kSnap; });
  splits.erase(last, splits.end());
}

std::vector<double> zone_splits(const Constraints& c, double length) {
  std::vector<double> splits;
  for (const VelocityZone& zone : c.velocity_zones) {
    // A zone at or above max_velocity never binds: no nodes for it, so that it changes nothing.
    if (!(zone.max_velocity < c.max_velocity)) continue;
    for (const double s : {zone.start_distance, zone.end_distance}) {
      if (s > 0.0 && s < length) splits.push_back(s);
    }
  }
  sort_unique_splits(splits);
  return splits;
}

Grid build_grid(const Path& path, std::span<const double> splits, const Constraints& c, double max_spacing,
                WheelGrid wheel, std::span<const double> peaks) {
  const PathArrays arrays(path);
  const auto ps = arrays.s;
  const double model = kBuilderReserve * path.curvature_tolerance();  // eq. 11: the builder's curve
  const std::span<const double> knots = path.knot_s();
  std::size_t next_knot = 1;
  const std::size_t n = path.size();
  // How many pieces each path segment gets, first, so the grid's storage is reserved once (it can
  // be large); and its cubic's d²κ/ds² at both ends, which the nodes' margins read (eq. 11).
  std::vector<std::size_t> counts(n - 1);
  std::vector<std::array<double, 2>> seconds(n - 1);
  // A joint step (a short step from an interior waypoint, where the builder confines a kink or a
  // curvature jump): the curve there is the next segment's, whose curvature the cubic from the
  // previous segment's end does not follow, so both curvatures count on it (eq. 11c).
  std::vector<unsigned char> joints(n - 1, 0);
  std::size_t total = splits.size() + 16;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const PathPiece piece = arrays.piece(i);
    seconds[i] = {piece.second0, piece.second1};
    while (next_knot + 1 < knots.size() && knots[next_knot] < ps[i] - kSnap) ++next_knot;
    joints[i] = next_knot + 1 < knots.size() && std::abs(knots[next_knot] - ps[i]) <= kSnap &&
                piece.ds <= kJointStepMax;
    const double ds = ps[i + 1] - ps[i];
    // (A path of one segment gets at least two pieces: a rest-to-rest move needs a node between.)
    counts[i] = n == 2 ? 2 : 1;
    // (No wheel refinement on a joint step: the robot stops or crawls there, eq. 12b.)
    const double step = grid_step(piece, c, max_spacing, joints[i] == 0, wheel);
    // No division where no motion can come near a curvature limit (eq. 14d): there no node of
    // a division could bind, and the plan is the same without them. (With a reserve of
    // 2 kChordGap: the nodes of such a segment are then never within kChordGap of its chord, so
    // that inside it the exact optimum of eq. 13a is placed as on the division.)
    if (step < ds && !(!peaks.empty() && joints[i] == 0 &&
                       lowest_chord(piece, c, model) >= peaks[i] * (1.0 + 2.0 * kChordGap))) {
      counts[i] = static_cast<std::size_t>(
          std::clamp(std::ceil(ds / step * (1.0 - 1e-12)), 1.0, static_cast<double>(kMaxPiecesPerSegment)));
    }
    total += counts[i] + 1;  // and room for a zero of the curvature
  }
  if (total > kMaxGridNodes) {
    // A curvature that swings wildly everywhere: coarser than kGridLoss asks (the margins keep
    // every limit; only optimality suffers), so that memory stays bounded.
    const double scale = static_cast<double>(kMaxGridNodes) / static_cast<double>(total);
    total = splits.size() + 16;
    for (std::size_t& count : counts) {
      count = std::max<std::size_t>(1, static_cast<std::size_t>(static_cast<double>(count) * scale));
      total += count + 1;
    }
  }
  // The wheel rows' margins (eq. 11b, 12b) are read only with a wheel acceleration limit
  // (segment_rows) or a jerk limit (jerk_limited.cpp); otherwise they stay empty.
  const bool wheel_margins = std::isfinite(c.max_wheel_acceleration) || std::isfinite(c.max_jerk);
  Grid g;
  g.points.reserve(total);
  g.margin.reserve(total);
  g.joint.reserve(total);
  if (wheel_margins) {
    g.wmargin.reserve(total);
    g.dmargin.reserve(total);
    g.wcurve.reserve(total);
    g.wslope.reserve(total);
  }
  std::size_t k = 0;
  std::size_t knot = 1;  // as next_knot above: the first waypoint at or after the segment's start
  g.points.push_back({ps[0], arrays.x[0], arrays.y[0], arrays.heading[0], arrays.curvature[0], arrays.curvature[0],
                      arrays.dcurvature[0]});
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const bool joint = joints[i] != 0;
    const double s0 = ps[i];
    const double s1 = ps[i + 1];
    const std::size_t pieces = counts[i];
    while (k < splits.size() && splits[k] <= s0 + kSnap) ++k;
    // Most path segments are one grid segment: no split inside, no zero of the curvature between
    // its samples, not a joint step. The node is the sample, the margins as put() below has them.
    const double k0 = arrays.curvature[i];
    const double k1 = arrays.curvature[i + 1];
    if (pieces == 1 && !joint && !(k0 * k1 < 0.0) && !(k < splits.size() && splits[k] < s1 - kSnap)) {
      if (k < splits.size() && std::abs(splits[k] - (s0 + (s1 - s0))) <= kSnap) ++k;
      const double ds = s1 - s0;
      const auto [second0, second1] = seconds[i];
      const double builder = model * (1.0 + std::max(std::abs(k0), std::abs(k1)));
      g.margin.push_back(curvature_margin(k0, k1, second0, second1, ds) + builder);
      g.joint.push_back(0);
      if (wheel_margins) {
        const double third = std::abs(second1 - second0) / ds;
        add_wheel_margins(g, arrays.piece(i), {ds, std::max(std::abs(second0), std::abs(second1)), 0.0, builder, 0.0, third, -1.0});
      }
      g.points.push_back({s1, arrays.x[i + 1], arrays.y[i + 1], arrays.heading[i + 1], k1, k1, arrays.dcurvature[i + 1]});
      continue;
    }
    const PathPiece piece = arrays.piece(i);
    const double jump = joint ? std::abs(piece.k1 - piece.k0) : 0.0;
    // Where the builder's curve itself jumps in curvature (beyond its curvature goal), its wheel
    // speeds step at the joint: with a wheel acceleration limit the robot stops there (eq. 12c).
    if (jump > model * (1.0 + std::max(std::abs(piece.k0), std::abs(piece.k1)))) g.stops.push_back(g.size() - 1);
    const double third = wheel_margins ? std::abs(piece.second1 - piece.second0) / piece.ds : 0.0;  // |d³κ/ds³| of the cubic
    // On a joint step the wheel rows take the curve's κ and dκ/ds at the sample that ends the
    // step; the curve leaves them by at most |dκ/ds| Δs + K Δs²/2 and K Δs over the step (eq. 12d).
    while (knot + 1 < knots.size() && knots[knot] < s0 - kSnap) ++knot;
    const double joint_bend = joint ? joint_curve_bend(arrays, knots, knot, i) : -1.0;
    const std::size_t first_segment = g.size() - 1;
    double f_prev = 0.0;
    double k2_prev = piece.second0;
    double forced_prev = 0.0;  // |κ| the previous node's curvature was moved by to make it 0
    // Appends the node at fraction f and the margins of the grid segment that it ends (eq. 11);
    // a node whose curvature was set to 0 adds how far it moved to both of its segments.
    const auto put = [&](double f, const Trajectory::GridPoint& p, double forced) {
      const double k2 = f == 1.0 ? piece.second1 : piece.second(f);
      const Trajectory::GridPoint& before = g.points.back();
      const double d = p.s - before.s;
      const double ka = before.curvature;
      const double kb = p.curvature;
      const double moved = forced + forced_prev;
      const double builder = model * (1.0 + std::max(std::abs(ka), std::abs(kb)));
      g.margin.push_back(curvature_margin(ka, kb, k2_prev, k2, d) + moved + builder);
      g.joint.push_back(joint ? 1 : 0);
      if (wheel_margins) {
        add_wheel_margins(g, piece, {d, std::max(std::abs(k2_prev), std::abs(k2)), moved, builder, jump, third, joint_bend});
      }
      g.points.push_back(p);
      f_prev = f;
      k2_prev = k2;
      forced_prev = forced;
    };
    // Where the curvature changes sign |κ| is not linear: a node at its zero keeps each side
    // one-signed (eq. 14), with κ = 0 exactly.
    const auto node = [&](double f) {
      const Trajectory::GridPoint next = f == 1.0 ? Trajectory::GridPoint{s1, piece.x1, piece.y1, arrays.heading[i + 1],
                                                                          piece.k1, piece.k1, piece.dk1}
                                                  : piece.at(f);
      const double k_prev = g.points.back().curvature;
      if (k_prev * next.curvature < 0.0) {
        const double zero = piece.curvature_zero(f_prev, f, k_prev);
        if ((zero - f_prev) * piece.ds > kSnap && (f - zero) * piece.ds > kSnap) {
          Trajectory::GridPoint p = piece.at(zero);
          const double forced = std::abs(p.curvature);
          p.curvature = 0.0;
          put(zero, p, forced);
        }
      }
      put(f, next, 0.0);
    };
    // Evenly spaced nodes merged with the split points inside (s0, s1).
    std::size_t q = 1;
    while (q <= pieces || (k < splits.size() && splits[k] < s1 - kSnap)) {
      const double even = static_cast<double>(q) / static_cast<double>(pieces);
      const bool split_next = k < splits.size() && splits[k] < s1 - kSnap &&
                              (q > pieces || splits[k] < s0 + (s1 - s0) * even - kSnap);
      double f = 1.0;
      if (split_next) {
        f = (splits[k++] - s0) / (s1 - s0);
      } else {
        if (k < splits.size() && std::abs(splits[k] - (s0 + (s1 - s0) * even)) <= kSnap) ++k;
        if (q < pieces) f = even;
        ++q;
      }
      node(f);
    }
    if (joint_bend >= 0.0) {
      const double reach = std::abs(piece.k1) + std::abs(piece.dk1) * piece.ds + joint_bend * piece.ds * piece.ds / 2.0 +
                           model * (1.0 + std::abs(piece.k1));
      g.joint_curves.push_back({first_segment, g.size() - 1, piece.k1, piece.dk1, reach});
    }
  }
  return g;
}

SegmentBounds segment_bounds(const Grid& g, const Constraints& c) {
  const std::size_t segments = g.size() - 1;
  SegmentBounds out;
  out.start.resize(segments);
  out.end.resize(segments);
  const double u_max = c.max_velocity * c.max_velocity;
  const double lateral = c.max_centripetal_acceleration;
  const double omega2 = c.max_angular_velocity * c.max_angular_velocity;
  const double wheel2 = c.max_wheel_speed * c.max_wheel_speed;
  const double half = c.track_width / 2.0;
  // The same chords as limits_of_segment(), without its zones and names (eq. 10, 10a); a limit
  // left infinite gives an infinite chord, so it is skipped.
  const bool with_lateral = lateral < kInf;
  const bool with_omega = omega2 < kInf;
  const bool with_wheel = wheel2 < kInf;
  for (std::size_t j = 0; j < segments; ++j) {
    const auto [h0, h1] = segment_curvature(g, j);  // eq. 11, 11c
    Chord bound{u_max, u_max};
    const auto take = [&bound](const Chord& limit) {
      bound.start = std::min(bound.start, limit.start);
      bound.end = std::min(bound.end, limit.end);
    };
    if (with_lateral) take(chord<1>(lateral, h0, h1));
    if (with_omega) take(chord<2>(omega2, h0, h1));
    if (with_wheel) take(chord<2>(wheel2, 1.0 + h0 * half, 1.0 + h1 * half));
    out.start[j] = bound.start;
    out.end[j] = bound.end;
  }
  // Velocity zones: constant bounds on the segments whose midpoint lies in the zone.
  for (const VelocityZone& zone : c.velocity_zones) {
    const double u = zone.max_velocity * zone.max_velocity;
    const auto first = std::lower_bound(
        g.points.begin(), g.points.end(), zone.start_distance,
        [](const Trajectory::GridPoint& p, double s) { return p.s < s; });
    auto j = static_cast<std::size_t>(std::max<std::ptrdiff_t>(first - g.points.begin() - 1, 0));
    for (; j < segments; ++j) {
      const double mid = 0.5 * (g.s(j) + g.s(j + 1));
      if (mid > zone.end_distance) break;
      if (mid >= zone.start_distance) {
        out.start[j] = std::min(out.start[j], u);
        out.end[j] = std::min(out.end[j], u);
      }
    }
  }
  return out;
}

Plan solve(const SolveInput& in) {
  const Grid& g = *in.grid;
  const Constraints& c = *in.constraints;
  const Path& path = *in.path;
  const std::size_t n = g.size();
  const std::size_t last = n - 1;
  const std::vector<double>& bound = in.node_bound;
  const double accel0 = c.max_acceleration;
  const double decel0 = c.deceleration();
  const bool per_segment = !in.accel.empty();
  const auto accel = [&](std::size_t j) { return per_segment ? in.accel[j] : accel0; };
  const auto decel = [&](std::size_t j) { return per_segment ? in.decel[j] : decel0; };
  // The passes without wheel rows take rate(j) for segment j: one instance with the constant
  // limits, so that the common case reads no per-segment arrays, one with the segments' own.
  const auto constant_accel = [accel0](std::size_t) { return accel0; };
  const auto constant_decel = [decel0](std::size_t) { return decel0; };
  const double v0 = c.start_velocity;
  const double v1 = c.end_velocity;
  const double u_start = v0 * v0;
  const double u_end = v1 * v1;
  const double tol = 1.0 + kFeasibilityTolerance;

  if (u_start > bound[0] * tol) {
    const auto [name, u] = binding_limit(in, 0);
    throw_invalid("start_velocity",
                  "<= " + rounded_down(std::sqrt(u)) + " m/s, " + name + " " + where(path, 0.0),
                  v0);
  }
  if (u_end > bound[last] * tol) {
    const auto [name, u] = binding_limit(in, last);
    throw_invalid("end_velocity",
                  "<= " + rounded_down(std::sqrt(u)) + " m/s, " + name + " " + where(path, g.s(last)),
                  v1);
  }

  // Backward pass: h[i] is the largest u at node i from which the end is still reachable (eq. 7).
  std::vector<double> h(n);
  h[last] = std::min(bound[last], u_end);
  Rows rows{};
  const auto backward = [&](const auto& rate) {
    for (std::size_t j = last; j-- > 0;) h[j] = std::min(bound[j], h[j + 1] + 2.0 * rate(j) * (g.s(j + 1) - g.s(j)));
  };
  if (!in.wheel_acceleration_rows) {
    if (per_segment) {
      backward(decel);
    } else {
      backward(constant_decel);
    }
  } else {
    std::size_t stop = g.stops.size();  // the stops (sorted) at or after node j + 1
    for (std::size_t j = last; j-- > 0;) {
      while (stop > 0 && g.stops[stop - 1] > j) --stop;
      if (stop > 0 && g.stops[stop - 1] == j && j > 0) {
        h[j] = 0.0;  // a curvature jump of the curve: at rest (eq. 12c)
        continue;
      }
      const std::size_t m = segment_rows(in, j, accel(j), decel(j), rows);
      const std::span<const Line> segment(rows.data(), m);
      // With wheel rows a larger u0 can leave a smaller u1 (rows with both coefficients > 0), so
      // the greedy forward pass could reach a node at u = 0 and stall there: keep every node
      // controllable into at least kContinuation of what is reachable from rest (eq. 13b).
      const double from_rest = reachable_max(segment, 0.0, h[j + 1]);
      h[j] = controllable_max(segment, h[j + 1], kContinuation * from_rest, bound[j]);
    }
  }

  // Diagnostics for a start that cannot slow down in time: follow the chain of binding nodes.
  const auto explain_backward = [&](std::size_t from) {
    std::size_t origin = from;
    bool wheel = false;
    while (origin < last && h[origin] < bound[origin]) {
      // With the wheel rows a node can be bounded by the wheel acceleration of its own segment.
      // (Braking at the wheel limit alone, |a| (1 + |κ| w/2) <= max_wheel_acceleration, is not it.)
      double braking_rate = decel(origin);
      if (in.wheel_acceleration_rows) {
        const double k = std::max(std::abs(g.curvature(origin)), std::abs(g.curvature(origin + 1)));
        braking_rate = std::min(braking_rate, c.max_wheel_acceleration / (1.0 + k * c.track_width / 2.0));
      }
      const double braking = h[origin + 1] + 2.0 * braking_rate * (g.s(origin + 1) - g.s(origin));
      if (in.wheel_acceleration_rows && h[origin] < braking * (1.0 - 1e-9)) {
        wheel = true;
        break;
      }
      ++origin;
    }
    // Otherwise h[origin] == bound[origin]: that node's limit propagates back to `from`.
    const auto [name, u] = binding_limit(in, origin);
    std::string rule = "<= " + rounded_down(std::sqrt(h[from])) + " m/s to slow down in time for ";
    if (wheel) {
      rule += "the max_wheel_acceleration limit " + where(path, g.s(origin));
    } else if (origin == last && h[last] < bound[last]) {
      rule += "end_velocity " + rounded(v1) + " m/s at the end of the path (" + rounded(g.s(last)) + " m)";
    } else {
      rule += name + " " + where(path, g.s(origin));
    }
    rule += " with max_deceleration " + rounded(decel0) + " m/s²";
    if (in.wheel_acceleration_rows) rule += " and max_wheel_acceleration " + rounded(c.max_wheel_acceleration) + " m/s²";
    return rule;
  };
  if (u_start > h[0] * tol) throw_invalid("start_velocity", explain_backward(0), v0);
  if (!in.hold.empty()) {
    for (std::size_t i = 0; i < n && in.hold[i] == LimitKind::jerk_hold && g.s(i) < 0.5 * g.s(last); ++i) {
      if (u_start > h[i] * tol) {
        throw_invalid("start_velocity",
                      explain_backward(i) + " (with max_jerk it is held for the first " +
                          rounded(g.s(i)) + " m)",
                      v0);
      }
    }
  }

  // Forward pass: the greedy largest reachable u at every node (eq. 8).
  std::vector<double> u(n);
  u[0] = u_start;
  const auto forward = [&](const auto& rate) {
    for (std::size_t j = 0; j < last; ++j) u[j + 1] = std::min(h[j + 1], u[j] + 2.0 * rate(j) * (g.s(j + 1) - g.s(j)));
  };
  if (!in.wheel_acceleration_rows) {
    if (per_segment) {
      forward(accel);
    } else {
      forward(constant_accel);
    }
  } else {
    for (std::size_t j = 0; j < last; ++j) {
      const std::size_t m = segment_rows(in, j, accel(j), decel(j), rows);
      u[j + 1] = reachable_max(std::span<const Line>(rows.data(), m), u[j], h[j + 1]);
    }
  }

  const auto explain_forward = [&](std::size_t to) {
    std::size_t origin = to;
    while (origin > 0 && u[origin] < h[origin]) --origin;
    std::string rule = "<= " + rounded_down(std::sqrt(u[to])) + " m/s, the fastest reachable " +
                       (to == last ? std::string("at the end of the path (") + rounded(g.s(last)) + " m)"
                                   : "at " + rounded(g.s(to)) + " m") +
                       " accelerating at max_acceleration " + rounded(accel0) + " m/s²";
    if (in.wheel_acceleration_rows) rule += " and max_wheel_acceleration " + rounded(c.max_wheel_acceleration) + " m/s²";
    if (origin == 0) {
      rule += " from start_velocity " + rounded(v0) + " m/s";
    } else {
      const auto [name, ub] = binding_limit(in, origin);
      rule += " after " + name + " " + where(path, g.s(origin));
    }
    return rule;
  };
  if (u[last] * tol < u_end) throw_invalid("end_velocity", explain_forward(last), v1);
  if (!in.hold.empty()) {
    for (std::size_t i = last; i > 0 && in.hold[i] == LimitKind::jerk_hold && g.s(i) > 0.5 * g.s(last); --i) {
      if (u[i] * tol < u_end) {
        throw_invalid("end_velocity",
                      explain_forward(i) + " (with max_jerk it is held for the last " +
                          rounded(g.s(last) - g.s(i)) + " m)",
                      v1);
      }
    }
  }
  u[last] = u_end;

  // Speeds; times and accelerations follow from v² linear in s on each segment (eq. 4).
  Plan plan;
  plan.v = std::move(u);
  for (double& value : plan.v) value = std::sqrt(value);
  plan.v[0] = v0;
  plan.v[last] = v1;
  if (in.with_times) add_times(g, plan);
  return plan;
}

namespace {

// The constant-acceleration pieces of a trajectory, appended in order (eq. 4).
struct PieceWriter {
  std::vector<Trajectory::Segment> segments;
  double accel = 0.0, decel = 0.0;
  double t = 0.0;

  // The piece from (s0, v0) to (s1, v1) on grid segment j, starting at time t.
  void append(double s0, double v0, double s1, double v1, std::size_t j) {
    const double dt = 2.0 * (s1 - s0) / (v0 + v1);
    // On a very short segment (a 1 µm joint step) the rounding of u = v² at the nodes is a
    // noticeable share of its change: keep the acceleration within its limits to the last bit
    // (the piece then ends within ~1e-15 m/s of v1).
    const double a = std::clamp((v1 - v0) / dt, -decel, accel);
    segments.push_back({t, s0, v0, a, 0.0, j});
    t += dt;
  }

  // Grid segment j from (s0, v0) to (s1, v1), with u = v², as the exact optimum inside it: the
  // lowest of three lines in u (eq. 13a), accelerating from the start, braking into the end, and
  // the chord bound from c_start to c_end.
  void append_envelope(double s0, double v0, double s1, double v1, double c_start, double c_end, std::size_t j) {
    const double ds = s1 - s0;
    const double u0 = v0 * v0;
    const double u1 = v1 * v1;
    const double f0 = u0, fs = 2.0 * accel;                 // F(σ) = f0 + fs σ
    const double b0 = u1 + 2.0 * decel * ds, bs = -2.0 * decel;  // B(σ)
    const double c0 = c_start, cs = (c_end - c_start) / ds;  // C(σ)
    const auto lowest = [&](double x) { return std::min({f0 + fs * x, b0 + bs * x, c0 + cs * x}); };
    std::array<double, 3> cross{};
    std::size_t count = 0;
    const auto consider = [&](double a0, double as, double z0, double zs) {
      if (as == zs) return;
      const double x = (z0 - a0) / (as - zs);
      if (x > ds * 1e-9 && x < ds * (1.0 - 1e-9)) {
        // A breakpoint of the lower envelope only if the third line is not lower there.
        if (a0 + as * x <= lowest(x) * (1.0 + 1e-12)) cross[count++] = x;
      }
    };
    if (std::isfinite(c0) && std::isfinite(cs)) {
      consider(f0, fs, b0, bs);
      consider(f0, fs, c0, cs);
      consider(b0, bs, c0, cs);
    } else {
      consider(f0, fs, b0, bs);
    }
    for (std::size_t a = 1; a < count; ++a) {  // at most 3 entries: insertion sort
      for (std::size_t b = a; b > 0 && cross[b] < cross[b - 1]; --b) std::swap(cross[b], cross[b - 1]);
    }
    double s_prev = s0;
    double v_prev = v0;
    for (std::size_t q = 0; q < count; ++q) {
      const double x = cross[q];
      const double u = lowest(x);
      // Keep only breakpoints that lift the speed noticeably above the straight line between the
      // nodes (a lift of 1e-6 changes the segment's time by less than 1e-6 of it).
      if (!(u > (u0 + (u1 - u0) * x / ds) * (1.0 + 1e-6)) || s0 + x <= s_prev) continue;
      const double v = std::sqrt(u);
      append(s_prev, v_prev, s0 + x, v, j);
      s_prev = s0 + x;
      v_prev = v;
    }
    append(s_prev, v_prev, s1, v1, j);
  }
};

}  // namespace

Trajectory make_trajectory(Grid grid, const Plan& plan, const Constraints& c, bool reversed,
                           const SegmentBounds* bounds, const std::vector<double>* node_bound) {
  const std::size_t n = grid.size();
  PieceWriter out;
  out.segments.reserve(n + n / 2 + 16);
  out.accel = c.max_acceleration;
  out.decel = c.deceleration();
  const double accel = out.accel;
  const double decel = out.decel;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double s0 = grid.s(j);
    const double s1 = grid.s(j + 1);
    const double v0 = plan.v[j];
    const double v1 = plan.v[j + 1];
    if (bounds == nullptr) {
      out.append(s0, v0, s1, v1, j);
      continue;
    }
    // Inside the segment the exact optimum is the lowest of three lines in u = v² (eq. 13a).
    const double ds = s1 - s0;
    const double u0 = v0 * v0;
    const double u1 = v1 * v1;
    // Most segments accelerate or brake at the limit, or ride the chord: nothing to refine.
    constexpr double kTight = 1.0 - 1e-12;
    // (Riding the limit from node bound to node bound, the chord would lift the speed only by
    // the second-order gap between the chords of neighbouring segments: not worth a piece. Not
    // so where a node's bound is well below this segment's chord, as at a zone's edge: the robot
    // must then brake or accelerate inside the segment. kChordGap.)
    if (u1 >= (u0 + 2.0 * accel * ds) * kTight || u0 >= (u1 + 2.0 * decel * ds) * kTight ||
        (u0 >= (*node_bound)[j] * kTight && u1 >= (*node_bound)[j + 1] * kTight &&
         (*node_bound)[j] >= bounds->start[j] * (1.0 - kChordGap) &&
         (*node_bound)[j + 1] >= bounds->end[j] * (1.0 - kChordGap))) {
      out.append(s0, v0, s1, v1, j);
    } else {
      out.append_envelope(s0, v0, s1, v1, bounds->start[j], bounds->end[j], j);
    }
  }
  const double a_last = out.segments.back().a;
  out.segments.push_back({out.t, grid.s(n - 1), plan.v[n - 1], a_last, 0.0, n - 1});
  return TrajectoryBuilder::single(std::move(grid.points), std::move(out.segments), reversed,
                                   c.track_width, out.t);
}

}  // namespace tread::detail
