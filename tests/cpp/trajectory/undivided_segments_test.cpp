// Eq. 14d: a path segment no motion comes near a curvature limit on is left undivided, and the
// plan is the one of the grid divided everywhere (docs/derivations/time_parameterization.md).
// The internal grid functions are compared directly: the same request planned on both grids.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "../../../src/tread/trajectory/time_parameterization.hpp"
#include "trajectory_test_support.hpp"
#include "tread/error.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

using namespace tread;
using namespace tread::testing;

namespace {

// The jerk-free plan on a grid (Trajectory::generate's); nullopt where the request is infeasible.
std::optional<Trajectory> plan_on(detail::Grid grid, const Path& path, const Constraints& c) {
  try {
    return detail::plan_on_grid(std::move(grid), path, c, c.reversed);
  } catch (const InvalidArgument&) {
    return std::nullopt;
  }
}

Path random_request_path(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  if (unit(rng) < 0.6) {
    std::vector<Pose2> poses;
    const int n = 2 + static_cast<int>(unit(rng) * 5);
    double x = 0.0, y = 0.0, h = 0.0;
    for (int k = 0; k < n; ++k) {
      poses.push_back(Pose2::make(x, y, h));
      x += between(0.5, 3.0);
      y += between(-1.5, 1.5);
      h = between(-1.2, 1.2);
    }
    return Path::quintic(poses);
  }
  std::vector<Piece> list;
  const int pieces = 1 + static_cast<int>(unit(rng) * 4.0);
  for (int k = 0; k < pieces; ++k) {
    const double kind = unit(rng);
    if (kind < 0.25) {
      list.push_back(line_piece(between(0.2, 3.0)));
    } else if (kind < 0.5) {
      list.push_back(arc_piece(between(0.3, 4.0) * (unit(rng) < 0.5 ? -1.0 : 1.0), between(0.2, 3.0)));
    } else if (kind < 0.75) {
      list.push_back(clothoid_piece(between(0.3, 3.0), between(-3.0, 3.0), between(-3.0, 3.0)));
    } else {
      list.push_back(wave_piece(between(1.0, 4.0), between(0.2, 2.5), between(0.5, 3.0)));
    }
  }
  return make_path(list, unit(rng) < 0.5 ? 0.005 : between(0.01, 0.1));
}

}  // namespace

TEST(UndividedSegments, GiveThePlanOfTheGridDividedEverywhere) {
  std::mt19937_64 rng(914);
  constexpr double kSpacing = std::numeric_limits<double>::infinity();
  std::size_t nodes_divided = 0, nodes_undivided = 0;
  int planned = 0;
  for (int i = 0; i < 400; ++i) {
    const Path path = random_request_path(rng);
    const Constraints c = random_constraints(rng, path.length(), false, 2.0);
    const std::string label = "case " + std::to_string(i);
    const std::vector<double> splits = detail::zone_splits(c, path.length());
    const std::vector<double> peaks = detail::segment_peaks(path, c);
    detail::Grid divided = detail::build_grid(path, splits, c, kSpacing);
    detail::Grid undivided = detail::build_grid(path, splits, c, kSpacing, {}, peaks);
    nodes_divided += divided.size();
    nodes_undivided += undivided.size();
    EXPECT_LE(undivided.size(), divided.size()) << label;
    const std::optional<Trajectory> a = plan_on(std::move(divided), path, c);
    const std::optional<Trajectory> b = plan_on(std::move(undivided), path, c);
    ASSERT_EQ(a.has_value(), b.has_value()) << label;
    if (!a) continue;
    ++planned;
    EXPECT_NEAR(b->duration(), a->duration(), 1e-12 * a->duration()) << label;
    for (int q = 0; q <= 100; ++q) {
      const double t = a->duration() * q / 100.0;
      EXPECT_NEAR(b->sample(t).velocity, a->sample(t).velocity, 1e-9) << label << " t " << t;
    }
  }
  EXPECT_GT(planned, 300);
  EXPECT_LT(nodes_undivided, nodes_divided);
  std::printf("%d plans: %zu grid nodes divided everywhere, %zu with eq. 14d\n", planned, nodes_divided, nodes_undivided);
}
