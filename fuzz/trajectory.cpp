// Trajectory generation on a fuzzed path with fuzzed constraints (every field, velocity zones,
// start and end speeds), then sampling. Properties: generate returns or throws
// tread::InvalidArgument; from finite accepted input the duration is finite and every sample is
// finite, with |velocity| within max_velocity and the wheel speeds within max_wheel_speed.
#include <cmath>
#include <optional>

#include "fuzz_support.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

using namespace tread;
using tread::fuzz::Numbers;

namespace {

double limit_or_none(Numbers& in, double lo, double hi) {
  return in.flag() ? Constraints::kNoLimit : in.mostly(lo, hi);
}

void check_state(const TrajectoryState& st, const Constraints& c) {
  if (!fuzz::all_finite({st.t, st.s, st.pose.x, st.pose.y, st.pose.heading, st.velocity, st.angular_velocity,
                         st.acceleration, st.jerk, st.curvature, st.left_velocity, st.right_velocity,
                         st.left_acceleration, st.right_acceleration})) {
    fuzz::note("sample.t", st.t), fuzz::note("s", st.s), fuzz::note("x", st.pose.x), fuzz::note("v", st.velocity);
    fuzz::note("a", st.acceleration), fuzz::note("jerk", st.jerk), fuzz::note("omega", st.angular_velocity);
    fuzz::note("left_acceleration", st.left_acceleration);
    fuzz::fail("trajectory sample not finite");
  }
  const double slack = 1e-6;
  if (std::abs(st.velocity) > c.max_velocity * (1 + slack) + slack) fuzz::fail("|velocity| > max_velocity");
  if (c.track_width > 0 && std::isfinite(c.max_wheel_speed)) {
    const double wheel = std::max(std::abs(st.left_velocity), std::abs(st.right_velocity));
    if (wheel > c.max_wheel_speed * (1 + slack) + slack) fuzz::fail("wheel speed > max_wheel_speed");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Numbers in(data, size);
  std::vector<Pose2> poses = {{0, 0, 0}};
  const auto n = in.integer<int>(1, 4);
  for (int i = 0; i < n; ++i) {
    poses.push_back({poses.back().x + in.typical(0.2, 5.0), in.typical(-3.0, 3.0), in.typical(-1.5, 1.5)});
  }
  std::optional<Path> path;
  if (!fuzz::plans([&] { path = Path::quintic(poses, {.reversed = in.flag()}); })) return 0;

  Constraints c;
  c.max_velocity = in.mostly(0.1, 5.0);
  c.max_acceleration = in.mostly(0.1, 10.0);
  if (in.flag()) c.max_deceleration = in.mostly(0.1, 10.0);
  c.max_centripetal_acceleration = limit_or_none(in, 0.1, 10.0);
  c.max_angular_velocity = limit_or_none(in, 0.1, 10.0);
  c.track_width = in.flag() ? 0.0 : in.mostly(0.1, 1.0);
  c.max_wheel_speed = limit_or_none(in, 0.1, 6.0);
  c.max_wheel_acceleration = limit_or_none(in, 0.1, 20.0);
  c.max_jerk = limit_or_none(in, 0.5, 100.0);
  c.start_velocity = in.flag() ? 0.0 : in.mostly(0.0, 3.0);
  c.end_velocity = in.flag() ? 0.0 : in.mostly(0.0, 3.0);
  c.reversed = path->reversed();
  const auto zones = in.integer<int>(0, 3);
  for (int i = 0; i < zones; ++i) {
    const double start = in.mostly(0.0, path->length());
    c.velocity_zones.push_back({start, start + in.mostly(0.0, 3.0), in.mostly(0.05, 3.0)});
  }
  fuzz::context().clear();
  for (const Pose2& q : poses) {
    fuzz::note("pose.x", q.x), fuzz::note("pose.y", q.y), fuzz::note("pose.heading", q.heading);
  }
  fuzz::note("reversed", path->reversed());
  fuzz::note("max_velocity", c.max_velocity), fuzz::note("max_acceleration", c.max_acceleration);
  fuzz::note("max_deceleration", c.deceleration());
  fuzz::note("max_centripetal_acceleration", c.max_centripetal_acceleration);
  fuzz::note("max_angular_velocity", c.max_angular_velocity), fuzz::note("track_width", c.track_width);
  fuzz::note("max_wheel_speed", c.max_wheel_speed), fuzz::note("max_wheel_acceleration", c.max_wheel_acceleration);
  fuzz::note("max_jerk", c.max_jerk), fuzz::note("start_velocity", c.start_velocity);
  fuzz::note("end_velocity", c.end_velocity);
  for (const auto& z : c.velocity_zones) {
    fuzz::note("zone.start", z.start_distance), fuzz::note("zone.end", z.end_distance);
    fuzz::note("zone.max_velocity", z.max_velocity);
  }
  std::optional<Trajectory> trajectory;
  if (!fuzz::plans([&] { trajectory = Trajectory::generate(*path, c); })) return 0;
  // max_velocity may be infinite (documented: no speed limit where other limits bound the speed).
  bool finite = fuzz::all_finite({c.max_acceleration, c.track_width, c.start_velocity, c.end_velocity,
                                  c.deceleration()}) &&
                !std::isnan(c.max_velocity);
  for (const auto& z : c.velocity_zones) finite = finite && fuzz::all_finite({z.start_distance, z.end_distance, z.max_velocity});
  if (!finite) fuzz::fail("generate accepted a non-finite constraint");
  fuzz::require_finite(trajectory->duration(), "trajectory duration");
  fuzz::require_finite(trajectory->length(), "trajectory length");
  const double duration = trajectory->duration();
  fuzz::note("duration", duration);
  for (int k = 0; k <= 64; ++k) check_state(trajectory->sample(duration * k / 64.0), c);
  for (int k = 0; k < 4 && !in.empty(); ++k) {
    const double t = in.any();
    fuzz::note("t", t);
    const TrajectoryState st = trajectory->sample(t);  // clamps: finite even for a wild t
    if (!std::isnan(t)) check_state(st, c);
    const double at = trajectory->time_at_distance(in.typical(-1.0, trajectory->length() + 1.0));
    fuzz::require_finite(at, "time_at_distance");
  }
  return 0;
}
