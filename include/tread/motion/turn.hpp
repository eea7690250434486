#pragma once
/**
 * @file
 * Turns: turn_to_heading, turn_to_point (in place) and swing_to_heading (one side held), each a
 * jerk-limited S-curve in heading within the wheel limits, with heading feedback on top of the
 * profile's speed and acceleration (docs/routines.md, "Turns and swings").
 */
#include <limits>
#include <optional>

#include "tread/control/pid.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/geometry/vec2.hpp"
#include "tread/motion/motion.hpp"
#include "tread/profile/scurve_profile.hpp"

namespace tread {

/** The side a swing holds still (the robot pivots about that side's wheels). */
enum class SwingSide : std::uint8_t {
  left,   ///< the left wheels stay, the right ones drive round them
  right,  ///< the right wheels stay
};

/**
 * Options of a turn or swing (LemLib's TurnToHeadingParams, in tread's units). Speeds are the
 * robot's angular speed, rad/s; errors rad. Validated when the motion is built.
 * @code
 * chassis.turn_to_heading(tread::deg_to_rad(90), {.direction = tread::TurnDirection::clockwise,
 *                                                 .max_speed = 6.0});
 * @endcode
 */
struct TurnOptions {
  TurnDirection direction = TurnDirection::shortest;  ///< which way round
  /** rad/s, the profile's top angular speed, in [1e-6, 1e6] or inf (the wheel limit decides). */
  double max_speed = std::numeric_limits<double>::infinity();
  /** rad/s: chain into the next motion at this speed instead of stopping (see MotionExitOptions). */
  double min_speed = 0.0;
  double early_exit_range = 0.0;  ///< rad, exit this far before the target when chaining
  bool forwards = true;           ///< turn_to_point: face the point with the front (false: the back)
  double settle_error = deg_to_rad(0.5);  ///< rad: arrived within this ...
  double settle_time = 0.1;               ///< ... for this long, s
  double stop_speed = 0.05;               ///< rad/s: stopped (stuck) under this ...
  double stop_time = 0.3;                 ///< ... for this long, s, after the profile ended
  std::optional<double> timeout = std::nullopt;  ///< s; nullopt: the profile's duration + 1 s

  /** The exit conditions of these options. */
  MotionExitOptions exit_options() const noexcept;
  /** @throws InvalidArgument naming the field. */
  void validate() const;
};

/**
 * A turn in place or a swing, to a heading or to face a point. Built by turn_to_heading,
 * turn_to_point or swing_to_heading. At start it plans an S-curve in heading from the measured
 * heading and angular speed to the target (at rest, or at min_speed when chaining), within the
 * drive's wheel speed, acceleration and jerk (each wheel moves at w/2 times the turn rate in
 * place, w times it in a swing); each tick it commands the profile's rate and acceleration plus
 * the heading Pid's correction of the measured heading against the profile (as it was
 * sensor_latency ago).
 */
class TurnMotion final : public Motion {
 public:
  /** How the robot turns. */
  enum class Pivot : std::uint8_t { center, left_wheels, right_wheels };

  /**
   * @param heading rad, finite (any range; the direction option picks the way round).
   * @param point m, the point to face, when given (then heading is not used).
   * @throws InvalidArgument naming the field.
   */
  TurnMotion(double heading, std::optional<Vec2> point, Pivot pivot, const TurnOptions& options);

  bool start(const MotionState& state, const MotionContext& context) noexcept override;
  MotionCommand update(const MotionInput& input) noexcept override;
  double planned_duration() const noexcept override { return profile_ ? profile_->duration() : 0.0; }
  /** A turn's or swing's travel is the heading turned, rad. */
  TravelUnit travel_unit() const noexcept override { return TravelUnit::radians; }

  /** rad, the heading the turn ends at (after start). */
  double target_heading() const noexcept { return target_heading_; }
  /** rad, the signed angle the turn sweeps (after start). */
  double planned_angle() const noexcept { return angle_; }
  const TurnOptions& options() const noexcept { return options_; }
  /** The heading profile (after a successful start). */
  const std::optional<SCurveProfile>& profile() const noexcept { return profile_; }

 private:
  double heading_;
  std::optional<Vec2> point_;
  Pivot pivot_;
  TurnOptions options_;
  MotionExits exits_;
  std::optional<SCurveProfile> profile_;
  std::optional<Pid> heading_pid_;
  MotionContext context_;
  double target_heading_ = 0.0;
  double angle_ = 0.0;         // rad, signed sweep of the plan
  double travelled_ = 0.0;     // rad, measured heading change since the start, unwrapped
  double last_heading_ = 0.0;  // rad, last measured heading
};

/** A turn in place to a heading (rad, counter-clockwise from +x). @throws InvalidArgument. */
TurnMotion turn_to_heading(double heading, const TurnOptions& options = {});
/** A turn in place to face point (m); options.forwards = false faces it with the back. */
TurnMotion turn_to_point(Vec2 point, const TurnOptions& options = {});
/** A swing to a heading, holding side still. */
TurnMotion swing_to_heading(double heading, SwingSide side, const TurnOptions& options = {});

/**
 * The signed angle from heading `from` to heading `to` going the given way, rad: in (-π, π] for
 * shortest, in (-2π, 0] for clockwise, in [0, 2π) for counter-clockwise.
 */
double turn_angle(double from, double to, TurnDirection direction) noexcept;

}  // namespace tread
