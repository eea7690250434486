#pragma once
/**
 * @file
 * The first time a piecewise constant-jerk motion reaches a position: the one search behind
 * TrapezoidProfile::time_left_until and SCurveProfile::time_left_until (a trapezoid is the
 * jerk-free case). Not part of the user API.
 *
 * Method: each piece is split at its velocity zeros into pieces on which the position is
 * monotone; the first monotone piece whose ends bracket the target holds the answer, found by
 * the bracketed Newton-bisection of polynomial_roots.hpp. An end within the tolerance of the
 * target counts as reaching it, so a profile that only touches the target (a turn-around
 * exactly there, or the goal itself) is found too.
 */
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "tread/profile/detail/polynomial_roots.hpp"

namespace tread::detail {

/** One constant-jerk piece: its start time and state, its duration and jerk (SI units). */
struct MotionPiece {
  double start_time = 0.0;    ///< s
  double duration = 0.0;      ///< s, >= 0
  double position = 0.0;      ///< m at start_time
  double velocity = 0.0;      ///< m/s at start_time
  double acceleration = 0.0;  ///< m/s^2 at start_time
  double jerk = 0.0;          ///< m/s^3 throughout
};

/** Distance below which a position counts as the target: 1e-12 relative, or 1e-12 m. */
inline double reach_tolerance(double target) noexcept { return 1e-12 * (1.0 + std::abs(target)); }

/**
 * The earliest time in the pieces at which the position equals target (within
 * reach_tolerance), or nullopt when the motion never gets there. Pieces are in time order.
 */
inline std::optional<double> first_time_at(double target, const MotionPiece* pieces,
                                           std::size_t count) noexcept {
  const double tolerance = reach_tolerance(target);
  for (std::size_t i = 0; i < count; ++i) {
    const MotionPiece& piece = pieces[i];
    // p(x) - target, lowest power first.
    const Polynomial c{piece.position - target, piece.velocity, 0.5 * piece.acceleration,
                       piece.jerk / 6.0, 0.0};
    auto offset = [&](double x) { return evaluate<3>(c, x); };
    // Velocity zeros inside the piece split it into monotone parts.
    std::array<double, 4> edges{0.0, piece.duration, piece.duration, piece.duration};
    std::size_t edge_count = 1;
    const Roots turns = roots_in({piece.velocity, piece.acceleration, 0.5 * piece.jerk, 0.0, 0.0},
                                 2, 0.0, piece.duration);
    for (std::size_t k = 0; k < turns.count; ++k) {
      if (turns.values[k] > edges[edge_count - 1] && turns.values[k] < piece.duration) {
        edges[edge_count++] = turns.values[k];
      }
    }
    edges[edge_count++] = piece.duration;
    double f_left = offset(0.0);
    if (std::abs(f_left) <= tolerance) return piece.start_time;
    for (std::size_t k = 1; k < edge_count; ++k) {
      const double left = edges[k - 1], right = edges[k];
      const double f_right = offset(right);
      if ((f_left < 0.0) != (f_right < 0.0) && std::abs(f_right) > tolerance) {
        return piece.start_time + bracketed_root<3>(c, left, right, f_left, f_right);
      }
      if (std::abs(f_right) <= tolerance) return piece.start_time + right;
      f_left = f_right;
    }
  }
  return std::nullopt;
}

}  // namespace tread::detail
