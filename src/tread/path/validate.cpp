#include "validate.hpp"

#include <cmath>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread::path_detail {

void require_waypoint_count(std::size_t count) {
  if (count < 2) throw_invalid("number of waypoints", "at least 2", static_cast<double>(count));
}

void require_finite_point(Vec2 point, std::size_t index, const char* x_name, const char* y_name) {
  // A range, not only finiteness: a 1e300 m coordinate overflows the spline's chord lengths.
  require_range(x_name, point.x, range::kCoordinate, index);
  require_range(y_name, point.y, range::kCoordinate, index);
}

void require_distinct(Vec2 previous, Vec2 point, std::size_t index) {
  const double gap = distance(previous, point);
  if (!(gap >= kMinWaypointDistance)) {
    throw_invalid("distance to the previous waypoint", ">= 1e-06 m", gap, index);
  }
}

}  // namespace tread::path_detail
