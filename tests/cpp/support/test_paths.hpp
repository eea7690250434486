#pragma once
// Analytic test paths built from samples, so the expected geometry is known exactly.
#include <cmath>
#include <cstddef>

#include "tread/path/path.hpp"

namespace tread::testing {

/** The samples of a circular arc of radius r (m) from the origin heading +x, turning left over sweep rad. */
inline PathSamples arc_samples(double r, double sweep, std::size_t n) {
  PathSamples p;
  for (std::size_t i = 0; i < n; ++i) {
    const double phi = sweep * static_cast<double>(i) / static_cast<double>(n - 1);
    p.s.push_back(r * phi);
    p.x.push_back(r * std::sin(phi));
    p.y.push_back(r - r * std::cos(phi));
    p.heading.push_back(phi);
    p.curvature.push_back(1.0 / r);
    p.dcurvature.push_back(0.0);
  }
  return p;
}

/** The same arc as a Path. */
inline Path arc_path(double r, double sweep, std::size_t n) { return Path::from_samples(arc_samples(r, sweep, n)); }

}  // namespace tread::testing
