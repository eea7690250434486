// Trajectory::from_samples: a trajectory exact at another planner's timed samples.
#include <cmath>
#include <string>
#include <vector>

#include "time_parameterization.hpp"
#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread {
namespace {

constexpr double kStillDistance = 1e-9;  // m: consecutive samples nearer than this do not move

void validate_samples(std::span<const TimedSample> samples, double track_width) {
  if (samples.size() < 2) throw_invalid("samples size", "at least 2", static_cast<double>(samples.size()));
  require_finite("track_width", track_width);
  if (!(track_width >= 0.0)) throw_invalid("track_width", ">= 0 m", track_width);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TimedSample& s = samples[i];
    require_finite("t", s.t, i);
    require_finite("x", s.pose.x, i);
    require_finite("y", s.pose.y, i);
    require_finite("heading", s.pose.heading, i);
    require_finite("velocity", s.velocity, i);
    if (i > 0 && !(s.t > samples[i - 1].t)) {
      throw_invalid_message("samples[" + std::to_string(i) + "].t must be > the previous sample's t (" +
                            format_number(samples[i - 1].t) + " s), got " + format_number(s.t));
    }
  }
}

// The samples with a zero-velocity state inserted wherever the velocity changes sign between two
// of them, at the linear zero crossing of the velocity (position and heading interpolated alike).
std::vector<TimedSample> with_zero_crossings(std::span<const TimedSample> samples) {
  std::vector<TimedSample> out;
  out.reserve(samples.size() + 8);
  out.push_back(samples[0]);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const TimedSample& a = samples[i - 1];
    const TimedSample& b = samples[i];
    if (a.velocity * b.velocity < 0.0) {
      const double f = a.velocity / (a.velocity - b.velocity);
      TimedSample zero;
      zero.t = a.t + (b.t - a.t) * f;
      zero.pose = Pose2::make(a.pose.x + (b.pose.x - a.pose.x) * f, a.pose.y + (b.pose.y - a.pose.y) * f,
                              a.pose.heading + angle_difference(b.pose.heading, a.pose.heading) * f);
      zero.velocity = 0.0;
      if (zero.t > a.t && zero.t < b.t) out.push_back(zero);
    }
    out.push_back(b);
  }
  return out;
}

// +1 forward, -1 backward, 0 still, for the interval from sample i to i + 1.
int interval_direction(const TimedSample& a, const TimedSample& b) {
  const double dx = b.pose.x - a.pose.x;
  const double dy = b.pose.y - a.pose.y;
  if (std::hypot(dx, dy) <= kStillDistance) return 0;
  const double v = a.velocity + b.velocity;
  if (v != 0.0) return v > 0.0 ? 1 : -1;
  const double along = dx * std::cos(a.pose.heading) + dy * std::sin(a.pose.heading);
  return along >= 0.0 ? 1 : -1;
}

// dθ/ds at each grid point from its neighbours (one-sided at the ends), 1/m.
std::vector<double> slopes(const std::vector<double>& s, const std::vector<double>& value, bool angles) {
  const std::size_t n = s.size();
  std::vector<double> out(n, 0.0);
  const auto diff = [&](std::size_t i, std::size_t j) {
    return angles ? angle_difference(value[j], value[i]) : value[j] - value[i];
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const std::size_t hi = i + 1 == n ? n - 1 : i + 1;
    out[i] = diff(lo, hi) / (s[hi] - s[lo]);
  }
  return out;
}

// One part: samples [first, last] of one direction (still intervals allowed), at least one moving.
Trajectory make_part(const std::vector<TimedSample>& all, std::size_t first, std::size_t last, bool reversed,
                     double track_width) {
  std::vector<double> s, heading;
  std::vector<std::size_t> grid_of(last - first + 1);
  std::vector<const TimedSample*> grid_sample;
  for (std::size_t i = first; i <= last; ++i) {
    const TimedSample& sample = all[i];
    const double travel = reversed ? sample.pose.heading + kPi : sample.pose.heading;
    if (!s.empty()) {
      const TimedSample& previous = *grid_sample.back();
      const double chord = std::hypot(sample.pose.x - previous.pose.x, sample.pose.y - previous.pose.y);
      if (chord <= kStillDistance) {
        grid_of[i - first] = s.size() - 1;
        continue;
      }
      s.push_back(s.back() + chord);
    } else {
      s.push_back(0.0);
    }
    heading.push_back(wrap_angle(travel));
    grid_sample.push_back(&sample);
    grid_of[i - first] = s.size() - 1;
  }
  const std::vector<double> curvature = slopes(s, heading, true);
  const std::vector<double> dcurvature = slopes(s, curvature, false);
  std::vector<Trajectory::GridPoint> grid(s.size());
  for (std::size_t g = 0; g < s.size(); ++g) {
    grid[g] = {s[g], grid_sample[g]->pose.x, grid_sample[g]->pose.y, heading[g], curvature[g], curvature[g],
               dcurvature[g]};
  }
  // s(τ) = s0 + v0 τ + a τ²/2 + j τ³/6 with s(dt) = s1 and v(dt) = v1: j = 6((v0 + v1) dt - 2 Δs) / dt³.
  std::vector<Trajectory::Segment> segments;
  const double t0 = all[first].t;
  for (std::size_t i = first; i < last; ++i) {
    const double dt = all[i + 1].t - all[i].t;
    const double s0 = s[grid_of[i - first]];
    const double ds = s[grid_of[i + 1 - first]] - s0;
    const double v0 = std::abs(all[i].velocity);
    const double v1 = std::abs(all[i + 1].velocity);
    const double j = 6.0 * ((v0 + v1) * dt - 2.0 * ds) / (dt * dt * dt);
    const double a = (v1 - v0) / dt - j * dt / 2.0;
    segments.push_back({all[i].t - t0, s0, v0, a, j, std::min(grid_of[i - first], grid.size() - 2)});
  }
  segments.push_back({all[last].t - t0, s.back(), std::abs(all[last].velocity), segments.back().a + segments.back().j *
                      (all[last].t - all[last - 1].t), 0.0, grid.size() - 1});
  return TrajectoryBuilder::single(std::move(grid), std::move(segments), reversed, track_width,
                                   all[last].t - t0);
}

}  // namespace

Trajectory Trajectory::from_samples(std::span<const TimedSample> samples, double track_width) {
  validate_samples(samples, track_width);
  const std::vector<TimedSample> all = with_zero_crossings(samples);
  std::vector<int> direction(all.size() - 1);
  for (std::size_t i = 0; i + 1 < all.size(); ++i) direction[i] = interval_direction(all[i], all[i + 1]);
  // Parts: runs of one moving direction; still intervals join the run they touch.
  std::vector<Trajectory> parts;
  std::size_t first = 0;
  int current = 0;
  for (std::size_t i = 0; i < direction.size(); ++i) {
    if (direction[i] == 0 || direction[i] == current) continue;
    if (current != 0) {
      // The direction flips at sample i (a zero crossing or a stop): end the part there.
      parts.push_back(make_part(all, first, i, current < 0, track_width));
      first = i;
    }
    current = direction[i];
  }
  if (current == 0) throw_invalid_message("samples never move the robot (every sample at one position)");
  parts.push_back(make_part(all, first, all.size() - 1, current < 0, track_width));
  return parts.size() == 1 ? std::move(parts.front()) : join(parts);
}

}  // namespace tread
