#pragma once
/**
 * @file
 * The seed paper's path builder: inject points at a fixed spacing along a polyline, then smooth
 * them by gradient descent (data weight α, smoothing weight β) with both endpoints fixed;
 * curvature by the circle through three consecutive points.
 */
#include <cstddef>
#include <vector>

#include "tread/geometry/vec2.hpp"
#include "tread/path/params.hpp"
#include "tread/path/path.hpp"

namespace tread {

/** A smoothed path and how the iteration went. */
struct SmoothingResult {
  Path path;                    ///< the smoothed points as a Path (s = cumulative chord length)
  std::size_t iterations = 0;   ///< sweeps run (<= max_iterations)
  bool converged = false;       ///< true if the last sweep moved no coordinate more than tolerance
  double final_change = 0.0;    ///< largest coordinate change in the last sweep, meters
};

/**
 * Point injection: each polyline segment is split into ceil(length / spacing) equal pieces, so
 * consecutive points are at most spacing apart and every polyline vertex is kept. (The seed paper
 * steps by exactly spacing and leaves a shorter remainder; equal pieces avoid a near-duplicate
 * point before each vertex, which would spike the three-point curvature.)
 * @param polyline at least 2 finite points, consecutive ones at least 1e-6 m apart.
 * @param spacing meters, finite and > 0.
 * @param vertex_index if not null, receives the index in the result of each polyline vertex.
 * @throws InvalidArgument naming the parameter, the value and the waypoint index.
 */
std::vector<Vec2> inject_points(const std::vector<Vec2>& polyline, double spacing,
                                std::vector<std::size_t>* vertex_index = nullptr);

/**
 * Gradient-descent smoothing of injected points (docs/paths.md, eq. S1-S4). One sweep updates
 * every interior point in place, in order:
 *   y_i += α (x_i - y_i) + β (y_{i-1} + y_{i+1} - 2 y_i)
 * where x are the injected points. This is successive over-relaxation with factor α + 2β on a
 * symmetric positive definite system, so it converges exactly when α > 0, β >= 0 and
 * α + 2β < 2 (eq. S4); other weights are rejected. Sweeps stop when no coordinate moves more than
 * tolerance, or after max_iterations. Heading follows the chord y_{i+1} - y_{i-1}; curvature is
 * the signed inverse radius of the circle through y_{i-1}, y_i, y_{i+1} (the end points copy
 * their neighbour's); dκ/ds is the central difference of that curvature. knot_s holds the arc
 * length of the smoothed point each polyline vertex became (interior vertices move).
 * @code
 * auto result = tread::smooth_polyline({{0, 0}, {2, 0}, {2, 2}}, {.spacing = 0.05});
 * // result.path, result.iterations, result.converged
 * @endcode
 * @throws InvalidArgument for bad points (as inject_points) or params: "weight_data must be
 *         finite and > 0", "weight_smooth must be finite and >= 0", "weight_data + 2 weight_smooth
 *         must be < 2 for the smoothing to converge", "tolerance must be finite and > 0",
 *         "max_iterations must be at least 1".
 */
SmoothingResult smooth_polyline(const std::vector<Vec2>& polyline, const SmoothingParams& params = {});

}  // namespace tread
