#pragma once
// The motions' keyword options, shared by the Chassis's one-line motions (motion.cpp) and the
// Routine builder (routine.cpp): names to enums, points, TurnOptions, readings.
#include <nanobind/nanobind.h>

#include <optional>

#include "convert_support.hpp"
#include "pursuit_support.hpp"  // enum_from
#include "tread/chassis/chassis.hpp"
#include "tread/motion/move_to.hpp"

namespace tread::bindings {

using namespace nanobind::literals;
namespace nb = nanobind;

inline TurnDirection direction_from(nb::handle value) {
  return enum_from<TurnDirection>(value, "direction",
                                  {{"shortest", TurnDirection::shortest},
                                   {"clockwise", TurnDirection::clockwise},
                                   {"counter_clockwise", TurnDirection::counter_clockwise}});
}

inline SwingSide side_from(nb::handle value) {
  return enum_from<SwingSide>(value, "side", {{"left", SwingSide::left}, {"right", SwingSide::right}});
}

inline Vec2 point_from(nb::handle value) {
  if (nb::isinstance<Vec2>(value)) return nb::cast<Vec2>(value);
  const nb::sequence s = nb::borrow<nb::sequence>(value);
  if (!is_sequence(value) || nb::len(s) != 2) throw_type("point", "a tread.Vec2 or (x, y)", value);
  return {to_double(s[0], "point.x"), to_double(s[1], "point.y")};
}

inline TurnOptions turn_options(nb::handle direction, double max_speed, double min_speed, double early_exit_range,
                         bool forwards, double settle_error, double settle_time, double stop_speed, double stop_time,
                         std::optional<double> timeout) {
  return {direction_from(direction), max_speed, min_speed, early_exit_range, forwards, settle_error, settle_time,
          stop_speed, stop_time, timeout};
}

inline const TurnOptions kTurn{};
inline const DriveOptions kDrive{};
inline const MoveOptions kMove{};

inline MoveOptions move_options(bool forwards, std::optional<double> lead, double max_speed, double min_speed,
                                double early_exit_range, double settle_error, double settle_heading_error,
                                double settle_time, double stop_speed, double stop_time, std::optional<double> timeout) {
  return {forwards, lead, max_speed, min_speed, early_exit_range, settle_error, settle_heading_error, settle_time,
          stop_speed, stop_time, timeout};
}

#define TREAD_MOVE_ARGS                                                                                         \
  "forwards"_a = kMove.forwards, "max_speed"_a = kMove.max_speed, "min_speed"_a = kMove.min_speed,              \
  "early_exit_range"_a = kMove.early_exit_range, "settle_error"_a = kMove.settle_error,                          \
  "settle_heading_error"_a = kMove.settle_heading_error, "settle_time"_a = kMove.settle_time,                    \
  "stop_speed"_a = kMove.stop_speed, "stop_time"_a = kMove.stop_time, "timeout"_a = nb::none()

#define TREAD_TURN_ARGS                                                                                       \
  "direction"_a = "shortest", "max_speed"_a = kTurn.max_speed, "min_speed"_a = kTurn.min_speed,                \
  "early_exit_range"_a = kTurn.early_exit_range, "forwards"_a = kTurn.forwards,                               \
  "settle_error"_a = kTurn.settle_error, "settle_time"_a = kTurn.settle_time, "stop_speed"_a = kTurn.stop_speed, \
  "stop_time"_a = kTurn.stop_time, "timeout"_a = nb::none()

inline ChassisReadings readings(double left, double right, std::optional<double> heading, std::optional<double> left_velocity,
                         std::optional<double> right_velocity, TrackingWheelDistances wheels = {}) {
  return ChassisReadings{left, right, heading, left_velocity, right_velocity, wheels};
}

}  // namespace tread::bindings
