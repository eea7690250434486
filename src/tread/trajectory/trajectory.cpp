#include "tread/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "time_parameterization.hpp"
#include "tread/detail/sorted_search.hpp"
#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"

namespace tread {
namespace {

std::string rounded(double x) { return format_number(std::round(x * 1e6) / 1e6); }

void validate_against_path(const Constraints& c, const Path& path) {
  for (std::size_t i = 0; i < c.velocity_zones.size(); ++i) {
    const double start = c.velocity_zones[i].start_distance;
    if (!(start < path.length())) {
      throw_invalid("velocity_zones[" + std::to_string(i) + "].start_distance",
                    "< the path length " + format_number(path.length()) + " m", start);
    }
  }
}

// u = v² of a one-part trajectory at the sorted arc lengths of `at`: linear in s on each of its
// constant-acceleration pieces (eq. 4).
std::vector<double> speed_squared_at(const Trajectory& t, std::span<const Trajectory::GridPoint> at) {
  const std::span<const Trajectory::Segment> pieces = TrajectoryBuilder::segments(t);
  std::vector<double> out(at.size());
  std::size_t q = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    while (q + 2 < pieces.size() && pieces[q + 1].s <= at[i].s) ++q;
    const Trajectory::Segment& p = pieces[q];
    out[i] = std::max(p.v * p.v + 2.0 * p.a * (at[i].s - p.s), 0.0);
  }
  return out;
}

// `divide_everywhere`: divide every path segment where a limit can bind, even where no motion comes
// near it (eq. 14d does not apply).
Trajectory generate_jerk_free(const Path& path, const Constraints& c, bool reversed, bool divide_everywhere = false) {
  std::vector<double> splits = detail::zone_splits(c, path.length());
  const bool wheel_acceleration = std::isfinite(c.max_wheel_acceleration);
  // With wheel acceleration rows a segment's constant acceleration must serve both of its ends,
  // so that mode keeps a fine grid; otherwise the grid is as coarse as the limits allow (eq. 14a).
  // The fine grid is closer to the optimum, so that an extra limit never shortens the motion the
  // fine mode is capped by the coarse mode's plan without that limit, on a grid that holds every
  // node of it (eq. 14b). (Divided everywhere, as this mode's grid was before eq. 14d: the plan is
  // the same, and its nodes are splits here.)
  std::optional<Trajectory> ceiling;
  if (wheel_acceleration) {
    Constraints without = c;
    without.max_wheel_acceleration = Constraints::kNoLimit;
    try {
      ceiling = generate_jerk_free(path, without, reversed, true);
    } catch (const InvalidArgument&) {
      // Infeasible without the limit: the solve below names the constraint.
    }
    if (ceiling) {
      const std::span<const Trajectory::GridPoint> nodes = TrajectoryBuilder::grid(*ceiling);
      for (std::size_t i = 1; i + 1 < nodes.size(); ++i) splits.push_back(nodes[i].s);
      std::sort(splits.begin(), splits.end());
      splits.erase(std::unique(splits.begin(), splits.end(),
                               [](double a, double b) { return b - a <= 1e-9; }),
                   splits.end());
    }
  }
  const double spacing = wheel_acceleration ? detail::kFineGridSpacing : std::numeric_limits<double>::infinity();
  // Without wheel rows, segments where no motion comes near a curvature limit stay whole (eq. 14d).
  // An infeasible request is planned again on the grid divided everywhere, so that its message
  // names the limit and distance it always has.
  if (!wheel_acceleration && !divide_everywhere) {
    const std::vector<double> peaks = detail::segment_peaks(path, c);
    if (!peaks.empty()) {
      try {
        return detail::plan_on_grid(detail::build_grid(path, splits, c, spacing, {}, peaks), path, c, reversed, nullptr);
      } catch (const InvalidArgument&) {
      }
    }
  }
  return detail::plan_on_grid(detail::build_grid(path, splits, c, spacing), path, c, reversed,
                              ceiling ? &*ceiling : nullptr);
}

}  // namespace

namespace detail {

// The jerk-free plan on `grid` (eq. 5-13), capped by `ceiling`'s speeds where given (eq. 14b).
Trajectory plan_on_grid(Grid grid, const Path& path, const Constraints& c, bool reversed,
                        const Trajectory* ceiling) {
  const bool wheel_acceleration = std::isfinite(c.max_wheel_acceleration);
  const SegmentBounds bounds = segment_bounds(grid, c);
  const std::size_t n = grid.size();
  SolveInput in;
  in.grid = &grid;
  in.constraints = &c;
  in.path = &path;
  in.node_bound.resize(n);
  // A node is bounded by the chords of both segments that meet there (eq. 10).
  in.node_bound[0] = bounds.start[0];
  for (std::size_t i = 1; i + 1 < n; ++i) in.node_bound[i] = std::min(bounds.end[i - 1], bounds.start[i]);
  in.node_bound[n - 1] = bounds.end[n - 2];
  if (ceiling) {
    const std::vector<double> cap = speed_squared_at(*ceiling, grid.points);
    // (Not at the ends: their speeds are the requested ones.)
    for (std::size_t i = 1; i + 1 < n; ++i) in.node_bound[i] = std::min(in.node_bound[i], cap[i]);
  }
  in.wheel_acceleration_rows = wheel_acceleration;
  const Plan plan = solve(in);
  return make_trajectory(std::move(grid), plan, c, reversed, in.wheel_acceleration_rows ? nullptr : &bounds,
                         &in.node_bound);
}

}  // namespace detail

Trajectory TrajectoryBuilder::single(std::vector<Trajectory::GridPoint> grid,
                                     std::vector<Trajectory::Segment> segments, bool reversed,
                                     double track_width, double jerk_free_duration) {
  Trajectory out;
  Trajectory::Part part;
  part.duration = segments.back().t;
  part.length = grid.back().s;
  part.reversed = reversed;
  part.half_track = track_width / 2.0;
  part.grid = std::move(grid);
  part.segments = std::move(segments);
  out.duration_ = part.duration;
  out.length_ = part.length;
  out.jerk_free_duration_ = jerk_free_duration;
  out.parts_.push_back(std::move(part));
  return out;
}

Trajectory Trajectory::generate(const Path& path, const Constraints& constraints) {
  constraints.validate();
  validate_against_path(constraints, path);
  const bool reversed = constraints.reversed || path.reversed();
  if (std::isfinite(constraints.max_jerk)) {
    Constraints jerk_free = constraints;
    jerk_free.max_jerk = Constraints::kNoLimit;
    const double optimum = generate_jerk_free(path, jerk_free, reversed).duration();
    return detail::make_jerk_limited(path, constraints, reversed, optimum);
  }
  return generate_jerk_free(path, constraints, reversed);
}

Trajectory Trajectory::join(std::span<const Trajectory> parts) {
  if (parts.empty()) throw_invalid("parts size", "at least 1", 0.0);
  constexpr double kVelocityTolerance = 1e-9;
  constexpr double kPositionTolerance = 1e-6;
  constexpr double kHeadingTolerance = 1e-6;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const TrajectoryState end = parts[i - 1].end_state();
    const TrajectoryState start = parts[i].start_state();
    const std::string name = "parts[" + std::to_string(i) + "]";
    const std::string previous = "parts[" + std::to_string(i - 1) + "]";
    if (!(std::abs(start.velocity - end.velocity) <= kVelocityTolerance)) {
      throw_invalid(name + " start velocity",
                    "equal to the end velocity of " + previous + " (" + rounded(end.velocity) +
                        " m/s) to chain the motion; generate it with start_velocity = the previous "
                        "end_velocity",
                    start.velocity);
    }
    const double gap = std::hypot(start.pose.x - end.pose.x, start.pose.y - end.pose.y);
    if (!(gap <= kPositionTolerance)) {
      throw_invalid(name + " start position offset", "<= 1e-6 m from the end of " + previous +
                        " (" + rounded(end.pose.x) + ", " + rounded(end.pose.y) + ")",
                    std::round(gap * 1e9) / 1e9);
    }
    if (!(std::abs(angle_difference(start.pose.heading, end.pose.heading)) <= kHeadingTolerance)) {
      throw_invalid(name + " start heading",
                    "equal to the end heading of " + previous + " (" + rounded(end.pose.heading) + " rad)",
                    start.pose.heading);
    }
    const double w0 = parts[i - 1].parts_.front().half_track * 2.0;
    const double w1 = parts[i].parts_.front().half_track * 2.0;
    if (w0 != w1) {
      throw_invalid(name + " track_width", "equal to the track_width of " + previous + " (" +
                        format_number(w0) + " m)", w1);
    }
  }
  Trajectory out;
  for (const Trajectory& trajectory : parts) {
    for (const Part& part : trajectory.parts_) {
      Part copy = part;
      copy.t_offset += out.duration_;
      copy.s_offset += out.length_;
      out.parts_.push_back(std::move(copy));
    }
    out.duration_ += trajectory.duration_;
    out.length_ += trajectory.length_;
    out.jerk_free_duration_ += trajectory.jerk_free_duration_;
  }
  return out;
}

Trajectory Trajectory::then(const Trajectory& next) const {
  const Trajectory both[] = {*this, next};
  return join(both);
}

std::size_t Trajectory::size() const noexcept {
  std::size_t n = 0;
  for (const Part& part : parts_) n += part.segments.size() - 1;
  return n;
}

TrajectoryState Trajectory::sample_part(const Part& part, double t, std::size_t& hint) const noexcept {
  const std::vector<Segment>& segs = part.segments;
  const std::vector<GridPoint>& grid = part.grid;
  t = std::clamp(t, 0.0, part.duration);
  // The piece holding t: the last with start time <= t (the terminal entry at t = duration).
  const std::size_t k = detail::last_index_at_or_below(
      segs.size(), [&segs](std::size_t i) { return segs[i].t; }, t, hint);
  hint = k;
  const Segment& seg = segs[k];
  const double tau = t - seg.t;
  // Closed-form motion along s (eq. 4 and eq. 18): exact between stored states.
  double s = seg.s + tau * (seg.v + tau * (seg.a / 2.0 + tau * seg.j / 6.0));
  double v = seg.v + tau * (seg.a + tau * seg.j / 2.0);
  const double a = seg.a + tau * seg.j;
  if (k + 1 < segs.size()) s = std::min(s, segs[k + 1].s);
  s = std::max(s, seg.s);
  v = std::max(v, 0.0);

  std::size_t g = std::min(seg.grid, grid.size() - 2);
  while (g + 2 < grid.size() && grid[g + 1].s < s) ++g;
  const GridPoint& p0 = grid[g];
  const GridPoint& p1 = grid[g + 1];
  const double ds = p1.s - p0.s;
  const double f = std::clamp((s - p0.s) / ds, 0.0, 1.0);
  // The path's own interpolation (Path::sample_at_distance): the cubic Hermite of a node pair
  // inside one path segment is that segment's cubic.
  const HermiteBasis basis(ds, f);
  const CubicAt curve = basis(p0.curvature, p0.dcurvature, p1.curvature, p1.dcurvature);
  const double kappa = curve.value;
  const double dkappa = curve.slope;
  const double turn = angle_difference(p1.heading, p0.heading);
  double heading = wrap_angle(p0.heading + basis(0.0, p0.dheading, turn, p1.dheading).value);
  const double sign = part.reversed ? -1.0 : 1.0;
  if (part.reversed) heading += kPi;

  TrajectoryState out;
  out.t = t + part.t_offset;
  out.s = s + part.s_offset;
  out.pose = Pose2::make(p0.x + (p1.x - p0.x) * f, p0.y + (p1.y - p0.y) * f, heading);
  out.velocity = sign * v;
  out.acceleration = sign * a;
  out.jerk = sign * seg.j;
  out.curvature = sign * kappa;
  // ω = v κ in either direction; α = dω/dt = a κ + v² dκ/ds (eq. 3).
  out.angular_velocity = v * kappa;
  const double angular_acceleration = a * kappa + v * v * dkappa;
  out.left_velocity = out.velocity - out.angular_velocity * part.half_track;
  out.right_velocity = out.velocity + out.angular_velocity * part.half_track;
  out.left_acceleration = out.acceleration - angular_acceleration * part.half_track;
  out.right_acceleration = out.acceleration + angular_acceleration * part.half_track;
  return out;
}

TrajectoryState Trajectory::sample(double t) const noexcept {
  std::size_t hint = 0;
  if (!parts_.empty()) hint = parts_.front().segments.size() / 2;
  return sample(t, hint);
}

TrajectoryState Trajectory::sample(double t, std::size_t& hint) const noexcept {
  if (!(t > 0.0)) t = 0.0;
  if (parts_.size() == 1) return sample_part(parts_.front(), t, hint);
  // The end exactly (t - t_offset could fall short of the last part's duration by rounding).
  if (t >= duration_) return sample_part(parts_.back(), parts_.back().duration, hint);
  // The last part starting at or before t.
  std::size_t p = parts_.size() - 1;
  while (p > 0 && parts_[p].t_offset > t) --p;
  return sample_part(parts_[p], t - parts_[p].t_offset, hint);
}

void Trajectory::sample_many(std::span<const double> times, std::span<TrajectoryState> out) const noexcept {
  const std::size_t n = std::min(times.size(), out.size());
  std::size_t hint = 0;  // bulk times are usually increasing: each search starts at the last piece
  for (std::size_t i = 0; i < n; ++i) out[i] = sample(times[i], hint);
}

double Trajectory::time_at_distance(double s) const noexcept {
  std::size_t hint = 0;
  if (!parts_.empty()) hint = parts_.front().segments.size() / 2;
  return time_at_distance(s, hint);
}

double Trajectory::time_at_distance(double s, std::size_t& hint) const noexcept {
  if (!(s > 0.0)) return 0.0;
  s = std::min(s, length_);
  std::size_t p = 0;
  while (p + 1 < parts_.size() && parts_[p + 1].s_offset < s) ++p;
  const Part& part = parts_[p];
  const double local = std::min(s - part.s_offset, part.length);
  const std::vector<Segment>& segs = part.segments;
  // The piece whose end reaches local: the last starting strictly before it.
  if (!(segs.front().s < local)) return part.t_offset;
  const std::size_t k = detail::last_index_at_or_below(
      segs.size(), [&segs](std::size_t i) { return segs[i].s; }, local, hint, /*strict=*/true);
  hint = k;
  const Segment& seg = segs[k];
  const double span_t = segs[k + 1].t - seg.t;
  const double target = local - seg.s;
  double tau = 0.0;
  if (seg.j == 0.0) {
    // Inverse of eq. 4, in the form without cancellation.
    const double disc = std::max(seg.v * seg.v + 2.0 * seg.a * target, 0.0);
    const double denominator = seg.v + std::sqrt(disc);
    tau = denominator > 0.0 ? 2.0 * target / denominator : span_t;
  } else {
    // s(τ) is monotone on the piece: safeguarded Newton on [0, span_t].
    double lo = 0.0;
    double hi = span_t;
    tau = 0.5 * span_t;
    for (int iteration = 0; iteration < 60; ++iteration) {
      const double value = tau * (seg.v + tau * (seg.a / 2.0 + tau * seg.j / 6.0)) - target;
      if (value > 0.0) hi = tau; else lo = tau;
      const double slope = seg.v + tau * (seg.a + tau * seg.j / 2.0);
      double next = slope > 0.0 ? tau - value / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - tau) <= 1e-15 * std::max(1.0, span_t)) {
        tau = next;
        break;
      }
      tau = next;
    }
  }
  return part.t_offset + seg.t + std::clamp(tau, 0.0, span_t);
}

}  // namespace tread
