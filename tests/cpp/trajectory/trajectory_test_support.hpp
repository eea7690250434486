#pragma once
// Test helpers of the trajectory layer: analytic paths with exact curvature, the fine-grid
// time-optimal reference, and a checker that samples a trajectory and measures every limit.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "tread/error.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/constraints.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread::testing {

/** A path piece: curvature as a function of its own arc length, with its derivative. */
struct Piece {
  double length = 0.0;
  std::function<double(double)> curvature;
  std::function<double(double)> dcurvature;
};

inline Piece line_piece(double length) {
  return {length, [](double) { return 0.0; }, [](double) { return 0.0; }};
}
/** A circular arc; positive radius turns left, negative turns right. */
inline Piece arc_piece(double radius, double angle) {
  const double k = 1.0 / radius;
  return {std::abs(radius * angle), [k](double) { return k; }, [](double) { return 0.0; }};
}
/** A clothoid: curvature linear from k0 to k1 over length. */
inline Piece clothoid_piece(double length, double k0, double k1) {
  const double rate = (k1 - k0) / length;
  return {length, [k0, rate](double s) { return k0 + rate * s; }, [rate](double) { return rate; }};
}
/** Curvature a sinusoid of arc length: k(s) = amplitude sin(2π s / period). */
inline Piece wave_piece(double length, double amplitude, double period) {
  const double w = 2.0 * kPi / period;
  return {length, [amplitude, w](double s) { return amplitude * std::sin(w * s); },
          [amplitude, w](double s) { return amplitude * w * std::cos(w * s); }};
}

/**
 * Samples the pieces one after another every `spacing` meters (plus each piece's end), with
 * heading and position integrated exactly for constant curvature and with a fine Simpson rule
 * otherwise. Knots are the piece boundaries.
 */
inline Path make_path(const std::vector<Piece>& pieces, double spacing = 0.005, Pose2 start = {},
                      bool reversed = false) {
  PathSamples out;
  std::vector<double> knots{0.0};
  double s_total = 0.0;
  double x = start.x;
  double y = start.y;
  double heading = start.heading;
  const auto push = [&](double k, double dk) {
    out.s.push_back(s_total);
    out.x.push_back(x);
    out.y.push_back(y);
    out.heading.push_back(heading);
    out.curvature.push_back(k);
    out.dcurvature.push_back(dk);
  };
  push(pieces.front().curvature(0.0), pieces.front().dcurvature(0.0));
  for (const Piece& piece : pieces) {
    const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(piece.length / spacing - 1e-9)));
    const double h = piece.length / static_cast<double>(steps);
    double local = 0.0;
    const double piece_start = s_total;
    for (std::size_t i = 0; i < steps; ++i) {
      // Integrate heading and position over [local, local + h] with 16 sub-steps (RK4-like).
      constexpr int kSub = 16;
      const double dh = h / kSub;
      for (int q = 0; q < kSub; ++q) {
        const double a = local + dh * q;
        const auto theta_at = [&](double u) {
          // heading at a + u: heading + ∫ k (Simpson on [a, a + u])
          const double k0 = piece.curvature(a);
          const double km = piece.curvature(a + u / 2.0);
          const double k1 = piece.curvature(a + u);
          return heading + u * (k0 + 4.0 * km + k1) / 6.0;
        };
        const double t0 = heading;
        const double tm = theta_at(dh / 2.0);
        const double t1 = theta_at(dh);
        x += dh * (std::cos(t0) + 4.0 * std::cos(tm) + std::cos(t1)) / 6.0;
        y += dh * (std::sin(t0) + 4.0 * std::sin(tm) + std::sin(t1)) / 6.0;
        heading = t1;
      }
      local = piece.length * static_cast<double>(i + 1) / static_cast<double>(steps);
      s_total = piece_start + local;
      push(piece.curvature(local), piece.dcurvature(local));
    }
    knots.push_back(s_total);
  }
  for (double& hd : out.heading) hd = wrap_angle(hd);
  return Path::from_samples(std::move(out), std::move(knots), reversed);
}

/** Pointwise speed limit u = v² at arc length s of path (no chords: the reference's view). */
inline double pointwise_u_limit(const Path& path, const Constraints& c, double s) {
  const double k = std::abs(path.sample_at_distance(s).curvature);
  double u = c.max_velocity * c.max_velocity;
  if (k > 0.0) {
    u = std::min(u, c.max_centripetal_acceleration / k);
    u = std::min(u, std::pow(c.max_angular_velocity / k, 2));
  }
  u = std::min(u, std::pow(c.max_wheel_speed / (1.0 + k * c.track_width / 2.0), 2));
  for (const VelocityZone& z : c.velocity_zones) {
    if (s >= z.start_distance && s <= z.end_distance) u = std::min(u, z.max_velocity * z.max_velocity);
  }
  return u;
}

/**
 * The exact time-optimal total time for velocity limits and tangential acceleration: a
 * forward-backward pass on a uniform `spacing` grid with pointwise limits (the reference).
 */
inline double reference_duration(const Path& path, const Constraints& c, double spacing = 0.0005) {
  const double length = path.length();
  const auto steps = static_cast<std::size_t>(std::ceil(length / spacing));
  // A uniform grid plus the zone boundaries, so zones start and end where they say.
  std::vector<double> s;
  for (std::size_t i = 0; i <= steps; ++i) s.push_back(std::min(length, spacing * static_cast<double>(i)));
  for (const VelocityZone& z : c.velocity_zones) {
    for (double b : {z.start_distance, z.end_distance}) {
      if (b > 0.0 && b < length) s.push_back(b);
    }
  }
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = pointwise_u_limit(path, c, s[i]);
  u[0] = std::min(u[0], c.start_velocity * c.start_velocity);
  u[n - 1] = std::min(u[n - 1], c.end_velocity * c.end_velocity);
  for (std::size_t i = n - 1; i-- > 0;) u[i] = std::min(u[i], u[i + 1] + 2.0 * c.deceleration() * (s[i + 1] - s[i]));
  for (std::size_t i = 0; i + 1 < n; ++i) u[i + 1] = std::min(u[i + 1], u[i] + 2.0 * c.max_acceleration * (s[i + 1] - s[i]));
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double ds = s[i + 1] - s[i];
    if (ds > 0.0) t += 2.0 * ds / (std::sqrt(u[i]) + std::sqrt(u[i + 1]));
  }
  return t;
}

/** Worst relative excess over each limit (0 when it holds), measured on 1 ms samples. */
struct Violations {
  double velocity = 0.0, zone = 0.0, centripetal = 0.0, angular = 0.0, wheel_speed = 0.0;
  double acceleration = 0.0, deceleration = 0.0, wheel_acceleration = 0.0, jerk = 0.0;
  double geometry = 0.0;       // |position - path position| (m) and consistency of fields
  bool finite = true;
  double worst() const {
    return std::max({velocity, zone, centripetal, angular, wheel_speed, acceleration, deceleration,
                     wheel_acceleration, jerk});
  }
};

inline double excess(double value, double limit) {
  if (!(limit < 1e300)) return 0.0;
  return std::max(0.0, value / limit - 1.0);
}

inline bool all_finite(const TrajectoryState& st) {
  for (double v : {st.t, st.s, st.pose.x, st.pose.y, st.pose.heading, st.velocity, st.angular_velocity,
                   st.acceleration, st.jerk, st.curvature, st.left_velocity, st.right_velocity,
                   st.left_acceleration, st.right_acceleration}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

/** Samples trajectory every dt (and at its end) and measures every limit of c against path. */
inline Violations check(const Trajectory& trajectory, const Path& path, const Constraints& c,
                        double dt = 1e-3) {
  Violations out;
  const bool reversed = c.reversed || path.reversed();
  const double sign = reversed ? -1.0 : 1.0;
  const auto count = static_cast<std::size_t>(std::floor(trajectory.duration() / dt)) + 2;
  TrajectoryState previous{};
  for (std::size_t i = 0; i < count; ++i) {
    const double t = std::min(trajectory.duration(), dt * static_cast<double>(i));
    const TrajectoryState st = trajectory.sample(t);
    if (!all_finite(st)) out.finite = false;
    const double speed = sign * st.velocity;
    const double k = std::abs(st.curvature);
    if (speed < -1e-12) out.velocity = std::max(out.velocity, 1.0);  // never backwards
    out.velocity = std::max(out.velocity, excess(std::abs(speed), c.max_velocity));
    for (const VelocityZone& z : c.velocity_zones) {
      if (st.s >= z.start_distance && st.s <= z.end_distance) {
        out.zone = std::max(out.zone, excess(std::abs(speed), z.max_velocity));
      }
    }
    out.centripetal = std::max(out.centripetal, excess(speed * speed * k, c.max_centripetal_acceleration));
    out.angular = std::max(out.angular, excess(std::abs(st.angular_velocity), c.max_angular_velocity));
    out.wheel_speed = std::max(out.wheel_speed,
                               excess(std::max(std::abs(st.left_velocity), std::abs(st.right_velocity)),
                                      c.max_wheel_speed));
    const double tangential = sign * st.acceleration;
    out.acceleration = std::max(out.acceleration, excess(tangential, c.max_acceleration));
    out.deceleration = std::max(out.deceleration, excess(-tangential, c.deceleration()));
    out.wheel_acceleration = std::max(
        out.wheel_acceleration,
        excess(std::max(std::abs(st.left_acceleration), std::abs(st.right_acceleration)),
               c.max_wheel_acceleration));
    if (i > 0 && st.t > previous.t) {
      const double jerk = std::abs(st.acceleration - previous.acceleration) / (st.t - previous.t);
      out.jerk = std::max(out.jerk, excess(jerk, c.max_jerk));
    }
    // The state lies on the path and its fields agree with each other.
    const PathSample p = path.sample_at_distance(st.s);
    out.geometry = std::max(out.geometry, std::hypot(st.pose.x - p.x, st.pose.y - p.y));
    out.geometry = std::max(out.geometry, std::abs(st.curvature - sign * p.curvature));
    out.geometry = std::max(out.geometry, std::abs(angle_difference(st.pose.heading,
                                                                    p.heading + (reversed ? kPi : 0.0))));
    out.geometry = std::max(out.geometry, std::abs(st.angular_velocity - st.velocity * st.curvature));
    previous = st;
  }
  return out;
}

/** The message of the InvalidArgument that call throws ("no exception" otherwise). */
template <class Call>
std::string message_of(Call&& call) {
  try {
    call();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no exception";
}

// Seeded random limits of every kind for a path of `length` m (the sweeps' request generator):
// a wheel acceleration limit when asked, a velocity zone, start and end speeds up to end_speed,
// sometimes reversed.
inline Constraints random_constraints(std::mt19937_64& rng, double length, bool wheel_acceleration,
                                      double end_speed = 0.4) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  Constraints c;
  c.max_velocity = between(0.5, 4.0);
  c.max_acceleration = between(0.5, 4.0);
  if (unit(rng) < 0.5) c.max_deceleration = between(0.5, 5.0);
  if (unit(rng) < 0.8) c.max_centripetal_acceleration = between(0.5, 4.0);
  if (unit(rng) < 0.3) c.max_angular_velocity = between(1.0, 6.0);
  if (unit(rng) < 0.7) {
    c.track_width = between(0.2, 0.8);
    c.max_wheel_speed = between(0.8, 4.0);
  }
  if (wheel_acceleration) {
    c.track_width = between(0.2, 0.8);
    c.max_wheel_acceleration = between(1.0, 6.0);
  }
  if (unit(rng) < 0.3) {
    const double a = between(0.0, length * 0.8);
    c.velocity_zones.push_back({a, a + between(0.05, length * 0.5), between(0.2, 2.0)});
  }
  if (unit(rng) < 0.3) c.start_velocity = between(0.0, end_speed);
  if (unit(rng) < 0.3) c.end_velocity = between(0.0, end_speed);
  c.reversed = unit(rng) < 0.15;
  return c;
}

}  // namespace tread::testing
