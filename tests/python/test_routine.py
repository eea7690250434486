"""Routines from Python: the builder's keyword options and errors, the RoutineRunner with a dict or
tread.NamedCommands, and tread.run_routine on the simulated V5 drive (pytest mirror of
tests/cpp/routine/routine_test.cpp)."""

import math

import pytest

import tread

DT = 0.01


def make_rig(seed=1):
    robot = tread.DrivetrainParams.vex_v5("blue")
    sim = tread.DrivetrainSim(robot, tread.SensorParams(encoder_ticks_per_revolution=300, imu_heading_noise=0.002,
                                                        imu_rate_noise=0.01, imu_drift_rate=0.0005, latency=0.01,
                                                        seed=seed))
    config = tread.ChassisConfig(
        drive=tread.FollowerConfig(track_width=robot.track_width, feedforward=tread.model_feedforward(robot),
                                   wheel_pid=tread.PidGains(kp=2.0)),
        max_wheel_speed=1.4, max_wheel_acceleration=5.0, max_wheel_jerk=60.0, sensor_latency=0.01)
    sensors = sim.step(0.0, 0.0, 0.0).sensors
    chassis = tread.Chassis(config, left_distance=sensors.left_distance, right_distance=sensors.right_distance,
                            heading=sensors.heading)
    return chassis, sim


def plan_for(path):
    return tread.Trajectory.generate(path, tread.Constraints(max_velocity=1.2, max_acceleration=2.5,
                                                             max_centripetal_acceleration=2.0, track_width=0.30,
                                                             max_wheel_speed=1.4))


def logger():
    log = []
    return log, lambda name: (lambda: log.append(name))


def event(record, name):
    return next(e for e in record.events if record.event_name(e) == name)


def test_builder_chains_and_names_steps_as_the_contract_does():
    routine = tread.Routine()
    same = routine.drive_distance(0.5, min_speed=0.4, early_exit_range=0.02).wait_until(distance=0.2)
    assert same is routine
    routine.command("a").wait(0.1).wait_until_done().turn_to_heading(1.0, direction="clockwise")
    routine.turn_to_point((1.0, 1.0), forwards=False).swing_to_heading(0.0, "left").cancel_all()
    routine.parallel([tread.Routine().wait(0.1), tread.Routine().drive_distance(0.1)], until="first")
    assert routine.step_names == ["drive_distance", "wait_until", "command", "wait", "wait_until_done",
                                  "turn_to_heading", "turn_to_point", "swing_to_heading", "cancel_all", "parallel"]
    assert len(routine) == 10 and routine.step_count == 12 and routine.holds_motions


def test_builder_rejects_bad_input_by_name():
    r = tread.Routine()
    with pytest.raises(ValueError, match=r"^wait_until needs exactly one of distance, time, fraction, event; got 2$"):
        r.wait_until(distance=0.3, time=1.0)
    with pytest.raises(ValueError, match=r"^wait_until needs exactly one .* got 0$"):
        r.wait_until()
    with pytest.raises(ValueError, match=r"^wait_until.distance must be finite and >= 0, got -1$"):
        r.wait_until(distance=-1.0)
    with pytest.raises(ValueError, match=r"^wait.time must be finite and >= 0, got nan$"):
        r.wait(math.nan)
    with pytest.raises(ValueError, match=r"^command.name must not be empty$"):
        r.command("")
    with pytest.raises(ValueError, match=r"^turn_to_heading.settle_time must be finite"):
        r.turn_to_heading(0.0, settle_time=-1.0)
    with pytest.raises(ValueError, match=r"^direction must be one of"):
        r.turn_to_heading(0.0, direction="sideways")
    with pytest.raises(ValueError, match=r"^until must be one of 'all', 'any', 'first', got 'race'$"):
        r.parallel([tread.Routine()], until="race")
    with pytest.raises(ValueError, match=r"^parallel.branches\[0\] and parallel.branches\[1\] both hold motion steps; "
                                         r"at most one branch may$"):
        r.parallel([tread.Routine().drive_distance(0.2), tread.Routine().turn_to_heading(1.0)])
    with pytest.raises(ValueError, match=r"^parallel.branches must not be empty$"):
        r.parallel([])
    with pytest.raises(TypeError, match="branches"):
        r.parallel([1, 2])
    with pytest.raises(TypeError):
        r.wait_until(distance="far")
    assert len(r) == 0


def test_runner_refuses_a_missing_command_when_built():
    with pytest.raises(ValueError, match=r"^step 0: command 'intake' is not registered; registered: \['lift'\]$"):
        tread.RoutineRunner(tread.Routine().command("intake"), {"lift": lambda: None})
    commands = tread.NamedCommands()
    commands.register("lift", lambda: None)
    with pytest.raises(ValueError, match=r"wait_until.event 'score' is fired by no marker or command"):
        tread.RoutineRunner(tread.Routine().command("lift").wait_until(event="score"), commands)
    with pytest.raises(TypeError, match="commands"):
        tread.RoutineRunner(tread.Routine(), ["lift"])
    with pytest.raises(TypeError, match="callable"):
        tread.RoutineRunner(tread.Routine(), {"lift": 3})


def test_run_routine_sequences_motions_and_waits_at_the_right_place():
    chassis, sim = make_rig()
    log, command = logger()
    routine = (tread.Routine()
               .drive_distance(1.0)
               .wait_until(distance=0.3).command("at_0.3")
               .wait_until_done()
               .turn_to_heading(math.radians(90))
               .wait_until(fraction=0.5).command("half_turn"))
    record = tread.run_routine(chassis, routine, sim, commands={"at_0.3": command("at_0.3"),
                                                                "half_turn": command("half_turn")})
    assert math.isfinite(record.finished) and not record.cancelled and record.fault == ""
    assert log == ["at_0.3", "half_turn"]
    drive, turn = record.steps[0], record.steps[4]
    assert drive.exit == tread.MotionExit.settled and turn.exit == tread.MotionExit.settled
    assert turn.started == drive.finished
    at = event(record, "at_0.3")
    assert 0.3 <= at.travel < 0.3 + 1.4 * DT  # within one tick's travel of 0.3 m
    assert at.motion == drive.motion
    assert abs(sim.pose.heading - math.radians(90)) < math.radians(0.5)
    assert abs(sim.pose.x - 1.0) < 0.02


def test_move_to_steps_plan_when_they_start():
    chassis, sim = make_rig()
    routine = (tread.Routine().move_to_point(0.8, 0.3).move_to_pose(0.2, 0.6, math.pi)
               .move_to_pose(0.6, 0.9, 0.0, lead=0.6))
    record = tread.run_routine(chassis, routine, sim)
    assert [s.name for s in record.steps] == ["move_to_point", "move_to_pose", "move_to_pose"]
    assert [s.exit for s in record.steps[:2]] == [tread.MotionExit.settled] * 2
    assert record.steps[2].exit in (tread.MotionExit.settled, tread.MotionExit.stopped)  # the boomerang
    assert math.hypot(sim.pose.x - 0.6, sim.pose.y - 0.9) < 0.05
    with pytest.raises(ValueError, match=r"^move_to_pose.lead"):
        tread.Routine().move_to_pose(0.0, 0.0, 0.0, lead=2.0)


def test_parallel_groups_end_as_their_until_says():
    def run(until, branches):
        chassis, sim = make_rig()
        log, command = logger()
        record = tread.run_routine(chassis, tread.Routine().parallel(branches, until=until).command("after"), sim,
                                   commands={n: command(n) for n in ("short", "long", "after")})
        return record, log, sim

    def branches():
        return [tread.Routine().drive_distance(1.5), tread.Routine().wait(0.3).command("short"),
                tread.Routine().wait(2.5).command("long")]

    record, log, _ = run("all", branches())
    assert log == ["short", "long", "after"] and record.steps[1].exit == tread.MotionExit.settled
    assert record.steps[0].finished == pytest.approx(record.started + 2.5, abs=1e-9)

    record, log, sim = run("any", branches())
    assert log == ["short", "after"] and record.steps[1].exit == tread.MotionExit.cancelled
    assert record.steps[0].finished == pytest.approx(record.started + 0.3, abs=1e-9)
    assert sim.pose.x < 0.5

    record, log, _ = run("first", branches())  # the drive is the deadline: "long" is cut
    assert log == ["short", "after"] and record.steps[1].exit == tread.MotionExit.settled
    assert record.steps[0].finished == record.steps[1].finished


def test_cancel_all_stops_the_motion_and_the_rest():
    chassis, sim = make_rig()
    log, command = logger()
    routine = tread.Routine().drive_distance(2.0).wait_until(distance=0.5).cancel_all().command("never")
    record = tread.run_routine(chassis, routine, sim, commands={"never": command("never")})
    assert record.cancelled and log == [] and record.steps[0].exit == tread.MotionExit.cancelled
    assert math.isnan(record.steps[3].started)
    assert not chassis.is_in_motion


def test_follow_markers_fire_once_each_and_wake_an_event_wait():
    chassis, sim = make_rig()
    log, command = logger()
    path = tread.Path.quintic([(0, 0, 0), (1.2, 0.3, 0.0)])
    markers = [tread.EventMarker("intake_on", tread.MarkerAnchor.distance, 0.4),
               tread.EventMarker("intake_off", tread.MarkerAnchor.distance, 0.401),
               tread.EventMarker("score", tread.MarkerAnchor.distance_before_end, 0.0)]
    routine = tread.Routine().follow(plan_for(path), path=path, markers=markers).wait_until(event="intake_on")
    routine.command("seen")
    commands = tread.NamedCommands()
    for name in ("intake_on", "intake_off", "score", "seen"):
        commands.register(name, command(name))
    runner = tread.RoutineRunner(routine, commands)
    record = tread.run_routine(chassis, runner, sim)
    assert runner.done and log == ["intake_on", "intake_off", "seen", "score"]
    for name in ("intake_on", "intake_off", "score", "seen"):
        assert record.fired_count(name) == 1
    assert event(record, "intake_off").time == event(record, "intake_on").time == event(record, "seen").time
    assert 0.4 <= event(record, "intake_on").travel < 0.4 + 1.4 * DT


def test_runner_ticks_like_the_chassis_and_keeps_min_speed_through_a_chain():
    chassis, sim = make_rig()
    routine = tread.Routine().drive_distance(0.8, min_speed=0.6, early_exit_range=0.03).drive_distance(0.8)
    runner = tread.RoutineRunner(routine)
    sensors = sim.step(0.0, 0.0, 0.0).sensors
    speeds = []
    while not runner.done and len(speeds) < 1000:
        tick = runner.tick_from_sensors(chassis, sensors, DT)
        step = sim.step(tick.left_voltage, tick.right_voltage, DT)
        sensors = step.sensors
        speeds.append((tick.time, step.state.velocity))
    first, second = runner.record.steps
    assert first.exit == tread.MotionExit.chained and second.exit == tread.MotionExit.settled
    assert second.started == first.finished
    assert min(v for t, v in speeds if abs(t - first.finished) <= 0.1 + 1e-9) >= 0.6
    assert chassis.progress.travel == pytest.approx(0.8, abs=0.01)
    assert chassis.progress.unit == tread.TravelUnit.meters


def test_a_command_that_raises_reaches_the_caller_and_is_not_run_again():
    chassis, sim = make_rig()
    calls = []

    def boom():
        calls.append(1)
        raise RuntimeError("intake jammed")

    runner = tread.RoutineRunner(tread.Routine().wait(0.05).command("boom").wait(0.05), {"boom": boom})
    with pytest.raises(RuntimeError, match="intake jammed"):
        tread.run_routine(chassis, runner, sim)
    tread.run_routine(chassis, runner, sim)  # goes on from where it was
    assert runner.done and calls == [1]


def test_run_routine_checks_its_arguments():
    chassis, sim = make_rig()
    with pytest.raises(ValueError, match=r"^dt must be"):
        tread.run_routine(chassis, tread.Routine(), sim, dt=0.0)
    with pytest.raises(ValueError, match=r"^timeout must be finite and > 0"):
        tread.run_routine(chassis, tread.Routine(), sim, timeout=-1.0)
    with pytest.raises(TypeError, match="routine"):
        tread.run_routine(chassis, [], sim)
    record = tread.run_routine(chassis, tread.Routine().drive_distance(3.0), sim, timeout=0.5)
    assert math.isnan(record.finished)  # the timeout came first
