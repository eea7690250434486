#pragma once
/**
 * @file
 * path_from_trajectory: the geometry of a Trajectory as a Path, for trackers given only the
 * trajectory (Follower(trajectory, config), Python's tread.Follower(trajectory, ...)).
 */
#include "tread/path/params.hpp"
#include "tread/path/path.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread {

/**
 * The path a trajectory drives, resampled every <= spacing meters of arc length: at each arc
 * length s the trajectory's state at time_at_distance(s) gives the position, the direction of
 * travel (the robot heading, turned by π when the robot drives backwards) and the curvature;
 * dcurvature is their finite difference. The arc lengths are the trajectory's, so the path's
 * length equals trajectory.length(). The result is reversed when the robot drives backwards.
 * Cost O(length / spacing × log size), once.
 * @param trajectory a trajectory that keeps one direction of travel.
 * @param spacing meters, finite, > 0 and at least length / 1e6 (at most range::kMaxPathSamples = 1e6 samples).
 * @throws InvalidArgument "spacing must be finite and > 0, got 0"; "trajectory must keep one
 *         direction of travel (it changes at s = 2.5 m); follow each part separately".
 */
/** Default spacing of path_from_trajectory(), meters (uniform steps, so 5 mm). */
inline constexpr double kTrajectoryPathSpacing = 0.005;

Path path_from_trajectory(const Trajectory& trajectory, double spacing = kTrajectoryPathSpacing);

}  // namespace tread
