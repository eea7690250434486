#pragma once
/**
 * @file
 * Path: an immutable curve in the plane, stored as dense samples parameterized by arc length.
 *
 * Builders (quintic Hermite, cubic Bezier, injection + smoothing) make Paths; trajectories,
 * pursuit and plots read them. A Path never changes after it is built.
 */
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "tread/geometry/field.hpp"
#include "tread/geometry/pose2.hpp"
#include "tread/geometry/vec2.hpp"
#include "tread/path/params.hpp"

namespace tread {

/** The state of a path at one arc length. */
struct PathSample {
  double s = 0.0;           ///< arc length from the start, meters
  double x = 0.0;           ///< meters
  double y = 0.0;           ///< meters
  double heading = 0.0;     ///< tangent direction of travel along increasing s, radians in (-π, π]
  double curvature = 0.0;   ///< dheading/ds, 1/m (positive turning left)
  double dcurvature = 0.0;  ///< dcurvature/ds, 1/m² (0 where the builder does not know it)

  constexpr Vec2 point() const noexcept { return {x, y}; }
  constexpr Pose2 pose() const noexcept { return {x, y, heading}; }
  constexpr bool operator==(const PathSample&) const = default;
};

/** The nearest point of a path to a query point. */
struct ClosestPoint {
  PathSample sample;       ///< the nearest point, interpolated on the segment (not only a stored sample)
  std::size_t index = 0;   ///< index i of the segment [i, i+1] that holds it
  double distance = 0.0;   ///< distance from the query point, meters
  /** Signed lateral offset of the query point: positive when it lies left of the path, meters. */
  double cross_track_error = 0.0;
};

/** A value and its arc-length derivative at one point between two samples. */
struct CubicAt {
  double value = 0.0;
  double slope = 0.0;  ///< d(value)/ds
};

/**
 * The cubic Hermite through values y0, y1 with arc-length derivatives dy0, dy1 at the ends of a
 * step of length ds, at fraction t in [0, 1]. A Path interpolates its curvature this way (with
 * dκ/ds) and its heading (with κ), so a path sampled every few centimetres still carries them to
 * ~1e-6 (docs/paths.md, "Interpolation"). Where a builder does not know dκ/ds (0 at both ends)
 * the curvature is a smooth step between the two values.
 */
constexpr CubicAt cubic_hermite(double y0, double dy0, double y1, double dy1, double ds, double t) noexcept;

/** The cubic Hermite basis at fraction t of a step of length ds: evaluates several cubics there. */
struct HermiteBasis {
  double ds = 1.0;
  double h00 = 1.0, h10 = 0.0, h01 = 0.0, h11 = 0.0;  // value weights of y0, ds dy0, y1, ds dy1
  double g00 = 0.0, g10 = 1.0, g11 = 0.0;             // slope weights of (y0 - y1) / ds, dy0, dy1

  constexpr HermiteBasis(double step, double t) noexcept : ds(step) {
    const double t2 = t * t;
    const double t3 = t2 * t;
    h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    h10 = t3 - 2.0 * t2 + t;
    h01 = 3.0 * t2 - 2.0 * t3;
    h11 = t3 - t2;
    g00 = 6.0 * (t2 - t);
    g10 = 3.0 * t2 - 4.0 * t + 1.0;
    g11 = 3.0 * t2 - 2.0 * t;
  }
  /** The cubic through y0, y1 with arc-length derivatives dy0, dy1 at the step's ends. */
  constexpr CubicAt operator()(double y0, double dy0, double y1, double dy1) const noexcept {
    return {h00 * y0 + h10 * ds * dy0 + h01 * y1 + h11 * ds * dy1,
            g00 * (y0 - y1) / ds + g10 * dy0 + g11 * dy1};
  }
};

constexpr CubicAt cubic_hermite(double y0, double dy0, double y1, double dy1, double ds, double t) noexcept {
  return HermiteBasis(ds, t)(y0, dy0, y1, dy1);
}

/** The raw arrays a Path is built from (one entry per sample). */
struct PathSamples {
  std::vector<double> s, x, y, heading, curvature, dcurvature;
};

/**
 * An immutable arc-length-parameterized curve.
 *
 * The builders place samples adaptively (at most 10 cm apart, the polyline within 0.1 mm of the
 * curve by default). Queries interpolate position linearly between samples, heading and
 * curvature by cubic_hermite().
 * `reversed()` marks a path the robot drives backwards: the geometry and `heading` still describe
 * the direction of travel; consumers (trajectories, pursuit) face the robot the other way.
 * @code
 * tread::Path path = tread::Path::quintic({{0, 0, 0}, {2, 1, 0}});
 * tread::PathSample mid = path.sample_at_distance(path.length() / 2);
 * auto nearest = path.closest({1.0, 0.8});
 * @endcode
 */
class Path {
 public:
  /**
   * Builds a path from sample arrays.
   * @param samples equal-length arrays, at least 2 samples, s starting at 0 and strictly
   *        increasing, every value finite; x and y in [-1e6, 1e6] m, curvature in [-1e6, 1e6] 1/m.
   * @param knot_s arc length at each waypoint the path was built from (for diagnostics that name
   *        a waypoint segment); may be empty, otherwise non-decreasing within [0, length].
   * @param reversed true when the robot drives this path backwards.
   * @param curvature_tolerance how far the curve the samples come from may be from the path's
   *        curvature interpolation, as a fraction of (1 + |κ|), 1/m: 0 when the samples are the
   *        geometry itself; builders pass their sampling goal (kPathCurvatureTolerance).
   *        Trajectories keep twice this in reserve. Finite and >= 0.
   * @throws InvalidArgument naming the array and index that breaks a rule.
   */
  static Path from_samples(PathSamples samples, std::vector<double> knot_s = {}, bool reversed = false,
                           double curvature_tolerance = 0.0);

  /**
   * Curvature-continuous quintic Hermite spline through poses (heading = direction of travel),
   * sampled every <= params.spacing meters (QuinticHermiteSpline; docs/paths.md). With two poses
   * and default params the geometry is WPILib's quintic spline. knot_s holds each pose's arc length.
   * @param poses at least 2, finite, consecutive positions at least 1e-6 m apart.
   * @throws InvalidArgument naming the parameter, the value and the waypoint index (also for a
   *         segment with a cusp).
   */
  static Path quintic(const std::vector<Pose2>& poses, const QuinticParams& params = {});

  /**
   * Cubic Bezier chain from a flat list of 3n + 1 points [anchor, next control, previous
   * control, anchor, ...] (meters), evaluated by De Casteljau and sampled every <= params.spacing
   * meters (CubicBezierChain). knot_s holds each anchor's arc length.
   * @throws InvalidArgument naming the parameter, the value and the anchor as "(waypoint k)".
   */
  static Path bezier(const std::vector<Vec2>& points, const BezierParams& params = {});

  /** Cubic Bezier chain from anchors with their control points (PathPlanner's waypoints). */
  static Path bezier(const std::vector<BezierWaypoint>& waypoints, const BezierParams& params = {});

  /**
   * Point injection along the polyline through points, then gradient-descent smoothing with both
   * endpoints fixed (smooth_polyline(), which also reports the iteration count).
   * @throws InvalidArgument for bad points or for weights outside the stable range
   *         (weight_data > 0, weight_smooth >= 0, weight_data + 2 weight_smooth < 2).
   */
  static Path smoothed(const std::vector<Vec2>& points, const SmoothingParams& params = {});

  /** Total arc length, meters. */
  double length() const noexcept;
  /** Number of stored samples. */
  std::size_t size() const noexcept;
  /** True when the robot drives this path backwards. */
  bool reversed() const noexcept;
  /** How far the builder's curve may be from the path's curvature, × (1 + |κ|), 1/m (from_samples()). */
  double curvature_tolerance() const noexcept;
  /** The same geometry with the reversed flag set to value. */
  Path with_reversed(bool value) const;

  /**
   * This path on the other alliance's side of a mirrored field: every sample reflected about the
   * centre line x = field.length / 2 (tread/geometry/field.hpp): x -> length - x, heading ->
   * π - heading, curvature and dcurvature change sign; s, the knots and the reversed flag are
   * kept, so the result is exactly as long and as smooth. mirrored(f).mirrored(f) is this path.
   * @throws InvalidArgument for a field size that is not finite and > 0.
   */
  Path mirrored(const FieldSize& field) const;
  /**
   * This path on the other alliance's side of a rotationally symmetric field: every sample
   * rotated 180° about the field's centre point: (x, y) -> (length - x, width - y), heading ->
   * heading + π; curvature, dcurvature, s, the knots and the reversed flag are kept.
   * @throws InvalidArgument for a field size that is not finite and > 0.
   */
  Path flipped(const FieldSize& field) const;

  std::span<const double> s() const noexcept;
  std::span<const double> x() const noexcept;
  std::span<const double> y() const noexcept;
  std::span<const double> heading() const noexcept;
  std::span<const double> curvature() const noexcept;
  std::span<const double> dcurvature() const noexcept;
  /** Arc length of each waypoint the builder used (empty if unknown), meters. */
  std::span<const double> knot_s() const noexcept;
  /** Index of the waypoint segment containing arc length s (0 if no knots are known). */
  std::size_t segment_at_distance(double s) const noexcept;

  /** The stored sample i (no interpolation); i is clamped to the last sample. */
  PathSample sample(std::size_t i) const noexcept;
  /** The state at arc length s, interpolated; s is clamped to [0, length]. */
  PathSample sample_at_distance(double s) const noexcept;
  /**
   * As sample_at_distance(s), but the segment is searched outward from hint (a segment index,
   * updated to the one found): O(1) when s moves a little between calls, as it does per tick.
   */
  PathSample sample_at_distance(double s, std::size_t& hint) const noexcept;

  /**
   * Nearest point of the whole path to point: every stored segment [i, i+1] is projected on
   * (exact on the polyline, not only the nearest stored sample). Cost O(size()); use
   * closest_forward() per tick.
   * @param point query point, meters. A non-finite point gives a non-finite distance.
   * @return the nearest point; ties go to the lowest arc length. cross_track_error is ±distance
   *         (positive when point lies left of the direction of travel), except beyond either end
   *         of the path, where it is the lateral component only (the offset perpendicular to the
   *         end segment).
   */
  ClosestPoint closest(Vec2 point) const noexcept;

  /**
   * Nearest point searched forward only, from segment start_index over window_length meters of
   * path (the monotone arc-length assumption of pure pursuit: the robot's nearest point never
   * moves backwards). Allocation-free.
   *
   * Searched: the segments [i, i+1] for i = start_index, start_index + 1, ... while
   * s[i] < s[start_index] + window_length (at least one segment, never past the end): the window
   * rounded up to whole segments, so the cost is the samples in the window + 1 segment
   * projections whatever the path length.
   * start_index is clamped to the last segment; a negative or NaN window_length searches one
   * segment.
   *
   * Fallback: if the best point found is farther than recovery_distance from point (the robot
   * was pushed off the path, or the window lost it), the result of the global closest() is
   * returned instead; that call costs O(size()), and may move backwards. Pass
   * recovery_distance = infinity to never fall back (NaN never falls back either).
   *
   * @param point query point, meters.
   * @param start_index segment to start from, usually the previous result's index.
   * @param window_length meters of path to search ahead of s[start_index].
   * @param recovery_distance meters; a windowed result farther than this triggers the global search.
   * @return the nearest point in the window (or globally, after a fallback); cross_track_error
   *         as in closest().
   */
  ClosestPoint closest_forward(Vec2 point, std::size_t start_index, double window_length,
                               double recovery_distance) const noexcept;

  /**
   * The first intersection, at arc length >= min_s, of the circle (center, radius) with the path,
   * found by line-segment/circle intersection on the stored segments: the point E + t d of the
   * segment from E with direction d where |E + t d - center| = radius, 0 <= t <= 1. Segments are
   * visited in order of increasing arc length; within a segment the crossing with the smaller t
   * that lies at or after min_s wins. Cost O(log size()) to find min_s plus one projection per
   * segment until a crossing is found: O(size()) in the worst case (no crossing); use the bounded
   * overload per tick.
   * @param center circle center, meters (usually the robot position); a coordinate outside
   *        [-1e6, 1e6] gives std::nullopt (the Python face raises ValueError).
   * @param radius circle radius, meters (usually the lookahead distance); outside [1e-6, 1e6]
   *        (or non-finite) gives std::nullopt.
   * @param min_s arc length to start from, meters (usually the closest point's s); clamped to
   *        [0, length].
   * @return the intersection point (interpolated sample), or std::nullopt if the circle does not
   *         cross the path ahead.
   */
  std::optional<PathSample> circle_intersection(Vec2 center, double radius, double min_s) const noexcept;

  /**
   * As circle_intersection(center, radius, min_s), but searches only the arc-length range
   * [min_s, max_s]: cost O(log size()) + one segment test per sample in the range, independent
   * of the path length beyond max_s. Allocation-free.
   * @param max_s last arc length searched, meters; values below min_s search nothing.
   * @return the first crossing with min_s <= s <= max_s, or std::nullopt.
   */
  std::optional<PathSample> circle_intersection(Vec2 center, double radius, double min_s,
                                                double max_s) const noexcept;
  /**
   * As the bounded circle_intersection, but the segment holding min_s is searched outward from
   * hint (a segment index, updated): the whole call then costs O(1 + window) per tick.
   */
  std::optional<PathSample> circle_intersection(Vec2 center, double radius, double min_s, double max_s,
                                                std::size_t& hint) const noexcept;

  /** The state at parameter t in [0, 1] along the stored segment [i, i+1] (i < size() - 1). */
  PathSample interpolate(std::size_t i, double t) const noexcept;

 private:
  Path() = default;
  ClosestPoint closest_on_segments(Vec2 point, std::size_t first, std::size_t last) const noexcept;
  ClosestPoint make_closest(Vec2 point, std::size_t i, double t) const noexcept;
  PathSamples samples_;
  std::vector<double> knot_s_;
  bool reversed_ = false;
  double curvature_tolerance_ = 0.0;
};

}  // namespace tread
