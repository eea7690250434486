// Path builders (quintic Hermite, cubic Bezier from points and from waypoints, smoothed
// polylines) on fuzzed waypoints and parameters, then the queries a controller makes on the
// result. Properties: a builder returns or throws tread::InvalidArgument; a path built from
// finite input has finite samples and non-decreasing arc length; queries at finite points within
// a field's reach (|x|, |y| <= 1e4 m) return finite values.
#include <cmath>
#include <optional>

#include "fuzz_support.hpp"
#include "tread/path/path.hpp"
#include "tread/path/smoothing.hpp"

using namespace tread;
using tread::fuzz::Numbers;

namespace {

void check_sample(const PathSample& p, const char* what) {
  if (!fuzz::all_finite({p.s, p.x, p.y, p.heading, p.curvature, p.dcurvature})) fuzz::fail(what, "not finite");
}

void check_path(const Path& path) {
  fuzz::require_finite(path.length(), "path length");
  const auto s = path.s();
  for (std::size_t i = 0; i < path.size(); ++i) {
    check_sample(path.sample(i), "stored sample");
    if (i > 0 && !(s[i] >= s[i - 1])) fuzz::fail("arc length decreases along the samples");
  }
}

void query(const Path& path, Numbers& in) {
  for (int k = 0; k < 8 && !in.empty(); ++k) {
    const bool in_reach = in.flag();
    const double x = in_reach ? in.typical(-1e4, 1e4) : in.any();
    const double y = in_reach ? in.typical(-1e4, 1e4) : in.any();
    const double s = in_reach ? in.typical(-1.0, path.length() + 1.0) : in.any();
    const double radius = in_reach ? in.typical(0.0, 1e3) : in.any();
    fuzz::note("query.x", x), fuzz::note("query.y", y), fuzz::note("query.s", s), fuzz::note("radius", radius);
    const PathSample at = path.sample_at_distance(s);
    const ClosestPoint closest = path.closest({x, y});
    const std::optional<PathSample> hit = path.circle_intersection({x, y}, radius, in_reach ? 0.0 : in.any());
    if (in_reach) {
      check_sample(at, "sample_at_distance");
      check_sample(closest.sample, "closest");
      fuzz::require_finite(closest.distance, "closest distance");
      fuzz::require_finite(closest.cross_track_error, "closest cross-track error");
      if (closest.index + 1 >= path.size() && path.size() > 1) fuzz::fail("closest segment index out of range");
      if (hit) check_sample(*hit, "circle_intersection");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Numbers in(data, size);
  const bool finite_only = in.flag();
  const int builder = in.integer<int>(0, 3);
  const double spacing = in.mostly(1e-3, 1.0);
  const double tolerance = in.mostly(1e-5, 1e-2);
  const bool reversed = in.flag();
  fuzz::context().clear();
  fuzz::note("builder", builder), fuzz::note("spacing", spacing), fuzz::note("tolerance", tolerance);
  std::optional<Path> path;
  bool finite_params = fuzz::all_finite({spacing, tolerance});
  if (builder == 0) {
    const auto poses = in.poses(12, finite_only);
    std::vector<double> scales;
    if (in.flag()) {
      for (std::size_t i = 0; i < poses.size(); ++i) scales.push_back(in.mostly(0.1, 3.0));
    }
    for (const Pose2& p : poses) fuzz::note("pose.x", p.x), fuzz::note("pose.y", p.y), fuzz::note("pose.h", p.heading);
    for (const Pose2& p : poses) finite_params = finite_params && fuzz::all_finite({p.x, p.y, p.heading});
    for (double v : scales) finite_params = finite_params && std::isfinite(v);
    fuzz::plans([&] { path = Path::quintic(poses, {.spacing = spacing, .tolerance = tolerance,
                                                   .tangent_scales = scales, .reversed = reversed}); });
  } else if (builder == 1) {
    const auto points = in.points(16, finite_only);
    for (const Vec2& p : points) fuzz::note("point.x", p.x), fuzz::note("point.y", p.y);
    for (const Vec2& p : points) finite_params = finite_params && fuzz::all_finite({p.x, p.y});
    fuzz::plans([&] { path = Path::bezier(points, {.spacing = spacing, .tolerance = tolerance, .reversed = reversed}); });
  } else if (builder == 2) {
    std::vector<BezierWaypoint> waypoints;
    const auto anchors = in.points(8, finite_only);
    for (const Vec2& a : anchors) {
      std::optional<Vec2> prev, next;
      if (in.flag()) prev = Vec2{a.x + in.mostly(-2.0, 2.0), a.y + in.mostly(-2.0, 2.0)};
      if (in.flag()) next = Vec2{a.x + in.mostly(-2.0, 2.0), a.y + in.mostly(-2.0, 2.0)};
      for (const auto& c : {std::optional<Vec2>(a), prev, next}) {
        if (c) finite_params = finite_params && fuzz::all_finite({c->x, c->y});
      }
      waypoints.emplace_back(a, prev, next);
    }
    fuzz::plans([&] { path = Path::bezier(waypoints, {.spacing = spacing, .tolerance = tolerance, .reversed = reversed}); });
  } else {
    const auto points = in.points(16, finite_only);
    SmoothingParams params{.spacing = in.mostly(0.01, 1.0), .weight_data = in.mostly(0.0, 1.0),
                           .weight_smooth = in.mostly(0.0, 1.0), .tolerance = in.mostly(1e-9, 1e-3),
                           .max_iterations = in.integer<std::size_t>(0, 2000), .reversed = reversed};
    // The smoother takes its own spacing and tolerance: the ones drawn above are not its inputs.
    finite_params = fuzz::all_finite({params.spacing, params.weight_data, params.weight_smooth, params.tolerance});
    for (const Vec2& p : points) finite_params = finite_params && fuzz::all_finite({p.x, p.y});
    fuzz::plans([&] { path = Path::smoothed(points, params); });
  }
  if (!path) return 0;
  if (!finite_params) fuzz::fail("a builder accepted a non-finite input");
  check_path(*path);
  query(*path, in);
  return 0;
}
