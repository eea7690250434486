// Jerk-limited trajectories: a moving average in time of a jerk-free plan solved under widened
// limits. Equation numbers refer to docs/derivations/time_parameterization.md (eq. 15-20).
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "time_parameterization.hpp"
#include "tread/error.hpp"

namespace tread::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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

struct Attempt {
  Grid grid;
  Plan plan;
};

Attempt plan_widened(const Path& path, const Constraints& c, double tau) {
  const double length = path.length();
  const double v0 = c.start_velocity;
  const double v1 = c.end_velocity;
  const double hold_start = v0 * tau / 2.0;  // eq. 20
  const double hold_end = v1 * tau / 2.0;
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

  Attempt out{build_grid(path, splits, c, kFineGridSpacing), {}};
  const Grid& g = out.grid;
  const std::size_t n = g.size();
  const std::size_t segments = n - 1;
  const SegmentBounds bounds = segment_bounds(g, c);
  // A constant bound per segment (eq. 15).
  std::vector<double> box(segments);
  for (std::size_t j = 0; j < segments; ++j) box[j] = std::min(bounds.start[j], bounds.end[j]);
  const bool wheel_acceleration = std::isfinite(c.max_wheel_acceleration);
  const double half = c.track_width / 2.0;
  std::vector<double> rate(wheel_acceleration ? segments : 0);  // |dκ/ds| w/2 per segment
  if (wheel_acceleration) {
    for (std::size_t j = 0; j < segments; ++j) {
      // The chord slope of the curvature, plus how far the path's cubic may leave it (eq. 11).
      rate[j] = (std::abs(g.curvature(j + 1) - g.curvature(j)) / (g.s(j + 1) - g.s(j)) + g.dmargin[j]) * half;
      // Keep half of the wheel acceleration for the change of curvature (eq. 17).
      if (rate[j] > 0.0) box[j] = std::min(box[j], c.max_wheel_acceleration / (2.0 * rate[j]));
    }
  }
  double box_max = std::max(v0 * v0, v1 * v1);
  for (double b : box) box_max = std::max(box_max, b);
  const double reachable = v0 * v0 + 2.0 * c.max_acceleration * length;
  const double v_cap = std::sqrt(std::max({std::min(box_max, reachable), v0 * v0, v1 * v1}));
  const double delta = v_cap * tau / 2.0;  // eq. 16
  std::vector<double> box_nodes(n);
  box_nodes[0] = box[0];
  for (std::size_t i = 1; i + 1 < n; ++i) box_nodes[i] = std::min(box[i - 1], box[i]);
  box_nodes[n - 1] = box[segments - 1];
  const std::vector<double> times =
      envelope_times(g, std::move(box_nodes), c.max_acceleration, c.deceleration(), v0, v1);
  const std::vector<double> widened = widened_min(g, box, delta, times, tau);

  SolveInput in;
  in.grid = &g;
  in.constraints = &c;
  in.path = &path;
  in.node_bound.resize(n);
  in.node_bound[0] = widened[0];
  for (std::size_t i = 1; i + 1 < n; ++i) in.node_bound[i] = std::min(widened[i - 1], widened[i]);
  in.node_bound[n - 1] = widened[segments - 1];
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
  if (wheel_acceleration) {
    // Tangential limits that leave room for the wheel-speed change of the curvature (eq. 17).
    std::vector<double> accel(segments);
    std::vector<double> decel(segments);
    for (std::size_t j = 0; j < segments; ++j) {
      const double kmax = std::max(std::abs(g.curvature(j)), std::abs(g.curvature(j + 1))) + g.margin[j];
      const double spare = (c.max_wheel_acceleration - widened[j] * rate[j]) / (1.0 + kmax * half);
      accel[j] = std::min(c.max_acceleration, spare);
      decel[j] = std::min(c.deceleration(), spare);
    }
    in.accel = widened_min(g, accel, delta, times, tau);
    in.decel = widened_min(g, decel, delta, times, tau);
  }
  in.with_times = true;
  out.plan = solve(in);
  return out;
}

}  // namespace

Trajectory make_jerk_limited(const Path& path, const Constraints& c, bool reversed,
                             double jerk_free_duration) {
  const double jerk = c.max_jerk;
  const double accel = c.max_acceleration;
  const double decel = c.deceleration();
  const double tau_cap = (accel + decel) / jerk;  // always enough (eq. 19)
  double tau = std::max(accel, decel) / jerk;
  Attempt attempt;
  for (int iteration = 0;; ++iteration) {
    attempt = plan_widened(path, c, tau);
    const PlanCurve curve(attempt.grid, attempt.plan);
    const double step = largest_step(curve, tau);
    if (step <= jerk * tau * (1.0 + 1e-12) || tau >= tau_cap) break;
    tau = iteration >= 3 ? tau_cap : std::min(tau_cap, step / jerk);
  }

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

  std::vector<Trajectory::Segment> segments;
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
  Grid grid = std::move(attempt.grid);
  return TrajectoryBuilder::single(std::move(grid.points), std::move(segments), reversed,
                                   c.track_width, jerk_free_duration);
}

}  // namespace tread::detail
