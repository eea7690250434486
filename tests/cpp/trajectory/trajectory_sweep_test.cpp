// Seeded random sweeps: every limit at 1 ms samples, endpoints exact, no NaN, and the total time
// within 0.1 % of the fine-grid optimum. TREAD_TRAJECTORY_SWEEP=<count> runs more cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "trajectory_test_support.hpp"
#include "tread/trajectory/trajectory.hpp"

using tread::Constraints;
using tread::Path;
using tread::Trajectory;
using namespace tread::testing;

namespace {

int sweep_count(int fallback) {
  if (const char* env = std::getenv("TREAD_TRAJECTORY_SWEEP")) return std::max(1, std::atoi(env));
  return fallback;
}

struct Case {
  Path path;
  Constraints constraints;
};

Path random_path(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const int pieces = 1 + static_cast<int>(unit(rng) * 4.0);
  std::vector<Piece> list;
  for (int i = 0; i < pieces; ++i) {
    const double kind = unit(rng);
    if (kind < 0.25) {
      list.push_back(line_piece(between(0.2, 3.0)));
    } else if (kind < 0.5) {
      const double radius = between(0.3, 4.0) * (unit(rng) < 0.5 ? -1.0 : 1.0);
      list.push_back(arc_piece(radius, between(0.2, 3.0)));
    } else if (kind < 0.75) {
      list.push_back(clothoid_piece(between(0.3, 3.0), between(-3.0, 3.0), between(-3.0, 3.0)));
    } else {
      list.push_back(wave_piece(between(1.0, 4.0), between(0.2, 2.5), between(0.5, 3.0)));
    }
  }
  const double spacing = unit(rng) < 0.8 ? 0.005 : between(0.01, 0.05);
  return make_path(list, spacing, {between(-2, 2), between(-2, 2), between(-3, 3)}, unit(rng) < 0.15);
}

void expect_endpoints(const Trajectory& trajectory, const Path& path, const Constraints& c,
                      const std::string& label) {
  const double sign = (c.reversed || path.reversed()) ? -1.0 : 1.0;
  const auto start = trajectory.start_state();
  const auto end = trajectory.end_state();
  EXPECT_EQ(start.s, 0.0) << label;
  EXPECT_EQ(end.s, path.length()) << label;
  EXPECT_EQ(start.velocity, sign * c.start_velocity) << label;
  EXPECT_EQ(end.velocity, sign * c.end_velocity) << label;
  EXPECT_NEAR(end.pose.x, path.x().back(), 1e-12) << label;
  EXPECT_NEAR(end.pose.y, path.y().back(), 1e-12) << label;
  EXPECT_GT(trajectory.duration(), 0.0) << label;
}

}  // namespace

TEST(TrajectorySweep, RandomPathsRespectEveryLimitAndAreOptimal) {
  std::mt19937_64 rng(20240611);
  const int count = sweep_count(150);
  int generated = 0;
  double worst_ratio = 1.0;
  double worst_coarse = 1.0;
  double best_ratio = 1.0;
  for (int i = 0; i < count; ++i) {
    const Path path = random_path(rng);
    const Constraints c = random_constraints(rng, path.length(), false);
    const std::string label = "case " + std::to_string(i);
    Trajectory trajectory = [&] {
      try {
        return Trajectory::generate(path, c);
      } catch (const tread::InvalidArgument& e) {
        // Only the start or end speed can be infeasible here; say which and move on.
        const std::string what = e.what();
        EXPECT_TRUE(what.rfind("start_velocity", 0) == 0 || what.rfind("end_velocity", 0) == 0)
            << label << ": " << what;
        return Trajectory::generate(path, [&] {
          Constraints rest = c;
          rest.start_velocity = 0.0;
          rest.end_velocity = 0.0;
          return rest;
        }());
      }
    }();
    ++generated;
    Constraints used = c;
    used.start_velocity = trajectory.start_state().velocity * (c.reversed || path.reversed() ? -1 : 1);
    used.end_velocity = trajectory.end_state().velocity * (c.reversed || path.reversed() ? -1 : 1);
    const Violations v = check(trajectory, path, used);
    EXPECT_TRUE(v.finite) << label;
    EXPECT_LT(v.worst(), 1e-6) << label << " velocity " << v.velocity << " zone " << v.zone
                               << " centripetal " << v.centripetal << " angular " << v.angular
                               << " wheel " << v.wheel_speed << " accel " << v.acceleration
                               << " decel " << v.deceleration;
    EXPECT_LT(v.geometry, 1e-6) << label;
    expect_endpoints(trajectory, path, used, label);
    const double ratio = trajectory.duration() / reference_duration(path, used);
    // Paths sampled every 5 mm (the builders' default) are within 0.1 % of the optimum. Coarser
    // samples pay for the curvature margin that keeps the limits on the true curve between them
    // (docs/derivations/time_parameterization.md, eq. 11): within 0.5 %.
    const bool dense = path.s()[1] <= 0.005 + 1e-12;
    (dense ? worst_ratio : worst_coarse) = std::max(dense ? worst_ratio : worst_coarse, ratio);
    best_ratio = std::min(best_ratio, ratio);
    EXPECT_LT(ratio, dense ? 1.001 : 1.005) << label;
    EXPECT_GT(ratio, 0.999) << label;
  }
  EXPECT_EQ(generated, count);
  std::printf("duration / fine-grid optimum over %d cases: [%.6f, %.6f] at 5 mm, up to %.6f coarser\n",
              count, best_ratio, worst_ratio, worst_coarse);
}

TEST(TrajectorySweep, WheelAccelerationHoldsAtEverySample) {
  std::mt19937_64 rng(77);
  // 2,000 cases by default: at 2,000 the old grid switch shortened 9 of them (issue 9), so the
  // "an extra limit only slows the robot" check below must see that many to catch it.
  const int count = std::getenv("TREAD_TRAJECTORY_SWEEP") != nullptr ? sweep_count(150) / 3 : 2000;
  for (int i = 0; i < count; ++i) {
    const Path path = random_path(rng);
    Constraints c = random_constraints(rng, path.length(), true);
    c.start_velocity = 0.0;
    c.end_velocity = 0.0;
    const Trajectory trajectory = Trajectory::generate(path, c);
    const Violations v = check(trajectory, path, c);
    const std::string label = "case " + std::to_string(i);
    EXPECT_TRUE(v.finite) << label;
    EXPECT_LT(v.worst(), 1e-6) << label << " wheel acceleration " << v.wheel_acceleration;
    expect_endpoints(trajectory, path, c, label);
    // The extra limit can only slow the robot down.
    Constraints without = c;
    without.max_wheel_acceleration = Constraints::kNoLimit;
    EXPECT_GE(trajectory.duration(), Trajectory::generate(path, without).duration() * (1 - 1e-12)) << label;
  }
}

TEST(TrajectorySweep, JerkLimitedTrajectoriesRespectEveryLimit) {
  std::mt19937_64 rng(4242);
  const int count = sweep_count(150) / 3;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_ratio = 1.0;
  for (int i = 0; i < count; ++i) {
    const Path path = random_path(rng);
    Constraints c = random_constraints(rng, path.length(), unit(rng) < 0.3);
    c.max_jerk = 2.0 + 30.0 * unit(rng);
    const std::string label = "case " + std::to_string(i);
    Trajectory trajectory = [&] {
      try {
        return Trajectory::generate(path, c);
      } catch (const tread::InvalidArgument&) {
        c.start_velocity = 0.0;
        c.end_velocity = 0.0;
        return Trajectory::generate(path, c);
      }
    }();
    const Violations v = check(trajectory, path, c);
    EXPECT_TRUE(v.finite) << label;
    EXPECT_LT(v.worst(), 1e-6) << label << " jerk " << v.jerk << " velocity " << v.velocity
                               << " centripetal " << v.centripetal << " wheel " << v.wheel_speed
                               << " accel " << v.acceleration << " decel " << v.deceleration
                               << " wheel accel " << v.wheel_acceleration << " zone " << v.zone;
    EXPECT_LT(v.geometry, 1e-6) << label;
    expect_endpoints(trajectory, path, c, label);
    EXPECT_NEAR(trajectory.start_state().acceleration, 0.0, 1e-9) << label;
    EXPECT_NEAR(trajectory.end_state().acceleration, 0.0, 1e-9) << label;
    EXPECT_GE(trajectory.duration(), trajectory.jerk_free_duration()) << label;
    worst_ratio = std::max(worst_ratio, trajectory.duration() / trajectory.jerk_free_duration());
  }
  std::printf("jerk-limited duration / jerk-free optimum, worst of %d: %.4f\n", count, worst_ratio);
}
