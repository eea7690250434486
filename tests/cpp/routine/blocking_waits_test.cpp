// The PROS-task mode on the host: a "chassis task" thread ticks the chassis against the simulator
// under a std::mutex while an "autonomous task" thread starts motions and blocks in tread's waits,
// as a PROS robot does with pros::Task and pros::Mutex (blocking_waits.hpp).
#include "tread/routine/blocking_waits.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <mutex>
#include <thread>
#include <vector>

#include "../chassis/chassis_rig.hpp"
#include "../support/error_message.hpp"

namespace {

using tread::deg_to_rad;
using tread::MotionExit;
using tread::testing::ChassisRig;

/** The chassis task: ticks the rig every millisecond of wall time until told to stop. */
class ChassisTask {
 public:
  ChassisTask(std::mutex& mutex, std::function<void()> tick)
      : thread_([this, &mutex, tick = std::move(tick)] {
          while (!stop_) {
            {
              std::lock_guard<std::mutex> lock(mutex);
              tick();
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
        }) {}
  ~ChassisTask() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

const auto kSleep = [] { std::this_thread::sleep_for(std::chrono::microseconds(100)); };

TEST(BlockingWaits, AnAutonomousThreadWaitsOnAChassisTickedInAnotherThread) {
  ChassisRig rig;
  rig.ticks.reserve(rig.ticks.size() + 20000);
  std::mutex mutex;
  struct Seen {
    double travel = 0.0;
    double tick_travel = 0.0;  // the travel of the tick the wait released after
    std::size_t ticks = 0;
  } at_mark;
  MotionExit drive_exit = MotionExit::none;
  MotionExit turn_exit = MotionExit::none;
  double turn_heading = 0.0;
  {
    ChassisTask task(mutex, [&] { rig.tick(); });
    std::thread autonomous([&] {
      {
        std::lock_guard<std::mutex> lock(mutex);
        rig.chassis.drive_distance(1.0);
      }
      tread::wait_until(rig.chassis, {.distance = 0.3}, mutex, kSleep);
      {
        std::lock_guard<std::mutex> lock(mutex);
        at_mark = {rig.chassis.progress().travel, rig.ticks.back().record.motion_travel, rig.ticks.size()};
      }
      tread::wait_until_done(rig.chassis, mutex, kSleep);
      {
        std::lock_guard<std::mutex> lock(mutex);
        drive_exit = rig.chassis.last_exit();
        rig.chassis.turn_to_heading(deg_to_rad(90));
      }
      tread::wait_until(rig.chassis, {.fraction = 0.5}, mutex, kSleep);
      tread::wait_until_done(rig.chassis, mutex, kSleep);
      std::lock_guard<std::mutex> lock(mutex);
      turn_exit = rig.chassis.last_exit();
      turn_heading = rig.ticks.back().truth.pose.heading;
    });
    autonomous.join();
  }
  EXPECT_EQ(drive_exit, MotionExit::settled);
  EXPECT_EQ(turn_exit, MotionExit::settled);
  EXPECT_NEAR(turn_heading, deg_to_rad(90), deg_to_rad(0.5));
  // Released at or past 0.3 m; how far past depends on how the threads were scheduled: the
  // chassis thread ticks every millisecond and the waiting thread checks every 0.1 ms, so it is
  // one tick's travel on an idle machine. The bound allows a loaded one (10 ticks, 0.14 m).
  EXPECT_GE(at_mark.travel, 0.3);
  EXPECT_DOUBLE_EQ(at_mark.travel, at_mark.tick_travel);
  EXPECT_LT(at_mark.travel - 0.3, 10 * 1.4 * rig.dt);
  std::printf("[ figures  ] wait_until(distance=0.3) across threads released at %.4f m\n", at_mark.travel);
}

TEST(BlockingWaits, AnAutonomousThreadWaitsOnARoutineRunnerTickedInAnotherThread) {
  ChassisRig rig;
  std::mutex mutex;
  std::vector<std::string> log;  // written by the chassis thread (commands run there), under the lock
  tread::NamedCommands commands;
  commands.register_command("intake_on", [&] { log.emplace_back("intake_on"); });
  tread::Routine routine;
  routine.drive_distance(0.8, {.min_speed = 0.5, .early_exit_range = 0.03})
      .wait_until({.distance = 0.4})
      .command("intake_on")
      .drive_distance(0.4);
  tread::RoutineRunner runner(routine, commands);
  bool fired_before_done = false;
  {
    ChassisTask task(mutex, [&] {
      const tread::ChassisRecord& tick = runner.tick(rig.chassis, tread::testing::to_readings(rig.sensors), rig.dt);
      rig.sensors = rig.sim.step(tick.left_voltage, tick.right_voltage, rig.dt).sensors;
    });
    std::thread autonomous([&] {
      tread::wait_until(runner, rig.chassis, {.event = "intake_on"}, mutex, kSleep);
      {
        std::lock_guard<std::mutex> lock(mutex);
        fired_before_done = runner.fired("intake_on") && !runner.done();
      }
      tread::wait_until_done(runner, mutex, kSleep);
    });
    autonomous.join();
  }
  EXPECT_TRUE(fired_before_done);
  EXPECT_TRUE(runner.done());
  EXPECT_EQ(log, std::vector<std::string>{"intake_on"});
  EXPECT_EQ(runner.record().steps[0].exit, MotionExit::chained);
  EXPECT_EQ(runner.record().steps[3].exit, MotionExit::settled);
  EXPECT_NEAR(rig.sim.pose().x, 1.2, 0.05);
}

TEST(BlockingWaits, AChassisFiresNoEventsSoAnEventWaitOnItIsRefused) {
  ChassisRig rig;
  std::mutex mutex;
  EXPECT_EQ(tread::testing::message_of([&] { tread::wait_until(rig.chassis, {.event = "x"}, mutex, kSleep); }),
            "wait_until.event needs a RoutineRunner (a Chassis fires no events)");
  EXPECT_EQ(tread::testing::message_of([&] { tread::wait_until(rig.chassis, {}, mutex, kSleep); }),
            "wait_until needs exactly one of distance, time, fraction, event; got 0");
}

}  // namespace
