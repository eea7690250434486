"""tread's LTV unicycle and Ramsete controllers (C++, to WPILib's equations) against WPILib's own
(robotpy-wpimath) for the same inputs, and the one C++ wheel loop (run_tracking_loop) that runs
every tracker, C++ or a Python callable, the same way.

Which controller tracks tighter is not asserted here: it is measured with equal information
(the same lead for every controller, or none) by bench/bench_pursuit.py and bench/bench_tracking.py.
"""

import math
import random
import warnings

import numpy as np
import pytest

import tread

wpimath = pytest.importorskip("wpimath")
from wpimath.controller import LTVUnicycleController, RamseteController  # noqa: E402
from wpimath.geometry import Pose2d, Rotation2d  # noqa: E402


def pose2d(p):
    return Pose2d(p[0], p[1], Rotation2d(p[2]))


def random_inputs(rng, n, max_speed):
    for _ in range(n):
        pose = (rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-math.pi, math.pi))
        ref = (pose[0] + rng.gauss(0, 0.3), pose[1] + rng.gauss(0, 0.3), rng.uniform(-math.pi, math.pi))
        yield pose, ref, rng.uniform(-1.2 * max_speed, 1.2 * max_speed), rng.uniform(-4, 4)


@pytest.mark.parametrize("dt,max_velocity", [(0.005, 9.0), (0.01, 4.0), (0.02, 9.0), (0.02, 14.9)])
def test_ltv_unicycle_matches_wpilib_within_1e_9(dt, max_velocity):
    ours = tread.LtvUnicycle(tread.LtvUnicycleConfig(dt=dt, max_velocity=max_velocity))
    theirs = LTVUnicycleController(dt, max_velocity)
    rng = random.Random(9)
    cases = list(random_inputs(rng, 1500, max_velocity))
    # Exactly on table entries, at rest, and beyond both ends of the table.
    speeds = list(ours.table_speeds[::97]) + [0.0, 1e-5, -1e-5, max_velocity, -max_velocity, 20.0, -20.0]
    cases += [((0.1, -0.2, 0.3), (0.15, 0.0, 0.1), v, 0.4) for v in speeds]
    for pose, ref, v, w in cases:
        a = ours.calculate(pose, ref, v, w)
        b = theirs.calculate(pose2d(pose), pose2d(ref), v, w)
        assert a.v == pytest.approx(b.vx, abs=1e-9), (pose, ref, v, w)
        assert a.omega == pytest.approx(b.omega, abs=1e-9), (pose, ref, v, w)


def test_ltv_unicycle_has_wpilibs_defaults_and_rejects_bad_settings():
    config = tread.LtvUnicycleConfig()
    assert (config.max_error_x, config.max_error_y, config.max_error_heading) == (0.0625, 0.125, 2.0)
    assert (config.max_velocity_effort, config.max_angular_effort, config.max_velocity) == (1.0, 2.0, 9.0)
    with pytest.raises(ValueError, match="max_velocity must be finite and in \\(0, 15\\), got 15"):
        tread.LtvUnicycle(tread.LtvUnicycleConfig(max_velocity=15.0))
    with pytest.raises(ValueError, match="dt must be finite and > 0, got nan"):
        tread.LtvUnicycle(tread.LtvUnicycleConfig(dt=math.nan))
    with pytest.raises(ValueError, match="max_error_y must be finite and > 0, got 0"):
        tread.LtvUnicycle(tread.LtvUnicycleConfig(max_error_y=0.0))


@pytest.mark.parametrize("b,zeta", [(2.0, 0.7), (0.5, 0.2), (8.0, 0.95)])
def test_ramsete_matches_wpilib_within_1e_9(b, zeta):
    ours = tread.Ramsete(tread.RamseteConfig(b=b, zeta=zeta))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        theirs = RamseteController(b, zeta)
    rng = random.Random(3)
    cases = list(random_inputs(rng, 1500, 4.0))
    # Heading errors in sinc's series branch (|e| < 1e-9) and just outside it.
    cases += [((1.0, 2.0, 0.5), (1.1, 2.05, 0.5 + e), 1.5, 0.2) for e in (0.0, 1e-12, -5e-10, 2e-9, 1e-6)]
    for pose, ref, v, w in cases:
        a = ours.calculate(pose, ref, v, w)
        r = theirs.calculate(pose2d(pose), pose2d(ref), v, w)
        assert a.v == pytest.approx(r.vx, abs=1e-9)
        assert a.omega == pytest.approx(r.omega, abs=1e-9)


def test_ramsete_rejects_bad_settings():
    with pytest.raises(ValueError, match="zeta must be finite and in \\(0, 1\\), got 1"):
        tread.Ramsete(tread.RamseteConfig(zeta=1.0))
    with pytest.raises(ValueError, match="b must be finite and > 0, got -1"):
        tread.Ramsete(tread.RamseteConfig(b=-1.0))


@pytest.fixture(scope="module")
def plan():
    path = tread.Path.quintic([(0, 0, 0), (2.5, 1.0, 0.6), (4.0, 3.0, 1.2)])
    limits = tread.Constraints(max_velocity=2.5, max_acceleration=2.0, max_centripetal_acceleration=2.0,
                               track_width=0.6, max_wheel_speed=2.8)
    return path, tread.Trajectory.generate(path, limits)


def sim_and_config(trajectory, offset=(0.05, -0.04, 0.03)):
    robot = tread.DrivetrainParams.frc_kitbot(track_width=0.6)
    start = trajectory.start_state.pose
    sim = tread.DrivetrainSim(robot, tread.SensorParams(), tread.Pose2(start.x + offset[0], start.y + offset[1],
                                                                       start.heading + offset[2]))
    config = tread.FollowerConfig(track_width=0.6, feedforward=tread.model_feedforward(robot),
                                  wheel_pid=tread.PidGains(kp=2.0), pursuit=dict(max_wheel_speed=2.8))
    return sim, config


def test_every_tick_of_the_loop_commands_what_wpilibs_ltv_commands_for_that_pose(plan):
    path, trajectory = plan
    dt, lead = 0.01, 0.05
    sim, config = sim_and_config(trajectory)
    law = tread.LtvUnicycle(tread.LtvUnicycleConfig(dt=dt))
    tracker = tread.ReferenceTracker(path, trajectory, law, time_lead=lead)
    out = tread.run_tracking_loop(tracker, path, sim, config, dt=dt, max_time=trajectory.duration + 2.0)
    theirs = LTVUnicycleController(dt)
    running = np.flatnonzero(~out["done"])
    assert len(running) > 100
    for i in running:
        t = out["time"][i]
        ref, ff = trajectory.sample(t), trajectory.sample(t + lead)
        s = theirs.calculate(Pose2d(out["x"][i], out["y"][i], Rotation2d(out["heading"][i])),
                             pose2d((ref.x, ref.y, ref.heading)), ff.velocity, ff.angular_velocity)
        assert out["v"][i] == pytest.approx(s.vx, abs=1e-9)
        assert out["omega"][i] == pytest.approx(s.omega, abs=1e-9)
    # It follows: on the path at the end, and every voltage finite.
    assert abs(out["true_cross_track_error"][-1]) < 0.01
    assert np.all(np.isfinite(out["left_voltage"])) and np.all(np.abs(out["left_voltage"]) <= 12.0)


def test_a_python_callable_runs_in_the_identical_loop(plan):
    path, trajectory = plan
    dt = 0.01

    def make():
        return tread.ReferenceTracker(path, trajectory, tread.Ramsete(), time_lead=0.02)

    sim, config = sim_and_config(trajectory)
    direct = tread.run_tracking_loop(make(), path, sim, config, dt=dt, max_time=trajectory.duration + 2.0)
    inner = make()
    seen = []

    def controller(t, pose, reference):
        seen.append((t, reference.t))
        return inner.update(pose, t, dt=dt)

    sim, config = sim_and_config(trajectory)
    called = tread.run_tracking_loop(controller, path, sim, config, dt=dt, max_time=trajectory.duration + 2.0,
                                     trajectory=trajectory)
    assert set(direct) == set(called)
    for key in direct:
        np.testing.assert_array_equal(direct[key], called[key], err_msg=key)
    assert seen[0] == (0.0, 0.0) and seen[5][0] == pytest.approx(5 * dt)


def test_a_callable_may_return_v_and_omega_and_its_errors_propagate(plan):
    path, trajectory = plan
    sim, config = sim_and_config(trajectory, offset=(0, 0, 0))
    out = tread.run_tracking_loop(lambda t, pose, ref: (ref.velocity, ref.angular_velocity), path, sim, config,
                                  dt=0.01, max_time=trajectory.duration + 1.0, trajectory=trajectory)
    # Done at the trajectory's end; the acceleration feedforward is the command's change per tick.
    first_done = int(np.flatnonzero(out["done"])[0])
    assert out["time"][first_done] == pytest.approx(trajectory.duration, abs=0.011)
    np.testing.assert_allclose(out["acceleration"][1:first_done], np.diff(out["v"][:first_done]) / 0.01, atol=1e-9)

    def broken(t, pose, ref):
        if t > 0.1:
            raise RuntimeError("controller failed")
        return 0.0, 0.0

    sim, config = sim_and_config(trajectory)
    with pytest.raises(RuntimeError, match="controller failed"):
        tread.run_tracking_loop(broken, path, sim, config, dt=0.01, max_time=2.0, trajectory=trajectory)
    sim, config = sim_and_config(trajectory)
    with pytest.raises(TypeError, match="must be a ChassisCommand"):
        tread.run_tracking_loop(lambda t, pose, ref: (1.0,), path, sim, config, dt=0.01, max_time=2.0,
                                trajectory=trajectory)
    with pytest.raises(TypeError, match="tracker must be"):
        tread.run_tracking_loop(3, path, sim, config, dt=0.01, max_time=2.0)


def test_simulate_runs_peers_in_the_same_loop_as_trackers(plan):
    path, trajectory = plan
    robot = tread.Robot.frc_kitbot(track_width=0.6)
    tracker = tread.ReferenceTracker(path, trajectory, tread.LtvUnicycle(tread.LtvUnicycleConfig(dt=0.01)))
    ours = tread.simulate(trajectory, robot, tracker, dt=0.01, path=path)
    ltv = LTVUnicycleController(0.01)

    def wpilib(t, pose, ref):
        s = ltv.calculate(pose2d((pose.x, pose.y, pose.heading)), pose2d((ref.x, ref.y, ref.heading)),
                          ref.velocity, ref.angular_velocity)
        return s.vx, s.omega

    theirs = tread.simulate(trajectory, robot, wpilib, dt=0.01, path=path)
    # The same law, with and without the planned acceleration feedforward: both track to a few mm.
    for result in (ours, theirs):
        assert result.summary["rms_cross_track_error"] < 0.01
        assert result.summary["final_position_error"] < 0.05
        assert np.all(np.isfinite(result.telemetry["left_voltage"]))
