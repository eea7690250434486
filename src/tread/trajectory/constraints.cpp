#include "tread/trajectory/constraints.hpp"

#include <cmath>
#include <string>

#include "tread/error.hpp"
#include "tread/ranges.hpp"

namespace tread {
void Constraints::validate() const {
  // Ranges, not signs: a 1e-300 limit or a 1e300 track width passes "> 0" and gives an endless
  // trajectory full of NaN (include/tread/ranges.hpp).
  require_limit("max_velocity", max_velocity);
  require_range("max_acceleration", max_acceleration, range::kLimit);
  if (max_deceleration) require_range("max_deceleration", *max_deceleration, range::kLimit);
  require_limit("max_centripetal_acceleration", max_centripetal_acceleration);
  require_limit("max_angular_velocity", max_angular_velocity);
  require_range_or("track_width", track_width, range::kTrackWidth, 0.0, "no wheels modelled");
  require_limit("max_wheel_speed", max_wheel_speed);
  require_limit("max_wheel_acceleration", max_wheel_acceleration);
  if (track_width == 0.0) {
    if (std::isfinite(max_wheel_speed)) {
      throw_invalid("track_width", "> 0 when max_wheel_speed is set", track_width);
    }
    if (std::isfinite(max_wheel_acceleration)) {
      throw_invalid("track_width", "> 0 when max_wheel_acceleration is set", track_width);
    }
  }
  require_limit("max_jerk", max_jerk);
  require_range("start_velocity", start_velocity, range::kSpeed);
  require_range("end_velocity", end_velocity, range::kSpeed);
  for (std::size_t i = 0; i < velocity_zones.size(); ++i) {
    const VelocityZone& zone = velocity_zones[i];
    const std::string name = "velocity_zones[" + std::to_string(i) + "]";
    require_range(name + ".start_distance", zone.start_distance, range::kNonNegativeLength);
    if (!(std::isfinite(zone.end_distance) && zone.end_distance > zone.start_distance)) {
      throw_invalid(name + ".end_distance",
                    "finite and > start_distance " + format_number(zone.start_distance),
                    zone.end_distance);
    }
    require_range(name + ".max_velocity", zone.max_velocity, range::kLimit);
  }
}

}  // namespace tread
