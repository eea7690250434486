// Instructions per Follower tick against path length, counted by callgrind (exact and repeatable,
// unlike wall time on a shared machine). Built and run by bench/bench_ticks.py (`make bench`):
//
//   bench_follower_tick SAMPLES TICKS MODE
//
// on a straight path of SAMPLES samples 5 mm apart (at least 1,000), the robot driving 1 m/s
// along it for 150 uncounted ticks of 10 ms and then TICKS counted ones. MODE normal: the robot is on the path (the windowed closest-point search).
// MODE recovery: the robot is 0.4 m beside it (beyond recovery_distance, within max_deviation),
// so every tick is a recovery tick (the bounded recovery window is searched too).
// Only the ticks are instrumented (CALLGRIND_START/STOP_INSTRUMENTATION around the loop); run
// under valgrind --tool=callgrind --instr-atstart=no, the instructions collected / TICKS is the
// cost of one tick.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "tread/follow/follower.hpp"
#include "tread/sim/model_feedforward.hpp"
#include "tread/trajectory/trajectory.hpp"

int main(int argc, char** argv) {
  if (argc != 4 || (std::strcmp(argv[3], "normal") != 0 && std::strcmp(argv[3], "recovery") != 0)) {
    std::fprintf(stderr, "usage: bench_follower_tick SAMPLES TICKS normal|recovery\n");
    return 2;
  }
  const std::size_t n = std::strtoul(argv[1], nullptr, 10);
  const int ticks = std::atoi(argv[2]);
  const bool recovery = std::strcmp(argv[3], "recovery") == 0;
  tread::PathSamples samples;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = 0.005 * static_cast<double>(i);  // a straight path sampled every 5 mm
    samples.s.push_back(s);
    samples.x.push_back(s);
    samples.y.push_back(0.0);
    samples.heading.push_back(0.0);
    samples.curvature.push_back(0.0);
    samples.dcurvature.push_back(0.0);
  }
  const tread::Path path = tread::Path::from_samples(samples);
  const tread::Trajectory trajectory =
      tread::Trajectory::generate(path, {.max_velocity = 2.0, .max_acceleration = 2.0});
  tread::FollowerConfig config;
  config.track_width = 0.56;
  config.feedforward = tread::model_feedforward(tread::DrivetrainParams::frc_kitbot());
  config.feedforward.track_width = 0.56;
  const tread::Pose2 start{0.0, recovery ? 0.4 : 0.0, 0.0};
  tread::Follower follower(path, trajectory, config, start);
  double total = 0.0;
  int recovery_ticks = 0;
  // 150 ticks first (1.5 m), uncounted, so that the recovery window (1 m either side of the
  // progress) is whole on every counted tick, as it is on any path away from its ends.
  constexpr int kWarmup = 150;
  for (int k = 0; k < kWarmup + ticks; ++k) {
    if (k == kWarmup) CALLGRIND_START_INSTRUMENTATION;
    const double d = 0.01 * k;  // the robot drives 1 m/s along the path
    const tread::TelemetryRecord& r =
        follower.update({.left_distance = d, .right_distance = d}, 0.01);
    total += r.left_voltage;
    if (k >= kWarmup && r.pursuit.recovery_search) ++recovery_ticks;
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  // The checksum keeps the loop from being optimized away; the count shows the mode held.
  std::printf("%g %d %d\n", total, recovery_ticks, follower.done() ? 1 : 0);
  return 0;
}
