#pragma once
/**
 * @file
 * move_to_point and move_to_pose: motions planned when they start, from the measured pose and
 * speed, with plan_to_point() / plan_to_pose() (turns in place and cusp-free drive steps, so a
 * target behind, beside or on top of the robot never fails), and tracked step by step: a drive
 * step by tread's adaptive pure pursuit (a FollowMotion, the TrackingLoop's tracker machinery), a
 * turn step by a TurnMotion. With `lead` given, move_to_pose is LemLib's boomerang instead: the
 * robot chases the carrot point (boomerang_carrot) with the chassis's distance and heading loops
 * (docs/routines.md, "Moving to a point or a pose").
 */
#include <cstddef>
#include <limits>
#include <optional>
#include <variant>
#include <vector>

#include "tread/control/pid.hpp"
#include "tread/geometry/angle.hpp"
#include "tread/geometry/pose2.hpp"
#include "tread/geometry/vec2.hpp"
#include "tread/motion/follow.hpp"
#include "tread/motion/motion.hpp"
#include "tread/motion/turn.hpp"
#include "tread/trajectory/plan_to_pose.hpp"

namespace tread {

/**
 * Options of move_to_point and move_to_pose (LemLib's MoveToPointParams / MoveToPoseParams, in
 * tread's units). Speeds m/s, errors m, headings rad. Validated when the motion is built.
 * @code
 * chassis.move_to_pose({1.2, 0.6, tread::deg_to_rad(90)}, {.max_speed = 1.0, .min_speed = 0.4,
 *                                                          .early_exit_range = 0.05});
 * @endcode
 */
struct MoveOptions {
  /** Drive forwards (false: backwards); a target on the other side is reached by turning first. */
  bool forwards = true;
  /**
   * move_to_pose only: LemLib's boomerang with this lead, in [0, 1] (kLemLibDefaultLead = 0.6 is
   * LemLib's default): the robot chases the carrot point instead of following a plan.
   * nullopt: tread's planned trajectory (the default).
   */
  std::optional<double> lead = std::nullopt;
  /** m/s, the plan's top speed, in [1e-6, 1e6] or inf (the wheel limit decides). */
  double max_speed = std::numeric_limits<double>::infinity();
  /** m/s: chain into the next motion at this speed instead of stopping (see MotionExitOptions). */
  double min_speed = 0.0;
  double early_exit_range = 0.0;  ///< m, exit this far before the target when chaining
  double settle_error = 0.005;    ///< m: arrived within this (along and across the end heading) ...
  /** rad, move_to_pose: ... and facing the target heading within this ... */
  double settle_heading_error = deg_to_rad(0.5);
  double settle_time = 0.1;  ///< ... for this long, s
  double stop_speed = 0.005;  ///< m/s: stopped (stuck) under this ...
  double stop_time = 0.5;     ///< ... for this long, s, once the plan has ended
  /** s; nullopt: the plan's duration + 2 s (the time to settle onto the pose). */
  std::optional<double> timeout = std::nullopt;

  /** The exit conditions of these options. */
  MotionExitOptions exit_options() const noexcept;
  /** @throws InvalidArgument naming the field. */
  void validate() const;
};

/**
 * A move to a point or a pose, planned at start from the measured pose and forward speed.
 *
 * Planned (no lead): start() makes the plan (plan_to_pose or plan_to_point, within the context's
 * wheel speed and wheel acceleration, capped at max_speed, ending at min_speed when chaining) and
 * one motion per step: a FollowMotion for each drive step (adaptive pure pursuit with the
 * context's pursuit settings; the last step settles onto the target, turning to its heading for
 * a pose) and a TurnMotion for each turn in place. Each tick runs the current step; when it ends
 * the next one starts from the measured state in the same tick. Ends as the last step does
 * (settled, stopped, chained), on a fault, or on the timeout.
 *
 * Boomerang (lead given): each tick the robot drives toward the carrot point with the distance
 * loop (capped at max_speed, and at the speed from which it can stop at the wheel acceleration,
 * scaled by the cosine of the heading error) and turns toward it with the heading loop; within
 * kBoomerangCloseDistance of the target it turns to the target heading instead. Ends settled
 * within settle_error of the target (and settle_heading_error of its heading), stopped, chained
 * within early_exit_range, or on the timeout.
 *
 * update() is noexcept and allocates nothing (every step is built in start()).
 */
class MoveToMotion final : public Motion {
 public:
  /**
   * @param target the point (heading unused) or pose to reach, finite.
   * @param with_heading move_to_pose (true) or move_to_point (false: a lead is refused).
   * @throws InvalidArgument naming the field.
   */
  MoveToMotion(const Pose2& target, bool with_heading, const MoveOptions& options = {});

  bool start(const MotionState& state, const MotionContext& context) noexcept override;
  MotionCommand update(const MotionInput& input) noexcept override;
  double planned_duration() const noexcept override { return duration_; }

  const Pose2& target() const noexcept { return target_; }
  bool with_heading() const noexcept { return with_heading_; }
  const MoveOptions& options() const noexcept { return options_; }
  /** The plan made at start (planned mode; empty steps for a boomerang or a robot already there). */
  const PosePlan& plan() const noexcept { return plan_; }
  /** The index of the running step of the plan. */
  std::size_t current_step() const noexcept { return current_; }

 private:
  using Step = std::variant<FollowMotion, TurnMotion>;

  bool start_planned(const MotionState& state);
  bool start_boomerang(const MotionState& state);
  MotionCommand update_planned(const MotionInput& input) noexcept;
  MotionCommand update_boomerang(const MotionInput& input) noexcept;
  MotionCommand run_step(const MotionInput& input) noexcept;

  Pose2 target_;
  bool with_heading_;
  MoveOptions options_;
  MotionExits exits_;
  MotionContext context_;
  PosePlan plan_;
  std::vector<Step> steps_;
  std::size_t current_ = 0;
  double step_start_ = 0.0;  // s, motion time when the current step started
  double duration_ = 0.0;
  double timeout_ = 0.0;
  // Boomerang
  std::optional<Pid> distance_pid_;
  std::optional<Pid> heading_pid_;
  bool close_ = false;
  double last_v_ = 0.0;
};

/**
 * Within this distance of the target (m, LemLib's 7.5 in) the boomerang stops chasing the carrot
 * and turns to the target heading.
 */
inline constexpr double kBoomerangCloseDistance = 0.1905;

/** A planned move to a point (m). @throws InvalidArgument naming the field. */
MoveToMotion move_to_point(Vec2 point, const MoveOptions& options = {});
/** A move to a pose: planned, or LemLib's boomerang when options.lead is given. */
MoveToMotion move_to_pose(const Pose2& pose, const MoveOptions& options = {});

}  // namespace tread
