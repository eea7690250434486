// Jerk-limited trajectories: a moving average in time of a jerk-free plan solved under widened
// limits. Equation numbers refer to docs/derivations/time_parameterization.md (eq. 15-25).
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "time_parameterization.hpp"
#include "tread/error.hpp"

namespace tread::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The largest slowing of eq. 25 tried, and how many times its factor is measured again.
constexpr double kMaxSlowing = 4.0;
constexpr int kSlowingRounds = 3;
// How much more than the measured factor eq. 25 slows a plan by (its average is not exactly the
// slowed motion: the start and end speeds stay).
constexpr double kSlowingMargin = 1.01;

// For each segment k, the minimum of values[m] over the segments m that can share a moving-average
// window with it (eq. 16): within `delta` meters, and within `tau` seconds of travel at the
// envelope speed (node times `envelope_time`). Both window ends only move forward, so a monotone
// deque does it in O(n).
std::vector<double> widened_min(const Grid& g, const std::vector<double>& values, double delta,
                                const std::vector<double>& envelope_time, double tau) {
  const std::size_t segments = values.size();
  std::vector<double> out(segments);
  std::deque<std::size_t> window;  // indices with increasing values
  std::size_t next = 0;            // next segment to enter the window
  const auto near = [&](std::size_t m, std::size_t k) {
    // Segment m starts no later than segment k ends, plus the window.
    return g.s(m) <= g.s(k + 1) + delta && envelope_time[m] <= envelope_time[k + 1] + tau;
  };
  const auto far_behind = [&](std::size_t m, std::size_t k) {
    return g.s(m + 1) < g.s(k) - delta || envelope_time[m + 1] < envelope_time[k] - tau;
  };
  for (std::size_t k = 0; k < segments; ++k) {
    while (next < segments && near(next, k)) {
      while (!window.empty() && values[window.back()] >= values[next]) window.pop_back();
      window.push_back(next++);
    }
    while (far_behind(window.front(), k)) window.pop_front();
    out[k] = values[window.front()];
  }
  return out;
}

// Node times of the fastest profile under node bounds u_bound and constant limits: an upper
// envelope of every slower plan, used as the time metric of the window (eq. 16).
std::vector<double> envelope_times(const Grid& g, std::vector<double> u, double accel, double decel,
                                   double v0, double v1) {
  const std::size_t n = g.size();
  u[0] = std::min(u[0], v0 * v0);
  u[n - 1] = std::min(u[n - 1], v1 * v1);
  for (std::size_t j = n - 1; j-- > 0;) u[j] = std::min(u[j], u[j + 1] + 2.0 * decel * (g.s(j + 1) - g.s(j)));
  for (std::size_t j = 0; j + 1 < n; ++j) u[j + 1] = std::min(u[j + 1], u[j] + 2.0 * accel * (g.s(j + 1) - g.s(j)));
  std::vector<double> times(n);
  times[0] = 0.0;
  double previous = std::sqrt(u[0]);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double v = std::sqrt(u[j + 1]);
    times[j + 1] = times[j] + 2.0 * (g.s(j + 1) - g.s(j)) / (previous + v);
    previous = v;
  }
  return times;
}

// The jerk-free plan as a function of time, extended at constant speed before 0 and after T.
struct PlanCurve {
  const Grid* grid;
  const Plan* plan;
  std::vector<double> integral;  // ∫_0^{t_k} s dt at each node
  double v0 = 0.0, v1 = 0.0, length = 0.0, duration = 0.0;

  PlanCurve(const Grid& g, const Plan& p) : grid(&g), plan(&p) {
    const std::size_t n = g.size();
    integral.resize(n);
    integral[0] = 0.0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double h = p.t[k + 1] - p.t[k];
      integral[k + 1] = integral[k] + h * (g.s(k) + h * (p.v[k] / 2.0 + h * p.a[k] / 6.0));
    }
    v0 = p.v.front();
    v1 = p.v.back();
    length = g.s(n - 1);
    duration = p.t.back();
  }

  // A cursor for non-decreasing times.
  struct Cursor {
    std::size_t k = 0;
  };
  // Segment of t (t inside [0, T)); advances the cursor.
  std::size_t locate(Cursor& c, double t) const noexcept {
    const std::size_t last = plan->t.size() - 2;
    while (c.k < last && plan->t[c.k + 1] <= t) ++c.k;
    return c.k;
  }
  struct Value {
    double x, v, a, integral;
  };
  Value at(Cursor& c, double t) const noexcept {
    if (t <= 0.0) return {v0 * t, v0, 0.0, v0 * t * t / 2.0};
    if (t >= duration) {
      const double h = t - duration;
      return {length + v1 * h, v1, 0.0, integral.back() + h * (length + v1 * h / 2.0)};
    }
    const std::size_t k = locate(c, t);
    const double h = t - plan->t[k];
    const double s0 = grid->s(k);
    const double v = plan->v[k];
    const double a = plan->a[k];
    return {s0 + h * (v + h * a / 2.0), v + h * a, a,
            integral[k] + h * (s0 + h * (v / 2.0 + h * a / 6.0))};
  }
  // Acceleration just after t (piecewise constant; 0 outside [0, T]).
  double accel_after(Cursor& c, double t) const noexcept {
    if (t < 0.0 || t >= duration) return 0.0;
    return plan->a[locate(c, t)];
  }
};

// sup_t |a(t + width) - a(t)| over the plan (eq. 19).
double largest_step(const PlanCurve& curve, double width) {
  const std::vector<double>& times = curve.plan->t;
  std::vector<double> shifted(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) shifted[i] = times[i] - width;
  std::vector<double> events(2 * times.size());
  std::merge(shifted.begin(), shifted.end(), times.begin(), times.end(), events.begin());
  PlanCurve::Cursor early;
  PlanCurve::Cursor late;
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < events.size(); ++i) {
    if (!(events[i + 1] > events[i])) continue;
    const double mid = 0.5 * (events[i] + events[i + 1]);
    const double step = curve.accel_after(late, mid + width) - curve.accel_after(early, mid);
    worst = std::max(worst, std::abs(step));
  }
  return worst;
}

// The window, in the earlier plan's seconds, of a plan measured with that plan's times (eq. 22).
constexpr double kRefinedWindow = 1.0;

struct Attempt {
  Grid grid;
  Plan plan;
  std::vector<double> box;   // the constant speed² bound of each segment's velocity limits (eq. 15)
  std::vector<double> rate;  // |dκ/ds| w/2 per segment (with a wheel acceleration limit)
  std::size_t exempt_first = 0;  // segments at the start left out of the widening (eq. 21)
  std::size_t exempt_last = 0;   // likewise at the end
};

// Which rest ends of a part may leave their near-stop segments out of the widening (eq. 21).
struct RestEnds {
  bool start = false;
  bool end = false;
  double stop_speed = 0.0;  // m/s: a segment whose bound is below it is a near-stop
  double creep = 0.5;       // share of its bound at which the plan crosses a near-stop's segments
};

// The creep shares tried in turn before a part is planned without rest ends (eq. 21).
constexpr std::array<double, 3> kCreeps{0.5, 0.25, 0.1};

// The grid of a jerk-limited plan: the path's, with nodes at the zones' edges and where the start
// (end) speed is held for half a window (eq. 20).
Grid hold_grid(const Path& path, const Constraints& c, double tau) {
  const double length = path.length();
  const double hold_start = c.start_velocity * tau / 2.0;  // eq. 20
  const double hold_end = c.end_velocity * tau / 2.0;
  if (!(hold_start + hold_end < length)) {
    throw_invalid("max_jerk",
                  "large enough that start_velocity and end_velocity can each be held for half a jerk "
                  "ramp within the path's " + format_number(length) + " m (needs " +
                      format_number(hold_start + hold_end) + " m)",
                  c.max_jerk);
  }
  std::vector<double> splits = zone_splits(c, length);
  if (hold_start > 0.0) splits.push_back(hold_start);
  if (hold_end > 0.0) splits.push_back(length - hold_end);
  sort_unique_splits(splits);
  return build_grid(path, splits, c, kFineGridSpacing, kJerkWheelGrid);
}

// A constant bound on u per segment and what it is made of (eq. 15, 17).
struct Boxes {
  std::vector<double> box;    // what the plan is widened with: the velocity limits, and with a
                              // wheel acceleration limit the reserve of eq. 17
  std::vector<double> limit;  // the velocity limits alone, which the checks of eq. 21-23 hold
  std::vector<double> rate;   // |dκ/ds| w/2 per segment (with a wheel acceleration limit)
};

Boxes segment_boxes(const Grid& g, const Constraints& c, bool exact_wheel) {
  const std::size_t segments = g.size() - 1;
  const SegmentBounds bounds = segment_bounds(g, c);
  Boxes out;
  out.box.resize(segments);
  for (std::size_t j = 0; j < segments; ++j) out.box[j] = std::min(bounds.start[j], bounds.end[j]);  // eq. 15
  out.limit = out.box;
  if (!std::isfinite(c.max_wheel_acceleration)) return out;
  const double half = c.track_width / 2.0;
  out.rate.resize(segments);
  for (std::size_t j = 0; j < segments; ++j) {
    // The chord slope of the curvature, plus how far the path's cubic may leave it (eq. 11).
    out.rate[j] = (std::abs(g.curvature(j + 1) - g.curvature(j)) / (g.s(j + 1) - g.s(j)) + g.dmargin[j]) * half;
    // Keep half of the wheel acceleration for the change of curvature (eq. 17).
    if (out.rate[j] > 0.0 && !exact_wheel) {
      out.box[j] = std::min(out.box[j], c.max_wheel_acceleration / (2.0 * out.rate[j]));
    }
  }
  return out;
}

// How many segments at the start (end) of a part that starts (ends) at rest where the path nearly
// stops the robot are left out of the widening: the window there is at rest for half its width,
// so the average creeps over them (eq. 21) and they need not slow their neighbours; make_part()
// checks that they hold.
std::pair<std::size_t, std::size_t> exempt_ends(const std::vector<double>& box, const Constraints& c,
                                                RestEnds rest) {
  const double stop2 = rest.stop_speed * rest.stop_speed;
  const std::size_t segments = box.size();
  std::size_t first = 0;
  std::size_t last = 0;
  if (rest.start && c.start_velocity == 0.0) {
    while (first < segments && box[first] < stop2) ++first;
  }
  if (rest.end && c.end_velocity == 0.0) {
    while (last + first < segments && box[segments - 1 - last] < stop2) ++last;
  }
  return {first, last};
}

// Each node's bound: the smaller of its two segments' (the first and last node have one).
std::vector<double> node_minimum(const std::vector<double>& per_segment) {
  const std::size_t segments = per_segment.size();
  std::vector<double> out(segments + 1);
  out[0] = per_segment[0];
  for (std::size_t i = 1; i < segments; ++i) out[i] = std::min(per_segment[i - 1], per_segment[i]);
  out[segments] = per_segment[segments - 1];
  return out;
}

// The widening of eq. 16 over a share of the window: its distance and time metric.
struct Widening {
  double delta = 0.0;          // m
  double window = 0.0;         // s, in the metric of `times`
  std::vector<double> times;   // node times the window is measured with

  std::vector<double> apply(const Grid& g, const std::vector<double>& values) const {
    return widened_min(g, values, delta, times, window);
  }
};

// window_times: node times of an earlier plan on the same grid (eq. 22), else the envelope's.
Widening widening(const Grid& g, const Constraints& c, double tau, const std::vector<double>& box,
                  const std::vector<double>* window_times, double widen) {
  const double v0 = c.start_velocity;
  const double v1 = c.end_velocity;
  double box_max = std::max(v0 * v0, v1 * v1);
  for (double b : box) box_max = std::max(box_max, std::isfinite(b) ? b : 0.0);
  const double reachable = v0 * v0 + 2.0 * c.max_acceleration * g.s(g.size() - 1);
  const double v_cap = std::sqrt(std::max({std::min(box_max, reachable), v0 * v0, v1 * v1}));
  Widening out;
  out.delta = widen * v_cap * tau / 2.0;  // eq. 16
  const bool earlier = window_times != nullptr && window_times->size() == g.size();
  out.times = earlier ? *window_times
                      : envelope_times(g, node_minimum(box), c.max_acceleration, c.deceleration(), v0, v1);
  // An earlier plan is slower than the one it bounds: its times get a wider window (eq. 22).
  out.window = widen * (window_times != nullptr ? kRefinedWindow * tau : tau);
  return out;
}

// window_times: node times of an earlier plan on the same grid to measure the window with
// (eq. 22), else the envelope's (eq. 16).
// widen: the share of the window that the widening covers (eq. 16 needs 1; a narrower widening
// is checked afterwards instead, eq. 23).
// caps (optional, one per node): lower node bounds found by the checks of eq. 24.
// exact_wheel: the plan keeps the wheel acceleration limit by the solver's exact rows (eq. 12)
// instead of the reserve of eq. 17 (then too only a check afterwards holds it, eq. 23).
Attempt plan_widened(const Path& path, const Constraints& c, double tau, RestEnds rest,
                     const std::vector<double>* window_times = nullptr, double widen = 1.0,
                     bool exact_wheel = false, const std::vector<double>* caps = nullptr) {
  Attempt out{hold_grid(path, c, tau), {}, {}, {}, 0, 0};
  const Grid& g = out.grid;
  const std::size_t n = g.size();
  const std::size_t segments = n - 1;
  Boxes boxes = segment_boxes(g, c, exact_wheel);
  const std::pair<std::size_t, std::size_t> ends = exempt_ends(boxes.box, c, rest);
  const std::size_t exempt_first = ends.first;  // not a structured binding: clang 14 cannot capture one
  const std::size_t exempt_last = ends.second;
  const auto exempt = [&](std::size_t j) { return j < exempt_first || j >= segments - exempt_last; };
  // The exempt segments do not slow their neighbours (eq. 21).
  std::vector<double> box = boxes.box;
  for (std::size_t j = 0; j < segments; ++j) {
    if (exempt(j)) box[j] = c.max_velocity * c.max_velocity;
  }
  const Widening wide = widening(g, c, tau, box, window_times, widen);
  const std::vector<double> widened = wide.apply(g, box);

  SolveInput in;
  in.grid = &g;
  in.constraints = &c;
  in.path = &path;
  in.node_bound = node_minimum(widened);
  // The exempt segments keep their own bound in the plan, at rest.creep of the speed, so that the
  // average, whose window reaches ahead, stays below it (only their neighbours are spared it).
  for (std::size_t j = 0; j < segments; ++j) {
    if (!exempt(j)) continue;
    const double creep = rest.creep * rest.creep * boxes.box[j];
    in.node_bound[j] = std::min(in.node_bound[j], creep);
    in.node_bound[j + 1] = std::min(in.node_bound[j + 1], creep);
  }
  if (caps != nullptr && caps->size() == n) {
    for (std::size_t i = 0; i < n; ++i) in.node_bound[i] = std::min(in.node_bound[i], (*caps)[i]);
  }
  // The start (end) speed held for half a window (eq. 20).
  const double v0 = c.start_velocity;
  const double v1 = c.end_velocity;
  const double hold_start = v0 * tau / 2.0;
  const double hold_end = v1 * tau / 2.0;
  const double length = g.s(n - 1);
  in.hold.assign(n, LimitKind::none);
  constexpr double kSnap = 1e-9;
  for (std::size_t i = 0; i < n; ++i) {
    if (hold_start > 0.0 && g.s(i) <= hold_start + kSnap) {
      in.node_bound[i] = std::min(in.node_bound[i], v0 * v0);
      in.hold[i] = LimitKind::jerk_hold;
    }
    if (hold_end > 0.0 && g.s(i) >= length - hold_end - kSnap) {
      in.node_bound[i] = std::min(in.node_bound[i], v1 * v1);
      in.hold[i] = LimitKind::jerk_hold;
    }
  }
  const bool wheel_acceleration = std::isfinite(c.max_wheel_acceleration);
  if (wheel_acceleration && !exact_wheel) {
    // Tangential limits that leave room for the wheel-speed change of the curvature (eq. 17).
    const double half = c.track_width / 2.0;
    std::vector<double> accel(segments);
    std::vector<double> decel(segments);
    for (std::size_t j = 0; j < segments; ++j) {
      const double kmax = std::max(std::abs(g.curvature(j)), std::abs(g.curvature(j + 1))) + g.margin[j];
      const double speed2 = exempt(j) ? boxes.box[j] : widened[j];
      const double spare = (c.max_wheel_acceleration - speed2 * boxes.rate[j]) / (1.0 + kmax * half);
      accel[j] = std::min(c.max_acceleration, spare);
      decel[j] = std::min(c.deceleration(), spare);
    }
    in.accel = wide.apply(g, accel);
    in.decel = wide.apply(g, decel);
  }
  in.wheel_acceleration_rows = wheel_acceleration && exact_wheel;
  in.with_times = true;
  out.plan = solve(in);
  out.box = std::move(boxes.limit);
  out.rate = std::move(boxes.rate);
  out.exempt_first = exempt_first;
  out.exempt_last = exempt_last;
  return out;
}

// How much slower the motion must run for every velocity limit to hold on grid segments
// [first, last) (eq. 21, 22): 1 when they hold. On each piece of motion inside a segment, the
// speed's exact maximum (v is quadratic in time on a piece) against the segment's bound, and with
// a wheel acceleration limit |a| (1 + |κ| w/2) + v² |κ'| w/2 against max_wheel_acceleration;
// running λ times slower divides speeds by λ and accelerations by λ².
// per_segment (optional, one entry per grid segment): each segment's own factor.
double needed_dilation(const Attempt& at, const std::vector<Trajectory::Segment>& pieces, const Constraints& c,
                       std::size_t first, std::size_t last, std::vector<double>* per_segment = nullptr) {
  const Grid& g = at.grid;
  const std::size_t segments = g.size() - 1;
  const bool wheel = std::isfinite(c.max_wheel_acceleration);
  const double half = c.track_width / 2.0;
  double worst = 1.0;
  std::size_t start = 0;  // first piece that can reach the segment (both advance with s)
  for (std::size_t j = first; j < std::min(last, segments); ++j) {
    const double before = worst;
    worst = 1.0;
    const double s0 = g.s(j);
    const double s1 = g.s(j + 1);
    const double kmax = std::max(std::abs(g.curvature(j)), std::abs(g.curvature(j + 1))) + g.margin[j];
    while (start + 2 < pieces.size() && pieces[start + 1].s < s0) ++start;
    for (std::size_t q = start; q + 1 < pieces.size() && pieces[q].s <= s1; ++q) {
      const Trajectory::Segment& p = pieces[q];
      if (pieces[q + 1].s < s0) continue;
      // The times within the piece where it enters and leaves the segment (s increases with
      // time: bisection), then the speed's maximum over them, at an end or at the vertex.
      const double dt = pieces[q + 1].t - p.t;
      const auto s_at = [&p](double tau) { return p.s + tau * (p.v + tau * (p.a / 2.0 + tau * p.j / 6.0)); };
      const auto time_of = [&](double target) {
        double lo = 0.0;
        double hi = dt;
        if (!(s_at(lo) < target)) return std::pair{lo, lo};
        if (!(s_at(hi) > target)) return std::pair{hi, hi};
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          (s_at(mid) < target ? lo : hi) = mid;
        }
        return std::pair{lo, hi};
      };
      const double enter = time_of(s0).first;
      const double leave = time_of(s1).second;
      const auto v_at = [&p](double tau) { return p.v + tau * (p.a + tau * p.j / 2.0); };
      double vmax = std::max(v_at(enter), v_at(leave));
      if (p.j != 0.0) {
        const double vertex = -p.a / p.j;
        if (vertex > enter && vertex < leave) vmax = std::max(vmax, v_at(vertex));
      }
      if (vmax > 0.0) worst = std::max(worst, at.box[j] > 0.0 ? vmax / std::sqrt(at.box[j]) : kInf);
      if (wheel) {
        const double amax = std::max(std::abs(p.a + p.j * enter), std::abs(p.a + p.j * leave));
        const double need = amax * (1.0 + kmax * half) + vmax * vmax * at.rate[j];
        worst = std::max(worst, std::sqrt(need / c.max_wheel_acceleration));
      }
      if (!std::isfinite(worst) || std::isnan(worst)) worst = kInf;
    }
    if (per_segment != nullptr) (*per_segment)[j] = worst;
    worst = std::max(worst, before);
    if (!(worst < kInf) && per_segment == nullptr) return kInf;
  }
  return worst;
}

bool exempt_segments_hold(const Attempt& at, const std::vector<Trajectory::Segment>& pieces,
                          const Constraints& c) {
  const std::size_t segments = at.grid.size() - 1;
  return needed_dilation(at, pieces, c, 0, at.exempt_first) <= 1.0 &&
         needed_dilation(at, pieces, c, segments - at.exempt_last, segments) <= 1.0;
}

// The same motion lam times slower: speeds / lam, accelerations / lam², jerk / lam³.
void dilate(std::vector<Trajectory::Segment>& pieces, double lam) {
  for (Trajectory::Segment& p : pieces) {
    p.t *= lam;
    p.v /= lam;
    p.a /= lam * lam;
    p.j /= lam * lam * lam;
  }
}

// A plan of eq. 23 or 24 that leaves a limit in a motion with a start or end speed, which cannot
// be dilated (eq. 22): how it was planned, and how much slower it would have to run (eq. 25).
struct Slowable {
  double estimate = kInf;  // s: its duration times the dilation it needs
  double lam = kInf;       // that dilation
  double window = 0.0;     // s
  double widen = 0.0;
  bool exact_wheel = false;
  std::vector<double> caps;   // node bounds of eq. 24 (m²/s²), empty for eq. 23
  std::vector<double> cap_s;  // their nodes' distances, m

  void offer(double duration, double needed, double tau, double share, bool exact,
             const std::vector<double>& bounds, const std::vector<double>& at) {
    if (!(needed > 1.0 && needed < kMaxSlowing && duration * needed < estimate)) return;
    estimate = duration * needed;
    lam = needed;
    window = tau;
    widen = share;
    exact_wheel = exact;
    caps = bounds;
    cap_s = at;
  }
};

double moving_average(const Path& path, const Constraints& c, RestEnds rest, Attempt& attempt,
                      std::vector<Trajectory::Segment>& segments);
void average(const Attempt& attempt, const Constraints& c, double tau,
             std::vector<Trajectory::Segment>& segments);
void try_narrower(const Path& path, const Constraints& c, RestEnds rest, double tau, Attempt& attempt,
                  std::vector<Trajectory::Segment>& segments, Slowable& slowable);

void try_tightened(const Path& path, const Constraints& c, RestEnds rest, double tau, Attempt& attempt,
                   std::vector<Trajectory::Segment>& segments, Slowable& slowable);
void try_slowed(const Path& path, const Constraints& c, RestEnds rest, const Slowable& slowable,
                Attempt& attempt, std::vector<Trajectory::Segment>& segments);
double jerk_dilation(const std::vector<Trajectory::Segment>& pieces, double max_jerk);

// The caps of nodes at distances cap_s moved onto grid g: each node takes the cap at its own
// distance, linear in u between the old nodes (all caps are kInf when there were none).
std::vector<double> caps_on_grid(const Grid& g, const std::vector<double>& cap_s, const std::vector<double>& caps) {
  std::vector<double> out(g.size(), kInf);
  if (caps.size() < 2 || cap_s.size() != caps.size()) return out;
  std::size_t k = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double s = g.s(i);
    while (k + 2 < cap_s.size() && cap_s[k + 1] < s) ++k;
    const double lo = caps[k];
    const double hi = caps[k + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      out[i] = std::min(lo, hi);
      continue;
    }
    const double share = std::clamp((s - cap_s[k]) / (cap_s[k + 1] - cap_s[k]), 0.0, 1.0);
    out[i] = lo + share * (hi - lo);
  }
  return out;
}

// Rounds of lowered bounds (eq. 24), and how much further than the excess each lowers.
constexpr int kTightenRounds = 8;
constexpr double kTightenMargin = 1.02;

// The shares of the window the widening covers in the plans tried after eq. 16-22 (eq. 23).
constexpr std::array<double, 3> kNarrower{0.5, 0.25, 0.0};

// How many times the window is measured again with the plan's own times (eq. 22).
constexpr int kRefinements = 3;

// A near-stop is a speed bound below this share of the speed one jerk ramp gains (eq. 21).
constexpr double kStopShare = 0.1;

// The speed below which a bound is a near-stop (eq. 21), m/s: kStopShare of max(a) min(a) / J.
double stop_speed(const Constraints& c) {
  const double a = std::min(c.max_acceleration, c.deceleration());
  return kStopShare * a * std::max(c.max_acceleration, c.deceleration()) / c.max_jerk;
}

// The moving average of one part (eq. 15-21); with rest ends that may creep, checked on those
// segments and else planned again without (the creep is then a crawl, eq. 16).
Trajectory make_part(const Path& path, const Constraints& c, bool reversed, RestEnds rest) {
  // The creep at half speed first; when it does not hold, the slower creeps and no rest ends,
  // the fastest that holds (without rest ends every limit holds by construction).
  std::vector<Trajectory::Segment> best;
  Grid best_grid;
  std::vector<Trajectory::Segment> segments;
  Attempt attempt;
  const bool any = rest.start || rest.end;
  for (std::size_t pass = any ? 0 : kCreeps.size(); pass <= kCreeps.size(); ++pass) {
    RestEnds ends = rest;
    if (pass == kCreeps.size()) {
      ends = {};
    } else {
      ends.creep = kCreeps[pass];
    }
    segments.clear();
    moving_average(path, c, ends, attempt, segments);
    const bool exempt = attempt.exempt_first + attempt.exempt_last > 0;
    if (exempt && !exempt_segments_hold(attempt, segments, c)) continue;
    if (best.empty() || segments.back().t < best.back().t) {
      best = std::move(segments);
      best_grid = std::move(attempt.grid);
      segments = {};
    }
    if (pass == 0 || !exempt) break;
  }
  return TrajectoryBuilder::single(std::move(best_grid.points), std::move(best), reversed, c.track_width, 0.0);
}

// The path's samples where the motion nearly stops (eq. 21): the smallest speed bound of each run
// of interior samples whose pointwise bound (the velocity limits of eq. 2 at the sample's
// curvature, and with a wheel acceleration limit half of it over the curvature's slope on either
// side, eq. 17) is below stop_speed. Pointwise, so a sample the grid's chords would bound lower
// is at worst not split at; the parts are checked as ever.
std::vector<std::size_t> near_stops(const Path& path, const Constraints& c, double speed) {
  const std::span<const double> s = path.s();
  const std::span<const double> k = path.curvature();
  const std::size_t n = s.size();
  const double half = c.track_width / 2.0;
  const bool wheel = std::isfinite(c.max_wheel_acceleration) && half > 0.0;
  const auto bound = [&](std::size_t i) {
    const double kappa = std::abs(k[i]);
    double u = c.max_velocity * c.max_velocity;
    if (kappa > 0.0) {
      u = std::min(u, c.max_centripetal_acceleration / kappa);
      u = std::min(u, std::pow(c.max_angular_velocity / kappa, 2));
    }
    u = std::min(u, std::pow(c.max_wheel_speed / (1.0 + kappa * half), 2));
    for (const VelocityZone& z : c.velocity_zones) {
      if (s[i] >= z.start_distance && s[i] <= z.end_distance) u = std::min(u, z.max_velocity * z.max_velocity);
    }
    if (wheel) {
      for (const std::size_t j : {i - 1, i}) {
        const double rate = std::abs(k[j + 1] - k[j]) / (s[j + 1] - s[j]) * half;
        if (rate > 0.0) u = std::min(u, c.max_wheel_acceleration / (2.0 * rate));
      }
    }
    return u;
  };
  std::vector<std::size_t> out;
  const double limit = speed * speed;
  std::size_t best = 0;
  double best_u = kInf;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double u = bound(i);
    if (u < limit && u < best_u) {
      best = i;
      best_u = u;
    }
    if ((!(u < limit) || i + 2 == n) && best_u < kInf) {
      out.push_back(best);
      best_u = kInf;
    }
  }
  return out;
}

// The near-stops the path is split at (eq. 21): all but those closer to an end than the end's
// speed held for half the widest window (eq. 19, 20). A first (last) part shorter than that
// cannot hold its start (end) speed; without the split the whole path was planned as one part,
// whose widening spreads every near-stop's bound over its neighbours (415x the jerk-free time in
// the sweep of bench/bench_jerk.py); without that one stop the other splits still stand.
std::vector<std::size_t> split_points(const Path& path, const Constraints& c) {
  std::vector<std::size_t> stops = near_stops(path, c, stop_speed(c));
  const double widest = (c.max_acceleration + c.deceleration()) / c.max_jerk;
  const double head = c.start_velocity * widest / 2.0;
  const double tail = path.length() - c.end_velocity * widest / 2.0;
  std::erase_if(stops, [&](std::size_t i) { return !(path.s()[i] > head && path.s()[i] < tail); });
  return stops;
}

// The samples from..to of path as a path of its own (s from 0).
Path sub_path(const Path& path, std::size_t from, std::size_t to) {
  PathSamples out;
  const double s0 = path.s()[from];
  const auto copy = [&](std::span<const double> in, std::vector<double>& v, double offset) {
    v.assign(in.begin() + static_cast<std::ptrdiff_t>(from), in.begin() + static_cast<std::ptrdiff_t>(to) + 1);
    for (double& x : v) x -= offset;
  };
  copy(path.s(), out.s, s0);
  out.s.front() = 0.0;
  copy(path.x(), out.x, 0.0);
  copy(path.y(), out.y, 0.0);
  copy(path.heading(), out.heading, 0.0);
  copy(path.curvature(), out.curvature, 0.0);
  copy(path.dcurvature(), out.dcurvature, 0.0);
  const double length = out.s.back();
  std::vector<double> knots;
  for (const double knot : path.knot_s()) {
    if (knot >= s0 && knot - s0 <= length) knots.push_back(knot - s0);
  }
  return Path::from_samples(std::move(out), std::move(knots), path.reversed(), path.curvature_tolerance());
}

// The constraints of the part between samples from and to: rest at a split, zones moved with it.
Constraints part_constraints(const Path& path, const Constraints& c, std::size_t from, std::size_t to) {
  Constraints out = c;
  const double s0 = path.s()[from];
  const double length = path.s()[to] - s0;
  if (from > 0) out.start_velocity = 0.0;
  if (to + 1 < path.size()) out.end_velocity = 0.0;
  out.velocity_zones.clear();
  for (const VelocityZone& z : c.velocity_zones) {
    if (z.end_distance - s0 > 0.0 && z.start_distance - s0 < length) {
      out.velocity_zones.push_back({std::max(z.start_distance - s0, 0.0), z.end_distance - s0, z.max_velocity});
    }
  }
  return out;
}

// Whether each piece of a one-part motion ends where the next begins (position, speed and
// acceleration, to rounding): a check on the parts of a split (eq. 21) before they are used.
bool is_continuous(const Trajectory& t) {
  const std::span<const Trajectory::Segment> pieces = TrajectoryBuilder::segments(t);
  double scale_s = 1.0;
  double scale_v = 1.0;
  double scale_a = 1.0;
  for (const Trajectory::Segment& p : pieces) {
    scale_s = std::max(scale_s, p.s);
    scale_v = std::max(scale_v, std::abs(p.v));
    scale_a = std::max(scale_a, std::abs(p.a));
  }
  for (std::size_t q = 0; q + 1 < pieces.size(); ++q) {
    const Trajectory::Segment& p = pieces[q];
    const Trajectory::Segment& next = pieces[q + 1];
    const double dt = next.t - p.t;
    const double s = p.s + dt * (p.v + dt * (p.a / 2.0 + dt * p.j / 6.0));
    const double v = p.v + dt * (p.a + dt * p.j / 2.0);
    const double a = p.a + dt * p.j;
    if (!(std::abs(s - next.s) <= 1e-9 * scale_s && std::abs(v - next.v) <= 1e-9 * scale_v &&
          (q + 2 == pieces.size() || std::abs(a - next.a) <= 1e-6 * scale_a))) {
      return false;
    }
  }
  return true;
}

}  // namespace

Trajectory make_jerk_limited(const Path& path, const Constraints& c, bool reversed,
                             double jerk_free_duration) {
  Trajectory out = make_part(path, c, reversed, {});
  // The path split at its near-stops (eq. 21), when that is faster and every part is continuous.
  const std::vector<std::size_t> stops = split_points(path, c);
  if (!stops.empty()) {
    try {
      std::vector<Trajectory> parts;
      std::size_t from = 0;
      for (std::size_t k = 0; k <= stops.size(); ++k) {
        const std::size_t to = k < stops.size() ? stops[k] : path.size() - 1;
        const Constraints part = part_constraints(path, c, from, to);
        parts.push_back(make_part(sub_path(path, from, to), part, reversed,
                                  {.start = from > 0, .end = k < stops.size(), .stop_speed = stop_speed(c)}));
        from = to;
      }
      bool continuous = true;
      for (const Trajectory& part : parts) continuous = continuous && is_continuous(part);
      Trajectory split = Trajectory::join(parts);
      if (continuous && split.duration() < out.duration()) out = std::move(split);
    } catch (const InvalidArgument&) {
      // A part too short for its limits: the whole path as one part.
    }
  }
  TrajectoryBuilder::set_jerk_free_duration(out, jerk_free_duration);
  return out;
}

namespace {

double moving_average(const Path& path, const Constraints& c, RestEnds rest, Attempt& attempt,
                      std::vector<Trajectory::Segment>& segments) {
  const double jerk = c.max_jerk;
  const double accel = c.max_acceleration;
  const double decel = c.deceleration();
  const double tau_cap = (accel + decel) / jerk;  // always enough (eq. 19)
  double tau = std::max(accel, decel) / jerk;
  for (int iteration = 0;; ++iteration) {
    attempt = plan_widened(path, c, tau, rest);
    const PlanCurve curve(attempt.grid, attempt.plan);
    const double step = largest_step(curve, tau);
    if (step <= jerk * tau * (1.0 + 1e-12) || tau >= tau_cap) break;
    tau = iteration >= 3 ? tau_cap : std::min(tau_cap, step / jerk);
  }
  average(attempt, c, tau, segments);
  // Windows measured with the plan's own times instead of the envelope's (eq. 22): kept while the
  // result is faster, its jerk within the limit and every velocity limit holds on every segment.
  for (int refinement = 0; refinement < kRefinements; ++refinement) {
    Attempt next = plan_widened(path, c, tau, rest, &attempt.plan.t);
    if (next.grid.size() != attempt.grid.size()) break;
    const PlanCurve curve(next.grid, next.plan);
    if (!(largest_step(curve, tau) <= jerk * tau)) break;
    std::vector<Trajectory::Segment> candidate;
    average(next, c, tau, candidate);
    // Where the faster plan leaves a limit, the motion from rest to rest runs slower by the
    // needed factor (every limit scales down with it, eq. 22); with a start or end speed only a
    // motion that holds as it is can be kept.
    const double lam = needed_dilation(next, candidate, c, 0, next.grid.size() - 1);
    const bool rest_to_rest = c.start_velocity == 0.0 && c.end_velocity == 0.0;
    if (!(lam <= 1.0 || (rest_to_rest && lam < kInf))) break;
    if (!(candidate.back().t * lam < segments.back().t * (1.0 - 1e-6))) break;
    if (lam > 1.0) dilate(candidate, lam * (1.0 + 1e-12));
    attempt = std::move(next);
    segments = std::move(candidate);
  }
  Slowable slowable;
  try_narrower(path, c, rest, tau, attempt, segments, slowable);
  try_tightened(path, c, rest, tau, attempt, segments, slowable);
  if (slowable.estimate < segments.back().t) try_slowed(path, c, rest, slowable, attempt, segments);
  return tau;
}

void try_tightened(const Path& path, const Constraints& c, RestEnds rest, double tau, Attempt& attempt,
                   std::vector<Trajectory::Segment>& segments, Slowable& slowable) {
  // A plan without widening whose node bounds are lowered where its average leaves a limit, by
  // the square of the excess found there, until the average holds every limit (eq. 24). The
  // checks are exact (eq. 21); a rest-to-rest motion that still leaves one after the last round
  // runs that much slower (eq. 22).
  const bool rest_to_rest = c.start_velocity == 0.0 && c.end_velocity == 0.0;
  const double tau_cap = (c.max_acceleration + c.deceleration()) / c.max_jerk;  // eq. 19
  std::vector<double> caps;
  std::vector<double> cap_s;  // the distance of each cap's node
  std::vector<double> excess;
  std::vector<Trajectory::Segment> candidate;
  for (int round = 0; round < kTightenRounds; ++round) {
    Attempt next;
    try {
      next = plan_widened(path, c, tau, rest, nullptr, 0.0, false, &caps);
    } catch (const InvalidArgument&) {
      return;
    }
    const std::size_t n = next.grid.size();
    if (caps.size() != n) {
      // A new window moved the grid's hold splits (eq. 20): the caps follow their distances.
      caps = caps_on_grid(next.grid, cap_s, caps);
      next = plan_widened(path, c, tau, rest, nullptr, 0.0, false, &caps);
    }
    cap_s.resize(n);
    for (std::size_t i = 0; i < n; ++i) cap_s[i] = next.grid.s(i);
    excess.assign(n - 1, 1.0);
    candidate.clear();
    average(next, c, tau, candidate);
    const double lam_v = needed_dilation(next, candidate, c, 0, n - 1, &excess);
    const double lam_j = jerk_dilation(candidate, c.max_jerk);
    const double lam = std::max(lam_v, lam_j);
    const bool last = round + 1 == kTightenRounds || (lam_j > 1.0 && !(tau < tau_cap));
    if (!rest_to_rest) slowable.offer(candidate.back().t, lam, tau, 0.0, false, caps, cap_s);
    if (lam <= 1.0 || (last && rest_to_rest && lam < kInf)) {
      if (candidate.back().t * lam < segments.back().t * (1.0 - 1e-6)) {
        if (lam > 1.0) dilate(candidate, lam * (1.0 + 1e-12));
        attempt = std::move(next);
        segments = std::move(candidate);
      }
      return;
    }
    if (last) return;
    if (lam_j > 1.0) {
      // The plan's acceleration changes faster than the window allows (eq. 19): a wider one.
      tau = std::min(tau_cap, tau * lam_j * lam_j * lam_j * (1.0 + 1e-9));
      continue;
    }
    // Lower each node next to a segment that leaves a limit by the square of the excess (u = v²);
    // not the nodes where the start (end) speed is held or braked from, which must keep it.
    const Grid& g = next.grid;
    const double v0 = c.start_velocity;
    const double v1 = c.end_velocity;
    const double head = v0 * tau + v0 * v0 / c.deceleration();
    const double tail = g.s(n - 1) - (v1 * tau + v1 * v1 / c.max_acceleration);
    for (std::size_t j = 0; j + 1 < n; ++j) {
      if (!(excess[j] > 1.0)) continue;
      const double r = std::isfinite(excess[j]) ? excess[j] * kTightenMargin : 1e3;
      for (const std::size_t i : {j, j + 1}) {
        if (i == 0 || i + 1 == n || (v0 > 0.0 && g.s(i) <= head) || (v1 > 0.0 && g.s(i) >= tail)) continue;
        const double u = std::min(caps[i], next.plan.v[i] * next.plan.v[i]);
        caps[i] = u / (r * r);
      }
    }
  }
}

// How much slower the pieces must run for the jerk limit to hold (jerk scales by 1/λ³): 1 when
// it holds to the rounding of eq. 19's own check.
double jerk_dilation(const std::vector<Trajectory::Segment>& pieces, double max_jerk) {
  double largest = 0.0;
  for (const Trajectory::Segment& p : pieces) largest = std::max(largest, std::abs(p.j));
  return std::cbrt(std::max(largest / (max_jerk * (1.0 + 1e-12)), 1.0));
}

void try_narrower(const Path& path, const Constraints& c, RestEnds rest, double tau, Attempt& attempt,
                  std::vector<Trajectory::Segment>& segments, Slowable& slowable) {
  // Plans whose widening covers only part of the window, and the first window of eq. 19 (eq. 23):
  // the exact check of eq. 21 says how much slower each must run to hold every velocity and
  // wheel acceleration limit, and its largest jerk how much slower to hold the jerk limit (jerk
  // scales by 1/λ³); kept when that is faster. With a start or end speed only a result that
  // holds as it is can be kept (dilation would change the speed at the end).
  const bool rest_to_rest = c.start_velocity == 0.0 && c.end_velocity == 0.0;
  const double first_tau = std::max(c.max_acceleration, c.deceleration()) / c.max_jerk;
  std::vector<Trajectory::Segment> candidate;
  const bool wheel = std::isfinite(c.max_wheel_acceleration);
  for (const double window : {tau, first_tau}) {
    if (window != tau && !(window < tau)) continue;
    for (const double widen : kNarrower) {
      for (const bool exact_wheel : {false, true}) {
      if (exact_wheel && !wheel) continue;
      Attempt next;
      try {
        next = plan_widened(path, c, window, rest, nullptr, widen, exact_wheel);
      } catch (const InvalidArgument&) {
        continue;  // the exact rows refuse a start or end speed the reserve allowed
      }
      candidate.clear();
      average(next, c, window, candidate);
      const double lam = std::max(needed_dilation(next, candidate, c, 0, next.grid.size() - 1),
                                  jerk_dilation(candidate, c.max_jerk));
      if (!(lam <= 1.0 || (rest_to_rest && lam < kInf))) {
        slowable.offer(candidate.back().t, lam, window, widen, exact_wheel, {}, {});
        continue;
      }
      if (!(candidate.back().t * lam < segments.back().t * (1.0 - 1e-6))) continue;
      if (lam > 1.0) dilate(candidate, lam * (1.0 + 1e-12));
      attempt = std::move(next);
      segments = std::move(candidate);
      candidate = {};
      }
    }
  }
}

// The limits of a motion run lam times slower (eq. 25): speeds / lam, accelerations / lam², jerk
// / lam³; the start and end speeds stay.
Constraints slowed(const Constraints& c, double lam) {
  Constraints out = c;
  const double lam2 = lam * lam;
  out.max_velocity /= lam;
  for (VelocityZone& z : out.velocity_zones) z.max_velocity /= lam;
  out.max_acceleration /= lam2;
  if (out.max_deceleration) *out.max_deceleration /= lam2;
  out.max_centripetal_acceleration /= lam2;
  out.max_angular_velocity /= lam;
  out.max_wheel_speed /= lam;
  out.max_wheel_acceleration /= lam2;
  out.max_jerk /= lam2 * lam;
  return out;
}

void try_slowed(const Path& path, const Constraints& c, RestEnds rest, const Slowable& slowable,
                Attempt& attempt, std::vector<Trajectory::Segment>& segments) {
  // A motion with a start or end speed cannot be dilated (eq. 22), but the plan that left a limit
  // by lam can be made again under every limit slowed by lam (eq. 25): its average is then close
  // to the dilated motion, with the ends at their own speeds. Checked exactly against the
  // request's own limits (eq. 21, 19), its factor measured again while it does not hold.
  double lam = slowable.lam * kSlowingMargin;
  std::vector<Trajectory::Segment> candidate;
  for (int round = 0; round < kSlowingRounds && lam < kMaxSlowing; ++round) {
    const Constraints slow = slowed(c, lam);
    Attempt next;
    try {
      Attempt probe = plan_widened(path, slow, slowable.window * lam, rest, nullptr, slowable.widen,
                                   slowable.exact_wheel);
      if (slowable.caps.empty()) {
        next = std::move(probe);
      } else {
        std::vector<double> caps = caps_on_grid(probe.grid, slowable.cap_s, slowable.caps);
        for (double& u : caps) u /= lam * lam;
        next = plan_widened(path, slow, slowable.window * lam, rest, nullptr, slowable.widen,
                            slowable.exact_wheel, &caps);
      }
    } catch (const InvalidArgument&) {
      return;  // the start or end speed is beyond the slowed limits
    }
    candidate.clear();
    average(next, slow, slowable.window * lam, candidate);
    // The velocity bounds of every segment scale as 1/lam² (eq. 2): the request's own are lam² times.
    for (double& u : next.box) u *= lam * lam;
    const double excess = std::max(needed_dilation(next, candidate, c, 0, next.grid.size() - 1),
                                   jerk_dilation(candidate, c.max_jerk));
    if (excess <= 1.0) {
      if (candidate.back().t < segments.back().t * (1.0 - 1e-6)) {
        attempt = std::move(next);
        segments = std::move(candidate);
      }
      return;
    }
    if (!(excess < kInf) || !(candidate.back().t * excess < segments.back().t)) return;
    lam *= excess * kSlowingMargin;
  }
}

void average(const Attempt& attempt, const Constraints& c, double tau,
             std::vector<Trajectory::Segment>& segments) {
  // The moving average of the plan over a window tau (eq. 18): breakpoints at t_k ± tau/2.
  const Grid& g = attempt.grid;
  const Plan& plan = attempt.plan;
  const PlanCurve curve(g, plan);
  const double v0 = c.start_velocity;
  const double v1 = c.end_velocity;
  const double t_start = v0 > 0.0 ? 0.0 : -tau / 2.0;
  const double t_end = v1 > 0.0 ? curve.duration : curve.duration + tau / 2.0;
  std::vector<double> early(plan.t.size());
  std::vector<double> late(plan.t.size());
  for (std::size_t i = 0; i < plan.t.size(); ++i) {
    early[i] = plan.t[i] - tau / 2.0;
    late[i] = plan.t[i] + tau / 2.0;
  }
  std::vector<double> breaks(2 * plan.t.size());
  std::merge(early.begin(), early.end(), late.begin(), late.end(), breaks.begin());
  std::vector<double> points;
  points.reserve(breaks.size() + 2);
  points.push_back(t_start);
  for (const double b : breaks) {
    if (b > points.back() + 1e-12 && b < t_end - 1e-12) points.push_back(b);
  }
  points.push_back(t_end);

  segments.reserve(points.size());
  PlanCurve::Cursor behind;
  PlanCurve::Cursor ahead;
  PlanCurve::Cursor jerk_behind;
  PlanCurve::Cursor jerk_ahead;
  std::size_t grid_index = 0;
  const double length = g.s(g.size() - 1);
  for (std::size_t m = 0; m + 1 < points.size(); ++m) {
    const double b = points[m];
    const PlanCurve::Value lo = curve.at(behind, b - tau / 2.0);
    const PlanCurve::Value hi = curve.at(ahead, b + tau / 2.0);
    double s = std::clamp((hi.integral - lo.integral) / tau, 0.0, length);
    double v = std::max((hi.x - lo.x) / tau, 0.0);
    double a = (hi.v - lo.v) / tau;
    const double mid = 0.5 * (b + points[m + 1]);
    const double j = (curve.accel_after(jerk_ahead, mid + tau / 2.0) -
                      curve.accel_after(jerk_behind, mid - tau / 2.0)) / tau;
    if (m == 0) {
      s = 0.0;
      v = v0;
      a = 0.0;
    }
    while (grid_index + 2 < g.size() && g.s(grid_index + 1) <= s) ++grid_index;
    segments.push_back({b - t_start, s, v, a, j, grid_index});
  }
  segments.push_back({t_end - t_start, length, v1, 0.0, 0.0, g.size() - 1});
}

}  // namespace

}  // namespace tread::detail
