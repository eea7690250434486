// Instructions per Follower tick against path length, counted by callgrind (exact and repeatable,
// unlike wall time on a shared machine). Build and run from the repository root:
//
//   cmake --build build/release
//   g++ -std=c++20 -O2 -Iinclude -Ibuild/release/generated bench/bench_follower_tick.cpp \
//       build/release/libtread.a -o /tmp/follower_tick
//   for n in 1000 100000; do for t in 200 400; do
//     valgrind --tool=callgrind --callgrind-out-file=/dev/null /tmp/follower_tick $n $t 2>&1 | grep Collected
//   done; done
//
// (instructions at 400 ticks - at 200 ticks) / 200 is the cost of one tick on an n-sample path.
#include <cstdio>
#include <cstdlib>

#include "tread/follow/follower.hpp"
#include "tread/sim/model_feedforward.hpp"
#include "tread/trajectory/trajectory.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: follower_tick SAMPLES TICKS\n");
    return 2;
  }
  const std::size_t n = std::strtoul(argv[1], nullptr, 10);
  const int ticks = std::atoi(argv[2]);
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
  tread::Follower follower(path, trajectory, config);
  double total = 0.0;
  for (int k = 0; k < ticks; ++k) {
    const double d = 0.01 * k;  // the robot drives 1 m/s along the path
    total += follower.update({.left_distance = d, .right_distance = d}, 0.01).left_voltage;
  }
  std::printf("%g\n", total);
  return 0;
}
