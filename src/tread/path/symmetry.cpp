// Path::mirrored() and Path::flipped(): the alliance symmetries of tread/geometry/field.hpp.
#include "tread/detail/field_map.hpp"
#include "tread/path/path.hpp"

namespace tread {
namespace {

using detail::FieldMap;

// Every sample is mapped in place; arc length is kept (the map is an isometry), so the path's
// interpolation of the mapped samples is the map of its interpolation (docs/routines.md).
void map_samples(PathSamples& samples, const FieldMap& map) noexcept {
  const double sign = map.turn_sign();
  for (std::size_t i = 0; i < samples.s.size(); ++i) {
    samples.x[i] = map.x(samples.x[i]);
    samples.y[i] = map.y(samples.y[i]);
    samples.heading[i] = map.heading(samples.heading[i]);
    samples.curvature[i] = sign * samples.curvature[i] + 0.0;  // + 0.0: a straight stays +0, not -0
    samples.dcurvature[i] = sign * samples.dcurvature[i] + 0.0;
  }
}

}  // namespace

Path Path::mirrored(const FieldSize& field) const {
  const FieldMap map(FieldMap::Kind::mirror, field);
  Path out = *this;
  map_samples(out.samples_, map);
  return out;
}

Path Path::flipped(const FieldSize& field) const {
  const FieldMap map(FieldMap::Kind::flip, field);
  Path out = *this;
  map_samples(out.samples_, map);
  return out;
}

}  // namespace tread
