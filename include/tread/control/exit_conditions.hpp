#pragma once
/**
 * @file
 * Exit conditions: small per-tick objects that decide when a motion is finished, and
 * ExitConditions, which ends a motion on the first of them and says which one it was.
 *
 * Each takes dt explicitly (no clock). A tick with dt outside [kMinDt, kMaxDt] (tread/tick.hpp) is
 * ignored and flagged by rejected(). Durations are
 * measured between observations: a condition "held for 0.1 s" has been seen true on ticks
 * spanning at least 0.1 s (within 1e-9 s, so ten 0.01 s ticks make 0.1 s despite rounding).
 */
#include <optional>

namespace tread {

/**
 * True once |error| has stayed at or under a tolerance for a duration.
 * @code
 * tread::ErrorExit settled{0.01, 0.1};  // within 1 cm for 100 ms
 * if (settled.update(target - position, 0.01)) { ... }
 * @endcode
 */
class ErrorExit {
 public:
  /**
   * @param tolerance largest |error| that counts as settled, error units, in [0, 1e6].
   * @param duration how long it must hold, seconds, in [0, 1e6] (0: the first tick within).
   * @throws InvalidArgument "tolerance must be finite and in [0, 1e+06], got -1" and so on.
   */
  ErrorExit(double tolerance, double duration);
  /** One tick. A non-finite error counts as outside. @return whether the condition holds. */
  bool update(double error, double dt) noexcept;
  /** Forgets the time spent within the tolerance. */
  void reset() noexcept;
  /** The last update's dt was outside [kMinDt, kMaxDt]; the tick was not counted. */
  bool rejected() const noexcept { return rejected_; }
  /** Time the error has stayed within, seconds; 0 when it is outside. */
  double time_within() const noexcept { return within_ ? time_ : 0.0; }
  double tolerance() const noexcept { return tolerance_; }  ///< error units
  double duration() const noexcept { return duration_; }    ///< seconds

 private:
  double tolerance_;
  double duration_;
  double time_ = 0.0;
  bool within_ = false;
  bool rejected_ = false;
};

/**
 * True once |speed| has stayed at or under a threshold for a duration: the robot stopped (it
 * arrived, or it is pushing against something).
 */
class SpeedExit {
 public:
  /**
   * @param max_speed largest |speed| that counts as stopped, speed units, in [0, 1e6].
   * @param duration seconds, in [0, 1e6].
   * @throws InvalidArgument "max_speed must be finite and in [0, 1e+06], got -1" and so on.
   */
  SpeedExit(double max_speed, double duration);
  /** One tick. A non-finite speed counts as moving. @return whether the condition holds. */
  bool update(double speed, double dt) noexcept;
  void reset() noexcept;
  /** The last update's dt was outside [kMinDt, kMaxDt]; the tick was not counted. */
  bool rejected() const noexcept { return below_.rejected(); }
  /** Time the speed has stayed under the threshold, seconds. */
  double time_below() const noexcept { return below_.time_within(); }

 private:
  ErrorExit below_;
};

/** True once a time budget is spent. */
class TimeoutExit {
 public:
  /** @param timeout seconds, in [1e-6, 1e6]. @throws InvalidArgument. */
  explicit TimeoutExit(double timeout);
  /** One tick. @return whether the elapsed time has reached the timeout. */
  bool update(double dt) noexcept;
  void reset() noexcept {
    elapsed_ = 0.0;
    rejected_ = false;
  }
  /** The last update's dt was outside [kMinDt, kMaxDt]; it was not added. */
  bool rejected() const noexcept { return rejected_; }
  double elapsed() const noexcept { return elapsed_; }  ///< seconds since construction or reset
  double timeout() const noexcept { return timeout_; }  ///< seconds

 private:
  double timeout_;
  double elapsed_ = 0.0;
  bool rejected_ = false;
};

/** Why a motion finished. */
enum class ExitReason {
  none,                    ///< not finished
  error_within_tolerance,  ///< the ErrorExit held: the motion arrived
  speed_below_threshold,   ///< the SpeedExit held: the robot stopped (arrived or stuck)
  timeout,                 ///< the TimeoutExit fired
  /**
   * The motion stopped on a fault, not on an exit condition (a PurePursuit or Follower: see its
   * PursuitFault). Never reported by ExitConditions.
   */
  fault,
};

/**
 * Any of an error, a speed and a timeout condition, whichever holds first. The reason latches
 * until reset(); when several hold on the same tick, the order above decides (error first).
 * @code
 * tread::ExitConditions exit{tread::ErrorExit{0.01, 0.1}, tread::SpeedExit{0.02, 0.25},
 *                            tread::TimeoutExit{3.0}};
 * while (exit.update(target - position, speed, 0.01) == tread::ExitReason::none) { ... }
 * @endcode
 */
class ExitConditions {
 public:
  /** @throws InvalidArgument when all three are empty (the motion would never end). */
  ExitConditions(std::optional<ErrorExit> error, std::optional<SpeedExit> speed,
                 std::optional<TimeoutExit> timeout);
  /**
   * One tick of every condition present.
   * @param error the motion's error, error units (ignored without an ErrorExit).
   * @param speed the robot's speed, speed units (ignored without a SpeedExit).
   * @param dt seconds since the last tick.
   * @return the reason the motion finished, or ExitReason::none.
   */
  ExitReason update(double error, double speed, double dt) noexcept;
  /** Resets every condition and the latched reason. */
  void reset() noexcept;
  /** The last update's dt was outside [kMinDt, kMaxDt]; no condition counted the tick. */
  bool rejected() const noexcept { return rejected_; }
  ExitReason reason() const noexcept { return reason_; }
  bool done() const noexcept { return reason_ != ExitReason::none; }
  const std::optional<ErrorExit>& error_exit() const noexcept { return error_; }
  const std::optional<SpeedExit>& speed_exit() const noexcept { return speed_; }
  const std::optional<TimeoutExit>& timeout_exit() const noexcept { return timeout_; }

 private:
  std::optional<ErrorExit> error_;
  std::optional<SpeedExit> speed_;
  std::optional<TimeoutExit> timeout_;
  ExitReason reason_ = ExitReason::none;
  bool rejected_ = false;
};

}  // namespace tread
