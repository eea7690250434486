// Velocity zones that share a boundary (or nearly: 1e-15 m apart) with a jerk limit: found by
// fuzz/trajectory (docs/reliability.md, F1). The grid got two nodes at one arc length, and the
// zero-length segment between them turned the samples into NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

using tread::Constraints;
using tread::Path;
using tread::Trajectory;
using tread::VelocityZone;

namespace {

void expect_finite_samples(const Trajectory& trajectory) {
  ASSERT_TRUE(std::isfinite(trajectory.duration()));
  for (int k = 0; k <= 2000; ++k) {
    const double t = trajectory.duration() * static_cast<double>(k) / 2000.0;
    const tread::TrajectoryState st = trajectory.sample(t);
    ASSERT_TRUE(std::isfinite(st.s) && std::isfinite(st.pose.x) && std::isfinite(st.pose.y) &&
                std::isfinite(st.velocity) && std::isfinite(st.angular_velocity) &&
                std::isfinite(st.left_acceleration))
        << "t = " << t;
  }
}

}  // namespace

TEST(TrajectoryZoneBoundaries, TwoZonesOnTheSameSpanWithAJerkLimitGiveFiniteSamples) {
  const Path path = Path::quintic({{0, 0, 0}, {4.7400969304145706, -2.9962921254775106, 1.4058823529411764}},
                                  {.reversed = true});
  Constraints c;
  c.max_velocity = 4.8462745098039219;
  c.max_acceleration = 9.6894117647058824;
  c.max_deceleration = 9.6894165039062496;
  c.max_angular_velocity = 1.6521197385940836;
  c.max_jerk = 94.32691482843137;
  c.reversed = true;
  c.velocity_zones = {{2.9164452807173928, 4.1282099865997459, 1.2415686274509805},
                      {2.9164452807173928, 4.1282099865997459, 0.78956023957979671},
                      {0.21655042999235974, 0.51933608053197011, 2.9884765625026821}};
  const Trajectory trajectory = Trajectory::generate(path, c);
  expect_finite_samples(trajectory);
  // The tighter of the two zones holds throughout their span.
  for (int k = 0; k <= 400; ++k) {
    const tread::TrajectoryState st = trajectory.sample(trajectory.duration() * static_cast<double>(k) / 400.0);
    if (st.s > 2.92 && st.s < 4.12) {
      EXPECT_LE(std::abs(st.velocity), 0.78956023957979671 + 1e-6) << st.s;
    }
  }
}

TEST(TrajectoryZoneBoundaries, ZoneBoundariesAFewUlpsApartGiveFiniteSamples) {
  const Path path = Path::quintic({{0, 0, 0}, {1.924575483049062, -0.72587298324105287, 1.3999912037568936}});
  Constraints c;
  c.max_velocity = 1.4450980392156865;
  c.max_acceleration = 2.8176470588235296;
  c.max_centripetal_acceleration = 2.8176470588235296;
  c.max_angular_velocity = 2.8176470588235296;
  c.track_width = 0.34705882352941181;
  c.max_wheel_speed = 1.7196078431389086;
  c.max_wheel_acceleration = 17.80893684794799;
  c.max_jerk = 78.220657099345146;
  c.velocity_zones = {{2.4530676532889824, 5.3118911827007462, 2.8611764699444815},
                      {2.4530676532889859, 5.3118911827007391, 2.861176470588235},
                      {2.4530676532889859, 5.3118911827000677, 2.861176470588235}};
  expect_finite_samples(Trajectory::generate(path, c));
}
