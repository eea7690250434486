// The routine layer on the simulated V5 drive: the chassis's progress of a motion, the Routine
// builder's checks, and the RoutineRunner's sequencing, waits, events, parallel groups, cancel
// and chaining (issue 12, part 3).
#include "tread/routine/routine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "../chassis/chassis_rig.hpp"
#include "../support/allocation_counter.hpp"
#include "../support/error_message.hpp"
#include "tread/routine/routine_runner.hpp"

namespace {

using tread::deg_to_rad;
using tread::MotionExit;
using tread::ParallelUntil;
using tread::Routine;
using tread::RoutineRunner;
using tread::testing::ChassisRig;
using tread::testing::message_of;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/** A chassis rig ticked through a RoutineRunner: every tick's chassis record and truth kept. */
struct RoutineRig : ChassisRig {
  /** Runs the routine to its end (or max_time s). */
  void run(RoutineRunner& runner, double max_time = 20.0) {
    for (double t = 0.0; !runner.done() && t < max_time; t += dt) tick_with(runner);
  }
  void tick_with(RoutineRunner& runner) {
    tread::testing::RigTick t;
    t.record = runner.tick(chassis, tread::testing::to_readings(sensors), dt);
    const tread::SimStepResult step = sim.step(t.record.left_voltage, t.record.right_voltage, dt);
    sensors = step.sensors;
    t.truth = step.state;
    ticks.push_back(t);
  }
  /** The tick whose record has chassis time t (within half a tick). */
  const tread::testing::RigTick& at(double t) const {
    for (const auto& tick : ticks) {
      if (std::abs(tick.record.time - t) < 0.5 * dt) return tick;
    }
    ADD_FAILURE() << "no tick at t = " << t;
    return ticks.front();
  }
};

/** Commands that log their names, in the order run. */
struct Log {
  std::vector<std::string> names;
  tread::NamedCommands commands(std::initializer_list<const char*> list) {
    tread::NamedCommands c;
    for (const char* name : list) c.register_command(name, [this, name] { names.emplace_back(name); });
    return c;
  }
};

const tread::EventRecord& event(const RoutineRunner& runner, const std::string& name) {
  const auto& events = runner.record().events;
  const auto it = std::find_if(events.begin(), events.end(),
                               [&](const tread::EventRecord& e) { return runner.record().event_name(e) == name; });
  if (it == events.end()) {
    ADD_FAILURE() << "event " << name << " never fired";
    static const tread::EventRecord none{};
    return none;
  }
  return *it;
}

tread::Trajectory plan_for(const tread::Path& path) {
  return tread::Trajectory::generate(path, {.max_velocity = 1.2, .max_acceleration = 2.5,
                                            .max_centripetal_acceleration = 2.0, .track_width = 0.30,
                                            .max_wheel_speed = 1.4});
}

// ---- the chassis's progress of a motion ------------------------------------------------------

TEST(ChassisProgress, ADriveMeasuresMetresTimeAndFractionOfItsPlan) {
  ChassisRig rig;
  EXPECT_EQ(rig.chassis.progress().motion, 0u);
  EXPECT_FALSE(rig.chassis.progress().running);
  rig.chassis.drive_distance(0.6);
  double last_travel = 0.0;
  while (rig.chassis.is_in_motion()) {
    rig.tick();
    const tread::MotionProgress p = rig.chassis.progress();
    EXPECT_EQ(p.unit, tread::TravelUnit::meters);
    EXPECT_DOUBLE_EQ(p.time, rig.ticks.back().record.motion_time);
    EXPECT_DOUBLE_EQ(p.travel, rig.ticks.back().record.motion_travel);
    EXPECT_DOUBLE_EQ(p.fraction, p.time / rig.chassis.motion()->planned_duration());
    EXPECT_GE(p.travel, last_travel - 1e-3);  // a forward drive only ever adds (to the estimate's jitter)
    last_travel = p.travel;
  }
  const tread::MotionProgress end = rig.chassis.progress();
  EXPECT_FALSE(end.running);
  EXPECT_EQ(end.motion, 1u);
  EXPECT_NEAR(end.travel, 0.6, 0.01);  // the settle band of drive_distance
  EXPECT_NEAR(end.travel, rig.ticks.back().truth.pose.x, 0.02);
}

TEST(ChassisProgress, ADriveBackwardsTravelsAPositiveDistance) {
  ChassisRig rig;
  rig.chassis.drive_distance(-0.4);
  rig.run_motion();
  EXPECT_NEAR(rig.chassis.progress().travel, 0.4, 0.01);
}

TEST(ChassisProgress, ATurnAndASwingMeasureTheHeadingTurned) {
  ChassisRig rig;
  rig.chassis.turn_to_heading(deg_to_rad(90));
  rig.run_motion();
  EXPECT_EQ(rig.chassis.progress().unit, tread::TravelUnit::radians);
  EXPECT_NEAR(rig.chassis.progress().travel, deg_to_rad(90), deg_to_rad(0.5));
  rig.chassis.swing_to_heading(deg_to_rad(30), tread::SwingSide::left, {.direction = tread::TurnDirection::clockwise});
  rig.run_motion();
  EXPECT_NEAR(rig.chassis.progress().travel, deg_to_rad(60), deg_to_rad(0.5));
  EXPECT_EQ(rig.chassis.progress().motion, 2u);
}

TEST(ChassisProgress, AFieldFixIsNotTravel) {
  ChassisRig rig;
  rig.chassis.drive_distance(1.0);
  rig.run_for(0.3);
  const double before = rig.chassis.progress().travel;
  ASSERT_TRUE(rig.chassis.set_pose({rig.chassis.pose().x + 0.5, rig.chassis.pose().y, rig.chassis.pose().heading}));
  rig.tick();
  EXPECT_LT(rig.chassis.progress().travel - before, 0.03);  // one tick's driving, not the 0.5 m jump
}

// ---- the builder's checks --------------------------------------------------------------------

TEST(RoutineBuilder, RejectsBadStepsByName) {
  Routine r;
  EXPECT_EQ(message_of([&] { r.wait_until({}); }), "wait_until needs exactly one of distance, time, fraction, event; got 0");
  EXPECT_EQ(message_of([&] { r.wait_until({.distance = 0.3, .time = 1.0}); }),
            "wait_until needs exactly one of distance, time, fraction, event; got 2");
  EXPECT_EQ(message_of([&] { r.wait_until({.distance = -0.3}); }), "wait_until.distance must be finite and >= 0, got -0.3");
  EXPECT_EQ(message_of([&] { r.wait_until({.fraction = kNaN}); }), "wait_until.fraction must be finite and >= 0, got nan");
  EXPECT_EQ(message_of([&] { r.wait_until({.event = ""}); }), "wait_until.event must not be empty");
  EXPECT_EQ(message_of([&] { r.wait(-1.0); }), "wait.time must be finite and >= 0, got -1");
  EXPECT_EQ(message_of([&] { r.command(""); }), "command.name must not be empty");
  EXPECT_EQ(message_of([&] { r.motion(std::unique_ptr<tread::Motion>()); }), "motion must not be null");
  EXPECT_EQ(message_of([&] { r.turn_to_heading(0.0, {.settle_time = -1.0}); }),
            "turn_to_heading.settle_time must be finite and in [0, 1e+06], got -1");
  EXPECT_EQ(message_of([&] { r.drive_distance(kNaN); }).rfind("drive_distance.distance", 0), 0u);
  EXPECT_EQ(message_of([&] { r.move_to_point(0.0, 1.0, {.lead = 0.5}); }).rfind("move_to_point.", 0), 0u);
  EXPECT_EQ(message_of([&] { r.move_to_pose(0.0, 1.0, 0.0, {.lead = 2.0}); }).rfind("move_to_pose.lead", 0), 0u);
  EXPECT_EQ(message_of([&] { r.parallel({}); }), "parallel.branches must not be empty");
  EXPECT_EQ(message_of([&] {
              r.parallel({Routine().drive_distance(0.5), Routine().wait(0.1), Routine().wait(0.1).turn_to_heading(1.0)});
            }),
            "parallel.branches[0] and parallel.branches[2] both hold motion steps; at most one branch may");
  // A motion nested in a branch's own parallel counts for that branch.
  EXPECT_EQ(message_of([&] {
              r.parallel({Routine().parallel({Routine().drive_distance(0.5)}), Routine().drive_distance(0.2)});
            }),
            "parallel.branches[0] and parallel.branches[1] both hold motion steps; at most one branch may");
  const tread::Path path = tread::Path::quintic({{0, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(message_of([&] { r.follow(path, plan_for(path), {}, {{"late", tread::MarkerAnchor::distance, 5.0}}); })
                .rfind("follow.markers[0]", 0),
            0u);
  EXPECT_EQ(r.size(), 0u);  // nothing was added by a rejected call
}

TEST(RoutineBuilder, CountsStepsDepthFirstAndKnowsWhichHoldMotions) {
  Routine r;
  r.drive_distance(0.5).parallel({Routine().wait(0.1).command("a"), Routine().turn_to_heading(1.0)}).cancel_all();
  EXPECT_EQ(r.size(), 3u);
  EXPECT_EQ(r.step_count(), 6u);
  EXPECT_TRUE(r.holds_motions());
  EXPECT_FALSE(Routine().wait(1.0).command("x").holds_motions());
  EXPECT_EQ(r.steps()[1].name, "parallel");
  EXPECT_EQ(r.steps()[0].name, "drive_distance");
}

TEST(RoutineRunner, RefusesAMissingCommandOrAnEventNothingFiresWhenBuilt) {
  Log log;
  EXPECT_EQ(message_of([&] { RoutineRunner(Routine().wait(0.1).command("intake"), log.commands({"lift"})); }),
            "step 1: command 'intake' is not registered; registered: ['lift']");
  EXPECT_EQ(message_of([&] {
              RoutineRunner(Routine().parallel({Routine().wait(0.1), Routine().command("lift")}).wait_until({.event = "lfit"}),
                            log.commands({"lift"}));
            }),
            "step 3: wait_until.event 'lfit' is fired by no marker or command of the routine; they fire ['lift']");
  // An event fired later in the routine is fine; so is a marker's name without a command.
  const tread::Path path = tread::Path::quintic({{0, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(message_of([&] {
              RoutineRunner(Routine()
                                .wait_until({.event = "half"})
                                .parallel({Routine().follow(path, plan_for(path), {},
                                                            {{"half", tread::MarkerAnchor::distance, 0.5}})}));
            }),
            "no exception");
}

// ---- sequencing ------------------------------------------------------------------------------

TEST(RoutineRunner, RunsMotionsInOrderEachStartingWhenThePreviousEnds) {
  RoutineRig rig;
  RoutineRunner runner(Routine().drive_distance(0.4).turn_to_heading(deg_to_rad(90)).drive_distance(0.3));
  rig.run(runner);
  ASSERT_TRUE(runner.done());
  const auto& steps = runner.record().steps;
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_DOUBLE_EQ(steps[0].started, 0.0);  // started before the first tick
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(steps[i].exit, MotionExit::settled) << i;
    EXPECT_EQ(steps[i].motion, i + 1);
    EXPECT_GT(steps[i].finished, steps[i].started);
  }
  EXPECT_DOUBLE_EQ(steps[1].started, steps[0].finished);  // at once after the tick it ended
  EXPECT_DOUBLE_EQ(steps[2].started, steps[1].finished);
  EXPECT_DOUBLE_EQ(runner.record().finished, steps[2].finished);
  const tread::Pose2 end = rig.ticks.back().truth.pose;
  EXPECT_NEAR(end.x, 0.4, 0.03);
  EXPECT_NEAR(end.y, 0.3, 0.03);
  EXPECT_FALSE(runner.record().cancelled);
  EXPECT_TRUE(runner.record().fault.empty());
}

TEST(RoutineRunner, RunsMoveToPointAndMoveToPosePlannedWhenTheirStepsStart) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine()
                           .move_to_point(0.8, 0.3)
                           .wait_until({.distance = 0.4})
                           .command("half")
                           .move_to_pose(0.2, 0.6, deg_to_rad(180))
                           .move_to_pose(0.6, 0.9, deg_to_rad(0), {.lead = 0.6}),
                       log.commands({"half"}));
  rig.run(runner, 30.0);
  ASSERT_TRUE(runner.done());
  const auto& steps = runner.record().steps;
  EXPECT_EQ(steps[0].name, "move_to_point");
  EXPECT_EQ(steps[3].name, "move_to_pose");
  EXPECT_EQ(steps[0].exit, MotionExit::settled);
  EXPECT_EQ(steps[3].exit, MotionExit::settled);
  // The boomerang settles on position and heading or stops within the stop band; either way it ends.
  EXPECT_TRUE(steps[4].exit == MotionExit::settled || steps[4].exit == MotionExit::stopped);
  EXPECT_GE(event(runner, "half").travel, 0.4);
  EXPECT_EQ(event(runner, "half").motion, 1u);
  EXPECT_DOUBLE_EQ(steps[3].started, steps[0].finished);
  const tread::Pose2 end = rig.ticks.back().truth.pose;
  EXPECT_LT(std::hypot(end.x - 0.6, end.y - 0.9), 0.05);
}

TEST(RoutineRunner, GoesOnAtOnceAfterStartingAMotionAndIsDoneOnlyWhenItEnds) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine().drive_distance(0.5).command("intake"), log.commands({"intake"}));
  runner.start(rig.chassis);
  EXPECT_EQ(log.names, std::vector<std::string>{"intake"});  // while the drive has not moved yet
  EXPECT_EQ(event(runner, "intake").motion, 1u);
  EXPECT_DOUBLE_EQ(event(runner, "intake").travel, 0.0);
  rig.tick_with(runner);
  EXPECT_FALSE(runner.done());  // every step has run, but the drive has not ended
  rig.run(runner);
  EXPECT_TRUE(runner.done());
  EXPECT_FALSE(rig.chassis.is_in_motion());
  EXPECT_EQ(log.names.size(), 1u);
}

TEST(RoutineRunner, WaitUntilDistanceReleasesWithinOneTicksTravel) {
  for (const double mark : {0.3, 0.55}) {
    SCOPED_TRACE(mark);
    RoutineRig rig;
    Log log;
    RoutineRunner runner(Routine().drive_distance(1.0).wait_until({.distance = mark}).command("mark"),
                         log.commands({"mark"}));
    rig.run(runner);
    const tread::EventRecord& e = event(runner, "mark");
    // Released on the first tick whose travel reached the mark: the tick before had not.
    const tread::testing::RigTick& release = rig.at(e.time);
    const tread::testing::RigTick& before = rig.at(e.time - rig.dt);
    EXPECT_DOUBLE_EQ(e.travel, release.record.motion_travel);
    EXPECT_GE(e.travel, mark);
    EXPECT_LT(before.record.motion_travel, mark);
    EXPECT_LE(e.travel - mark, release.record.motion_travel - before.record.motion_travel);
    EXPECT_LT(e.travel - mark, 1.4 * rig.dt);  // one tick at the top wheel speed
  }
}

TEST(RoutineRunner, WaitUntilDistanceOnATurnIsTheHeadingTurned) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine().turn_to_heading(deg_to_rad(90)).wait_until({.distance = deg_to_rad(45)}).command("half"),
                       log.commands({"half"}));
  rig.run(runner);
  const tread::EventRecord& e = event(runner, "half");
  EXPECT_GE(e.travel, deg_to_rad(45));
  EXPECT_LE(e.travel - deg_to_rad(45), rig.at(e.time).record.motion_travel - rig.at(e.time - rig.dt).record.motion_travel);
  // The estimate's heading then is 45 degrees round (plus at most that tick's turn).
  EXPECT_NEAR(rig.at(e.time).record.estimate.pose.heading, deg_to_rad(45), deg_to_rad(4));
}

TEST(RoutineRunner, WaitUntilTimeAndFractionCountFromTheMotionsStart) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine()
                           .drive_distance(1.0)
                           .wait_until({.time = 0.5})
                           .command("half_second")
                           .wait_until({.fraction = 0.75})
                           .command("three_quarters"),
                       log.commands({"half_second", "three_quarters"}));
  rig.run(runner);
  const double start = runner.record().steps[0].started;
  const double plan = rig.chassis.motion()->planned_duration();
  const double half = event(runner, "half_second").time - start;
  const double three_quarters = event(runner, "three_quarters").time - start;
  EXPECT_GE(half + 1e-9, 0.5);
  EXPECT_LT(half, 0.5 + rig.dt);
  EXPECT_GE(three_quarters + 1e-9, 0.75 * plan);
  EXPECT_LT(three_quarters, 0.75 * plan + rig.dt);
}

TEST(RoutineRunner, WaitsHoldTheRoutineForTheirTime) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine().command("a").wait(0.3).command("b").wait(0.0).command("c"),
                       log.commands({"a", "b", "c"}));
  rig.run(runner, 2.0);
  ASSERT_TRUE(runner.done());
  EXPECT_EQ(log.names, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_NEAR(event(runner, "b").time - event(runner, "a").time, 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(event(runner, "c").time, event(runner, "b").time);
}

TEST(RoutineRunner, WaitUntilDoneReleasesOnTheTickTheMotionEnds) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine().drive_distance(0.3).wait_until_done().command("after"), log.commands({"after"}));
  rig.run(runner);
  EXPECT_DOUBLE_EQ(event(runner, "after").time, runner.record().steps[0].finished);
  EXPECT_EQ(event(runner, "after").motion, 0u);  // no motion was running any more
  // A wait with no motion running releases at once.
  RoutineRig idle;
  RoutineRunner waits(Routine().wait_until({.distance = 5.0}).wait_until_done().command("after"),
                      log.commands({"after"}));
  waits.start(idle.chassis);
  EXPECT_TRUE(waits.done());
}

// ---- events ----------------------------------------------------------------------------------

TEST(RoutineRunner, MarkersAndCommandsFireEachEventExactlyOncePerRun) {
  Log log;
  const tread::Path path = tread::Path::quintic({{0, 0, 0}, {1.2, 0.3, 0.0}});
  const tread::Trajectory plan = plan_for(path);
  // Two markers a millimetre apart (one tick jumps past both) and one at the very end.
  const std::vector<tread::EventMarker> markers = {{"intake_on", tread::MarkerAnchor::distance, 0.4},
                                                   {"intake_off", tread::MarkerAnchor::distance, 0.401},
                                                   {"lift", tread::MarkerAnchor::time, 0.5},
                                                   {"score", tread::MarkerAnchor::distance_before_end, 0.0}};
  Routine routine;
  routine.follow(path, plan, {}, markers).wait_until({.event = "intake_on"}).command("seen").wait_until_done();
  RoutineRunner runner(routine, log.commands({"intake_on", "intake_off", "score", "seen"}));
  for (int run = 0; run < 2; ++run) {
    SCOPED_TRACE(run);
    log.names.clear();
    RoutineRig rig;  // the same runner run again, on a robot back at the start
    runner.start(rig.chassis);
    rig.run(runner);
    ASSERT_TRUE(runner.done());
    // "lift" has no command: it is an event only.
    EXPECT_EQ(log.names, (std::vector<std::string>{"intake_on", "intake_off", "seen", "score"}));
    for (const char* name : {"intake_on", "intake_off", "lift", "score", "seen"}) {
      EXPECT_EQ(runner.record().fired_count(name), 1u) << name;
    }
    const tread::EventRecord& on = event(runner, "intake_on");
    EXPECT_DOUBLE_EQ(event(runner, "intake_off").time, on.time);  // the same tick
    EXPECT_DOUBLE_EQ(event(runner, "seen").time, on.time);        // the wait released in that tick
    EXPECT_GE(on.travel, 0.4);
    EXPECT_LT(on.travel - 0.4, 1.4 * rig.dt);  // within one tick's travel of the marker
    EXPECT_NEAR(event(runner, "lift").time - runner.record().steps[0].started, 0.5, rig.dt);
    // The end marker fires when the travel reaches the path's length, or at the latest when the
    // follow ends short of it.
    const tread::EventRecord& score = event(runner, "score");
    EXPECT_LE(score.time, runner.record().steps[0].finished);
    if (score.time < runner.record().steps[0].finished) {
      EXPECT_GE(score.travel, path.length());
    }
    EXPECT_EQ(runner.record().steps[0].exit, MotionExit::settled);
  }
}

// ---- parallel groups -------------------------------------------------------------------------

Routine drive_branch(double distance) { return Routine().drive_distance(distance); }
Routine timed_branch(double time, const char* name) { return Routine().wait(time).command(name); }

TEST(RoutineParallel, AllEndsWhenEveryBranchHasEnded) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine()
                           .parallel({drive_branch(0.5), timed_branch(0.2, "short"), timed_branch(3.0, "long")})
                           .command("after"),
                       log.commands({"short", "long", "after"}));
  rig.run(runner);
  const auto& steps = runner.record().steps;  // 0 parallel, 1 drive, 2-3 short, 4-5 long, 6 after
  EXPECT_EQ(steps[1].exit, MotionExit::settled);
  EXPECT_LT(steps[1].finished, 3.0);  // the drive took less than the long wait
  EXPECT_DOUBLE_EQ(steps[0].finished, event(runner, "long").time);
  EXPECT_DOUBLE_EQ(event(runner, "after").time, steps[0].finished);
  EXPECT_EQ(log.names, (std::vector<std::string>{"short", "long", "after"}));
}

TEST(RoutineParallel, AllWaitsForTheMotionOfTheMotionBranch) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine().parallel({drive_branch(0.8), timed_branch(0.1, "short")}).command("after"),
                       log.commands({"short", "after"}));
  rig.run(runner);
  EXPECT_EQ(runner.record().steps[1].exit, MotionExit::settled);
  EXPECT_DOUBLE_EQ(event(runner, "after").time, runner.record().steps[1].finished);
}

TEST(RoutineParallel, AnyEndsWithTheFirstBranchToEndAndCancelsTheOthersMotion) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(Routine()
                           .parallel({timed_branch(0.3, "race"), drive_branch(1.5), timed_branch(0.6, "late")},
                                     ParallelUntil::any)
                           .command("after"),
                       log.commands({"race", "late", "after"}));
  rig.run(runner);
  const auto& steps = runner.record().steps;  // 0 parallel, 1-2 race, 3 drive, 4-5 late, 6 after
  EXPECT_NEAR(steps[0].finished - steps[0].started, 0.3, 1e-9);
  EXPECT_EQ(steps[3].exit, MotionExit::cancelled);
  EXPECT_DOUBLE_EQ(steps[3].finished, steps[0].finished);
  EXPECT_TRUE(std::isnan(steps[5].started));  // the cut branch's command never ran
  EXPECT_EQ(log.names, (std::vector<std::string>{"race", "after"}));
  EXPECT_LT(rig.ticks.back().truth.pose.x, 0.5);  // cut well short of 1.5 m
  rig.tick();  // the next tick: 0 V
  EXPECT_EQ(rig.ticks.back().record.left_voltage, 0.0);
}

TEST(RoutineParallel, FirstEndsWithTheFirstBranchWhicheverEndsFirst) {
  {  // the deadline is the drive: the long wait is cut when it ends
    RoutineRig rig;
    Log log;
    RoutineRunner runner(Routine().parallel({drive_branch(0.5), timed_branch(5.0, "long")}, ParallelUntil::first),
                         log.commands({"long"}));
    rig.run(runner);
    EXPECT_EQ(runner.record().steps[1].exit, MotionExit::settled);
    EXPECT_DOUBLE_EQ(runner.record().steps[0].finished, runner.record().steps[1].finished);
    EXPECT_TRUE(log.names.empty());
    EXPECT_LT(runner.record().finished, 5.0);
  }
  {  // the deadline is a wait: the drive behind it is cut, though a short branch ended sooner
    RoutineRig rig;
    Log log;
    RoutineRunner runner(
        Routine().parallel({timed_branch(0.4, "deadline"), drive_branch(1.5), timed_branch(0.1, "quick")},
                           ParallelUntil::first),
        log.commands({"deadline", "quick"}));
    rig.run(runner);
    EXPECT_NEAR(runner.record().finished - runner.record().started, 0.4, 1e-9);
    EXPECT_EQ(runner.record().steps[3].exit, MotionExit::cancelled);
    EXPECT_EQ(log.names, (std::vector<std::string>{"quick", "deadline"}));
  }
}

// ---- cancel ----------------------------------------------------------------------------------

TEST(RoutineRunner, CancelAllStopsTheMotionAndSkipsTheRest) {
  RoutineRig rig;
  Log log;
  RoutineRunner runner(
      Routine().drive_distance(2.0).wait_until({.distance = 0.5}).cancel_all().command("never").turn_to_heading(1.0),
      log.commands({"never"}));
  rig.run(runner);
  ASSERT_TRUE(runner.done());
  EXPECT_TRUE(runner.record().cancelled);
  const auto& steps = runner.record().steps;
  EXPECT_EQ(steps[0].exit, MotionExit::cancelled);
  EXPECT_DOUBLE_EQ(steps[0].finished, steps[2].finished);
  EXPECT_TRUE(std::isnan(steps[3].started));
  EXPECT_TRUE(std::isnan(steps[4].started));
  EXPECT_TRUE(log.names.empty());
  EXPECT_EQ(rig.chassis.motion_count(), 1u);
  EXPECT_FALSE(rig.chassis.is_in_motion());
  rig.tick();  // after the routine: the wheels get 0 V
  EXPECT_EQ(rig.ticks.back().record.left_voltage, 0.0);
  EXPECT_EQ(rig.ticks.back().record.right_voltage, 0.0);
}

TEST(RoutineRunner, CancelAllFromOutsideEndsTheRoutine) {
  RoutineRig rig;
  RoutineRunner runner(Routine().drive_distance(2.0).turn_to_heading(1.0));
  for (int i = 0; i < 30; ++i) rig.tick_with(runner);
  runner.cancel_all(rig.chassis);
  EXPECT_TRUE(runner.done());
  EXPECT_TRUE(runner.record().cancelled);
  EXPECT_EQ(runner.record().steps[0].exit, MotionExit::cancelled);
  EXPECT_TRUE(std::isnan(runner.record().steps[1].started));
  EXPECT_FALSE(rig.chassis.is_in_motion());
}

// ---- chaining and allocation -----------------------------------------------------------------

TEST(RoutineRunner, ChainingThroughTheRunnerKeepsMinSpeedAtTheHandOff) {
  RoutineRig rig;
  const double min_speed = 0.6;
  RoutineRunner runner(
      Routine().drive_distance(0.8, {.min_speed = min_speed, .early_exit_range = 0.03}).drive_distance(0.8));
  rig.run(runner);
  const auto& steps = runner.record().steps;
  ASSERT_EQ(steps[0].exit, MotionExit::chained);
  EXPECT_EQ(steps[1].exit, MotionExit::settled);
  EXPECT_DOUBLE_EQ(steps[1].started, steps[0].finished);  // started before the next tick
  double slowest = std::numeric_limits<double>::infinity();
  const double handoff = steps[0].finished;
  for (const auto& tick : rig.ticks) {
    if (std::abs(tick.record.time - handoff) <= 0.1 + 1e-9) slowest = std::min(slowest, tick.truth.velocity);
  }
  EXPECT_GE(slowest, min_speed);
  EXPECT_NEAR(rig.ticks.back().truth.pose.x, 1.6, 0.05);
}

TEST(RoutineRunner, TicksThatStartNoMotionAllocateNothing) {
  RoutineRig rig;
  int count = 0;
  tread::NamedCommands commands;
  commands.register_command("count", [&count] { ++count; });
  const tread::Path path = tread::Path::quintic({{0, 0, 0}, {1.2, 0.3, 0.0}});
  RoutineRunner runner(Routine()
                           .follow(path, plan_for(path), {}, {{"count", tread::MarkerAnchor::distance, 0.3}})
                           .parallel({Routine().wait_until({.distance = 0.5}).command("count").wait(0.2).command("count")}),
                       commands);
  runner.start(rig.chassis);
  rig.ticks.reserve(rig.ticks.size() + 2000);
  tread::testing::AllocationCounter counter;
  rig.run(runner);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(runner.done());
  EXPECT_EQ(count, 3);
}

TEST(RoutineRunner, APrebuiltMotionRunsOnceAndASecondRunFaultsByName) {
  RoutineRig rig;
  RoutineRunner runner(Routine().motion(std::make_unique<tread::DriveDistance>(0.2), "drive_distance"));
  rig.run(runner);
  EXPECT_EQ(runner.record().steps[0].exit, MotionExit::settled);
  runner.start(rig.chassis);
  EXPECT_TRUE(runner.done());
  EXPECT_EQ(runner.record().steps[0].exit, MotionExit::fault);
  EXPECT_EQ(runner.record().fault.rfind("step 0 (drive_distance): no motion to start", 0), 0u);
  // By value it is copied for each run.
  RoutineRunner again(Routine().motion(tread::drive_distance(0.2)));
  rig.run(again);
  again.start(rig.chassis);
  rig.run(again);
  EXPECT_EQ(again.record().steps[0].exit, MotionExit::settled);
  EXPECT_EQ(again.record().steps[0].name, "motion");
}

TEST(RoutineRunner, AMotionFactoryPlansFromWhereTheRobotIsWhenItsStepStarts) {
  RoutineRig rig;
  tread::Pose2 seen{kNaN, kNaN, kNaN};
  Routine routine;
  routine.drive_distance(0.4).motion_factory(
      [&seen](const tread::Chassis& chassis) -> std::unique_ptr<tread::Motion> {
        seen = chassis.pose();
        const tread::Path path = tread::Path::quintic({chassis.pose(), {1.0, 0.3, 0.0}});
        return std::make_unique<tread::FollowMotion>(tread::follow(path, plan_for(path), chassis.pursuit_config()));
      },
      "follow");
  RoutineRunner runner(routine);
  rig.run(runner);
  EXPECT_NEAR(seen.x, 0.4, 0.01);
  EXPECT_EQ(runner.record().steps[1].exit, MotionExit::settled);
  EXPECT_LT(std::hypot(rig.ticks.back().truth.pose.x - 1.0, rig.ticks.back().truth.pose.y - 0.3), 0.03);
}

TEST(RoutineRunner, AFactoryThatThrowsEndsTheRunWithItsMessage) {
  RoutineRig rig;
  RoutineRunner runner(Routine().motion_factory(
      [](const tread::Chassis&) -> std::unique_ptr<tread::Motion> { throw tread::InvalidArgument("no path here"); },
      "follow"));
  rig.tick_with(runner);
  EXPECT_TRUE(runner.done());
  EXPECT_EQ(runner.record().fault, "step 0 (follow): no path here");
}

}  // namespace
