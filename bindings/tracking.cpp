// Python face of the chassis trackers and the shared wheel loop: LtvUnicycle, Ramsete,
// ChassisCommand, PursuitTracker, ReferenceTracker, and run_tracking_loop (a TrackingLoop driving a
// DrivetrainSim in C++; a Python callable is called back from the same loop).
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "convert_support.hpp"
#include "pursuit_support.hpp"
#include "tread/error.hpp"
#include "tread/follow/tracking_loop.hpp"
#include "tread/pursuit/chassis_tracker.hpp"
#include "tread/pursuit/ltv_unicycle.hpp"
#include "tread/pursuit/ramsete.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

using Out = nb::ndarray<nb::numpy, double, nb::shape<-1>>;
using Flags = nb::ndarray<nb::numpy, bool, nb::shape<-1>>;

template <class T, class A>
A column(std::size_t n) {
  T* data = new T[n == 0 ? 1 : n]();
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return A(data, {n}, owner);
}

// A Python callable as a ChassisTracker: controller(t, pose_estimate, reference_state) returns a
// ChassisCommand, or (v, omega) or (v, omega, done) (done: t >= the trajectory's duration when
// absent). An exception is kept and re-raised when the loop returns (the tick itself is noexcept).
class CallbackTracker final : public ChassisTracker {
 public:
  CallbackTracker(nb::callable fn, const Trajectory* trajectory) : fn_(std::move(fn)), trajectory_(trajectory) {}

  ChassisCommand update(const TrackerInput& in) noexcept override {
    if (error_) return {.done = true};
    try {
      nb::object ref = trajectory_ ? nb::cast(trajectory_->sample(in.time)) : nb::none();
      nb::object result = fn_(in.time, in.pose, ref);
      if (nb::isinstance<ChassisCommand>(result)) return nb::cast<ChassisCommand>(result);
      constexpr const char* kShape = "a ChassisCommand, (v, omega) or (v, omega, done)";
      if (!is_sequence(result)) throw_type("controller's return value", kShape, result);
      const std::size_t n = nb::len(result);
      if (n < 2 || n > 3) throw_type("controller's return value", kShape, result);
      ChassisCommand cmd{.v = to_double(result[0], "controller's v"), .omega = to_double(result[1], "controller's omega")};
      cmd.done = n == 3 ? to_bool(result[2], "controller's done") : (trajectory_ && in.time >= trajectory_->duration());
      return cmd;
    } catch (nb::python_error& e) {
      error_.emplace(std::move(e));
    } catch (const std::exception& e) {
      error_.emplace([&] {
        PyErr_SetString(PyExc_TypeError, e.what());
        return nb::python_error();
      }());
    }
    return {.done = true};
  }
  void reset() noexcept override {}
  void rethrow() {
    if (error_) {
      nb::python_error e = std::move(*error_);
      error_.reset();
      e.restore();
      throw nb::python_error();
    }
  }

 private:
  nb::callable fn_;
  const Trajectory* trajectory_;
  std::optional<nb::python_error> error_;
};

nb::dict tracking_arrays(const std::vector<TrackingSample>& samples) {
  nb::dict out;
  const std::size_t n = samples.size();
  using Get = double (*)(const TrackingSample&);
  const std::pair<const char*, Get> reals[] = {
      {"time", [](const TrackingSample& s) { return s.record.time; }},
      {"dt", [](const TrackingSample& s) { return s.record.dt; }},
      {"x", [](const TrackingSample& s) { return s.record.odometry.pose.x; }},
      {"y", [](const TrackingSample& s) { return s.record.odometry.pose.y; }},
      {"heading", [](const TrackingSample& s) { return s.record.odometry.pose.heading; }},
      {"v", [](const TrackingSample& s) { return s.record.v; }},
      {"omega", [](const TrackingSample& s) { return s.record.omega; }},
      {"acceleration", [](const TrackingSample& s) { return s.record.acceleration; }},
      {"angular_acceleration", [](const TrackingSample& s) { return s.record.angular_acceleration; }},
      {"left_target_velocity", [](const TrackingSample& s) { return s.record.left_target_velocity; }},
      {"right_target_velocity", [](const TrackingSample& s) { return s.record.right_target_velocity; }},
      {"left_target_acceleration", [](const TrackingSample& s) { return s.record.left_target_acceleration; }},
      {"right_target_acceleration", [](const TrackingSample& s) { return s.record.right_target_acceleration; }},
      {"left_measured_velocity", [](const TrackingSample& s) { return s.record.left_measured_velocity; }},
      {"right_measured_velocity", [](const TrackingSample& s) { return s.record.right_measured_velocity; }},
      {"left_feedforward", [](const TrackingSample& s) { return s.record.left_feedforward; }},
      {"right_feedforward", [](const TrackingSample& s) { return s.record.right_feedforward; }},
      {"left_voltage", [](const TrackingSample& s) { return s.record.left_voltage; }},
      {"right_voltage", [](const TrackingSample& s) { return s.record.right_voltage; }},
      {"true_x", [](const TrackingSample& s) { return s.truth.pose.x; }},
      {"true_y", [](const TrackingSample& s) { return s.truth.pose.y; }},
      {"true_heading", [](const TrackingSample& s) { return s.truth.pose.heading; }},
      {"true_velocity", [](const TrackingSample& s) { return s.truth.velocity; }},
      {"true_angular_velocity", [](const TrackingSample& s) { return s.truth.angular_velocity; }},
      {"true_cross_track_error", [](const TrackingSample& s) { return s.true_cross_track_error; }},
      {"sim_time", [](const TrackingSample& s) { return s.truth.time; }},
  };
  for (const auto& [name, get] : reals) {
    Out array = column<double, Out>(n);
    for (std::size_t i = 0; i < n; ++i) array.data()[i] = get(samples[i]);
    out[name] = array;
  }
  using Flag = bool (*)(const TrackingSample&);
  const std::pair<const char*, Flag> flags[] = {
      {"voltage_limited", [](const TrackingSample& s) { return s.record.voltage_limited; }},
      {"wheel_velocity_rejected", [](const TrackingSample& s) { return s.record.wheel_velocity_rejected; }},
      {"sensor_lost", [](const TrackingSample& s) { return s.record.sensor_lost; }},
      {"done", [](const TrackingSample& s) { return s.record.done; }},
  };
  for (const auto& [name, get] : flags) {
    Flags array = column<bool, Flags>(n);
    for (std::size_t i = 0; i < n; ++i) array.data()[i] = get(samples[i]);
    out[name] = array;
  }
  return out;
}

std::string ltv_repr(const LtvUnicycleConfig& c) {
  return "LtvUnicycleConfig(max_error_x=" + format_number(c.max_error_x) +
         ", max_error_y=" + format_number(c.max_error_y) +
         ", max_error_heading=" + format_number(c.max_error_heading) +
         ", max_velocity_effort=" + format_number(c.max_velocity_effort) +
         ", max_angular_effort=" + format_number(c.max_angular_effort) + ", dt=" + format_number(c.dt) +
         ", max_velocity=" + format_number(c.max_velocity) + ")";
}

}  // namespace

void bind_tracking(nb::module_& m) {
  const LtvUnicycleConfig ltv;
  nb::class_<LtvUnicycleConfig>(m, "LtvUnicycleConfig",
                                "Settings of an LtvUnicycle (WPILib's defaults): error tolerances (m, m, rad), "
                                "correction tolerances (m/s, rad/s), dt (s), max_velocity (m/s).")
      .def("__init__",
           [](LtvUnicycleConfig* self, double ex, double ey, double eh, double ev, double ew, double dt,
              double vmax) { new (self) LtvUnicycleConfig{ex, ey, eh, ev, ew, dt, vmax}; },
           nb::kw_only(), "max_error_x"_a = ltv.max_error_x, "max_error_y"_a = ltv.max_error_y,
           "max_error_heading"_a = ltv.max_error_heading, "max_velocity_effort"_a = ltv.max_velocity_effort,
           "max_angular_effort"_a = ltv.max_angular_effort, "dt"_a = ltv.dt, "max_velocity"_a = ltv.max_velocity)
      .def_rw("max_error_x", &LtvUnicycleConfig::max_error_x, "m")
      .def_rw("max_error_y", &LtvUnicycleConfig::max_error_y, "m")
      .def_rw("max_error_heading", &LtvUnicycleConfig::max_error_heading, "rad")
      .def_rw("max_velocity_effort", &LtvUnicycleConfig::max_velocity_effort, "m/s")
      .def_rw("max_angular_effort", &LtvUnicycleConfig::max_angular_effort, "rad/s")
      .def_rw("dt", &LtvUnicycleConfig::dt, "s")
      .def_rw("max_velocity", &LtvUnicycleConfig::max_velocity, "m/s")
      .def("__repr__", &ltv_repr);
  nb::class_<LtvUnicycle>(m, "LtvUnicycle",
                          "LTV unicycle feedback (WPILib's equations): an LQR on the unicycle model "
                          "linearized about the reference speed, gains tabled over that speed.\n\n"
                          ">>> ltv = tread.LtvUnicycle(tread.LtvUnicycleConfig(dt=0.01))\n"
                          ">>> cmd = ltv.calculate(pose, ref.pose, ref.velocity, ref.angular_velocity)")
      .def(nb::init<const LtvUnicycleConfig&>(), "config"_a)
      .def("calculate",
           [](const LtvUnicycle& c, nb::handle pose, nb::handle pose_ref, double v, double w) {
             return c.calculate(to_pose2(pose), to_pose2(pose_ref, "pose_ref"), v, w);
           },
           "pose"_a, "pose_ref"_a, "velocity_ref"_a, "angular_velocity_ref"_a,
           "The chassis speed command (tread.ChassisSpeeds) for the robot's pose and the reference.")
      .def("gain", &LtvUnicycle::gain, "velocity_ref"_a,
           "The interpolated gain at a reference speed (m/s): 6 numbers, row-major 2 x 3.")
      .def_prop_ro("table_speeds", &LtvUnicycle::table_speeds, "the gain table's reference speeds, m/s")
      .def_prop_ro("config", &LtvUnicycle::config);

  nb::class_<RamseteConfig>(m, "RamseteConfig", "Ramsete's b (rad^2/m^2, > 0) and zeta (1/rad, in (0, 1)).")
      .def("__init__", [](RamseteConfig* self, double b, double zeta) { new (self) RamseteConfig{b, zeta}; },
           "b"_a = 2.0, "zeta"_a = 0.7)
      .def_rw("b", &RamseteConfig::b)
      .def_rw("zeta", &RamseteConfig::zeta);
  nb::class_<Ramsete>(m, "Ramsete",
                      "Ramsete feedback (WPILib's equations).\n\n"
                      ">>> cmd = tread.Ramsete().calculate(pose, ref.pose, ref.velocity, ref.angular_velocity)")
      .def(nb::init<const RamseteConfig&>(), "config"_a = RamseteConfig{})
      .def("calculate",
           [](const Ramsete& c, nb::handle pose, nb::handle pose_ref, double v, double w) {
             return c.calculate(to_pose2(pose), to_pose2(pose_ref, "pose_ref"), v, w);
           },
           "pose"_a, "pose_ref"_a, "velocity_ref"_a, "angular_velocity_ref"_a,
           "The chassis speed command (tread.ChassisSpeeds).")
      .def_prop_ro("config", &Ramsete::config);

  nb::class_<ChassisCommand>(m, "ChassisCommand",
                             "What a tracker asks of the chassis for one tick: v (m/s), omega (rad/s), the "
                             "acceleration feedforward (m/s^2, rad/s^2; None: from the change of the command) "
                             "and done.")
      .def(nb::init<double, double, std::optional<double>, std::optional<double>, bool>(), "v"_a = 0.0,
           "omega"_a = 0.0, "acceleration"_a = nb::none(), "angular_acceleration"_a = nb::none(),
           "done"_a = false)
      .def_rw("v", &ChassisCommand::v)
      .def_rw("omega", &ChassisCommand::omega)
      .def_rw("acceleration", &ChassisCommand::acceleration)
      .def_rw("angular_acceleration", &ChassisCommand::angular_acceleration)
      .def_rw("done", &ChassisCommand::done);

  nb::class_<ChassisTracker>(m, "ChassisTracker",
                             "A chassis-speed tracker run by run_tracking_loop (PursuitTracker, ReferenceTracker).")
      .def("update",
           [](ChassisTracker& t, nb::handle pose, double time, double dt, double measured_speed) {
             return t.update({.pose = to_pose2(pose), .time = time, .dt = dt, .measured_speed = measured_speed});
           },
           "pose"_a, "time"_a, "dt"_a, "measured_speed"_a = 0.0,
           "One tick: pose estimate, time since the first tick (s), dt (s) -> ChassisCommand.")
      .def("reset", &ChassisTracker::reset, "Start the motion over.");
  nb::class_<PursuitTracker, ChassisTracker>(m, "PursuitTracker", "tread's PurePursuit as a ChassisTracker.")
      .def(nb::init<PurePursuit>(), "pursuit"_a)
      .def_prop_ro("pursuit", &PursuitTracker::pursuit);
  nb::class_<ReferenceTracker, ChassisTracker>(
      m, "ReferenceTracker",
      "A trajectory tracker: the reference pose at t, the speed feedforward at t + time_lead (s), and a "
      "feedback law (LtvUnicycle or Ramsete); done at duration + settle_time.\n\n"
      ">>> ltv = tread.ReferenceTracker(path, trajectory, tread.LtvUnicycle(tread.LtvUnicycleConfig(dt=0.01)),\n"
      "...                              time_lead=0.05)")
      .def("__init__",
           [](ReferenceTracker* self, Path path, Trajectory trajectory, nb::handle law, double lead, double settle) {
             ReferenceTracker::Law l = nb::isinstance<LtvUnicycle>(law)
                                           ? ReferenceTracker::Law(nb::cast<const LtvUnicycle&>(law))
                                           : ReferenceTracker::Law(nb::cast<const Ramsete&>(law));
             new (self) ReferenceTracker(std::move(path), std::move(trajectory), std::move(l),
                                         {.time_lead = lead, .settle_time = settle});
           },
           "path"_a, "trajectory"_a, "law"_a, nb::kw_only(), "time_lead"_a = 0.0, "settle_time"_a = 0.0)
      .def_prop_ro("reference", &ReferenceTracker::reference,
                   "the last tick's reference (pose at t, speeds at t + time_lead)")
      .def_prop_ro("trajectory", &ReferenceTracker::trajectory);

  m.def(
      "run_tracking_loop",
      [](nb::handle tracker, const Path& path, DrivetrainSim& sim, const FollowerConfig& config, double dt,
         double max_time, std::optional<Trajectory> trajectory, bool use_imu, bool use_wheel_velocity,
         double settle_after_done, double rest_speed) {
        const ClosedLoopOptions options{use_imu, use_wheel_velocity, settle_after_done, rest_speed};
        std::vector<TrackingSample> samples;
        if (nb::isinstance<ChassisTracker>(tracker)) {
          ChassisTracker& t = nb::cast<ChassisTracker&>(tracker);
          nb::gil_scoped_release release;
          samples = run_tracking_loop(t, path, sim, config, dt, max_time, options);
        } else if (PyCallable_Check(tracker.ptr())) {
          CallbackTracker t(nb::borrow<nb::callable>(tracker), trajectory ? &*trajectory : nullptr);
          samples = run_tracking_loop(t, path, sim, config, dt, max_time, options);
          t.rethrow();
        } else {
          throw nb::type_error("tracker must be a tread.ChassisTracker or a callable");
        }
        return tracking_arrays(samples);
      },
      "tracker"_a, "path"_a, "sim"_a, "config"_a, "dt"_a, "max_time"_a, nb::kw_only(), "trajectory"_a = nb::none(),
      "use_imu"_a = true, "use_wheel_velocity"_a = true, "settle_after_done"_a = 1.0, "rest_speed"_a = 0.01,
      "Run a tracker (a ChassisTracker, or a callable controller(t, pose, reference_state) -> ChassisCommand\n"
      "or (v, omega[, done]), reference_state from trajectory) through the Follower's wheel loop on sim every\n"
      "dt s in C++, until done and at rest (or max_time). Returns a dict of numpy arrays, one entry per tick:\n"
      "the loop's record (time, x, y, heading, v, omega, wheel targets, voltages, done ...) and the truth\n"
      "(true_x, true_y, true_heading, true_cross_track_error, sim_time ...).");
}

}  // namespace tread::bindings
