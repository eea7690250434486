#pragma once
/**
 * @file
 * follow(path, constraints): a path follow planned when it starts, from the measured pose and
 * speed. A robot at the path's start follows the path timed from its speed; a robot off it (a real
 * start: placed by hand, pushed, or ending the last motion elsewhere) first drives onto it along a
 * planned approach (plan_approach), within the declared bound max_approach_distance, instead of
 * faulting off_path on its first tick (docs/routines.md, "Following a path").
 */
#include <optional>

#include "tread/motion/follow.hpp"
#include "tread/motion/motion.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/approach.hpp"
#include "tread/trajectory/constraints.hpp"

namespace tread {

/** Options of a planned follow. Validated when the motion is built. */
struct FollowPathOptions {
  /** s from the start; nullopt: the planned duration + 1 s. In [1e-6, 1e6]. */
  std::optional<double> timeout = std::nullopt;
  /** m: end (MotionExit::chained) this close to the path's end; 0: run until done. In [0, 1e6]. */
  double early_exit_range = 0.0;
  /**
   * m, in [1e-6, 1]: a robot within this of the path's start follows the path as it is; farther,
   * it drives onto the path along a planned approach.
   */
  double start_tolerance = 0.05;
  /** The approach: its declared bound (max_approach_distance, 3 m), join distance, tangent scale. */
  ApproachOptions approach = {};

  /** @throws InvalidArgument naming the field. */
  void validate() const;
};

/**
 * Follows a path with tread's adaptive pure pursuit (the context's pursuit settings, as
 * FollowMotion), planned at start: the trajectory is timed from the measured speed within the
 * given constraints (their track width and wheel acceleration default to the chassis's: the
 * wheel acceleration to MotionContext::plan_wheel_acceleration, so the wheel targets never step).
 * A robot farther than start_tolerance from the path's start drives onto the path first: the
 * plan is plan_approach()'s, the approach and the rest of the path as one trajectory. A robot
 * beyond max_approach_distance, or one facing away from the path, cannot be planned for: the
 * motion ends at start with MotionExit::fault (plan_approach() says why).
 */
class FollowPathMotion final : public Motion {
 public:
  /**
   * @param constraints the route's limits, validated here (start_velocity is set at start).
   * @throws InvalidArgument naming the field.
   */
  FollowPathMotion(Path path, Constraints constraints, const FollowPathOptions& options = {});

  bool start(const MotionState& state, const MotionContext& context) noexcept override;
  MotionCommand update(const MotionInput& input) noexcept override;
  double planned_duration() const noexcept override { return follow_ ? follow_->planned_duration() : 0.0; }

  /** The robot started off the path and drives onto it first (after start). */
  bool approached() const noexcept { return approached_; }
  /** The running follow (after a successful start): its tracker holds the planned path and timing. */
  const std::optional<FollowMotion>& follow() const noexcept { return follow_; }
  const FollowPathOptions& options() const noexcept { return options_; }

 private:
  Path path_;
  Constraints constraints_;
  FollowPathOptions options_;
  std::optional<FollowMotion> follow_;
  bool approached_ = false;
};

/** A planned follow of path within constraints. @throws InvalidArgument naming the field. */
FollowPathMotion follow_path(Path path, Constraints constraints, const FollowPathOptions& options = {});

}  // namespace tread
