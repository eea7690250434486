#pragma once
/** @file Value structs shared by the 1-D motion profiles (trapezoid and S-curve). */

namespace tread {

/**
 * Where a trapezoid profile starts or ends: a position (meters, or radians for a turn) and a
 * velocity (m/s or rad/s). Any consistent unit works; the profile only needs SI-like consistency.
 */
struct ProfileBoundary {
  double position = 0.0;  ///< meters
  double velocity = 0.0;  ///< meters per second
  constexpr bool operator==(const ProfileBoundary&) const = default;
};

/**
 * The kinematic state of a 1-D profile at one instant, or a boundary state of an S-curve:
 * position (m), velocity (m/s), acceleration (m/s^2).
 */
struct ProfileState {
  double position = 0.0;      ///< meters
  double velocity = 0.0;      ///< meters per second
  double acceleration = 0.0;  ///< meters per second squared
  constexpr bool operator==(const ProfileState&) const = default;
};

/** The state of a jerk-limited profile at one instant: ProfileState plus the jerk (m/s^3). */
struct SCurveState {
  double position = 0.0;      ///< meters
  double velocity = 0.0;      ///< meters per second
  double acceleration = 0.0;  ///< meters per second squared
  double jerk = 0.0;          ///< meters per second cubed
  constexpr bool operator==(const SCurveState&) const = default;
};

}  // namespace tread
