#pragma once
/** @file The skills-style autonomous routine of the VEX V5 example, and what it reports. */
#include <array>
#include <cstddef>
#include <cstdint>

#include "tread/geometry/pose2.hpp"
#include "tread/motion/motion.hpp"

/** PROS runs this in the autonomous period (its main.h declares it extern "C" too). */
extern "C" void autonomous();

/** Where the robot starts: m, m, rad (field coordinates, origin at the field's centre). */
tread::Pose2 skills_start();

/** Where the routine plans to end: the target of its last motion. */
tread::Pose2 skills_planned_end();

/** One motion of the routine as it ran (chassis clock, s). */
struct MotionLog {
  std::array<char, 48> name{};  ///< the routine step's name ("drive_distance", "move_to_pose", ...)
  tread::MotionExit expected = tread::MotionExit::settled;  ///< settled, or chained for a chain's first
  tread::MotionExit exit = tread::MotionExit::none;
  double start_time = 0.0;
  double end_time = 0.0;
  double planned_duration = 0.0;
};

/** One intake event: where it was planned and the motion's progress at the tick it fired. */
struct EventLog {
  std::array<char, 24> name{};    ///< the event ("intake_slow", a marker's name)
  std::size_t event = 0;          ///< its index in the routine record's events
  std::uint32_t motion = 0;       ///< the chassis's number of the motion it fired in
  double place = 0.0;             ///< m along that motion where it was planned (a wait's distance, a marker's)
  double progress = 0.0;          ///< m the motion had driven at the tick it fired (Chassis::progress)
  double previous_progress = 0.0; ///< m at the tick before
  double time = 0.0;              ///< s, chassis clock
};

/** What autonomous() did, for the desktop run's checks (fixed storage, filled without allocating in ticks). */
struct SkillsReport {
  std::array<MotionLog, 24> motions{};
  std::size_t motion_count = 0;
  std::array<EventLog, 8> events{};
  std::size_t event_count = 0;
  std::array<double, 24> planned_durations{};  ///< s, by chassis motion number - 1
  bool planned = false;   ///< the routine was built and started (false: it stayed put)
  bool fault = false;     ///< a motion step could not start (the routine record's fault)
  tread::Pose2 estimate;  ///< the chassis's pose estimate after its last tick
};

/** The report of the last autonomous() run. */
const SkillsReport& skills_report() noexcept;
