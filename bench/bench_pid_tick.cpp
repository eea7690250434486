// Per-tick cost of tread::Pid::update in C++ (no Python): best of 7 runs of 200000 ticks.
// Built and run by bench/bench_ticks.py (make bench), through bench/ticks/CMakeLists.txt.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "tread/control/pid.hpp"

int main() {
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> setpoints(200000), measurements(200000);
  for (double& x : setpoints) x = value(rng);
  for (double& x : measurements) x = value(rng);
  const tread::PidGains gains{.kp = 1.3, .ki = 0.7, .kd = 0.05};
  struct Case {
    const char* name;
    tread::PidConfig config;
  };
  const Case cases[] = {
      {"plain PID", {.anti_windup = tread::AntiWindup::none}},
      {"limits + back-calculation + D filter + slew",
       {.output_min = -1.0, .output_max = 1.0, .anti_windup = tread::AntiWindup::back_calculation,
        .derivative_filter_time = 0.02, .max_output_rate = 50.0}},
  };
  std::printf("| Pid::update | best ns/tick |\n|---|---|\n");
  double checksum = 0.0;
  for (const Case& c : cases) {
    tread::Pid pid(gains, c.config);
    double best = 1e300;
    for (int repeat = 0; repeat < 7; ++repeat) {
      const auto start = std::chrono::steady_clock::now();
      for (std::size_t k = 0; k < setpoints.size(); ++k) {
        checksum += pid.update(setpoints[k], measurements[k], 0.01);
      }
      const auto stop = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count() /
                                static_cast<double>(setpoints.size()));
    }
    std::printf("| %s | %.1f |\n", c.name, best);
  }
  std::printf("\n(checksum %g)\n", checksum);  // keeps the loops from being optimized away
}
