"""tread.PurePursuit and its configs from Python: construction, keyword configs, ticks, the end
of the path, reverse driving, bad input, and the per-tick cost measured in visited segments."""

import math

import numpy as np
import pytest

import tread


def s_curve():
    return tread.Path.quintic([(0.0, 0.0, 0.0), (3.0, 2.0, 0.0)])


def limits(**overrides):
    args = dict(max_velocity=2.0, max_acceleration=2.0, max_centripetal_acceleration=2.0,
                track_width=0.5, max_wheel_speed=2.0)
    args.update(overrides)
    return tread.Constraints(**args)


def straight(n, spacing=0.005, reversed=False):
    s = np.arange(n) * spacing
    zeros = np.zeros(n)
    return tread.Path.from_samples(s, s, zeros, zeros, zeros, reversed=reversed)


def drive(pose, out, dt):
    """An exact unicycle: the robot moves along the commanded arc."""
    return pose.exp(tread.Twist2(out.v * dt, 0.0, out.omega * dt))


def run(pursuit, pose, dt=0.01, max_ticks=3000):
    ticks = []
    for _ in range(max_ticks):
        out = pursuit.update(pose, dt)
        ticks.append(out)
        if out.done:
            break
        pose = drive(pose, out, dt)
    return ticks, pose


def test_lookahead_distance_is_fixed_or_adaptive_and_clamped():
    fixed = tread.LookaheadConfig(distance=0.5)
    assert tread.lookahead_distance(fixed, 3.0, 0.2) == 0.5
    adaptive = tread.LookaheadConfig(distance=0.15, speed_gain=0.15, error_gain=1.0,
                                     min_distance=0.1, max_distance=1.0)
    assert tread.lookahead_distance(adaptive, 2.0, 0.05) == pytest.approx(0.5)
    assert tread.lookahead_distance(adaptive, 10.0, 0.0) == 1.0
    with pytest.raises(ValueError, match=r"^lookahead.max_distance must be <= 1e\+06 and >= min_distance \(0.5\), got 0.4$"):
        tread.LookaheadConfig(min_distance=0.5, max_distance=0.4).validate()


def test_arc_curvature_of_a_point_on_a_circle_is_its_curvature():
    r, phi = 2.0, 0.6
    assert tread.arc_curvature(tread.Pose2(0, 0, 0), r * math.sin(phi), r - r * math.cos(phi)) == pytest.approx(0.5)


def test_config_takes_keywords_enum_names_and_validates():
    c = tread.PurePursuitConfig(track_width=0.6, max_wheel_speed=3.0, timing="spatial", steering="pure",
                                lookahead=tread.LookaheadConfig(distance=0.4), settle_heading=True)
    assert c.timing == tread.PursuitTiming.spatial
    assert c.steering == tread.SteeringLaw.pure
    assert c.lookahead.distance == 0.4 and c.settle_heading
    c.timing = tread.PursuitTiming.temporal
    c.lookahead.speed_gain = 0.2  # nested fields edit in place
    assert c.lookahead.speed_gain == 0.2
    from_dict = tread.PurePursuitConfig(track_width=0.6, lookahead=dict(distance=0.3, speed_gain=0.1))
    assert from_dict.lookahead.distance == 0.3 and from_dict.lookahead.max_distance == 1.0
    with pytest.raises(ValueError, match=r"^lookahead has no field 'gain'$"):
        tread.PurePursuitConfig(lookahead=dict(gain=1.0))
    with pytest.raises(ValueError, match=r"^timing must be one of 'spatial', 'temporal', got 'soon'$"):
        tread.PurePursuitConfig(timing="soon")
    with pytest.raises(TypeError, match="unexpected keyword argument 'lookahed'"):
        tread.PurePursuitConfig(lookahed=0.3)
    with pytest.raises(ValueError, match=r"^track_width must be finite and in \[0.01, 10\], got 0$"):
        tread.PurePursuitConfig().validate()
    with pytest.raises(ValueError, match=r"^max_wheel_speed must be in \[1e-06, 1e\+06\] or inf \(no limit\), got -1$"):
        tread.PurePursuitConfig(track_width=0.5, max_wheel_speed=-1.0).validate()
    with pytest.raises(ValueError, match=r"^lookahead.distance must be finite and in \[1e-06, 1e\+06\], got nan$"):
        tread.PurePursuit(s_curve(), limits(), tread.PurePursuitConfig(
            track_width=0.5, lookahead=tread.LookaheadConfig(distance=math.nan)))


def test_follows_a_trajectory_on_an_exact_robot_and_reports_why_it_stopped():
    path = s_curve()
    plan = tread.Trajectory.generate(path, limits())
    pursuit = tread.PurePursuit(path, plan, tread.PurePursuitConfig(track_width=0.5))
    ticks, pose = run(pursuit, plan.start_state.pose)
    assert pursuit.done and ticks[-1].done
    assert pursuit.exit_reason == tread.ExitReason.error_within_tolerance
    assert pursuit.state == tread.PursuitState.done
    assert max(abs(t.cross_track_error) for t in ticks) < 1e-3
    assert math.hypot(pose.x - pursuit.goal.x, pose.y - pursuit.goal.y) < 0.006
    assert abs(ticks[-1].time - plan.duration) < 0.15
    states = [t.state for t in ticks]
    assert tread.PursuitState.settling in states
    out = ticks[len(ticks) // 2]
    assert out.left_velocity == pytest.approx(out.v - out.omega * 0.25)
    assert out.right_velocity == pytest.approx(out.v + out.omega * 0.25)
    assert isinstance(out.closest, tread.PathSample)
    assert out.lookahead_source in (tread.LookaheadSource.intersection, tread.LookaheadSource.extension)


def test_constructs_from_constraints_or_from_the_trajectory_alone():
    path = s_curve()
    plan = tread.Trajectory.generate(path, limits())
    config = tread.PurePursuitConfig(track_width=0.5)
    for pursuit in (tread.PurePursuit(path, limits(), config), tread.PurePursuit(plan, config)):
        assert pursuit.update((0.0, 0.0, 0.0), 0.01).v >= 0.0  # a tuple pose works too
        pursuit.reset()
        run(pursuit, tread.Pose2(0.0, 0.0, 0.0))
        assert pursuit.exit_reason == tread.ExitReason.error_within_tolerance
    rebuilt = tread.path_from_trajectory(plan)
    assert rebuilt.length == pytest.approx(path.length, abs=1e-9)
    mid = path.sample(path.length / 2)
    assert rebuilt.sample(path.length / 2).x == pytest.approx(mid.x, abs=1e-4)


def test_drives_a_reversed_path_backwards():
    path = tread.Path.quintic([(0, 0, 0), (2, 1, 0)], reversed=True)
    plan = tread.Trajectory.generate(path, limits())
    pursuit = tread.PurePursuit(path, plan, tread.PurePursuitConfig(track_width=0.5))
    ticks, pose = run(pursuit, plan.start_state.pose)
    assert pursuit.exit_reason == tread.ExitReason.error_within_tolerance
    assert all(t.v <= 1e-12 for t in ticks if t.state == tread.PursuitState.following)
    assert math.hypot(pose.x - 2.0, pose.y - 1.0) < 0.006


def test_bad_input_is_rejected_not_raised_and_never_gives_nan():
    path = s_curve()
    plan = tread.Trajectory.generate(path, limits())
    pursuit = tread.PurePursuit(path, plan, tread.PurePursuitConfig(track_width=0.5, max_rejected_ticks=3))
    good = pursuit.update((0.0, 0.0, 0.0), 0.01)
    for dt in (0.0, -1.0, math.nan):
        out = pursuit.update((0.0, 0.0, 0.0), dt)
        assert out.input_rejected and out.v == good.v
    assert pursuit.update((math.inf, 0.0, 0.0), 0.01).state == tread.PursuitState.fault
    assert pursuit.fault == tread.PursuitFault.invalid_input
    assert pursuit.output.v == 0.0 and math.isfinite(pursuit.output.omega)
    with pytest.raises(TypeError, match=r"^pose must be a tread.Pose2 or \(x, y, heading\), got 'here' \(str\)$"):
        pursuit.update("here", 0.01)


def test_pushed_beyond_max_deviation_stops_with_a_fault():
    path = s_curve()
    plan = tread.Trajectory.generate(path, limits())
    pursuit = tread.PurePursuit(path, plan, tread.PurePursuitConfig(track_width=0.5, max_deviation=0.5))
    pursuit.update((0.0, 0.0, 0.0), 0.01)
    out = pursuit.update((0.05, -0.9, 0.0), 0.01)
    assert out.state == tread.PursuitState.fault and out.fault == tread.PursuitFault.off_path
    assert out.done and out.exit_reason == tread.ExitReason.fault and out.v == 0.0


@pytest.mark.parametrize("timing", ["temporal", "spatial"])
def test_both_timings_arrive(timing):
    path = s_curve()
    plan = tread.Trajectory.generate(path, limits())
    pursuit = tread.PurePursuit(path, plan, tread.PurePursuitConfig(track_width=0.5, timing=timing))
    _, pose = run(pursuit, plan.start_state.pose)
    assert pursuit.exit_reason == tread.ExitReason.error_within_tolerance
    assert math.hypot(pose.x - 3.0, pose.y - 2.0) < 0.006


def test_closest_point_search_visits_the_same_segments_on_paths_of_100_to_100000_points():
    worst = {}
    for n in (100, 1_000, 10_000, 100_000):
        path = straight(n)
        plan = tread.Trajectory.generate(path, limits())
        pursuit = tread.PurePursuit(path, plan, tread.PurePursuitConfig(track_width=0.5))
        pose = tread.Pose2(0.0, 0.01, 0.0)
        counts = []
        for _ in range(40):
            out = pursuit.update(pose, 0.01)
            assert not out.recovery_search
            counts.append(out.visited_segments)
            pose = drive(pose, out, 0.01)
        worst[n] = max(counts)
    assert worst[100] <= 99  # the whole path is inside the 0.5 m window
    for n in (1_000, 10_000, 100_000):
        assert 100 <= worst[n] <= 101, worst  # 0.5 m of 5 mm segments, whatever the length
