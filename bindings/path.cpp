// Python face of the path layer: tread.Path and its builders.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/operators.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert_support.hpp"
#include "tread/error.hpp"
#include "tread/path/bezier.hpp"
#include "tread/path/path.hpp"
#include "tread/path/quintic_hermite.hpp"
#include "tread/path/smoothing.hpp"
#include "tread/ranges.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

using ReadOnlyArray = nb::ndarray<nb::numpy, const double, nb::ndim<1>>;

/** A read-only float64 numpy view of one of the path's arrays, keeping the Path alive. */
ReadOnlyArray view(std::span<const double> values, nb::handle owner) {
  const size_t shape[1] = {values.size()};
  return ReadOnlyArray(values.data(), 1, shape, owner);
}

using SegmentArray = nb::ndarray<nb::numpy, const double, nb::ndim<3>>;

/** Each segment's N points as a read-only (segments, N, 2) float64 array (a copy). */
template <std::size_t N, class Curve, class Get>
SegmentArray segment_points(const Curve& curve, Get get) {
  const std::size_t segments = curve.segment_count();
  auto* data = new double[segments * N * 2 + 1];
  for (std::size_t k = 0; k < segments; ++k) {
    const std::array<Vec2, N>& points = get(curve, k);
    for (std::size_t j = 0; j < N; ++j) {
      data[(k * N + j) * 2] = points[j].x;
      data[(k * N + j) * 2 + 1] = points[j].y;
    }
  }
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  const size_t shape[3] = {segments, N, 2};
  return SegmentArray(data, 3, shape, owner);
}

std::string describe(nb::handle item) { return short_repr(item); }

// The quintic builder's interior convention from its Python name.
QuinticInterior to_interior(const std::string& name) {
  if (name == "c2") return QuinticInterior::kC2;
  if (name == "wpilib") return QuinticInterior::kWpilib;
  throw_invalid_message("interior must be \"c2\" or \"wpilib\", got \"" + name + "\"");
}

/** Sequence items as Pose2: a Pose2 or any (x, y, heading) sequence. */
std::vector<Pose2> to_poses(nb::handle poses) {
  std::vector<Pose2> out;
  std::size_t index = 0;
  for (nb::handle item : poses) {
    Pose2 pose;
    if (nb::try_cast(item, pose)) {
      out.push_back(pose);
    } else {
      const std::string name = "poses[" + std::to_string(index) + "]";
      if (!is_sequence(item) || nb::len(item) != 3) throw_type(name, "a Pose2 or an (x, y, heading) tuple", item);
      // Headings are kept as given (not wrapped) so non-finite values reach the builder's check.
      out.push_back(Pose2{to_double(item[0], name + "[0]"), to_double(item[1], name + "[1]"),
                          to_double(item[2], name + "[2]")});
    }
    ++index;
  }
  return out;
}

/** One point: a Vec2 or any (x, y) sequence. */
Vec2 to_point(nb::handle item, const std::string& name) {
  Vec2 point;
  if (nb::try_cast(item, point)) return point;
  if (!is_sequence(item) || nb::len(item) != 2) throw_type(name, "a Vec2 or an (x, y) pair", item);
  return {to_double(item[0], name + "[0]"), to_double(item[1], name + "[1]")};
}

/** Sequence items (or rows of an (N, 2) array) as points. */
std::vector<Vec2> to_points(nb::handle points) {
  std::vector<Vec2> out;
  std::size_t index = 0;
  for (nb::handle item : points) {
    out.push_back(to_point(item, "points[" + std::to_string(index) + "]"));
    ++index;
  }
  return out;
}

std::optional<Vec2> to_optional_point(nb::handle item, const std::string& name) {
  if (item.is_none()) return std::nullopt;
  return to_point(item, name);
}

std::string sample_repr(const PathSample& p) {
  return "PathSample(s=" + format_number(p.s) + ", x=" + format_number(p.x) + ", y=" + format_number(p.y) +
         ", heading=" + format_number(p.heading) + ", curvature=" + format_number(p.curvature) + ")";
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/**
 * A query point of Path.closest / closest_forward / circle_intersection: x and y in
 * range::kCoordinate (the core's documented precondition; a NaN point gives a NaN distance there).
 */
Vec2 query_point(double x, double y) {
  require_range("x", x, range::kCoordinate);
  require_range("y", y, range::kCoordinate);
  return {x, y};
}

/** The curve parameter of evaluate(): finite and in [0, 1] (the segment's own range). */
double checked_u(double u) {
  require_in_range("u", u, 0.0, 1.0);
  return u;
}

}  // namespace

// The path layer registers its Python names here.
void bind_path(nb::module_& m) {
  m.attr("DEFAULT_PATH_SPACING") = kDefaultPathSpacing;
  m.attr("DEFAULT_PATH_TOLERANCE") = kDefaultPathTolerance;
  m.attr("PATH_CURVATURE_TOLERANCE") = kPathCurvatureTolerance;
  m.attr("DEFAULT_TANGENT_SCALE") = kDefaultTangentScale;

  nb::class_<PathSample>(m, "PathSample", "The state of a path at one arc length (SI units).")
      .def(nb::init<>())
      .def_ro("s", &PathSample::s, "arc length from the start, m")
      .def_ro("x", &PathSample::x, "m")
      .def_ro("y", &PathSample::y, "m")
      .def_ro("heading", &PathSample::heading, "direction of travel, rad in (-pi, pi]")
      .def_ro("curvature", &PathSample::curvature, "1/m, positive turning left")
      .def_ro("dcurvature", &PathSample::dcurvature, "dcurvature/ds, 1/m^2")
      .def("point", &PathSample::point)
      .def("pose", &PathSample::pose)
      .def(nb::self == nb::self)
      .def("__repr__", &sample_repr);

  nb::class_<ClosestPoint>(m, "ClosestPoint",
                           "The nearest point of a path: the sample fields plus index, distance and "
                           "cross_track_error.")
      .def_ro("sample", &ClosestPoint::sample)
      .def_ro("index", &ClosestPoint::index, "segment [index, index + 1] holding the point")
      .def_ro("distance", &ClosestPoint::distance, "from the query point, m")
      .def_ro("cross_track_error", &ClosestPoint::cross_track_error,
              "signed lateral offset of the query point, m, positive left of the path")
      .def_prop_ro("s", [](const ClosestPoint& c) { return c.sample.s; })
      .def_prop_ro("x", [](const ClosestPoint& c) { return c.sample.x; })
      .def_prop_ro("y", [](const ClosestPoint& c) { return c.sample.y; })
      .def_prop_ro("heading", [](const ClosestPoint& c) { return c.sample.heading; })
      .def_prop_ro("curvature", [](const ClosestPoint& c) { return c.sample.curvature; })
      .def_prop_ro("dcurvature", [](const ClosestPoint& c) { return c.sample.dcurvature; })
      .def("__repr__", [](const ClosestPoint& c) {
        return "ClosestPoint(s=" + format_number(c.sample.s) + ", x=" + format_number(c.sample.x) +
               ", y=" + format_number(c.sample.y) + ", index=" + std::to_string(c.index) +
               ", distance=" + format_number(c.distance) +
               ", cross_track_error=" + format_number(c.cross_track_error) + ")";
      });

  nb::class_<CurveDerivatives>(m, "CurveDerivatives", "r(u) and its first three derivatives in u.")
      .def_ro("position", &CurveDerivatives::position)
      .def_ro("d1", &CurveDerivatives::d1)
      .def_ro("d2", &CurveDerivatives::d2)
      .def_ro("d3", &CurveDerivatives::d3);

  nb::class_<BezierWaypoint>(m, "BezierWaypoint",
                             "A Bezier anchor with its control points (PathPlanner layout), m.")
      .def("__init__",
           [](BezierWaypoint* self, nb::handle anchor, nb::handle prev_control, nb::handle next_control) {
             new (self) BezierWaypoint{to_point(anchor, "anchor"), to_optional_point(prev_control, "prev_control"),
                                       to_optional_point(next_control, "next_control")};
           },
           "anchor"_a, "prev_control"_a = nb::none(), "next_control"_a = nb::none())
      .def_ro("anchor", &BezierWaypoint::anchor)
      .def_ro("prev_control", &BezierWaypoint::prev_control)
      .def_ro("next_control", &BezierWaypoint::next_control);

  nb::class_<Path>(m, "Path",
                   "An immutable arc-length-parameterized curve: dense samples (s, x, y, heading, "
                   "curvature, dcurvature) and queries.")
      .def_static(
          "from_samples",
          [](std::vector<double> s, std::vector<double> x, std::vector<double> y, std::vector<double> heading,
             std::vector<double> curvature, std::optional<std::vector<double>> dcurvature,
             std::optional<std::vector<double>> knot_s, bool reversed, double curvature_tolerance) {
            PathSamples samples{std::move(s), std::move(x), std::move(y), std::move(heading), std::move(curvature), {}};
            samples.dcurvature = dcurvature ? std::move(*dcurvature) : std::vector<double>(samples.s.size(), 0.0);
            return Path::from_samples(std::move(samples), knot_s ? std::move(*knot_s) : std::vector<double>{},
                                      reversed, curvature_tolerance);
          },
          "s"_a, "x"_a, "y"_a, "heading"_a, "curvature"_a, "dcurvature"_a = nb::none(), "knot_s"_a = nb::none(),
          "reversed"_a = false, "curvature_tolerance"_a = 0.0,
          "A path from sample arrays (s from 0, strictly increasing; dcurvature defaults to zeros).")
      .def_static(
          "quintic",
          [](nb::handle poses, std::optional<std::vector<double>> tangent_scales, double spacing, bool reversed,
             double tolerance, const std::string& interior, std::optional<std::vector<double>> tangent_lengths) {
            QuinticParams params;
            params.spacing = spacing;
            params.tolerance = tolerance;
            if (tangent_scales) params.tangent_scales = std::move(*tangent_scales);
            params.reversed = reversed;
            params.interior = to_interior(interior);
            if (tangent_lengths) params.tangent_lengths = std::move(*tangent_lengths);
            return Path::quintic(to_poses(poses), params);
          },
          "poses"_a, "tangent_scales"_a = nb::none(), "spacing"_a = kDefaultPathSpacing, "reversed"_a = false,
          "tolerance"_a = kDefaultPathTolerance, "interior"_a = "c2", "tangent_lengths"_a = nb::none(),
          "Curvature-continuous quintic Hermite spline through poses (Pose2 or (x, y, heading)), "
          "sampled adaptively: steps of at most spacing m, the polyline within tolerance m of the curve. "
          "Two poses give WPILib's quintic spline. interior=\"wpilib\": zero second derivatives at "
          "interior waypoints (WPILib's and PathWeaver's spline: curvature 0 there, its slope jumps); "
          "tangent_lengths (m, with interior=\"wpilib\"): |dr/du| per waypoint, WPILib's control vectors.")
      .def_static(
          "bezier",
          [](nb::handle points, double spacing, bool reversed, double tolerance) {
            BezierParams params;
            params.spacing = spacing;
            params.tolerance = tolerance;
            params.reversed = reversed;
            std::vector<BezierWaypoint> waypoints;
            bool all_waypoints = nb::len(points) > 0;
            for (nb::handle item : points) all_waypoints = all_waypoints && nb::isinstance<BezierWaypoint>(item);
            if (all_waypoints) {
              for (nb::handle item : points) waypoints.push_back(nb::cast<BezierWaypoint>(item));
              return Path::bezier(waypoints, params);
            }
            return Path::bezier(to_points(points), params);
          },
          "points"_a, "spacing"_a = kDefaultPathSpacing, "reversed"_a = false, "tolerance"_a = kDefaultPathTolerance,
          "Cubic Bezier chain from 3n + 1 points [anchor, next control, prev control, anchor, ...] "
          "or from a list of BezierWaypoint, sampled adaptively (steps <= spacing m, polyline within "
          "tolerance m of the curve).")
      .def_static(
          "smoothed",
          [](nb::handle points, double spacing, double weight_data, double weight_smooth, double tolerance,
             std::size_t max_iterations, bool reversed) {
            return Path::smoothed(to_points(points), SmoothingParams{spacing, weight_data, weight_smooth, tolerance,
                                                                     max_iterations, reversed});
          },
          "points"_a, "spacing"_a = SmoothingParams{}.spacing, "weight_data"_a = SmoothingParams{}.weight_data,
          "weight_smooth"_a = SmoothingParams{}.weight_smooth, "tolerance"_a = SmoothingParams{}.tolerance,
          "max_iterations"_a = SmoothingParams{}.max_iterations, "reversed"_a = false,
          "Point injection every spacing m along the polyline, then gradient-descent smoothing "
          "(stable for weight_data > 0, weight_smooth >= 0, weight_data + 2 weight_smooth < 2).")
      .def_prop_ro("length", &Path::length, "total arc length, m")
      .def_prop_ro("size", &Path::size, "number of stored samples")
      .def("__len__", &Path::size)
      .def_prop_ro("reversed", &Path::reversed, "True when the robot drives this path backwards")
      .def_prop_ro("curvature_tolerance", &Path::curvature_tolerance,
                   "How far the builder's curve may be from the path's curvature, x (1 + |curvature|), 1/m")
      .def("with_reversed", &Path::with_reversed, "value"_a, "The same geometry with the reversed flag set.")
      .def_prop_ro("s", [](nb::handle self) { return view(nb::cast<const Path&>(self).s(), self); },
                   "arc length of each sample, m (read-only float64 view)")
      .def_prop_ro("x", [](nb::handle self) { return view(nb::cast<const Path&>(self).x(), self); }, "m")
      .def_prop_ro("y", [](nb::handle self) { return view(nb::cast<const Path&>(self).y(), self); }, "m")
      .def_prop_ro("heading", [](nb::handle self) { return view(nb::cast<const Path&>(self).heading(), self); },
                   "rad in (-pi, pi]")
      .def_prop_ro("curvature",
                   [](nb::handle self) { return view(nb::cast<const Path&>(self).curvature(), self); }, "1/m")
      .def_prop_ro("dcurvature",
                   [](nb::handle self) { return view(nb::cast<const Path&>(self).dcurvature(), self); },
                   "dcurvature/ds, 1/m^2")
      .def_prop_ro("knot_s", [](nb::handle self) { return view(nb::cast<const Path&>(self).knot_s(), self); },
                   "arc length of each waypoint, m")
      .def("segment_at_distance", &Path::segment_at_distance, "s"_a,
           "Index of the waypoint segment containing arc length s.")
      .def("sample", nb::overload_cast<double>(&Path::sample_at_distance, nb::const_), "s"_a,
           "The state at arc length s (m), interpolated; s is clamped to [0, length].")
      .def("sample_at_distance", nb::overload_cast<double>(&Path::sample_at_distance, nb::const_), "s"_a, "Same as sample(s).")
      .def("closest", [](const Path& p, double x, double y) { return p.closest(query_point(x, y)); }, "x"_a, "y"_a,
           "Exact nearest point of the path to (x, y) (global search); x, y in [-1e6, 1e6] m.")
      .def(
          "closest_forward",
          [](const Path& p, double x, double y, nb::handle start_index, double window_length,
             double recovery_distance) {
            return p.closest_forward(query_point(x, y), to_index(start_index, "start_index", p.size()), window_length,
                                     recovery_distance);
          },
          "x"_a, "y"_a, "start_index"_a, "window_length"_a, "recovery_distance"_a = kInf,
          "Nearest point searched forward from segment start_index over window_length m; a global "
          "search if the best found is farther than recovery_distance m.")
      .def(
          "circle_intersection",
          [](const Path& p, double x, double y, double radius, double min_s, double max_s) {
            // The core's documented ranges, raised here rather than answered with None.
            const Vec2 center = query_point(x, y);
            require_range("radius", radius, range::kLength);
            return p.circle_intersection(center, radius, min_s, max_s);
          },
          "x"_a, "y"_a, "radius"_a, "min_s"_a = 0.0, "max_s"_a = kInf,
          "First crossing at arc length in [min_s, max_s] of the circle centred at (x, y) with the "
          "path, or None.")
      .def("__repr__", [](const Path& p) {
        return "Path(length=" + format_number(p.length()) + ", samples=" + std::to_string(p.size()) +
               (p.reversed() ? ", reversed=True" : "") + ")";
      });

  nb::class_<QuinticHermiteSpline>(m, "QuinticHermiteSpline",
                                   "Curvature-continuous quintic Hermite spline through poses.")
      .def_static(
          "through",
          [](nb::handle poses, std::optional<std::vector<double>> tangent_scales, const std::string& interior,
             std::optional<std::vector<double>> tangent_lengths) {
            QuinticParams params;
            if (tangent_scales) params.tangent_scales = std::move(*tangent_scales);
            params.interior = to_interior(interior);
            if (tangent_lengths) params.tangent_lengths = std::move(*tangent_lengths);
            return QuinticHermiteSpline::through(to_poses(poses), params);
          },
          "poses"_a, "tangent_scales"_a = nb::none(), "interior"_a = "c2", "tangent_lengths"_a = nb::none())
      .def_prop_ro("segment_count", &QuinticHermiteSpline::segment_count)
      .def("evaluate",
           [](const QuinticHermiteSpline& c, nb::handle segment, double u) {
             return c.evaluate(to_index(segment, "segment", c.segment_count()), checked_u(u));
           },
           "segment"_a, "u"_a, "r and its u-derivatives on a segment at u in [0, 1].")
      .def("knot_second_derivative",
           [](const QuinticHermiteSpline& c, nb::handle k) {
             return c.knot_second_derivative(to_index(k, "k", c.segment_count() + 1));
           },
           "k"_a,
           "Second derivative at waypoint k in the chord-length parameter, 1/m.")
      .def_prop_ro(
          "coefficients",
          [](const QuinticHermiteSpline& s) {
            return segment_points<6>(s, [](const QuinticHermiteSpline& c, std::size_t k) -> const auto& {
              return c.coefficients(k);
            });
          },
          nb::rv_policy::automatic,
          "Read-only (segments, 6, 2) float64 array: c[k, j] is the coefficient of u^j of segment k, "
          "r(u) = sum_j c[k, j] u^j for u in [0, 1], m.")
      .def("to_path", &QuinticHermiteSpline::to_path, "spacing"_a = kDefaultPathSpacing, "reversed"_a = false,
           "tolerance"_a = kDefaultPathTolerance);

  nb::class_<CubicBezierChain>(m, "CubicBezierChain", "A chain of cubic Bezier segments (De Casteljau).")
      .def_static("from_points", [](nb::handle points) { return CubicBezierChain::from_points(to_points(points)); },
                  "points"_a)
      .def_static("from_waypoints", &CubicBezierChain::from_waypoints, "waypoints"_a)
      .def_prop_ro("segment_count", &CubicBezierChain::segment_count)
      .def("evaluate",
           [](const CubicBezierChain& c, nb::handle segment, double u) {
             return c.evaluate(to_index(segment, "segment", c.segment_count()), checked_u(u));
           },
           "segment"_a, "u"_a, "r and its u-derivatives on a segment at u in [0, 1].")
      .def_prop_ro(
          "control_points",
          [](const CubicBezierChain& chain) {
            return segment_points<4>(chain, [](const CubicBezierChain& c, std::size_t k) -> const auto& {
              return c.segment(k);
            });
          },
          nb::rv_policy::automatic,
          "Read-only (segments, 4, 2) float64 array: the control points P0..P3 of each segment, m.")
      .def("to_path", &CubicBezierChain::to_path, "spacing"_a = kDefaultPathSpacing, "reversed"_a = false,
           "tolerance"_a = kDefaultPathTolerance);

  nb::class_<SmoothingResult>(m, "SmoothingResult", "A smoothed path and how the iteration went.")
      .def_ro("path", &SmoothingResult::path)
      .def_ro("iterations", &SmoothingResult::iterations)
      .def_ro("converged", &SmoothingResult::converged)
      .def_ro("final_change", &SmoothingResult::final_change, "largest move in the last sweep, m");

  m.def(
      "smooth_polyline",
      [](nb::handle points, double spacing, double weight_data, double weight_smooth, double tolerance,
         std::size_t max_iterations, bool reversed) {
        return smooth_polyline(to_points(points),
                               SmoothingParams{spacing, weight_data, weight_smooth, tolerance, max_iterations, reversed});
      },
      "points"_a, "spacing"_a = SmoothingParams{}.spacing, "weight_data"_a = SmoothingParams{}.weight_data,
      "weight_smooth"_a = SmoothingParams{}.weight_smooth, "tolerance"_a = SmoothingParams{}.tolerance,
      "max_iterations"_a = SmoothingParams{}.max_iterations, "reversed"_a = false,
      "Injection + gradient-descent smoothing with the iteration report (Path.smoothed returns only the path).");

  m.def(
      "inject_points",
      [](nb::handle points, double spacing) {
        const std::vector<Vec2> injected = inject_points(to_points(points), spacing);
        auto* data = new double[injected.size() * 2];
        for (std::size_t i = 0; i < injected.size(); ++i) {
          data[2 * i] = injected[i].x;
          data[2 * i + 1] = injected[i].y;
        }
        nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<double*>(p); });
        return nb::ndarray<nb::numpy, double, nb::ndim<2>>(data, {injected.size(), 2}, owner);
      },
      "points"_a, "spacing"_a, "Points every <= spacing m along the polyline, as an (N, 2) float64 array.");
}

}  // namespace tread::bindings
