#pragma once
/**
 * @file
 * Options of the Path builders (quintic Hermite, cubic Bezier, injection + smoothing), kept apart
 * from the builders so path.hpp can offer them as Path::quintic(), Path::bezier(), Path::smoothed().
 */
#include <cstddef>
#include <optional>
#include <vector>

#include "tread/geometry/vec2.hpp"

namespace tread {

/** Default largest arc-length step between the samples of an analytic path, meters. */
inline constexpr double kDefaultPathSpacing = 0.1;

/**
 * Default sampling tolerance of an analytic path, meters: the stored polyline stays within
 * 0.5 mm of the curve (docs/paths.md, "Adaptive sampling").
 */
inline constexpr double kDefaultPathTolerance = 5e-4;

/**
 * Curvature goal of the adaptive sampling, × (1 + |κ|), 1/m: between samples the Path's cubic
 * Hermite curvature stays this close to the curve's (checked at each step's middle).
 */
inline constexpr double kPathCurvatureTolerance = 2e-5;

/** Smallest sampling tolerance accepted, meters. */
inline constexpr double kMinPathTolerance = 1e-9;

/** WPILib's tangent magnitude: |dr/du| at both ends of a segment = 1.2 × its chord length. */
inline constexpr double kDefaultTangentScale = 1.2;

/**
 * How the quintic builder chooses the second derivative at interior waypoints.
 * kC2 (tread's default): minimize the integral of |r'''|^2 over the whole spline, so curvature is
 * continuous at every waypoint (docs/derivations/quintic_hermite.md, eq. 9-11). kWpilib: zero, as
 * WPILib's SplineHelper builds quintic splines from waypoints or control vectors (before any
 * optimizeCurvature step) and PathWeaver exports them;
 * each segment then depends only on its two waypoints; the curvature is 0 at every interior
 * waypoint and its slope dκ/ds jumps there.
 */
enum class QuinticInterior { kC2, kWpilib };

/** Options of the quintic Hermite builder (docs/paths.md, "Quintic Hermite splines"). */
struct QuinticParams {
  /** Largest arc-length step between samples, meters, finite, > 0 and >= length / 1e6 (at most 1e6 samples). */
  double spacing = kDefaultPathSpacing;
  /**
   * Largest distance between the stored polyline and the curve, meters, finite and >= 1e-9:
   * samples are placed adaptively (denser where the path bends), see docs/paths.md.
   */
  double tolerance = kDefaultPathTolerance;
  /**
   * Tangent scale λ per waypoint (empty: kDefaultTangentScale everywhere): the first derivative
   * at waypoint k is λ_k × (unit heading) in the chord-length parameter, so each adjacent segment
   * leaves or enters it with |dr/du| = λ_k × its chord. Larger values make the path hold the
   * waypoint's heading longer. Each in [1e-6, 1e6]; one per pose.
   */
  std::vector<double> tangent_scales = {};
  /** Second derivatives at interior waypoints: kC2 (curvature-continuous) or kWpilib (zero). */
  QuinticInterior interior = QuinticInterior::kC2;
  /**
   * WPILib's control-vector form (PathWeaver's tangents), instead of tangent_scales: |dr/du| at
   * waypoint k in each adjacent segment's own parameter u in [0, 1], meters, the same on both
   * sides. Empty (default) or one finite value > 0 per pose; only with interior = kWpilib (the
   * kC2 solve needs one tangent in the chord-length parameter), and not with tangent_scales.
   */
  std::vector<double> tangent_lengths = {};
  /** True when the robot drives this path backwards (Path::reversed()). */
  bool reversed = false;
};

/**
 * One anchor of a cubic Bezier chain with its control points, the way PathPlanner (`anchor`,
 * `prevControl`, `nextControl`, meters) and path.jerryio (end-point and control points, after
 * conversion to meters) store them.
 */
struct BezierWaypoint {
  Vec2 anchor;                       ///< the point the path passes through, meters
  std::optional<Vec2> prev_control;  ///< control point before the anchor (unused on the first), meters
  std::optional<Vec2> next_control;  ///< control point after the anchor (unused on the last), meters

  /**
   * A waypoint from its anchor and optional controls. (A constructor rather than an aggregate so
   * that a braced list of points, `Path::bezier({{0, 0}, {1, 0}, ...})`, is not ambiguous.)
   */
  constexpr BezierWaypoint(Vec2 anchor_point, std::optional<Vec2> prev = std::nullopt,
                           std::optional<Vec2> next = std::nullopt) noexcept
      : anchor(anchor_point), prev_control(prev), next_control(next) {}
  bool operator==(const BezierWaypoint&) const = default;
};

/** Options of the cubic Bezier builder. */
struct BezierParams {
  /** Largest arc-length step between samples, meters, finite, > 0 and >= length / 1e6 (at most 1e6 samples). */
  double spacing = kDefaultPathSpacing;
  /**
   * Largest distance between the stored polyline and the curve, meters, finite and >= 1e-9:
   * samples are placed adaptively (denser where the path bends), see docs/paths.md.
   */
  double tolerance = kDefaultPathTolerance;
  /** True when the robot drives this path backwards. */
  bool reversed = false;
};

/**
 * Options of point injection + gradient-descent smoothing (the seed paper's method; docs/paths.md,
 * "Injection and smoothing"). The iteration is stable exactly when weight_data > 0,
 * weight_smooth >= 0 and weight_data + 2 weight_smooth < 2.
 */
struct SmoothingParams {
  /** Distance between injected points, meters, finite, > 0 and >= length / 1e6 (at most 1e6 points). */
  double spacing = 0.05;
  /** α: pull of each point toward its injected position, in (0, 2). */
  double weight_data = 0.1;
  /** β: pull toward the midpoint of the neighbours, >= 0, with α + 2β < 2. */
  double weight_smooth = 0.3;
  /** Stop when no coordinate moves more than this in one sweep, meters, finite and > 0. */
  double tolerance = 1e-8;
  /** Iteration cap (sweeps over all points), in [1, 1000000]. */
  std::size_t max_iterations = 10000;
  /** True when the robot drives this path backwards. */
  bool reversed = false;
};

}  // namespace tread
