// The reference paths of tests/data/scenarios.json, built with the quintic builder: every
// limit at 1 ms samples, and the total time within 0.05 % of the fine-grid optimum (the README's
// claim; measured 1.000002-1.000434).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "trajectory_json_reader.hpp"
#include "trajectory_test_support.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

using namespace tread::testing;

namespace {

tread::Constraints constraints_of(const json::Value& c) {
  tread::Constraints out;
  out.max_velocity = c["max_velocity"].number;
  out.max_acceleration = c["max_acceleration"].number;
  out.max_centripetal_acceleration = c["max_centripetal_acceleration"].number;
  out.track_width = c["track_width"].number;
  out.max_wheel_speed = c["max_wheel_speed"].number;
  return out;
}

}  // namespace

TEST(TrajectoryReference, ScenarioPathsAreExactAndWithinATenthOfAPercentOfTheOptimum) {
  const json::Value scenarios = json::read_file(std::string(TREAD_DATA_DIR) + "/scenarios.json");
  const json::Value& paths = scenarios["paths"];
  ASSERT_EQ(paths.size(), 8u);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const json::Value& scenario = paths[i];
    const std::string id = scenario["id"].string;
    std::vector<tread::Pose2> poses;
    for (const json::Value& p : scenario["poses"].array) poses.push_back({p[0].number, p[1].number, p[2].number});
    const tread::Path path = tread::Path::quintic(poses);
    const tread::Constraints c = constraints_of(scenario["constraints"]);
    const tread::Trajectory trajectory = tread::Trajectory::generate(path, c);
    const Violations v = check(trajectory, path, c);
    EXPECT_TRUE(v.finite) << id;
    EXPECT_LT(v.worst(), 1e-6) << id;
    EXPECT_LT(v.geometry, 1e-9) << id;
    const double ratio = trajectory.duration() / reference_duration(path, c);
    EXPECT_LT(ratio, 1.0005) << id;
    EXPECT_GT(ratio, 0.9995) << id;
    // With a jerk limit as well: the same limits hold and |da/dt| stays within it.
    tread::Constraints jerk = c;
    jerk.max_jerk = 15.0;
    const tread::Trajectory smooth = tread::Trajectory::generate(path, jerk);
    EXPECT_LT(check(smooth, path, jerk).worst(), 1e-6) << id;
    EXPECT_DOUBLE_EQ(smooth.jerk_free_duration(), trajectory.duration()) << id;
    std::printf("%-20s T %.4f s, T / optimum %.6f, with max_jerk 15: %.4f s (x%.3f)\n", id.c_str(),
                trajectory.duration(), ratio, smooth.duration(), smooth.duration() / trajectory.duration());
  }
}
