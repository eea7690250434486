// Python face of the pursuit layer: LookaheadConfig, PurePursuitConfig (keyword construction,
// enums or their names), PursuitOutput, PurePursuit, and the geometry helpers.
#include <nanobind/nanobind.h>
#include <nanobind/operators.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include <optional>
#include <string>

#include "bindings.hpp"
#include "pursuit_support.hpp"
#include "tread/error.hpp"
#include "tread/pursuit/lookahead.hpp"
#include "tread/pursuit/path_cursor.hpp"
#include "tread/pursuit/pure_pursuit.hpp"
#include "tread/pursuit/trajectory_path.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

std::string lookahead_repr(const LookaheadConfig& c) {
  return "LookaheadConfig(distance=" + format_number(c.distance) +
         ", speed_gain=" + format_number(c.speed_gain) + ", error_gain=" + format_number(c.error_gain) +
         ", min_distance=" + format_number(c.min_distance) +
         ", max_distance=" + format_number(c.max_distance) + ")";
}

}  // namespace

void bind_pursuit(nb::module_& m) {
  nb::enum_<SteeringLaw>(m, "SteeringLaw", "How PurePursuit forms its curvature command.")
      .value("pure", SteeringLaw::pure, "classic pure pursuit: kappa = 2 y / L^2")
      .value("feedforward", SteeringLaw::feedforward,
             "planned curvature + pure pursuit's correction of the error (the default)");
  nb::enum_<PursuitTiming>(m, "PursuitTiming", "Where PurePursuit's speed command comes from.")
      .value("spatial", PursuitTiming::spatial, "the trajectory's speed at the closest point")
      .value("temporal", PursuitTiming::temporal,
             "the trajectory's speed at the clock, plus an along-track catch-up (the default)");
  nb::enum_<PursuitState>(m, "PursuitState", "Phase of a pursuit.")
      .value("following", PursuitState::following)
      .value("settling", PursuitState::settling)
      .value("done", PursuitState::done)
      .value("fault", PursuitState::fault);
  nb::enum_<PursuitFault>(m, "PursuitFault", "Why a pursuit stopped on a fault.")
      .value("none", PursuitFault::none)
      .value("off_path", PursuitFault::off_path, "cross-track error beyond max_deviation")
      .value("invalid_input", PursuitFault::invalid_input, "too many non-finite poses or bad dt in a row")
      .value("sensor_lost", PursuitFault::sensor_lost, "too many rejected odometry readings in a row");
  nb::enum_<LookaheadSource>(m, "LookaheadSource", "Where a lookahead point came from.")
      .value("intersection", LookaheadSource::intersection)
      .value("extension", LookaheadSource::extension, "the path's extension past its end")
      .value("along_path", LookaheadSource::along_path, "no crossing: one lookahead along the path")
      .value("held", LookaheadSource::held, "kept from the last tick (never moves backwards)");

  const LookaheadConfig look;
  nb::class_<LookaheadConfig>(
      m, "LookaheadConfig",
      "L = clamp(distance + speed_gain*|v| + error_gain*|cross-track error|, min_distance, "
      "max_distance) (m). Both gains 0: fixed lookahead.")
      .def("__init__",
           [](LookaheadConfig* self, double distance, double speed_gain, double error_gain,
              double min_distance, double max_distance) {
             new (self) LookaheadConfig{distance, speed_gain, error_gain, min_distance, max_distance};
           },
           "distance"_a = look.distance, "speed_gain"_a = look.speed_gain,
           "error_gain"_a = look.error_gain, "min_distance"_a = look.min_distance,
           "max_distance"_a = look.max_distance)
      .def_rw("distance", &LookaheadConfig::distance, "base lookahead, m")
      .def_rw("speed_gain", &LookaheadConfig::speed_gain, "s: extra lookahead per m/s of planned speed")
      .def_rw("error_gain", &LookaheadConfig::error_gain, "extra lookahead per m of cross-track error")
      .def_rw("min_distance", &LookaheadConfig::min_distance, "m")
      .def_rw("max_distance", &LookaheadConfig::max_distance, "m")
      .def("validate", [](const LookaheadConfig& c) { c.validate(); },
           "Raise ValueError naming the first invalid field.")
      .def(nb::self == nb::self)
      .def("__repr__", &lookahead_repr);
  m.def("lookahead_distance", &lookahead_distance, "config"_a, "speed"_a, "cross_track_error"_a,
        "The lookahead distance (m) for a planned speed (m/s) and a cross-track error (m).");
  m.def("arc_curvature", [](const Pose2& pose, double x, double y) { return arc_curvature(pose, {x, y}); },
        "pose"_a, "x"_a, "y"_a,
        "Curvature (1/m) of the arc leaving pose tangent to its heading through (x, y): 2 y_local / d^2.");

  auto config = nb::class_<PurePursuitConfig>(
      m, "PurePursuitConfig",
      "Settings of a PurePursuit (SI units). Every field is a keyword argument and an attribute;\n"
      "only track_width is required. steering and timing accept the enum or its name:\n\n"
      ">>> tread.PurePursuitConfig(track_width=0.6, max_wheel_speed=3.0, timing='spatial')");
  define_pursuit_config(config);

  nb::class_<PursuitOutput>(m, "PursuitOutput",
                            "Everything a PurePursuit tick decided (SI units; see the C++ docs).")
      .def_ro("time", &PursuitOutput::time, "s since the first tick")
      .def_ro("v", &PursuitOutput::v, "forward velocity command, m/s")
      .def_ro("omega", &PursuitOutput::omega, "angular velocity command, rad/s")
      .def_ro("acceleration", &PursuitOutput::acceleration, "m/s^2 feedforward")
      .def_ro("angular_acceleration", &PursuitOutput::angular_acceleration, "rad/s^2 feedforward")
      .def_ro("left_velocity", &PursuitOutput::left_velocity, "left wheel target, m/s")
      .def_ro("right_velocity", &PursuitOutput::right_velocity, "right wheel target, m/s")
      .def_ro("left_acceleration", &PursuitOutput::left_acceleration, "m/s^2")
      .def_ro("right_acceleration", &PursuitOutput::right_acceleration, "m/s^2")
      .def_ro("curvature", &PursuitOutput::curvature, "commanded curvature, 1/m (robot frame)")
      .def_ro("reference_curvature", &PursuitOutput::reference_curvature, "planned curvature fed forward, 1/m")
      .def_ro("reference_time", &PursuitOutput::reference_time, "trajectory time sampled, s")
      .def_ro("reference_velocity", &PursuitOutput::reference_velocity, "the trajectory's velocity there, m/s")
      .def_ro("closest", &PursuitOutput::closest, "closest PathSample")
      .def_ro("closest_index", &PursuitOutput::closest_index, "its segment index")
      .def_prop_ro("lookahead_x", [](const PursuitOutput& o) { return o.lookahead_point.x; }, "m")
      .def_prop_ro("lookahead_y", [](const PursuitOutput& o) { return o.lookahead_point.y; }, "m")
      .def_ro("lookahead_point", &PursuitOutput::lookahead_point, "Vec2, m")
      .def_ro("lookahead_s", &PursuitOutput::lookahead_s, "arc length of the lookahead point, m")
      .def_ro("lookahead_distance", &PursuitOutput::lookahead_distance, "lookahead radius used, m")
      .def_ro("lookahead_source", &PursuitOutput::lookahead_source)
      .def_ro("cross_track_error", &PursuitOutput::cross_track_error, "m, positive left of the path")
      .def_ro("along_track_error", &PursuitOutput::along_track_error, "m, positive behind schedule")
      .def_ro("heading_error", &PursuitOutput::heading_error, "rad, path heading - robot heading")
      .def_ro("distance_to_goal", &PursuitOutput::distance_to_goal, "m")
      .def_ro("visited_segments", &PursuitOutput::visited_segments,
              "segments the closest-point search projected on this tick")
      .def_ro("recovery_search", &PursuitOutput::recovery_search, "off the path: the bounded recovery window was searched this tick")
      .def_ro("limited", &PursuitOutput::limited, "a speed limit cut the speed this tick")
      .def_ro("input_rejected", &PursuitOutput::input_rejected, "the pose or dt was unusable")
      .def_ro("state", &PursuitOutput::state)
      .def_ro("done", &PursuitOutput::done)
      .def_ro("exit_reason", &PursuitOutput::exit_reason)
      .def_ro("fault", &PursuitOutput::fault)
      .def("__repr__", [](const PursuitOutput& o) {
        return "PursuitOutput(time=" + format_number(o.time) + ", v=" + format_number(o.v) +
               ", omega=" + format_number(o.omega) +
               ", cross_track_error=" + format_number(o.cross_track_error) +
               ", state=" + std::to_string(static_cast<int>(o.state)) + ")";
      });

  nb::class_<PurePursuit>(
      m, "PurePursuit",
      "Adaptive pure pursuit on a Path with the speeds of a Trajectory.\n\n"
      ">>> pursuit = tread.PurePursuit(path, trajectory, tread.PurePursuitConfig(track_width=0.6))\n"
      ">>> out = pursuit.update(pose, dt=0.01)   # out.left_velocity, out.right_velocity ...")
      .def(nb::init<Path, Trajectory, const PurePursuitConfig&>(), "path"_a, "trajectory"_a, "config"_a)
      .def(nb::init<Path, const Constraints&, const PurePursuitConfig&>(), "path"_a, "constraints"_a,
           "config"_a, "Plans the trajectory from constraints.")
      .def(nb::init<Trajectory, const PurePursuitConfig&>(), "trajectory"_a, "config"_a,
           "Follows a trajectory alone (its path from path_from_trajectory).")
      .def("update",
           [](PurePursuit& p, nb::handle pose, double dt, std::optional<double> measured_speed) {
             return p.update(to_pose2(pose), dt, measured_speed);
           },
           "pose"_a, "dt"_a, "measured_speed"_a = nb::none(),
           "One tick: pose (tread.Pose2 or (x, y, heading)), dt (s) -> PursuitOutput.")
      .def("reset", &PurePursuit::reset, "Start over from the beginning of the path.")
      .def("stop", &PurePursuit::stop, "fault"_a, "Stop now with a fault.")
      .def_prop_ro("output", &PurePursuit::output, "the last PursuitOutput")
      .def_prop_ro("done", &PurePursuit::done)
      .def_prop_ro("state", &PurePursuit::state)
      .def_prop_ro("exit_reason", &PurePursuit::exit_reason)
      .def_prop_ro("fault", &PurePursuit::fault)
      .def_prop_ro("goal", &PurePursuit::goal, "the robot pose at the end of the trajectory")
      .def_prop_ro("path", &PurePursuit::path)
      .def_prop_ro("trajectory", &PurePursuit::trajectory)
      .def_prop_ro("config", &PurePursuit::config);

  m.def("path_from_trajectory", &path_from_trajectory, "trajectory"_a, "spacing"_a = kTrajectoryPathSpacing,
        "The Path a Trajectory drives, resampled every <= spacing m (reversed when it drives backwards).");
}

}  // namespace tread::bindings
