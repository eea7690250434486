#pragma once
// Input checks shared by the path builders (internal header, not installed).
#include <cstddef>
#include <vector>

#include "tread/geometry/vec2.hpp"

namespace tread::path_detail {

/** Consecutive waypoints closer than this are duplicates, meters. */
inline constexpr double kMinWaypointDistance = 1e-6;

/** Throws "number of waypoints must be at least 2, got n" unless count >= 2. */
void require_waypoint_count(std::size_t count);

/**
 * Throws "x must be finite and in [-1e+06, 1e+06], got nan (waypoint i)" (or y) unless both
 * coordinates are in range::kCoordinate.
 */
void require_finite_point(Vec2 point, std::size_t index, const char* x_name = "x",
                          const char* y_name = "y");

/**
 * Throws "distance to the previous waypoint must be >= 1e-06 m, got 0 (waypoint i)" when the
 * point at index coincides with previous.
 */
void require_distinct(Vec2 previous, Vec2 point, std::size_t index);

}  // namespace tread::path_detail
