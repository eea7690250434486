#pragma once
/**
 * @file
 * The geometry of pure pursuit on a Path: the curvature of the arc to a target point, the path
 * extended along its final tangent, and PathCursor, which keeps the closest point and the
 * lookahead point moving forward along the path at a per-tick cost independent of its length.
 */
#include <cstddef>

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
  ClosestPoint closest;             ///< the nearest point (see Path::closest_forward)
  /**
   * Path segments projected on this tick (the windowed search, plus size() - 1 after a global
   * search): the measure of the per-tick cost.
   */
  std::size_t visited_segments = 0;
  /** The window lost the robot (farther than recovery_distance) and the whole path was searched. */
  bool global_search = false;
};

/**
 * The monotone state of a pursuit along its path: the segment index of the last closest point
 * and the arc length of the last lookahead point, neither of which moves backwards (the seed
 * paper's monotone arc-length assumption), except that a global search after the robot was
 * pushed off the path restarts both where it is now.
 *
 * Per tick: closest() projects the robot on at most search_window / spacing + 1 segments ahead
 * of the last closest point (Path::closest_forward); lookahead() intersects the lookahead circle
 * with at most 3 L / spacing + 2 segments ahead of the closest point (the bounded
 * Path::circle_intersection). Neither cost grows with the path's length; only the recovery
 * search, which the robot triggers by leaving the path, does.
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
   * @param search_window meters of path searched ahead of the last closest point, finite and > 0.
   * @param recovery_distance a windowed closest point farther than this (m, > 0, inf: never)
   *        triggers a search of the whole path.
   * @throws InvalidArgument "search_window must be finite and > 0, got 0",
   *         "recovery_distance must be > 0 (inf: never search globally), got 0".
   */
  PathCursor(double search_window, double recovery_distance);

  /**
   * The closest point of path to position, searched forward from the last one.
   * @param position m; a non-finite position returns the last closest segment's start unchanged
   *        (distance NaN) without moving the cursor.
   */
  CursorClosest closest(const Path& path, Vec2 position) noexcept;

  /**
   * The lookahead point: the first crossing, at arc length >= max(closest_s, last lookahead s),
   * of the circle (position, radius) with the path or its extension past the end; without a
   * crossing, the point radius along the path from closest_s; never behind the last one.
   * @param position circle center, m (the robot).
   * @param radius lookahead distance, m, > 0.
   * @param closest_s arc length of this tick's closest point, m.
   */
  LookaheadPoint lookahead(const Path& path, Vec2 position, double radius, double closest_s) noexcept;

  /** Back to the start of the path. */
  void reset() noexcept;

  /** Segment index of the last closest point. */
  std::size_t index() const noexcept { return index_; }
  /** Arc length of the last lookahead point, m (negative before the first). */
  double lookahead_s() const noexcept { return lookahead_s_; }
  double search_window() const noexcept { return search_window_; }       ///< m
  double recovery_distance() const noexcept { return recovery_distance_; }  ///< m

 private:
  double search_window_;
  double recovery_distance_;
  std::size_t index_ = 0;
  double lookahead_s_ = -1.0;
  std::size_t lookahead_hint_ = 0;  // segment of the last lookahead search, to start the next from
};

}  // namespace tread
