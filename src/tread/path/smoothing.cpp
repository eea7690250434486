#include "tread/path/smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "tread/error.hpp"
#include "tread/ranges.hpp"
#include "validate.hpp"

namespace tread {
namespace {

void validate_polyline(const std::vector<Vec2>& polyline) {
  path_detail::require_waypoint_count(polyline.size());
  for (std::size_t i = 0; i < polyline.size(); ++i) path_detail::require_finite_point(polyline[i], i);
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    path_detail::require_distinct(polyline[i - 1], polyline[i], i);
  }
}

void validate_params(const SmoothingParams& p) {
  require_positive("spacing", p.spacing);
  require_positive("weight_data", p.weight_data);
  require_non_negative("weight_smooth", p.weight_smooth);
  const double relaxation = p.weight_data + 2.0 * p.weight_smooth;  // docs/paths.md, eq. S4
  if (!(relaxation < 2.0)) {
    throw_invalid("weight_data + 2 weight_smooth", "< 2 for the smoothing to converge", relaxation);
  }
  require_positive("tolerance", p.tolerance);
  if (p.max_iterations < 1 || p.max_iterations > range::kMaxIterations) {
    throw_invalid("max_iterations", "in [1, " + std::to_string(range::kMaxIterations) + "]",
                  static_cast<double>(p.max_iterations));
  }
}

/** Signed curvature of the circle through a, b, c (positive when a -> b -> c turns left), 1/m. */
double circumcircle_curvature(Vec2 a, Vec2 b, Vec2 c) noexcept {
  const double denominator = distance(a, b) * distance(b, c) * distance(a, c);
  if (!(denominator > 0.0)) return 0.0;
  return 2.0 * (b - a).cross(c - b) / denominator;
}

}  // namespace

std::vector<Vec2> inject_points(const std::vector<Vec2>& polyline, double spacing,
                                std::vector<std::size_t>* vertex_index) {
  validate_polyline(polyline);
  require_positive("spacing", spacing);
  // Bounded memory: at most kMaxPathSamples points from the spacing (ranges.hpp).
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < polyline.size(); ++k) total += distance(polyline[k], polyline[k + 1]);
  constexpr double kMax = static_cast<double>(range::kMaxPathSamples);
  if (!(total / spacing <= kMax)) {
    throw_invalid("spacing", "at least length / " + format_number(kMax) + " = " + format_number(total / kMax) + " m",
                  spacing);
  }
  std::vector<Vec2> out;
  if (vertex_index) vertex_index->clear();
  for (std::size_t k = 0; k + 1 < polyline.size(); ++k) {
    const Vec2 a = polyline[k];
    const Vec2 b = polyline[k + 1];
    const double pieces_real = std::ceil(distance(a, b) / spacing);
    const auto pieces = std::max<std::size_t>(1, static_cast<std::size_t>(pieces_real));
    if (vertex_index) vertex_index->push_back(out.size());
    for (std::size_t i = 0; i < pieces; ++i) {
      out.push_back(lerp(a, b, static_cast<double>(i) / static_cast<double>(pieces)));
    }
  }
  if (vertex_index) vertex_index->push_back(out.size());
  out.push_back(polyline.back());
  return out;
}

SmoothingResult smooth_polyline(const std::vector<Vec2>& polyline, const SmoothingParams& params) {
  validate_polyline(polyline);
  validate_params(params);
  std::vector<std::size_t> vertex_index;
  const std::vector<Vec2> data = inject_points(polyline, params.spacing, &vertex_index);
  std::vector<Vec2> y = data;
  const std::size_t n = y.size();
  const double alpha = params.weight_data;
  const double beta = params.weight_smooth;

  std::size_t iterations = 0;
  double final_change = 0.0;
  bool converged = false;
  for (std::size_t sweep = 1; sweep <= params.max_iterations; ++sweep) {
    double change = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      // docs/paths.md, eq. S1: the seed paper's update, in place (Gauss-Seidel order).
      const Vec2 step = (data[i] - y[i]) * alpha + (y[i - 1] + y[i + 1] - y[i] * 2.0) * beta;
      y[i] += step;
      change = std::max({change, std::abs(step.x), std::abs(step.y)});
    }
    iterations = sweep;
    final_change = change;
    if (change <= params.tolerance) {
      converged = true;
      break;
    }
  }

  PathSamples samples;
  samples.s.resize(n);
  samples.x.resize(n);
  samples.y.resize(n);
  samples.heading.resize(n);
  samples.curvature.resize(n);
  samples.dcurvature.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    samples.s[i] = i == 0 ? 0.0 : samples.s[i - 1] + distance(y[i - 1], y[i]);
    samples.x[i] = y[i].x;
    samples.y[i] = y[i].y;
    const Vec2 chord = y[std::min(i + 1, n - 1)] - y[i == 0 ? 0 : i - 1];
    samples.heading[i] = std::atan2(chord.y, chord.x);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    samples.curvature[i] = circumcircle_curvature(y[i - 1], y[i], y[i + 1]);
  }
  if (n > 2) {
    samples.curvature[0] = samples.curvature[1];
    samples.curvature[n - 1] = samples.curvature[n - 2];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const std::size_t hi = std::min(i + 1, n - 1);
    samples.dcurvature[i] = (samples.curvature[hi] - samples.curvature[lo]) / (samples.s[hi] - samples.s[lo]);
  }
  std::vector<double> knot_s;
  for (const std::size_t index : vertex_index) knot_s.push_back(samples.s[index]);
  return SmoothingResult{Path::from_samples(std::move(samples), std::move(knot_s), params.reversed),
                         iterations, converged, final_change};
}

Path Path::smoothed(const std::vector<Vec2>& points, const SmoothingParams& params) {
  return smooth_polyline(points, params).path;
}

}  // namespace tread
