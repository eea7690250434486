#pragma once
/**
 * @file
 * A planned approach onto a path: a robot that starts off a path drives onto it first, joining it
 * tangentially ahead of its closest point, and the rest of the path is timed with the approach as
 * one trajectory, so a Follower starts on its own path instead of faulting off_path.
 */
#include "tread/geometry/pose2.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/constraints.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread {

/** Options of plan_approach(). */
struct ApproachOptions {
  /**
   * The declared bound: the farthest the robot may be from the path (its closest point), m, in
   * [1e-3, 100]. Farther, plan_approach() throws: the robot is lost, not merely off the path.
   */
  double max_approach_distance = 3.0;
  /**
   * Arc length ahead of the closest point where the approach joins the path, m, in [1e-3, 100]; at
   * least twice the robot's distance from the path is used, and the join is moved farther ahead (up
   * to 4 times) until both headings are within 90° of the chord (the cusp-free rule of
   * plan_to_pose, docs/routines.md eq. P1-P2); clamped to the path's end.
   */
  double join_distance = 0.5;
  /** Tangent scale of the approach curve, in [0.1, 15/7) (PlanToPoseOptions::tangent_scale). */
  double tangent_scale = 1.2;

  /** @throws InvalidArgument naming the first bad field. */
  void validate() const;
};

/** The approach and the rest of the path as one route. */
struct ApproachPlan {
  Path path;              ///< the approach curve, then the path from join_distance on
  Trajectory trajectory;  ///< its timing, from the robot's speed
  double join_distance = 0.0;    ///< arc length of the original path where the approach joins it, m
  double approach_length = 0.0;  ///< arc length of the approach curve, m (path: the rest after it)
};

/**
 * Plans the drive onto path from the robot's pose and speed: a quintic Hermite from the robot to
 * the path's pose at the join point (tangent there), joined with the rest of the path and timed
 * as one trajectory (velocity zones are moved with the path). Follow the result with
 * Follower(plan.path, plan.trajectory, config, robot).
 * @param path the route, at least 2 samples; a reversed path is approached backwards.
 * @param robot the robot's pose, finite.
 * @param velocity the robot's forward speed, m/s, finite; its magnitude is the start speed (cut to
 *        the limits), and it must not point against the path's direction of travel.
 * @param constraints the route's limits (start_velocity and reversed are set here).
 * @throws InvalidArgument naming the rule: the robot farther than max_approach_distance from the
 *         path ("robot is 3.5 m from the path, beyond max_approach_distance 3 m"), no join point
 *         with both headings within 90° of the chord (turn to the path first), or a speed the
 *         approach cannot slow down from.
 * @code
 * tread::ApproachPlan plan = tread::plan_approach(path, robot_pose, 0.0, limits);
 * tread::Follower follower(plan.path, plan.trajectory, config, robot_pose);
 * @endcode
 */
ApproachPlan plan_approach(const Path& path, const Pose2& robot, double velocity, const Constraints& constraints,
                           const ApproachOptions& options = {});

}  // namespace tread
