// Eq. 12d: on a joint step (a short step from an interior waypoint) the wheel rows take the curve
// of the step's own waypoint segment, read from the next path step; a joint step that is its
// whole waypoint segment has no such next step, and keeps eq. 12b's margins
// (docs/derivations/time_parameterization.md). The internal grid is read directly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../../../src/tread/trajectory/time_parameterization.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

using namespace tread;

namespace {

// A path along the x axis through samples at `s`, with waypoints at `knots`, curvature 0.5 1/m
// on the first half and 0.2 1/m after (the jump at the second knot), slope 0.
Path path_through(const std::vector<double>& s, std::vector<double> knots) {
  PathSamples samples;
  for (const double x : s) {
    samples.s.push_back(x);
    samples.x.push_back(x);
    samples.y.push_back(0.0);
    samples.heading.push_back(0.0);
    samples.curvature.push_back(x < 0.5 + 1e-12 ? 0.5 : 0.2);
    samples.dcurvature.push_back(0.0);
  }
  return Path::from_samples(std::move(samples), std::move(knots));
}

Constraints wheel_limits() {
  return {.max_velocity = 2.0, .max_acceleration = 2.0, .track_width = 0.5, .max_wheel_acceleration = 3.0};
}

// The joint curves the grid records, by the arc length at the start of their step.
std::vector<double> joint_curve_starts(const Path& path) {
  const detail::Grid g = detail::build_grid(path, {}, wheel_limits(), detail::kFineGridSpacing);
  std::vector<double> out;
  for (const detail::Grid::JointCurve& j : g.joint_curves) out.push_back(g.s(j.first));
  return out;
}

}  // namespace

TEST(JointSteps, AJointStepFollowedByItsOwnSegmentTakesThatSegmentsCurve) {
  // Waypoints at 0, 0.5 and 1; the joint step 0.5 -> 0.5005 is followed by more of its segment.
  const Path path = path_through({0.0, 0.25, 0.5, 0.5005, 0.75, 1.0}, {0.0, 0.5, 1.0});
  const std::vector<double> starts = joint_curve_starts(path);
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_DOUBLE_EQ(starts[0], 0.5);
}

TEST(JointSteps, AJointStepThatIsItsWholeSegmentKeepsTheNodeMargins) {
  // Waypoints at 0, 0.5, 0.5005 and 1: the step 0.5 -> 0.5005 is a whole waypoint segment, and
  // the next path step belongs to the next segment's curve, which says nothing of this one's.
  // The joint step at 0.5005 is followed by more of its own segment.
  const Path path = path_through({0.0, 0.25, 0.5, 0.5005, 0.5010, 0.75, 1.0}, {0.0, 0.5, 0.5005, 1.0});
  const std::vector<double> starts = joint_curve_starts(path);
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_DOUBLE_EQ(starts[0], 0.5005);
}
