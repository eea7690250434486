#pragma once
/**
 * @file
 * Blocking waits for the PROS-task mode: the chassis ticks in its own task, and the autonomous
 * task starts motions and waits in these calls, which check the shared state under the caller's
 * lock and sleep with the caller's sleep between checks. The core has no threads and no clock:
 * the lock is any BasicLockable (std::mutex, pros::Mutex: lock() and unlock()) and the sleep any
 * callable taking nothing (docs/routines.md, "On PROS: the chassis in its own task").
 *
 * A PROS robot (PROS 4; robot_io.hpp has the sensor and motor bodies) ticks the chassis in a task
 * and runs the autonomous in another:
 * @code
 * tread::Chassis chassis(config, start_pose, robot_io::readings());
 * pros::Mutex chassis_mutex;
 *
 * void chassis_task() {                            // started once in initialize()
 *   std::uint32_t last = pros::millis();
 *   while (true) {
 *     {
 *       std::lock_guard<pros::Mutex> lock(chassis_mutex);
 *       const tread::ChassisRecord& tick = chassis.tick(robot_io::readings(), 0.01);
 *       robot_io::set_drive_voltages(tick.left_voltage, tick.right_voltage);
 *     }
 *     pros::Task::delay_until(&last, 10);
 *   }
 * }
 * // initialize(): pros::Task ticker(chassis_task, "chassis");
 *
 * void autonomous() {
 *   const auto sleep = [] { pros::delay(10); };
 *   {
 *     std::lock_guard<pros::Mutex> lock(chassis_mutex);
 *     chassis.drive_distance(1.2);
 *   }
 *   tread::wait_until(chassis, {.distance = 0.4}, chassis_mutex, sleep);   // 0.4 m into the drive
 *   intake.move_voltage(12000);
 *   tread::wait_until_done(chassis, chassis_mutex, sleep);
 *   {
 *     std::lock_guard<pros::Mutex> lock(chassis_mutex);
 *     chassis.turn_to_heading(tread::deg_to_rad(90));
 *   }
 *   tread::wait_until_done(chassis, chassis_mutex, sleep);
 * }
 * @endcode
 * To run a whole Routine this way (events, commands, parallel groups, chaining without a gap),
 * tick a RoutineRunner in the chassis task instead (runner.tick(chassis, readings, 0.01) under the
 * lock: commands then run in that task) and wait for it in the autonomous task with
 * wait_until_done(runner, ...) or wait_until(runner, {.event = ...}, ...). A motion started from
 * the autonomous task after a chained exit starts up to one sleep later, while the chassis
 * commands 0 V: chain through a RoutineRunner.
 */
#include <mutex>
#include <utility>

#include "tread/chassis/chassis.hpp"
#include "tread/error.hpp"
#include "tread/routine/routine.hpp"
#include "tread/routine/routine_runner.hpp"

namespace tread {

namespace detail {
/** Checks over() under the lock, sleeping between checks, until it is true. */
template <class Lockable, class Sleep, class Over>
void block_until(Lockable& lock, Sleep&& sleep, Over&& over) {
  for (;;) {
    {
      std::lock_guard<Lockable> guard(lock);
      if (over()) return;
    }
    sleep();
  }
}
}  // namespace detail

/**
 * Blocks until the chassis's current motion has ended (returns at once when none runs).
 * @param chassis ticked in another task. @param lock guards it (held only while checking).
 * @param sleep called between checks (pros::delay(10), std::this_thread::sleep_for(...)).
 */
template <class Lockable, class Sleep>
void wait_until_done(const Chassis& chassis, Lockable& lock, Sleep&& sleep) {
  detail::block_until(lock, std::forward<Sleep>(sleep), [&] { return !chassis.is_in_motion(); });
}

/**
 * Blocks until the chassis's current motion has driven condition.distance m (rad for a turn),
 * run condition.time s or condition.fraction of its plan, or has ended.
 * @throws InvalidArgument for a bad condition or an event (a Chassis fires none: wait on a RoutineRunner).
 */
template <class Lockable, class Sleep>
void wait_until(const Chassis& chassis, const WaitUntil& condition, Lockable& lock, Sleep&& sleep) {
  condition.validate();
  if (condition.event) throw_invalid_message("wait_until.event needs a RoutineRunner (a Chassis fires no events)");
  detail::block_until(lock, std::forward<Sleep>(sleep), [&] { return wait_satisfied(chassis.progress(), condition); });
}

/** Blocks until the runner (ticked in another task under lock) is done. */
template <class Lockable, class Sleep>
void wait_until_done(const RoutineRunner& runner, Lockable& lock, Sleep&& sleep) {
  detail::block_until(lock, std::forward<Sleep>(sleep), [&] { return runner.done(); });
}

/**
 * Blocks until the event has fired in the runner's run (or the run is done), or, for distance,
 * time or fraction, as wait_until(chassis, ...) on the chassis the runner drives.
 * @throws InvalidArgument for a bad condition.
 */
template <class Lockable, class Sleep>
void wait_until(const RoutineRunner& runner, const Chassis& chassis, const WaitUntil& condition, Lockable& lock,
                Sleep&& sleep) {
  condition.validate();
  detail::block_until(lock, std::forward<Sleep>(sleep), [&] {
    if (condition.event) return runner.fired(*condition.event) || runner.done();
    return wait_satisfied(chassis.progress(), condition);
  });
}

}  // namespace tread
