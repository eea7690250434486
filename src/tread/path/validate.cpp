#include "validate.hpp"

#include <cmath>

#include "tread/error.hpp"

namespace tread::path_detail {

void require_waypoint_count(std::size_t count) {
  if (count < 2) throw_invalid("number of waypoints", "at least 2", static_cast<double>(count));
}

void require_finite_point(Vec2 point, std::size_t index, const char* x_name, const char* y_name) {
  require_finite(x_name, point.x, index);
  require_finite(y_name, point.y, index);
}

void require_distinct(Vec2 previous, Vec2 point, std::size_t index) {
  const double gap = distance(previous, point);
  if (!(gap >= kMinWaypointDistance)) {
    throw_invalid("distance to the previous waypoint", ">= 1e-06 m", gap, index);
  }
}

}  // namespace tread::path_detail
