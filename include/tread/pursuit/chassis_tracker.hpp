#pragma once
/**
 * @file
 * ChassisTracker: the one interface every path or trajectory tracker offers to a wheel loop
 * (TrackingLoop): given the pose estimate, the time and the tick, a chassis speed command with its
 * acceleration feedforward. tread's pure pursuit (PursuitTracker), and LTV and Ramsete on a
 * trajectory (ReferenceTracker) implement it, and so can a user's controller (in Python through
 * tread.simulate, which calls back into Python from the same C++ loop).
 */
#include <optional>
#include <variant>

#include "tread/geometry/pose2.hpp"
#include "tread/path/path.hpp"
#include "tread/pursuit/ltv_unicycle.hpp"
#include "tread/pursuit/pure_pursuit.hpp"
#include "tread/pursuit/ramsete.hpp"
#include "tread/trajectory/trajectory.hpp"

namespace tread {

/** What a tracker asks of the chassis for one tick. */
struct ChassisCommand {
  double v = 0.0;      ///< forward velocity, m/s
  double omega = 0.0;  ///< angular velocity, rad/s, counter-clockwise
  /**
   * Forward acceleration feedforward, m/s²; nullopt: the wheel loop uses the change of the
   * commanded v since the last tick over dt.
   */
  std::optional<double> acceleration = std::nullopt;
  /** Angular acceleration feedforward, rad/s²; nullopt: as acceleration, from ω. */
  std::optional<double> angular_acceleration = std::nullopt;
  /** The motion is over: the wheel loop commands 0 V from this tick on. */
  bool done = false;
};

/** One tick's inputs of a tracker. */
struct TrackerInput {
  Pose2 pose;                 ///< the pose estimate (m, m, rad)
  double time = 0.0;          ///< s since the motion's first tick (which is at 0)
  double dt = 0.0;            ///< s since the last tick, finite and > 0
  double measured_speed = 0.0;  ///< the robot's measured forward speed, m/s
};

/**
 * A chassis-speed tracker: the part of a motion that turns a pose into (v, ω).
 *
 * update() is called once per tick by TrackingLoop; it must be noexcept, allocate nothing and
 * never return a non-finite command (the loop replaces one by 0 V anyway).
 */
class ChassisTracker {
 public:
  virtual ~ChassisTracker() = default;
  /** One tick. */
  virtual ChassisCommand update(const TrackerInput& input) noexcept = 0;
  /** Starts the motion over. */
  virtual void reset() noexcept = 0;

 protected:
  ChassisTracker() = default;
  ChassisTracker(const ChassisTracker&) = default;
  ChassisTracker& operator=(const ChassisTracker&) = default;
};

/**
 * tread's PurePursuit as a ChassisTracker: the command is the pursuit's (v, ω) with its own
 * acceleration feedforward, done with its state machine. The input time is not used (the pursuit
 * keeps its own clock, which also starts at 0 on the first tick).
 * @code
 * tread::PursuitTracker tracker(tread::PurePursuit(path, trajectory, {.track_width = 0.6}));
 * @endcode
 */
class PursuitTracker final : public ChassisTracker {
 public:
  explicit PursuitTracker(PurePursuit pursuit) : pursuit_(std::move(pursuit)) {}
  ChassisCommand update(const TrackerInput& input) noexcept override;
  void reset() noexcept override { pursuit_.reset(); }
  const PurePursuit& pursuit() const noexcept { return pursuit_; }

 private:
  PurePursuit pursuit_;
};

/** Settings of a ReferenceTracker. */
struct ReferenceTrackerConfig {
  /**
   * The drive's response lag, s, finite and >= 0: the speed feedforward (v_ref, ω_ref and the
   * accelerations) is the trajectory's state time_lead later than the reference pose, so that
   * the wheels reach the plan's speed when the robot reaches the plan's place. The same
   * information as PurePursuitConfig::time_lead (which also samples dt/2 later; this does not).
   */
  double time_lead = 0.0;
  /**
   * After the trajectory's duration, keep regulating onto its end state this long before done,
   * s, finite and >= 0.
   */
  double settle_time = 0.0;

  /** @throws InvalidArgument naming the first bad field. */
  void validate() const;
};

/**
 * A trajectory tracker of the textbook kind: at time t the reference pose is the trajectory's
 * pose at t, the feedforward its speed at t + time_lead, and a feedback law (LtvUnicycle or
 * Ramsete) corrects the pose error. The acceleration feedforward is the trajectory's: a, and
 * α = a κ + v |v| dκ/ds from the path (robot frame). Done once t >= duration + settle_time.
 * Cost per tick does not grow with the trajectory's length (hinted lookups).
 * @code
 * tread::ReferenceTracker ltv(path, trajectory, tread::LtvUnicycle({.dt = 0.01}), {.time_lead = 0.05});
 * tread::ReferenceTracker ramsete(path, trajectory, tread::Ramsete({}));
 * @endcode
 */
class ReferenceTracker final : public ChassisTracker {
 public:
  using Law = std::variant<LtvUnicycle, Ramsete>;

  /**
   * @param path the trajectory's path (for the curvature's rate in the angular acceleration).
   * @param trajectory the plan (Trajectory::generate(path, ...)).
   * @throws InvalidArgument for a bad config, or a trajectory whose length differs from the path's.
   */
  ReferenceTracker(Path path, Trajectory trajectory, Law law, const ReferenceTrackerConfig& config = {});
  /** Tracks a trajectory alone (its path: path_from_trajectory). */
  ReferenceTracker(Trajectory trajectory, Law law, const ReferenceTrackerConfig& config = {});

  ChassisCommand update(const TrackerInput& input) noexcept override;
  void reset() noexcept override;

  /** The reference state (pose at t, speeds at t + time_lead) used by the last tick. */
  const TrajectoryState& reference() const noexcept { return feedforward_; }
  const Law& law() const noexcept { return law_; }
  const Trajectory& trajectory() const noexcept { return trajectory_; }
  const ReferenceTrackerConfig& config() const noexcept { return config_; }

 private:
  Path path_;
  Trajectory trajectory_;
  Law law_;
  ReferenceTrackerConfig config_;
  TrajectoryState feedforward_;
  std::size_t pose_hint_ = 0;
  std::size_t lead_hint_ = 0;
  std::size_t path_hint_ = 0;
};

}  // namespace tread
