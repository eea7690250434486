#pragma once
/**
 * @file
 * Cubic Bezier chains evaluated by De Casteljau's algorithm (repeated linear interpolation, the
 * seed paper's construction), from control points as PathPlanner and path.jerryio store them.
 */
#include <array>
#include <cstddef>
#include <vector>

#include "tread/geometry/vec2.hpp"
#include "tread/path/arc_length.hpp"
#include "tread/path/params.hpp"
#include "tread/path/path.hpp"

namespace tread {

/**
 * A chain of cubic Bezier segments [P0, P1, P2, P3], each ending where the next begins.
 *
 * Joints are G1 when each anchor's two control points are collinear with it (PathPlanner keeps
 * them so); a chain with a kink is accepted (its heading jumps at that anchor; path.jerryio files
 * have kinks up to 137.5 degrees), a chain that turns back at an anchor by more than 170 degrees
 * (a PathPlanner reversal, 180) is rejected: split it into two paths there. A control point on its
 * anchor is accepted (the curve stays regular; the tangent there is the limit from inside).
 * @code
 * // A flat list [anchor, next control, prev control, anchor, ...], meters.
 * auto chain = tread::CubicBezierChain::from_points({{0, 0}, {1, 0}, {2, 1}, {3, 1}});
 * tread::Path path = chain.to_path();
 * @endcode
 */
class CubicBezierChain final : public ParametricCurve {
 public:
  /**
   * From a flat list of 3n + 1 points: anchor, next control, previous control, anchor, ... (the
   * PathPlanner `bezierPoints` / path.jerryio segment layout, meters).
   * @throws InvalidArgument for fewer than 2 anchors, a count that is not 3n + 1, a non-finite
   *         coordinate, consecutive anchors closer than 1e-6 m, a segment with a cusp, or a
   *         reversal at an anchor; messages name the anchor as "(waypoint k)".
   */
  static CubicBezierChain from_points(const std::vector<Vec2>& points);

  /**
   * From anchors with their control points (PathPlanner's `waypoints`: anchor, prevControl,
   * nextControl). prev_control of the first and next_control of the last waypoint are ignored;
   * every other control point must be given.
   * @throws InvalidArgument as from_points(), and for a missing interior control point.
   */
  static CubicBezierChain from_waypoints(const std::vector<BezierWaypoint>& waypoints);

  std::size_t segment_count() const noexcept override;
  /**
   * De Casteljau position and hodograph derivatives on segment k at u in [0, 1].
   * @pre segment < segment_count() and u in [0, 1] (unchecked: this runs in the sampler's inner
   *      loop; a segment past the end reads out of bounds). The Python face checks both.
   */
  CurveDerivatives evaluate(std::size_t segment, double u) const noexcept override;
  /** The four control points of segment k. @pre k < segment_count() (unchecked). */
  const std::array<Vec2, 4>& segment(std::size_t k) const noexcept;

  /**
   * Samples the chain adaptively (curve_to_path()): steps of at most spacing meters of arc
   * length, the polyline within tolerance meters of the curve.
   * @throws InvalidArgument if spacing is not finite and > 0, or tolerance not finite and >= 1e-9.
   */
  Path to_path(double spacing = kDefaultPathSpacing, bool reversed = false,
               double tolerance = kDefaultPathTolerance) const;

 private:
  static CubicBezierChain from_segments(std::vector<std::array<Vec2, 4>> segments);
  std::vector<std::array<Vec2, 4>> segments_;
};

}  // namespace tread
