// Trapezoid and jerk-limited S-curve profiles on fuzzed limits and boundary states, then sampling.
// Properties: construction returns or throws tread::InvalidArgument; from finite accepted input
// the duration is finite, every sample is finite and within the velocity limit (the start may
// exceed it: a profile then brakes), and the profile ends at the goal position.
#include <algorithm>
#include <cmath>
#include <optional>

#include "fuzz_support.hpp"
#include "tread/profile/scurve_profile.hpp"
#include "tread/profile/trapezoid_profile.hpp"

using namespace tread;
using tread::fuzz::Numbers;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Numbers in(data, size);
  const bool scurve = in.flag();
  const double vmax = in.mostly(0.1, 5.0), amax = in.mostly(0.1, 10.0), jmax = in.mostly(0.5, 100.0);
  const double p0 = in.mostly(-10.0, 10.0), v0 = in.flag() ? 0.0 : in.mostly(-3.0, 3.0);
  const double p1 = in.mostly(-10.0, 10.0), v1 = in.flag() ? 0.0 : in.mostly(-3.0, 3.0);
  const double a0 = scurve && in.flag() ? in.mostly(-5.0, 5.0) : 0.0;
  fuzz::context().clear();
  fuzz::note("scurve", scurve), fuzz::note("max_velocity", vmax), fuzz::note("max_acceleration", amax);
  fuzz::note("max_jerk", jmax), fuzz::note("start.position", p0), fuzz::note("start.velocity", v0);
  fuzz::note("start.acceleration", a0), fuzz::note("goal.position", p1), fuzz::note("goal.velocity", v1);
  const bool finite = fuzz::all_finite({vmax, amax, scurve ? jmax : 0.0, p0, v0, p1, v1, a0});
  double duration = 0.0;
  double v_bound = std::max(vmax, std::abs(v0)) * (1 + 1e-6) + 1e-9;
  // The end position's rounding grows with the largest position the motion passes: a brake from
  // a start far beyond the limits (1e6 m/s at a jerk of 2.45 m/s³) goes out to 1e21 m and back,
  // where one ulp is 2.6e5 m. So the goal check's scale counts the samples' reach too.
  double reach = std::max({1.0, std::abs(p0), std::abs(p1)});
  auto check = [&](double position, double velocity, double acceleration, const char* what) {
    if (!fuzz::all_finite({position, velocity, acceleration})) fuzz::fail(what, "sample not finite");
    if (std::abs(velocity) > v_bound) fuzz::fail(what, "|velocity| above the limit");
    reach = std::max(reach, std::abs(position));
  };
  if (scurve) {
    std::optional<SCurveProfile> profile;
    if (!fuzz::plans([&] { profile.emplace(SCurveConstraints{vmax, amax, jmax}, ProfileState{p0, v0, a0},
                                           ProfileState{p1, v1, 0.0}); })) return 0;
    if (!finite) fuzz::fail("SCurveProfile accepted a non-finite input");
    duration = profile->duration();
    fuzz::require_finite(duration, "scurve duration");
    v_bound = std::max(v_bound, std::abs(v0) + a0 * a0 / (2 * jmax) + 1e-6);  // a start acceleration overshoots
    for (int k = 0; k <= 64; ++k) {
      const SCurveState s = profile->sample(duration * k / 64.0);
      check(s.position, s.velocity, s.acceleration, "scurve");
      fuzz::require_finite(s.jerk, "scurve jerk");
    }
    if (std::abs(profile->sample(duration).position - p1) > 1e-4 * reach) fuzz::fail("scurve misses the goal");
  } else {
    std::optional<TrapezoidProfile> profile;
    if (!fuzz::plans([&] { profile.emplace(TrapezoidConstraints{vmax, amax}, ProfileBoundary{p0, v0},
                                           ProfileBoundary{p1, v1}); })) return 0;
    if (!finite) fuzz::fail("TrapezoidProfile accepted a non-finite input");
    duration = profile->duration();
    fuzz::require_finite(duration, "trapezoid duration");
    for (int k = 0; k <= 64; ++k) {
      const ProfileState s = profile->sample(duration * k / 64.0);
      check(s.position, s.velocity, s.acceleration, "trapezoid");
    }
    if (std::abs(profile->sample(duration).position - p1) > 1e-4 * reach) fuzz::fail("trapezoid misses the goal");
  }
  return 0;
}
