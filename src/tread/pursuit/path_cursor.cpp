#include "tread/pursuit/path_cursor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "tread/error.hpp"

namespace tread {
namespace {

// Unit tangent of the path's last segment (the direction of its extension), or of its heading
// when the last segment is degenerate.
Vec2 end_tangent(const Path& path) noexcept {
  const PathSample end = path.sample(path.size() - 1);
  return {std::cos(end.heading), std::sin(end.heading)};
}

// The straight continuation of an end sample by `along` meters in direction `unit`, reported at
// arc length s (beyond either end the path continues straight, with no curvature).
PathSample straight_from(PathSample out, Vec2 unit, double along, double s) noexcept {
  const Vec2 p = out.point() + unit * along;
  out.s = s;
  out.x = p.x;
  out.y = p.y;
  out.curvature = 0.0;
  out.dcurvature = 0.0;
  return out;
}

}  // namespace

double arc_curvature(const Pose2& pose, Vec2 target) noexcept {
  const Vec2 local = pose.inverse_transform_point(target);
  const double d2 = local.squared_norm();
  if (!(std::isfinite(d2) && d2 > 1e-18)) return 0.0;
  return 2.0 * local.y / d2;
}

PathSample extended_sample(const Path& path, double s) noexcept {
  std::size_t hint = path.size() / 2;
  return extended_sample(path, s, hint);
}

PathSample extended_sample(const Path& path, double s, std::size_t& hint) noexcept {
  const double length = path.length();
  if (s > length) return straight_from(path.sample(path.size() - 1), end_tangent(path), s - length, s);
  if (s < 0.0) {
    const PathSample start = path.sample(0);
    return straight_from(start, {std::cos(start.heading), std::sin(start.heading)}, s, s);
  }
  return path.sample_at_distance(std::isnan(s) ? 0.0 : s, hint);
}

PathCursor::PathCursor(double search_window, double recovery_distance, double recovery_window)
    : search_window_(search_window),
      recovery_distance_(recovery_distance),
      recovery_window_(recovery_window) {
  require_positive("search_window", search_window);
  if (!(recovery_distance > 0.0)) {
    throw_invalid("recovery_distance", "> 0 (inf: never search the recovery window)",
                  recovery_distance);
  }
  require_positive("recovery_window", recovery_window);
}

PathCursor::Candidate PathCursor::nearest_reachable(const Path& path, Vec2 position,
                                                    std::size_t first, std::size_t last) const noexcept {
  // docs/pursuit.md, "Progress" (eq. 8): a point P(s) is a candidate only if the path between
  // it and the progress P(s_p) is nearly straight, |s - s_p| <= k |P(s) - P(s_p)|: the robot
  // can have driven (or been pushed along) it in one step. A route that comes back near itself
  // has far more path between its two passes than their distance, so the progress neither
  // jumps ahead to a later pass nor back to an earlier one (which would make the robot drive
  // that part again).
  const auto xs = path.x();
  const auto ys = path.y();
  const auto arc = path.s();
  Candidate best{first, std::numeric_limits<double>::infinity()};
  for (std::size_t i = first; i <= last; ++i) {
    const Vec2 a{xs[i], ys[i]};
    const Vec2 d = Vec2{xs[i + 1], ys[i + 1]} - a;
    const double length_squared = d.squared_norm();
    double t = length_squared > 0.0 ? (position - a).dot(d) / length_squared : 0.0;
    if (!(t > 0.0)) t = 0.0;
    if (t > 1.0) t = 1.0;
    const Vec2 foot = a + d * t;
    const double squared = (position - foot).squared_norm();
    if (!(squared < best.squared)) continue;
    const double s = arc[i] + t * (arc[i + 1] - arc[i]);
    if (std::abs(s - progress_s_) > kMaxPathPerChord * distance(foot, progress_point_)) continue;
    best = {i, squared};
  }
  return best;
}

CursorClosest PathCursor::closest(const Path& path, Vec2 position) noexcept {
  CursorClosest out;
  if (!std::isfinite(position.x) || !std::isfinite(position.y)) {
    out.closest.sample = path.sample(index_);
    out.closest.index = index_;
    out.closest.distance = std::numeric_limits<double>::quiet_NaN();
    out.closest.cross_track_error = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  if (!started_) {
    progress_point_ = path.sample(0).point();
    started_ = true;
  }
  const auto arc = path.s();
  const std::size_t last = path.size() - 2;
  const std::size_t first = std::min(index_, last);
  // The forward window: the segments that start within search_window of the progress's segment.
  std::size_t end = first;
  while (end < last && arc[end + 1] < arc[first] + search_window_) ++end;
  out.visited_segments = end - first + 1;
  Candidate best = nearest_reachable(path, position, first, end);
  if (std::sqrt(best.squared) > recovery_distance_) {
    // Off the path: the bounded recovery window, both ways around the progress (eq. 8 applies
    // there too). Never the whole path: the nearest point of the whole path may be another leg
    // of the route, one the robot has not driven to yet (or has driven already).
    std::size_t begin = first;
    while (begin > 0 && arc[begin] > progress_s_ - recovery_window_) --begin;
    std::size_t stop = first;
    while (stop < last && arc[stop + 1] < progress_s_ + recovery_window_) ++stop;
    const Candidate wide = nearest_reachable(path, position, begin, stop);
    out.visited_segments += stop - begin + 1;
    out.recovery_search = true;
    if (wide.squared < best.squared) best = wide;
  }
  // The ClosestPoint of the chosen segment (one segment: a zero window).
  out.closest = path.closest_forward(position, best.index, 0.0,
                                     std::numeric_limits<double>::infinity());
  // Re-acquired behind the window (the robot was pushed back): the lookahead restarts there.
  if (out.recovery_search && out.closest.index < first) lookahead_s_ = -1.0;
  index_ = out.closest.index;
  progress_s_ = out.closest.sample.s;
  progress_point_ = out.closest.sample.point();
  return out;
}

bool PathCursor::reachable_from(const Path& path, double closest_s,
                                const LookaheadPoint& point) const noexcept {
  // The lookahead point obeys eq. 8 too, with a looser bound (on the path, the crossing is a
  // lookahead distance from the robot however tight the turn): a circle crossing on a later pass
  // of the route (the return leg of a hairpin narrower than 3 L, say) is much farther along the
  // path than it is from the progress point, and would steer the robot across the part between.
  const Vec2 from = started_ && closest_s == progress_s_ ? progress_point_
                                                         : path.sample_at_distance(closest_s).point();
  return point.s - closest_s <= kMaxLookaheadPathPerChord * distance(point.point, from);
}

LookaheadPoint PathCursor::lookahead(const Path& path, Vec2 position, double radius,
                                     double closest_s) noexcept {
  const double length = path.length();
  if (!std::isfinite(closest_s)) closest_s = lookahead_s_ > 0.0 ? lookahead_s_ : 0.0;
  const double min_s = std::max(closest_s, lookahead_s_);
  const bool usable = std::isfinite(position.x) && std::isfinite(position.y) &&
                      std::isfinite(radius) && radius > 0.0;
  std::optional<LookaheadPoint> found;
  if (usable && min_s < length) {
    const double max_s = min_s + 3.0 * radius;
    if (auto hit = path.circle_intersection(position, radius, min_s, max_s, lookahead_hint_)) {
      found = LookaheadPoint{hit->point(), hit->s, hit->heading, LookaheadSource::intersection};
    }
  }
  if (found && !reachable_from(path, closest_s, *found)) found.reset();
  if (usable && !found && min_s + 3.0 * radius >= length) {
    // The extension E + t u (t >= 0) past the end: the exit crossing |E + t u - c| = r.
    const PathSample end = path.sample(path.size() - 1);
    const Vec2 u = end_tangent(path);
    const Vec2 f = end.point() - position;
    const double b = f.dot(u);
    const double disc = b * b - (f.squared_norm() - radius * radius);
    if (disc >= 0.0) {
      const double t = -b + std::sqrt(disc);
      if (t >= std::max(0.0, min_s - length)) {
        found = LookaheadPoint{end.point() + u * t, length + t, end.heading,
                               LookaheadSource::extension};
      }
    }
  }
  if (found && !reachable_from(path, closest_s, *found)) found.reset();
  if (!found) {
    // No crossing ahead (or only one across a bend the robot has not driven, eq. 8): aim one
    // lookahead along the path, never behind the last point.
    const double step = usable ? radius : 0.0;
    double s = closest_s + step;
    LookaheadSource source = LookaheadSource::along_path;
    if (s < lookahead_s_) {
      s = lookahead_s_;
      source = LookaheadSource::held;
    }
    const PathSample p = extended_sample(path, s, lookahead_hint_);
    found = LookaheadPoint{p.point(), s, p.heading, source};
  }
  lookahead_s_ = found->s;
  return *found;
}

void PathCursor::reset() noexcept {
  index_ = 0;
  progress_s_ = 0.0;
  started_ = false;
  lookahead_s_ = -1.0;
  lookahead_hint_ = 0;
}

}  // namespace tread
