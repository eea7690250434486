#include "tread/path/path.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "tread/error.hpp"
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

}  // namespace

Path Path::from_samples(PathSamples samples, std::vector<double> knot_s, bool reversed) {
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
  require_all_finite("s", samples.s);
  for (const auto& [name, values] : arrays) require_all_finite(name, *values);
  if (samples.s[0] != 0.0) throw_invalid("s[0]", "0", samples.s[0]);
  for (std::size_t i = 1; i < n; ++i) {
    if (!(samples.s[i] > samples.s[i - 1])) {
      throw_invalid_message("s must be strictly increasing, got s[" + std::to_string(i) +
                            "] = " + format_number(samples.s[i]) + " after " +
                            format_number(samples.s[i - 1]));
    }
  }
  require_all_finite("knot_s", knot_s);
  for (std::size_t i = 0; i < knot_s.size(); ++i) {
    if (knot_s[i] < 0.0 || knot_s[i] > samples.s.back() || (i > 0 && knot_s[i] < knot_s[i - 1])) {
      throw_invalid_message("knot_s must be non-decreasing within [0, length], got knot_s[" +
                            std::to_string(i) + "] = " + format_number(knot_s[i]));
    }
  }
  for (double& h : samples.heading) h = wrap_angle(h);
  Path path;
  path.samples_ = std::move(samples);
  path.knot_s_ = std::move(knot_s);
  path.reversed_ = reversed;
  return path;
}

double Path::length() const noexcept { return samples_.s.back(); }
std::size_t Path::size() const noexcept { return samples_.s.size(); }
bool Path::reversed() const noexcept { return reversed_; }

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

PathSample Path::sample_at_distance(double s) const noexcept {
  const std::vector<double>& arc = samples_.s;
  if (!(s > 0.0)) return sample(0);  // also catches NaN: the start is the safe answer
  if (s >= arc.back()) return sample(size() - 1);
  // Segment [i, i+1] with arc[i] <= s < arc[i+1].
  const auto it = std::upper_bound(arc.begin(), arc.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - arc.begin()) - 1;
  const double t = (s - arc[i]) / (arc[i + 1] - arc[i]);
  const double dheading = angle_difference(samples_.heading[i + 1], samples_.heading[i]);
  return PathSample{s,
                    lerp_scalar(samples_.x[i], samples_.x[i + 1], t),
                    lerp_scalar(samples_.y[i], samples_.y[i + 1], t),
                    wrap_angle(samples_.heading[i] + dheading * t),
                    lerp_scalar(samples_.curvature[i], samples_.curvature[i + 1], t),
                    lerp_scalar(samples_.dcurvature[i], samples_.dcurvature[i + 1], t)};
}

}  // namespace tread
