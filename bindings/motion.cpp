// The routine layer's motions and the Chassis (tread/motion/*.hpp, tread/chassis/chassis.hpp):
// one-line motions with keyword options whose defaults are the C++ structs' own.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "motion_options.hpp"   // direction_from, side_from, point_from, turn_options, readings
#include "pursuit_support.hpp"  // to_pose2, enum_from
#include "tread/chassis/chassis.hpp"
#include "tread/error.hpp"
#include "tread/sim/drivetrain_sim.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {
namespace {

// A tread.PoseStdDevs or an (x, y, heading) sequence of numbers.
PoseStdDevs std_devs_from(nb::handle value) {
  if (nb::isinstance<PoseStdDevs>(value)) return nb::cast<PoseStdDevs>(value);
  if (!is_sequence(value) || nb::len(value) != 3) {
    throw_type("std_devs", "a tread.PoseStdDevs or an (x, y, heading) tuple", value);
  }
  return {to_double(value[0], "std_devs.x"), to_double(value[1], "std_devs.y"), to_double(value[2], "std_devs.heading")};
}

// The Chassis's pose source: encoder odometry, or a PoseEstimator on the drive encoders or on
// tracking wheels (EstimatorPoseSource).
std::unique_ptr<PoseSource> pose_source(const ChassisConfig& config, const std::optional<PoseEstimatorConfig>& estimator,
                                        const std::optional<TrackingWheelConfig>& wheels, const Pose2& pose,
                                        const ChassisReadings& r) {
  const PoseEstimatorConfig fusion = estimator.value_or(PoseEstimatorConfig{});
  if (wheels) return std::make_unique<EstimatorPoseSource>(*wheels, fusion, pose, r);
  config.validate();
  if (estimator) return std::make_unique<EstimatorPoseSource>(config.drive.normalized().odometry, fusion, pose, r);
  return std::make_unique<EncoderPoseSource>(config.drive.normalized().odometry, pose, r);
}

template <class T>
using Column = nb::ndarray<nb::numpy, T, nb::shape<-1>>;

template <class T, class Get>
Column<T> column(const detail::RingBuffer<ChassisRecord>& log, Get get) {
  const std::size_t n = log.size();
  T* data = new T[n == 0 ? 1 : n]();
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  for (std::size_t i = 0; i < n; ++i) data[i] = static_cast<T>(get(log[i]));
  return Column<T>(data, {n}, owner);
}

nb::dict telemetry_arrays(const detail::RingBuffer<ChassisRecord>& log) {
  nb::dict d;
  using R = ChassisRecord;
  d["time"] = column<double>(log, [](const R& r) { return r.time; });
  d["dt"] = column<double>(log, [](const R& r) { return r.dt; });
  d["x"] = column<double>(log, [](const R& r) { return r.estimate.pose.x; });
  d["y"] = column<double>(log, [](const R& r) { return r.estimate.pose.y; });
  d["heading"] = column<double>(log, [](const R& r) { return r.estimate.pose.heading; });
  d["velocity"] = column<double>(log, [](const R& r) { return r.estimate.velocity_robot.x; });
  d["angular_velocity"] = column<double>(log, [](const R& r) { return r.estimate.angular_velocity; });
  d["motion"] = column<std::int64_t>(log, [](const R& r) { return r.motion; });
  d["motion_time"] = column<double>(log, [](const R& r) { return r.motion_time; });
  d["motion_travel"] = column<double>(log, [](const R& r) { return r.motion_travel; });
  d["remaining"] = column<double>(log, [](const R& r) { return r.command.remaining; });
  d["exit"] = column<std::int64_t>(log, [](const R& r) { return static_cast<int>(r.command.exit); });
  d["left_target_velocity"] = column<double>(log, [](const R& r) { return r.command.left_velocity; });
  d["right_target_velocity"] = column<double>(log, [](const R& r) { return r.command.right_velocity; });
  d["left_measured_velocity"] = column<double>(log, [](const R& r) { return r.left_measured_velocity; });
  d["right_measured_velocity"] = column<double>(log, [](const R& r) { return r.right_measured_velocity; });
  d["left_voltage"] = column<double>(log, [](const R& r) { return r.left_voltage; });
  d["right_voltage"] = column<double>(log, [](const R& r) { return r.right_voltage; });
  d["voltage_limited"] = column<bool>(log, [](const R& r) { return r.voltage_limited; });
  d["sensor_lost"] = column<bool>(log, [](const R& r) { return r.sensor_lost; });
  return d;
}

void bind_enums(nb::module_& m) {
  nb::enum_<MotionExit>(m, "MotionExit", "Why a motion finished.")
      .value("none", MotionExit::none, "not finished")
      .value("settled", MotionExit::settled, "the error stayed within settle_error for settle_time")
      .value("stopped", MotionExit::stopped, "the robot stayed under stop_speed for stop_time (stuck)")
      .value("timeout", MotionExit::timeout, "the timeout passed")
      .value("chained", MotionExit::chained, "early exit at min_speed: the next motion takes the speed over")
      .value("cancelled", MotionExit::cancelled, "cancel() or a new motion ended it")
      .value("fault", MotionExit::fault, "the sensors were lost or no plan could be made");
  nb::enum_<TurnDirection>(m, "TurnDirection", "Which way a turn or swing goes round.")
      .value("shortest", TurnDirection::shortest)
      .value("clockwise", TurnDirection::clockwise)
      .value("counter_clockwise", TurnDirection::counter_clockwise);
  nb::enum_<SwingSide>(m, "SwingSide", "The side a swing holds still.")
      .value("left", SwingSide::left)
      .value("right", SwingSide::right);
  m.def("turn_angle", [](double from, double to, nb::handle direction) {
    return turn_angle(from, to, direction_from(direction));
  }, "from_heading"_a, "to_heading"_a, "direction"_a = "shortest",
        "The signed angle (rad) from one heading to another going the given way (a TurnDirection or its name).");
}

void bind_records(nb::module_& m) {
  nb::class_<MotionCommand>(m, "MotionCommand", "A motion's wheel targets for one tick.")
      .def_ro("left_velocity", &MotionCommand::left_velocity, "m/s")
      .def_ro("right_velocity", &MotionCommand::right_velocity, "m/s")
      .def_ro("left_acceleration", &MotionCommand::left_acceleration, "m/s^2")
      .def_ro("right_acceleration", &MotionCommand::right_acceleration, "m/s^2")
      .def_ro("remaining", &MotionCommand::remaining, "m or rad left to go")
      .def_ro("exit", &MotionCommand::exit);
  nb::class_<ChassisRecord>(m, "ChassisRecord", "Everything one Chassis tick read, estimated and commanded.")
      .def_ro("time", &ChassisRecord::time, "s since the chassis was built")
      .def_ro("dt", &ChassisRecord::dt)
      .def_ro("estimate", &ChassisRecord::estimate, "OdometryOutput of the pose source")
      .def_ro("left_measured_velocity", &ChassisRecord::left_measured_velocity)
      .def_ro("right_measured_velocity", &ChassisRecord::right_measured_velocity)
      .def_ro("wheel_velocity_rejected", &ChassisRecord::wheel_velocity_rejected)
      .def_ro("motion", &ChassisRecord::motion, "number of the motion ticked (1 = first), 0 = none")
      .def_ro("motion_time", &ChassisRecord::motion_time, "s since that motion started")
      .def_ro("motion_travel", &ChassisRecord::motion_travel, "m driven along that motion (rad turned for a turn)")
      .def_ro("command", &ChassisRecord::command)
      .def_ro("left_feedforward", &ChassisRecord::left_feedforward)
      .def_ro("right_feedforward", &ChassisRecord::right_feedforward)
      .def_ro("left_voltage", &ChassisRecord::left_voltage, "V, finite, within the battery")
      .def_ro("right_voltage", &ChassisRecord::right_voltage, "V")
      .def_ro("voltage_limited", &ChassisRecord::voltage_limited)
      .def_ro("sensor_lost", &ChassisRecord::sensor_lost)
      .def_ro("dt_rejected", &ChassisRecord::dt_rejected)
      .def("__repr__", [](const ChassisRecord& r) {
        return "ChassisRecord(time=" + format_number(r.time) + ", motion=" + std::to_string(r.motion) +
               ", left_voltage=" + format_number(r.left_voltage) + ", right_voltage=" +
               format_number(r.right_voltage) + ")";
      });
}

void bind_config(nb::module_& m) {
  const ChassisConfig defaults{};
  nb::class_<ChassisConfig>(
      m, "ChassisConfig",
      "Settings of a Chassis: drive (a FollowerConfig: track width, feedforward, wheel loops,\n"
      "battery, odometry, telemetry_capacity), the wheel limits every motion plans within\n"
      "(max_wheel_speed m/s, max_wheel_acceleration m/s^2, max_wheel_jerk m/s^3), heading_pid\n"
      "(rad/s per rad) and distance_pid (m/s per m) as PidGains, sensor_latency (s).\n\n"
      ">>> config = tread.ChassisConfig(drive=tread.FollowerConfig(track_width=0.3, feedforward=ff),\n"
      "...                              max_wheel_speed=1.4, max_wheel_acceleration=5.0, max_wheel_jerk=60.0)")
      .def(nb::init<FollowerConfig, double, double, double, PidGains, PidGains, double>(), "drive"_a,
           "max_wheel_speed"_a = defaults.max_wheel_speed, "max_wheel_acceleration"_a = defaults.max_wheel_acceleration,
           "max_wheel_jerk"_a = defaults.max_wheel_jerk, "heading_pid"_a = defaults.heading_pid,
           "distance_pid"_a = defaults.distance_pid, "sensor_latency"_a = defaults.sensor_latency)
      .def_rw("drive", &ChassisConfig::drive)
      .def_rw("max_wheel_speed", &ChassisConfig::max_wheel_speed, "m/s")
      .def_rw("max_wheel_acceleration", &ChassisConfig::max_wheel_acceleration, "m/s^2")
      .def_rw("max_wheel_jerk", &ChassisConfig::max_wheel_jerk, "m/s^3")
      .def_rw("heading_pid", &ChassisConfig::heading_pid, "PidGains, rad/s per rad")
      .def_rw("distance_pid", &ChassisConfig::distance_pid, "PidGains, m/s per m")
      .def_rw("sensor_latency", &ChassisConfig::sensor_latency, "s")
      .def("validate", &ChassisConfig::validate, "Raise ValueError naming the first invalid field.")
      .def_prop_ro("plan_wheel_acceleration", &ChassisConfig::plan_wheel_acceleration,
                   "m/s^2: the wheel acceleration limit of move_to_point/move_to_pose plans, from the\n"
                   "motor model with 10 % of the battery to spare, at most max_wheel_acceleration\n"
                   "(docs/routines.md, eq. A1).");
}

void bind_motions(nb::class_<Chassis>& c) {
  c.def("turn_to_heading",
        [](Chassis& self, double heading, nb::handle direction, double max_speed, double min_speed,
           double early_exit_range, bool forwards, double settle_error, double settle_time, double stop_speed,
           double stop_time, std::optional<double> timeout) {
          self.turn_to_heading(heading, turn_options(direction, max_speed, min_speed, early_exit_range, forwards,
                                                     settle_error, settle_time, stop_speed, stop_time, timeout));
        },
        "heading"_a, TREAD_TURN_ARGS,
        "Turn in place to heading (rad), an S-curve within the wheel limits with heading feedback.\n"
        "direction: 'shortest', 'clockwise' or 'counter_clockwise'; speeds rad/s, errors rad, times s;\n"
        "min_speed > 0 chains (exits within early_exit_range at that speed); timeout None: the\n"
        "profile's duration + 1 s. Returns at once; tick() runs it.")
      .def("turn_to_point",
           [](Chassis& self, nb::handle point, nb::handle direction, double max_speed, double min_speed,
              double early_exit_range, bool forwards, double settle_error, double settle_time, double stop_speed,
              double stop_time, std::optional<double> timeout) {
             self.turn_to_point(point_from(point),
                                turn_options(direction, max_speed, min_speed, early_exit_range, forwards, settle_error,
                                             settle_time, stop_speed, stop_time, timeout));
           },
           "point"_a, TREAD_TURN_ARGS,
           "Turn in place to face point (x, y) in m (forwards=False: face it with the back); options as turn_to_heading.")
      .def("swing_to_heading",
           [](Chassis& self, double heading, nb::handle side, nb::handle direction, double max_speed,
              double min_speed, double early_exit_range, bool forwards, double settle_error, double settle_time,
              double stop_speed, double stop_time, std::optional<double> timeout) {
             self.swing_to_heading(heading, side_from(side),
                                   turn_options(direction, max_speed, min_speed, early_exit_range, forwards,
                                                settle_error, settle_time, stop_speed, stop_time, timeout));
           },
           "heading"_a, "side"_a, TREAD_TURN_ARGS,
           "Swing to heading (rad) holding side ('left' or 'right') still; options as turn_to_heading.")
      .def("drive_distance",
           [](Chassis& self, double distance, double max_speed, double min_speed, double early_exit_range,
              std::optional<double> heading, double settle_error, double settle_time, double stop_speed,
              double stop_time, std::optional<double> timeout) {
             self.drive_distance(distance, DriveOptions{max_speed, min_speed, early_exit_range, heading, settle_error,
                                                        settle_time, stop_speed, stop_time, timeout});
           },
           "distance"_a, "max_speed"_a = kDrive.max_speed, "min_speed"_a = kDrive.min_speed,
           "early_exit_range"_a = kDrive.early_exit_range, "heading"_a = nb::none(),
           "settle_error"_a = kDrive.settle_error, "settle_time"_a = kDrive.settle_time,
           "stop_speed"_a = kDrive.stop_speed, "stop_time"_a = kDrive.stop_time, "timeout"_a = nb::none(),
           "Drive distance m straight (negative: backwards), holding heading (rad; None: the current one).\n"
           "Speeds m/s, errors m; min_speed > 0 chains into the next motion.")
      .def("follow",
           [](Chassis& self, nb::handle plan, std::optional<Path> path, std::optional<double> timeout,
              double early_exit_range, std::optional<Constraints> constraints, double start_tolerance,
              double max_approach_distance) {
             const FollowOptions options{timeout, early_exit_range};
             if (nb::isinstance<Path>(plan)) {
               if (!constraints) {
                 throw_type("plan", "a tread.Trajectory, tread.ReferenceTracker or tread.PursuitTracker, or a "
                            "tread.Path with constraints=", plan);
               }
               FollowPathOptions planned{.timeout = timeout, .early_exit_range = early_exit_range,
                                         .start_tolerance = start_tolerance};
               planned.approach.max_approach_distance = max_approach_distance;
               self.follow(nb::cast<const Path&>(plan), *constraints, planned);
             } else if (nb::isinstance<Trajectory>(plan)) {
               const Trajectory& trajectory = nb::cast<const Trajectory&>(plan);
               if (path) self.follow(*path, trajectory, options);
               else self.follow(trajectory, options);
             } else if (nb::isinstance<ReferenceTracker>(plan)) {
               self.follow(FollowMotion::Tracker(nb::cast<const ReferenceTracker&>(plan)), options);
             } else if (nb::isinstance<PursuitTracker>(plan)) {
               self.follow(FollowMotion::Tracker(nb::cast<const PursuitTracker&>(plan)), options);
             } else {
               throw_type("plan", "a tread.Path, tread.Trajectory, tread.ReferenceTracker or tread.PursuitTracker",
                          plan);
             }
           },
           "plan"_a, "path"_a = nb::none(), "timeout"_a = nb::none(), "early_exit_range"_a = 0.0,
           nb::kw_only(), "constraints"_a = nb::none(), "start_tolerance"_a = FollowPathOptions{}.start_tolerance,
           "max_approach_distance"_a = ApproachOptions{}.max_approach_distance,
           "Follow a Trajectory (along path, default path_from_trajectory) with adaptive pure pursuit\n"
           "(config.drive.pursuit), or run a ReferenceTracker (LTV or Ramsete) or PursuitTracker as built.\n"
           "A Path with constraints= is planned when it starts, from the measured pose and speed: a robot\n"
           "farther than start_tolerance (m) from its start drives onto it first (plan_approach), up to\n"
           "max_approach_distance (m) away (beyond: MotionExit.fault at start).\n"
           "timeout s (None: the plan's duration + 1 s); early_exit_range m: end 'chained' this close to\n"
           "the end, for the next motion to take the speed over.")
      .def("move_to_point",
           [](Chassis& self, double x, double y, bool forwards, double max_speed, double min_speed,
              double early_exit_range, double settle_error, double settle_heading_error, double settle_time,
              double stop_speed, double stop_time, std::optional<double> timeout) {
             self.move_to_point(x, y, move_options(forwards, std::nullopt, max_speed, min_speed, early_exit_range,
                                                   settle_error, settle_heading_error, settle_time, stop_speed,
                                                   stop_time, timeout));
           },
           "x"_a, "y"_a, nb::kw_only(), TREAD_MOVE_ARGS,
           "Move to the point (x, y) in m, planned from the measured pose and speed (plan_to_point:\n"
           "a turn in place first when the point is not ahead) and tracked with pure pursuit.\n"
           "forwards=False backs there; speeds m/s, errors m, times s; min_speed > 0 chains;\n"
           "timeout None: the plan's duration + 2 s. Returns at once; tick() runs it.")
      .def("move_to_pose",
           [](Chassis& self, double x, double y, double heading, bool forwards, std::optional<double> lead,
              double max_speed, double min_speed, double early_exit_range, double settle_error,
              double settle_heading_error, double settle_time, double stop_speed, double stop_time,
              std::optional<double> timeout) {
             self.move_to_pose(x, y, heading, move_options(forwards, lead, max_speed, min_speed, early_exit_range,
                                                           settle_error, settle_heading_error, settle_time,
                                                           stop_speed, stop_time, timeout));
           },
           "x"_a, "y"_a, "heading"_a, nb::kw_only(), "forwards"_a = kMove.forwards, "lead"_a = nb::none(),
           "max_speed"_a = kMove.max_speed, "min_speed"_a = kMove.min_speed,
           "early_exit_range"_a = kMove.early_exit_range, "settle_error"_a = kMove.settle_error,
           "settle_heading_error"_a = kMove.settle_heading_error, "settle_time"_a = kMove.settle_time,
           "stop_speed"_a = kMove.stop_speed, "stop_time"_a = kMove.stop_time, "timeout"_a = nb::none(),
           "Move to the pose (x, y in m, heading in rad), planned from the measured pose and speed\n"
           "(plan_to_pose: never fails for a target behind, beside or on the robot) and tracked with\n"
           "pure pursuit, settling onto the heading. lead (in [0, 1], LemLib's default 0.6): LemLib's\n"
           "boomerang instead, chasing the carrot point. Options as move_to_point.");
}

}  // namespace

void bind_motion(nb::module_& m) {
  bind_enums(m);
  bind_records(m);
  bind_config(m);
  auto chassis = nb::class_<Chassis>(
      m, "Chassis",
      "The robot across a routine: encoder odometry, the wheel loops (feedforward + PID, clamped to\n"
      "the battery) and the current motion. Start a motion (it returns at once), then call tick()\n"
      "every period until is_in_motion is False.\n\n"
      ">>> chassis = tread.Chassis(config, initial_pose=(0, 0, 0))\n"
      ">>> chassis.turn_to_heading(math.radians(90))\n"
      ">>> while chassis.is_in_motion:\n"
      "...     tick = chassis.tick_from_sensors(sim_step.sensors, 0.01)");
  chassis
      .def("__init__",
           [](Chassis* self, const ChassisConfig& config, nb::handle initial_pose, double left_distance,
              double right_distance, std::optional<double> heading, std::optional<PoseEstimatorConfig> pose_estimator,
              std::optional<TrackingWheelConfig> tracking_wheels, double parallel, double second_parallel,
              double perpendicular) {
             const Pose2 pose = initial_pose.is_none() ? Pose2{} : to_pose2(initial_pose, "initial_pose");
             const ChassisReadings r =
                 readings(left_distance, right_distance, heading, std::nullopt, std::nullopt,
                          {parallel, second_parallel, perpendicular});
             new (self) Chassis(config, pose_source(config, pose_estimator, tracking_wheels, pose, r), r);
           },
           "config"_a, "initial_pose"_a = nb::none(), "left_distance"_a = 0.0, "right_distance"_a = 0.0,
           "heading"_a = nb::none(), nb::kw_only(), "pose_estimator"_a = nb::none(), "tracking_wheels"_a = nb::none(),
           "parallel"_a = 0.0, "second_parallel"_a = 0.0, "perpendicular"_a = 0.0,
           "initial_pose: Pose2 or (x, y, heading), default the origin; the readings at that pose.\n"
           "pose_estimator (a PoseEstimatorConfig) fuses add_pose_measurement() into the estimate;\n"
           "tracking_wheels (a TrackingWheelConfig) runs it on tracking wheels (parallel, second_parallel,\n"
           "perpendicular: their readings, m) instead of the drive encoders. Neither: encoder odometry.")
      .def("tick",
           [](Chassis& self, double left_distance, double right_distance, double dt, std::optional<double> heading,
              std::optional<double> left_velocity, std::optional<double> right_velocity, double parallel,
              double second_parallel, double perpendicular) {
             return self.tick(readings(left_distance, right_distance, heading, left_velocity, right_velocity,
                                       {parallel, second_parallel, perpendicular}),
                              dt);
           },
           "left_distance"_a, "right_distance"_a, "dt"_a, "heading"_a = nb::none(), "left_velocity"_a = nb::none(),
           "right_velocity"_a = nb::none(), nb::kw_only(), "parallel"_a = 0.0, "second_parallel"_a = 0.0,
           "perpendicular"_a = 0.0,
           "One tick: encoder distances (m), dt (s), optional IMU heading (rad) and wheel speeds (m/s),\n"
           "tracking-wheel travels (m, read by a tracking-wheel estimator)\n"
           "-> ChassisRecord (a copy). Bad readings are rejected and flagged, never raised.")
      .def("tick_from_sensors",
           [](Chassis& self, const SensorReadings& s, double dt) {
             return self.tick(readings(s.left_distance, s.right_distance, s.heading, s.left_velocity, s.right_velocity),
                              dt);
           },
           "sensors"_a, "dt"_a,
           "One tick from a DrivetrainSim step's SensorReadings (encoders, IMU, wheel speeds). Tracking\n"
           "wheels: pass sensors.tracking_wheels[i] to tick() as parallel=, perpendicular=, ...")
      .def(
          "add_pose_measurement",
          [](Chassis& self, nb::handle pose, double timestamp, nb::handle std_devs) {
            return self.add_pose_measurement(to_pose2(pose, "pose"), timestamp, std_devs_from(std_devs));
          },
          "pose"_a, "timestamp"_a, "std_devs"_a,
          "Fuse a pose (GPS, vision; Pose2 or (x, y, heading)) measured at timestamp (s on the chassis\n"
          "clock: last.time minus the sensor's latency) with std_devs (PoseStdDevs or (x, y, heading)).\n"
          "Returns MeasurementFault.none, or why it was rejected; None without a pose_estimator.")
      .def("cancel", &Chassis::cancel, "End the running motion (MotionExit.cancelled).")
      .def_prop_ro("is_in_motion", &Chassis::is_in_motion)
      .def_prop_ro("last_exit", &Chassis::last_exit, "how the last finished motion ended")
      .def_prop_ro("motion_count", &Chassis::motion_count, "motions started so far")
      .def_prop_ro("progress", &Chassis::progress,
                   "MotionProgress of the running or last motion: time (s), travel (m, or rad turned\n"
                   "for a turn or swing), fraction of its planned duration; what wait_until waits on")
      .def_prop_ro("planned_duration",
                   [](const Chassis& self) { return self.motion() ? self.motion()->planned_duration() : 0.0; },
                   "s, the running or last motion's profile duration")
      .def("set_pose", [](Chassis& self, nb::handle pose) { return self.set_pose(to_pose2(pose)); }, "pose"_a,
           "Move the pose estimate (a field fix); False if not finite.")
      .def_prop_ro("pose", &Chassis::pose)
      .def_prop_ro("last", &Chassis::last, "the last ChassisRecord")
      .def_prop_ro("config", &Chassis::config)
      .def("telemetry", [](const Chassis& self) { return telemetry_arrays(self.telemetry()); },
           "The kept records as a dict of numpy arrays (time, x, y, heading, velocity, motion, exit,\n"
           "wheel targets, measured speeds, voltages, ...), oldest first.");
  bind_motions(chassis);
}

}  // namespace tread::bindings
