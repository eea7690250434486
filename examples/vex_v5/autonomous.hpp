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
  std::array<char, 48> name{};  ///< what the routine called, e.g. "turn_to_heading(90 deg)"
  tread::MotionExit expected = tread::MotionExit::settled;  ///< settled, or chained for a chain's first
  tread::MotionExit exit = tread::MotionExit::none;
  double start_time = 0.0;
  double end_time = 0.0;
  double planned_duration = 0.0;
};

/** One intake event: where it was planned and the motion's progress at the tick it fired. */
struct EventLog {
  const char* name = "";
  std::uint32_t motion = 0;       ///< the chassis's number of the motion it belongs to
  double place = 0.0;             ///< m along that motion (a wait's distance or a marker's arc length)
  double progress = 0.0;          ///< m along it at the tick the event fired
  double previous_progress = 0.0; ///< m along it at the tick before
  double time = 0.0;              ///< s, chassis clock
};

/** What autonomous() did, for the desktop run's checks (fixed storage: nothing allocates). */
struct SkillsReport {
  std::array<MotionLog, 24> motions{};
  std::size_t motion_count = 0;
  std::array<EventLog, 8> events{};
  std::size_t event_count = 0;
  bool planned = false;  ///< the routine's plans were made (false: it stayed put)
  tread::Pose2 estimate;  ///< the chassis's pose estimate after its last tick
};

/** The report of the last autonomous() run. */
const SkillsReport& skills_report() noexcept;
