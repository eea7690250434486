// Trajectory::mirrored() and Trajectory::flipped(): the alliance symmetries of
// tread/geometry/field.hpp applied to the geometry only, so the timing is kept exactly.
#include "tread/detail/field_map.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread {
namespace {

using detail::FieldMap;

// The motion along s (the segments) is untouched; the geometry points are mapped as
// Path::mirrored() maps samples. sample() derives the robot's heading, curvature, angular
// velocity and wheel speeds from these, so they follow (the wheels swap under a mirror).
void map_grid(std::vector<Trajectory::GridPoint>& grid, const FieldMap& map) noexcept {
  const double sign = map.turn_sign();
  for (Trajectory::GridPoint& point : grid) {
    point.x = map.x(point.x);
    point.y = map.y(point.y);
    point.heading = map.heading(point.heading);
    point.curvature = sign * point.curvature + 0.0;  // + 0.0: a straight stays +0, not -0
    point.dheading = sign * point.dheading + 0.0;
    point.dcurvature = sign * point.dcurvature + 0.0;
  }
}

}  // namespace

Trajectory Trajectory::mirrored(const FieldSize& field) const {
  const FieldMap map(FieldMap::Kind::mirror, field);
  Trajectory out = *this;
  for (Part& part : out.parts_) map_grid(part.grid, map);
  return out;
}

Trajectory Trajectory::flipped(const FieldSize& field) const {
  const FieldMap map(FieldMap::Kind::flip, field);
  Trajectory out = *this;
  for (Part& part : out.parts_) map_grid(part.grid, map);
  return out;
}

}  // namespace tread
