"""Alliance symmetry and compass headings from Python (tread/geometry/field.hpp, angle.hpp)."""

import math

import numpy as np
import pytest

import tread

FIELD = tread.FieldSize(16.54, 8.07)


def slalom():
    return tread.Path.quintic([(1.0, 1.0, 0.0), (3.0, 2.5, 0.8), (5.0, 1.0, -1.2), (7.0, 3.0, 0.0)])


def constraints():
    return tread.Constraints(max_velocity=3.0, max_acceleration=2.5, max_centripetal_acceleration=2.0,
                             track_width=0.6, max_wheel_speed=3.2)


def test_compass_named_angles_and_round_trip():
    assert tread.compass_deg_to_rad(0.0) == math.pi / 2
    assert tread.compass_deg_to_rad(90.0) == 0.0
    assert tread.compass_deg_to_rad(180.0) == -math.pi / 2
    assert tread.compass_deg_to_rad(270.0) == math.pi
    assert [tread.rad_to_compass_deg(h) for h in (math.pi / 2, 0.0, -math.pi / 2, math.pi)] == [0, 90, 180, 270]
    rng = np.random.default_rng(1)
    for compass in rng.uniform(0.0, 360.0, 500):
        back = tread.rad_to_compass_deg(tread.compass_deg_to_rad(compass))
        assert math.remainder(back - compass, 360.0) == pytest.approx(0.0, abs=1e-12)
        heading = tread.compass_deg_to_rad(compass)  # oracle: compass c points along (sin c, cos c)
        assert (math.cos(heading), math.sin(heading)) == pytest.approx(
            (math.sin(math.radians(compass)), math.cos(math.radians(compass))), abs=1e-12)


def test_compass_pose():
    start = tread.pose_from_compass(-60.0, -36.0, 90.0)
    assert (start.x, start.y, start.heading) == pytest.approx((-1.524, -0.9144, 0.0))
    assert tuple(tread.to_compass_pose(start)) == pytest.approx((-60.0, -36.0, 90.0))


def test_pose_mirror_and_flip():
    pose = tread.Pose2(1.0, 2.0, 0.3)
    assert tuple(pose.mirrored(FIELD)) == pytest.approx((15.54, 2.0, math.pi - 0.3))
    assert tuple(pose.flipped(FIELD)) == pytest.approx((15.54, 6.07, 0.3 - math.pi))


def test_path_mirror_equals_mirrored_points():
    path = slalom()
    mirrored, flipped = path.mirrored(FIELD), path.flipped(FIELD)
    assert mirrored.length == path.length
    for s in np.linspace(0.0, path.length, 301):
        o, m, f = path.sample_at_distance(s), mirrored.sample_at_distance(s), flipped.sample_at_distance(s)
        assert (m.x, m.y, m.curvature) == pytest.approx((FIELD.length - o.x, o.y, -o.curvature), abs=1e-12)
        assert math.remainder(m.heading - (math.pi - o.heading), 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
        assert (f.x, f.y, f.curvature) == pytest.approx(
            (FIELD.length - o.x, FIELD.width - o.y, o.curvature), abs=1e-12)
        assert math.remainder(f.heading - (o.heading + math.pi), 2 * math.pi) == pytest.approx(0.0, abs=1e-12)


def test_trajectory_mirror_keeps_timing_and_replanning_takes_the_same_time():
    trajectory = tread.Trajectory.generate(slalom(), constraints())
    mirrored = trajectory.mirrored(FIELD)
    assert mirrored.duration == trajectory.duration
    for t in np.linspace(0.0, trajectory.duration, 101):
        o, m = trajectory.sample(t), mirrored.sample(t)
        assert (m.t, m.s, m.velocity, m.acceleration) == (o.t, o.s, o.velocity, o.acceleration)
        assert (m.left_velocity, m.right_velocity) == pytest.approx((o.right_velocity, o.left_velocity), abs=1e-12)
        assert m.pose.x == pytest.approx(FIELD.length - o.pose.x, abs=1e-12)
    replanned = tread.Trajectory.generate(slalom().mirrored(FIELD), constraints())
    assert replanned.duration == pytest.approx(trajectory.duration, rel=1e-9)
    twice = trajectory.flipped(FIELD).flipped(FIELD).sample(1.0).pose
    assert tuple(twice) == pytest.approx(tuple(trajectory.sample(1.0).pose), abs=1e-12)


def test_bad_field_raises():
    with pytest.raises(ValueError, match=r"^field.length must be finite and > 0, got 0$"):
        tread.FieldSize(0.0, 8.0)
    with pytest.raises(TypeError):
        slalom().mirrored((16.54, 8.07))


def test_names_are_exported():
    for name in ("CompassPose", "FieldSize", "compass_deg_to_rad", "pose_from_compass", "rad_to_compass_deg",
                 "to_compass_pose"):
        assert name in tread.__all__
