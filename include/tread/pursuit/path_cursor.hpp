#pragma once
/**
 * @file
 * The geometry of pure pursuit on a Path: the curvature of the arc to a target point, the path
 * extended along its final tangent, and PathCursor, which keeps the closest point and the
 * lookahead point moving forward along the path at a per-tick cost independent of its length.
 */
#include <cstddef>
#include <limits>

#include "tread/geometry/pose2.hpp"
#include "tread/geometry/vec2.hpp"
#include "tread/path/path.hpp"

namespace tread {

/**
 * Curvature of the circular arc that leaves pose tangent to its heading and passes through
 * target: κ = 2 y / d², with y the target's lateral offset in the robot frame (left positive) and
 * d its distance (docs/pursuit.md, eq. 1). Positive turns left.
 * @param pose robot pose (m, m, rad).
 * @param target point, m.
 * @return 1/m; 0 when the target is within 1e-9 m of the pose or an input is not finite.
 */
double arc_curvature(const Pose2& pose, Vec2 target) noexcept;

/**
 * The path's point at arc length s, continued along the final tangent past the end (and along
 * the initial tangent before the start): for s > length the point is end + (s - length) u, with
 * u the unit tangent at the end, and the sample keeps the end's heading with zero curvature.
 * @param path the path.
 * @param s arc length, m (NaN gives the start).
 */
PathSample extended_sample(const Path& path, double s) noexcept;
/** As extended_sample(path, s), searching the path from hint (a segment index, updated): O(1) per tick. */
PathSample extended_sample(const Path& path, double s, std::size_t& hint) noexcept;

/** Where a lookahead point came from. */
enum class LookaheadSource {
  intersection,  ///< the circle crossed the path ahead of the closest point
  extension,     ///< the circle crossed the path's extension past its end (final tangent)
  along_path,    ///< no crossing (robot farther than the lookahead from the path): the point
                 ///< one lookahead distance along the path from the closest point
  held,          ///< the new point would have been behind the last one, so the last one is kept
};

/** The point pure pursuit steers toward. */
struct LookaheadPoint {
  Vec2 point;           ///< m
  double s = 0.0;       ///< arc length of the point, m (> length() on the extension)
  double heading = 0.0; ///< path tangent there, rad
  LookaheadSource source = LookaheadSource::intersection;
};

/** The closest point found by a PathCursor, and what finding it cost. */
struct CursorClosest {
  ClosestPoint closest;             ///< the progress point (see PathCursor::closest)
  /**
   * Path segments projected on this tick (the forward window, plus the recovery window on a
   * recovery tick): the measure of the per-tick cost.
   */
  std::size_t visited_segments = 0;
  /**
   * The forward window found nothing within recovery_distance, so the recovery window around
   * the progress was searched too (bounded: never the whole path).
   */
  bool recovery_search = false;
};

/**
 * The progress of a pursuit along its path: the point of the path the robot has driven to, and
 * the arc length of the last lookahead point, which never moves backwards.
 *
 * The progress moves forward only over path the robot could have driven in one step: a point
 * s meters along the path must satisfy s - s_p <= kMaxPathPerChord |P(s) - P(s_p)|, the path
 * between it and the progress point P(s_p) nearly straight (docs/pursuit.md eq. 8). A route
 * that comes back near itself (a hairpin, a figure-eight's crossing, an out-and-back on one
 * line) has much more path between its two passes than their distance, so the progress never
 * jumps to the later pass, however near the robot is to it; it gets there by driving.
 *
 * Per tick: closest() projects the robot on at most search_window / spacing + 1 segments ahead
 * of the progress (the monotone arc-length assumption of pure pursuit), and, when none of them
 * is within recovery_distance (the robot was pushed off the path), also on the segments within
 * recovery_window of the progress either way, where it may also move back. lookahead()
 * intersects the lookahead circle with at most 3 L / spacing + 2 segments ahead of the closest
 * point (the bounded Path::circle_intersection). No cost grows with the path's length.
 *
 * The cursor does not hold the path: every call takes it, and must be given the same one.
 * @code
 * tread::PathCursor cursor{0.5, 0.3};
 * tread::CursorClosest c = cursor.closest(path, robot.translation());
 * tread::LookaheadPoint target = cursor.lookahead(path, robot.translation(), 0.4, c.closest.sample.s);
 * double kappa = tread::arc_curvature(robot, target.point);
 * @endcode
 */
class PathCursor {
 public:
  /**
   * Most path per meter of chord that the progress may move forward over in one tick (eq. 8):
   * 1.25 accepts a stretch that turns up to about 125° between its ends (a circular arc of
   * angle φ is φ / (2 sin(φ/2)) times its chord) and rejects a U-turn (π/2 = 1.57 times) or any
   * loop.
   */
  static constexpr double kMaxPathPerChord = 1.25;
  /**
   * The same bound for the lookahead point (eq. 9): 1.5 accepts a crossing up to about 165°
   * round a turn from the progress (a lookahead circle wider than a tight turn crosses it far
   * round) and rejects one on a later pass of the route, which has turned at least 180° (π/2).
   */
  static constexpr double kMaxLookaheadPathPerChord = 1.5;

  /**
   * @param search_window meters of path searched ahead of the progress per tick, finite and > 0.
   * @param recovery_distance when the forward window has no point this near (m, > 0; inf:
   *        never), the recovery window is searched too.
   * @param recovery_window meters of path searched either side of the progress on a recovery
   *        tick, finite and > 0.
   * @throws InvalidArgument "search_window must be finite and > 0, got 0",
   *         "recovery_distance must be > 0 (inf: never search the recovery window), got 0",
   *         "recovery_window must be finite and > 0, got 0".
   */
  PathCursor(double search_window, double recovery_distance, double recovery_window = 1.0);

  /**
   * The new progress: the nearest point of path to position among those the progress may move
   * to (eq. 8), in the forward window, or in the recovery window when the forward window has
   * none within recovery_distance. Its distance is the robot's distance from where it should be
   * on the route (never from another leg of it).
   * @param position m; a non-finite position returns the last closest segment's start unchanged
   *        (distance NaN) without moving the cursor.
   */
  CursorClosest closest(const Path& path, Vec2 position) noexcept;

  /**
   * The lookahead point: the first crossing, at arc length >= max(closest_s, last lookahead s),
   * of the circle (position, radius) with the path or its extension past the end, if the path
   * from closest_s to it turns less than a U-turn (eq. 9); otherwise the point
   * radius along the path from closest_s; never behind the last one.
   * @param position circle center, m (the robot).
   * @param radius lookahead distance, m, > 0.
   * @param closest_s arc length of this tick's closest point, m.
   */
  LookaheadPoint lookahead(const Path& path, Vec2 position, double radius, double closest_s) noexcept;

  /** Back to the start of the path. */
  void reset() noexcept;

  /** Segment index of the progress. */
  std::size_t index() const noexcept { return index_; }
  /** Arc length of the progress, m. */
  double progress() const noexcept { return progress_s_; }
  /** Arc length of the last lookahead point, m (negative before the first). */
  double lookahead_s() const noexcept { return lookahead_s_; }
  double search_window() const noexcept { return search_window_; }       ///< m
  double recovery_distance() const noexcept { return recovery_distance_; }  ///< m
  double recovery_window() const noexcept { return recovery_window_; }  ///< m

 private:
  struct Candidate {
    std::size_t index = 0;  // segment
    double squared = std::numeric_limits<double>::infinity();  // squared distance, m²
  };
  // Whether a lookahead point is within eq. 8 of the path's point at closest_s.
  bool reachable_from(const Path& path, double closest_s, const LookaheadPoint& point) const noexcept;
  // The nearest point on segments [first, last] the progress may move to (eq. 8).
  Candidate nearest_reachable(const Path& path, Vec2 position, std::size_t first,
                              std::size_t last) const noexcept;

  double search_window_;
  double recovery_distance_;
  double recovery_window_;
  std::size_t index_ = 0;
  double progress_s_ = 0.0;
  Vec2 progress_point_;   // P(progress_s_)
  bool started_ = false;  // progress_point_ is set (the first closest() sets it to the start)
  double lookahead_s_ = -1.0;
  std::size_t lookahead_hint_ = 0;  // segment of the last lookahead search, to start the next from
};

}  // namespace tread
