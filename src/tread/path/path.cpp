#include "tread/path/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "tread/detail/sorted_search.hpp"
#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "tread/geometry/angle.hpp"

namespace tread {
namespace {

void require_all_finite(const char* name, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw_invalid_message(std::string(name) + "[" + std::to_string(i) +
                            "] must be finite, got " + format_number(values[i]));
    }
  }
}

double lerp_scalar(double a, double b, double t) noexcept { return a + (b - a) * t; }

// 1 when b holds: conditions combined with & as integers (no branches; & on bools themselves is
// what clang's -Wbitwise-instead-of-logical flags).
constexpr unsigned bit(bool b) noexcept { return b ? 1U : 0U; }

// True when every sample passes the checks of from_samples() below (finite, in range, s from 0
// strictly increasing): one pass without branches, so that valid samples (every builder's) cost
// little; otherwise from_samples() runs its checks one by one and names the first failure.
// headings_wrapped: every heading is in (-π, π] already (every builder's), so none needs wrapping.
// (s from 0 strictly increasing is finite but for its last value; a heading in (-π, π] is finite.)
bool samples_valid(const PathSamples& p, bool& headings_wrapped) noexcept {
  constexpr double kMax = std::numeric_limits<double>::max();
  const Range xy = range::kCoordinate;
  const std::size_t n = p.s.size();
  unsigned ok = bit(n >= 2 && p.s[0] == 0.0 && std::abs(p.s[n - 1]) <= kMax);
  unsigned wrapped = 1U;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned ranged = bit(p.x[i] >= xy.min) & bit(p.x[i] <= xy.max) & bit(p.y[i] >= xy.min) &
                            bit(p.y[i] <= xy.max) & bit(p.curvature[i] >= -1e6) & bit(p.curvature[i] <= 1e6);
    ok &= ranged & bit(std::abs(p.dcurvature[i]) <= kMax) & bit(i == 0 || p.s[i] > p.s[i - 1]);
    wrapped &= bit(p.heading[i] > -kPi) & bit(p.heading[i] <= kPi);
  }
  headings_wrapped = wrapped != 0U;
  if (!headings_wrapped) {
    for (std::size_t i = 0; i < n; ++i) ok &= bit(std::abs(p.heading[i]) <= kMax);
  }
  return ok != 0U;
}

}  // namespace

Path Path::from_samples(PathSamples samples, std::vector<double> knot_s, bool reversed,
                        double curvature_tolerance) {
  if (!(curvature_tolerance >= 0.0 && std::isfinite(curvature_tolerance))) {
    throw_invalid("curvature_tolerance", "finite and >= 0", curvature_tolerance);
  }
  const std::size_t n = samples.s.size();
  if (n < 2) throw_invalid("samples.s size", "at least 2", static_cast<double>(n));
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"x", &samples.x},           {"y", &samples.y},
      {"heading", &samples.heading}, {"curvature", &samples.curvature},
      {"dcurvature", &samples.dcurvature}};
  for (const auto& [name, values] : arrays) {
    if (values->size() != n) {
      throw_invalid_message(std::string("samples.") + name + " must have " + std::to_string(n) +
                            " entries like samples.s, got " + std::to_string(values->size()));
    }
  }
  bool headings_wrapped = false;
  if (!samples_valid(samples, headings_wrapped)) {
    require_all_finite("s", samples.s);
    for (const auto& [name, values] : arrays) require_all_finite(name, *values);
    // Ranges, not only finiteness: a 1e300 m coordinate or curvature overflows the queries'
    // squares and the trajectory's speed limits (ranges.hpp).
    const std::pair<const char*, const std::vector<double>*> ranged[] = {
        {"x", &samples.x}, {"y", &samples.y}, {"curvature", &samples.curvature}};
    for (const auto& [name, values] : ranged) {
      const Range r = *name == 'c' ? Range{-1e6, 1e6} : range::kCoordinate;
      for (std::size_t i = 0; i < n; ++i) {
        if (!((*values)[i] >= r.min && (*values)[i] <= r.max)) {
          require_range(std::string(name) + "[" + std::to_string(i) + "]", (*values)[i], r);
        }
      }
    }
    if (samples.s[0] != 0.0) throw_invalid("s[0]", "0", samples.s[0]);
    for (std::size_t i = 1; i < n; ++i) {
      if (!(samples.s[i] > samples.s[i - 1])) {
        throw_invalid_message("s must be strictly increasing, got s[" + std::to_string(i) +
                              "] = " + format_number(samples.s[i]) + " after " +
                              format_number(samples.s[i - 1]));
      }
    }
  }
  require_all_finite("knot_s", knot_s);
  for (std::size_t i = 0; i < knot_s.size(); ++i) {
    if (knot_s[i] < 0.0 || knot_s[i] > samples.s.back() || (i > 0 && knot_s[i] < knot_s[i - 1])) {
      throw_invalid_message("knot_s must be non-decreasing within [0, length], got knot_s[" +
                            std::to_string(i) + "] = " + format_number(knot_s[i]));
    }
  }
  if (!headings_wrapped) {  // builders already give (-π, π]
    for (double& h : samples.heading) {
      if (!(h > -kPi && h <= kPi)) h = wrap_angle(h);
    }
  }
  Path path;
  path.samples_ = std::move(samples);
  path.knot_s_ = std::move(knot_s);
  path.reversed_ = reversed;
  path.curvature_tolerance_ = curvature_tolerance;
  return path;
}

double Path::length() const noexcept { return samples_.s.back(); }
std::size_t Path::size() const noexcept { return samples_.s.size(); }
bool Path::reversed() const noexcept { return reversed_; }
double Path::curvature_tolerance() const noexcept { return curvature_tolerance_; }

Path Path::with_reversed(bool value) const {
  Path copy = *this;
  copy.reversed_ = value;
  return copy;
}

std::span<const double> Path::s() const noexcept { return samples_.s; }
std::span<const double> Path::x() const noexcept { return samples_.x; }
std::span<const double> Path::y() const noexcept { return samples_.y; }
std::span<const double> Path::heading() const noexcept { return samples_.heading; }
std::span<const double> Path::curvature() const noexcept { return samples_.curvature; }
std::span<const double> Path::dcurvature() const noexcept { return samples_.dcurvature; }
std::span<const double> Path::knot_s() const noexcept { return knot_s_; }

std::size_t Path::segment_at_distance(double s) const noexcept {
  if (knot_s_.size() < 2) return 0;
  // Index of the last knot at or before s, capped to the last segment.
  const auto it = std::upper_bound(knot_s_.begin(), knot_s_.end(), s);
  const auto after = static_cast<std::size_t>(it - knot_s_.begin());
  if (after == 0) return 0;
  return std::min(after - 1, knot_s_.size() - 2);
}

PathSample Path::sample(std::size_t i) const noexcept {
  i = std::min(i, size() - 1);
  return PathSample{samples_.s[i],         samples_.x[i],         samples_.y[i],
                    samples_.heading[i],   samples_.curvature[i], samples_.dcurvature[i]};
}

PathSample Path::interpolate(std::size_t i, double t) const noexcept {
  const std::vector<double>& arc = samples_.s;
  const double dheading = angle_difference(samples_.heading[i + 1], samples_.heading[i]);
  const double ds = arc[i + 1] - arc[i];
  const double k0 = samples_.curvature[i];
  const double k1 = samples_.curvature[i + 1];
  const HermiteBasis basis(ds, t);
  const CubicAt k = basis(k0, samples_.dcurvature[i], k1, samples_.dcurvature[i + 1]);
  const CubicAt turn = basis(0.0, k0, dheading, k1);  // dheading/ds = κ
  return PathSample{lerp_scalar(arc[i], arc[i + 1], t),
                    lerp_scalar(samples_.x[i], samples_.x[i + 1], t),
                    lerp_scalar(samples_.y[i], samples_.y[i + 1], t),
                    wrap_angle(samples_.heading[i] + turn.value),
                    k.value, k.slope};
}

PathSample Path::sample_at_distance(double s) const noexcept {
  std::size_t hint = size() / 2;
  return sample_at_distance(s, hint);
}

PathSample Path::sample_at_distance(double s, std::size_t& hint) const noexcept {
  const std::vector<double>& arc = samples_.s;
  if (!(s > 0.0)) return sample(0);  // also catches NaN: the start is the safe answer
  if (s >= arc.back()) return sample(size() - 1);
  // Segment [i, i+1] with arc[i] <= s < arc[i+1].
  const std::size_t i = detail::last_index_at_or_below(
      size(), [&arc](std::size_t k) { return arc[k]; }, s, hint);
  hint = i;
  const double t = (s - arc[i]) / (arc[i + 1] - arc[i]);
  PathSample out = interpolate(i, t);
  out.s = s;
  return out;
}

namespace {

/** Projection of a point on one stored segment. */
struct Projection {
  double t = 0.0;         // parameter on the segment, in [0, 1]
  double squared = 0.0;   // squared distance to the point, m^2
};

Projection project(Vec2 a, Vec2 b, Vec2 point) noexcept {
  const Vec2 d = b - a;
  const double length_squared = d.squared_norm();
  double t = length_squared > 0.0 ? (point - a).dot(d) / length_squared : 0.0;
  if (!(t > 0.0)) t = 0.0;  // NaN too
  if (t > 1.0) t = 1.0;
  const Vec2 foot = a + d * t;
  return {t, (point - foot).squared_norm()};
}

/** v / |v|, or the unit vector of heading when v has zero length (coincident samples). */
Vec2 unit_or_heading(Vec2 v, double heading) noexcept {
  const double n = v.norm();
  if (n > 0.0) return v / n;
  return {std::cos(heading), std::sin(heading)};
}

}  // namespace

ClosestPoint Path::closest_on_segments(Vec2 point, std::size_t first, std::size_t last) const noexcept {
  std::size_t best_index = first;
  Projection best = project({samples_.x[first], samples_.y[first]},
                            {samples_.x[first + 1], samples_.y[first + 1]}, point);
  for (std::size_t i = first + 1; i <= last; ++i) {
    const Projection candidate =
        project({samples_.x[i], samples_.y[i]}, {samples_.x[i + 1], samples_.y[i + 1]}, point);
    if (candidate.squared < best.squared) {
      best = candidate;
      best_index = i;
    }
  }
  return make_closest(point, best_index, best.t);
}

ClosestPoint Path::make_closest(Vec2 point, std::size_t i, double t) const noexcept {
  // A projection that lands on the far end of segment i is the start of segment i+1: report it
  // there so index always names the segment whose interior (or start) holds the point.
  if (t >= 1.0 && i + 2 < size()) {
    ++i;
    t = 0.0;
  }
  ClosestPoint out;
  out.sample = interpolate(i, t);
  out.index = i;
  const Vec2 offset = point - out.sample.point();
  out.distance = offset.norm();
  const Vec2 a{samples_.x[i], samples_.y[i]};
  const Vec2 b{samples_.x[i + 1], samples_.y[i + 1]};
  Vec2 direction = unit_or_heading(b - a, samples_.heading[i]);
  const std::size_t last = size() - 2;
  const bool before_start = i == 0 && t <= 0.0 && offset.dot(direction) < 0.0;
  const bool after_end = i == last && t >= 1.0 && offset.dot(direction) > 0.0;
  if (before_start || after_end) {
    out.cross_track_error = direction.cross(offset);  // lateral component only
    return out;
  }
  if (t <= 0.0 && i > 0) {
    // On a vertex: the side is judged against the bisector of the two segment directions.
    const Vec2 previous =
        unit_or_heading(a - Vec2{samples_.x[i - 1], samples_.y[i - 1]}, samples_.heading[i - 1]);
    direction = direction + previous;
  }
  const double side = direction.cross(offset);
  out.cross_track_error = side < 0.0 ? -out.distance : (side > 0.0 ? out.distance : 0.0);
  return out;
}

ClosestPoint Path::closest(Vec2 point) const noexcept {
  return closest_on_segments(point, 0, size() - 2);
}

ClosestPoint Path::closest_forward(Vec2 point, std::size_t start_index, double window_length,
                                   double recovery_distance) const noexcept {
  const std::size_t last = size() - 2;
  const std::size_t first = std::min(start_index, last);
  const std::vector<double>& arc = samples_.s;
  const double window = window_length > 0.0 ? window_length : 0.0;  // NaN -> 0
  const double limit = arc[first] + window;
  std::size_t end = first;
  while (end < last && arc[end + 1] < limit) ++end;
  ClosestPoint best = closest_on_segments(point, first, end);
  if (best.distance > recovery_distance) return closest(point);
  return best;
}

std::optional<PathSample> Path::circle_intersection(Vec2 center, double radius,
                                                    double min_s) const noexcept {
  return circle_intersection(center, radius, min_s, length());
}

std::optional<PathSample> Path::circle_intersection(Vec2 center, double radius, double min_s,
                                                    double max_s) const noexcept {
  std::size_t hint = size() / 2;
  return circle_intersection(center, radius, min_s, max_s, hint);
}

std::optional<PathSample> Path::circle_intersection(Vec2 center, double radius, double min_s,
                                                    double max_s, std::size_t& hint) const noexcept {
  // Outside the documented ranges (ranges.hpp) the squares below could overflow: no crossing.
  const auto in = [](double v, Range r) { return v >= r.min && v <= r.max; };
  if (!in(radius, range::kLength) || !in(center.x, range::kCoordinate) || !in(center.y, range::kCoordinate) ||
      std::isnan(min_s) || std::isnan(max_s)) {
    return std::nullopt;
  }
  const std::vector<double>& arc = samples_.s;
  const double start = std::clamp(min_s, 0.0, length());
  const double stop = std::min(max_s, length());
  if (stop < start) return std::nullopt;
  // First segment: the one holding start (the last segment if start is the end).
  std::size_t i = std::min(detail::last_index_at_or_below(
                               size(), [&arc](std::size_t k) { return arc[k]; }, start, hint),
                           size() - 2);
  hint = i;
  const double radius_squared = radius * radius;
  for (; i + 1 < size() && arc[i] <= stop; ++i) {
    // Segment E + t d, t in [0, 1]; solve |E + t d - C|^2 = r^2 (quadratic a t^2 + 2 b t + c = 0).
    const Vec2 e{samples_.x[i], samples_.y[i]};
    const Vec2 d = Vec2{samples_.x[i + 1], samples_.y[i + 1]} - e;
    const Vec2 f = e - center;
    const double a = d.squared_norm();
    const double b = f.dot(d);
    const double c = f.squared_norm() - radius_squared;
    const double discriminant = b * b - a * c;
    if (discriminant < 0.0 || a <= 0.0) continue;
    const double root = std::sqrt(discriminant);
    // Numerically stable pair of roots (no cancellation in -b ± root).
    const double q = b >= 0.0 ? -(b + root) : -(b - root);
    double t1 = q / a;
    double t2 = q != 0.0 ? c / q : t1;
    if (t2 < t1) std::swap(t1, t2);
    const double segment_length = arc[i + 1] - arc[i];
    for (const double t : {t1, t2}) {
      if (t < 0.0 || t > 1.0) continue;
      const double s = arc[i] + t * segment_length;
      if (s < start || s > stop) continue;
      PathSample out = interpolate(i, t);
      out.s = s;
      return out;
    }
  }
  return std::nullopt;
}

}  // namespace tread
