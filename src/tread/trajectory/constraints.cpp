#include "tread/trajectory/constraints.hpp"

#include <cmath>
#include <string>

#include "tread/error.hpp"

namespace tread {
namespace {

// A limit that may be left at infinity: > 0, NaN rejected.
void require_limit(const char* name, double value) {
  if (!(value > 0.0)) throw_invalid(name, "> 0 (or inf for no limit)", value);
}

}  // namespace

void Constraints::validate() const {
  if (!(max_velocity > 0.0)) throw_invalid("max_velocity", "> 0", max_velocity);
  require_positive("max_acceleration", max_acceleration);
  if (max_deceleration) require_positive("max_deceleration", *max_deceleration);
  require_limit("max_centripetal_acceleration", max_centripetal_acceleration);
  require_limit("max_angular_velocity", max_angular_velocity);
  require_non_negative("track_width", track_width);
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
  require_non_negative("start_velocity", start_velocity);
  require_non_negative("end_velocity", end_velocity);
  for (std::size_t i = 0; i < velocity_zones.size(); ++i) {
    const VelocityZone& zone = velocity_zones[i];
    const std::string name = "velocity_zones[" + std::to_string(i) + "]";
    require_non_negative(name + ".start_distance", zone.start_distance);
    if (!(std::isfinite(zone.end_distance) && zone.end_distance > zone.start_distance)) {
      throw_invalid(name + ".end_distance",
                    "finite and > start_distance " + format_number(zone.start_distance),
                    zone.end_distance);
    }
    require_positive(name + ".max_velocity", zone.max_velocity);
  }
}

}  // namespace tread
