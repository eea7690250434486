#pragma once
// Test paths for the pursuit layer: analytic polylines and arcs built from samples, so the
// expected geometry is known exactly.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "tread/error.hpp"
#include "tread/path/path.hpp"
#include "error_message.hpp"
#include "test_paths.hpp"

namespace tread::pursuit_test {

// A straight path along +x from (0, 0), n samples over length meters.
inline Path straight(double length, std::size_t n, bool reversed = false) {
  PathSamples p;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = length * static_cast<double>(i) / static_cast<double>(n - 1);
    p.s.push_back(s);
    p.x.push_back(s);
    p.y.push_back(0.0);
    p.heading.push_back(0.0);
    p.curvature.push_back(0.0);
    p.dcurvature.push_back(0.0);
  }
  return Path::from_samples(p, {}, reversed);
}

// A circular arc of radius r starting at the origin heading +x, turning left over sweep radians.
inline Path arc(double r, double sweep, std::size_t n) { return tread::testing::arc_path(r, sweep, n); }

using tread::testing::message_of;

}  // namespace tread::pursuit_test
