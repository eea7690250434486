"""tread.EncoderOdometry against WPILib's DifferentialDriveOdometry on seeded random streams."""

import math

import numpy as np
import pytest

import tread

wpimath_geometry = pytest.importorskip("wpimath.geometry")
wpimath_kinematics = pytest.importorskip("wpimath.kinematics")
Pose2d = wpimath_geometry.Pose2d
Rotation2d = wpimath_geometry.Rotation2d
DifferentialDriveOdometry = wpimath_kinematics.DifferentialDriveOdometry

TOL = 1e-12  # m and rad: the README claims agreement with WPILib to 1e-12 m
TRACK_WIDTH = 0.55


def random_stream(seed, n=2000):
    """Cumulative wheel distances (m) and an unwrapped gyro reading (rad), with a random start."""
    rng = np.random.default_rng(seed)
    left = rng.uniform(-5.0, 5.0) + np.cumsum(rng.uniform(-0.03, 0.05, n))
    right = rng.uniform(-5.0, 5.0) + np.cumsum(rng.uniform(-0.03, 0.05, n))
    # The gyro counts continuously past ±π, as FRC gyros do, from an arbitrary zero.
    gyro = rng.uniform(-10.0, 10.0) + np.cumsum(rng.uniform(-0.3, 0.3, n))
    start = (rng.uniform(-8, 8), rng.uniform(-4, 4), rng.uniform(-math.pi, math.pi))
    return left, right, gyro, start


def assert_same_pose(ours, theirs, where):
    assert abs(ours.x - theirs.x) < TOL, where
    assert abs(ours.y - theirs.y) < TOL, where
    assert abs(tread.angle_difference(ours.heading, theirs.rotation().radians())) < TOL, where


@pytest.mark.parametrize("seed", range(5))
def test_matches_wpilib_with_gyro_heading(seed):
    left, right, gyro, start = random_stream(seed)
    # Element 0 is the reading at the start pose; WPILib takes the gyro relative to it.
    theirs = DifferentialDriveOdometry(Rotation2d(gyro[0]), left[0], right[0],
                                       Pose2d(start[0], start[1], Rotation2d(start[2])))
    ours = tread.EncoderOdometry(TRACK_WIDTH, pose=start, left_distance=left[0],
                                 right_distance=right[0], heading=gyro[0])
    for i in range(1, len(left)):
        pose = ours.update(left[i], right[i], 0.02, gyro[i]).pose
        assert ours.output.accepted
        assert_same_pose(pose, theirs.update(Rotation2d(gyro[i]), left[i], right[i]), i)


@pytest.mark.parametrize("seed", range(5))
def test_matches_wpilib_with_heading_from_the_encoders(seed):
    left, right, _, start = random_stream(seed + 100)
    # WPILib needs a gyro; give it the encoders' own heading, (right - left) / track width.
    encoder_heading = (right - left) / TRACK_WIDTH
    theirs = DifferentialDriveOdometry(Rotation2d(encoder_heading[0]), left[0], right[0],
                                       Pose2d(start[0], start[1], Rotation2d(start[2])))
    ours = tread.EncoderOdometry(TRACK_WIDTH, pose=tread.Pose2(*start), left_distance=left[0],
                                 right_distance=right[0])
    for i in range(1, len(left)):
        pose = ours.update(left[i], right[i], 0.02).pose
        assert_same_pose(pose, theirs.update(Rotation2d(encoder_heading[i]), left[i], right[i]), i)


def test_matches_wpilib_through_a_reset_and_in_bulk():
    left, right, gyro, start = random_stream(7, n=1000)
    theirs = DifferentialDriveOdometry(Rotation2d(gyro[0]), left[0], right[0],
                                       Pose2d(start[0], start[1], Rotation2d(start[2])))
    ours = tread.EncoderOdometry(TRACK_WIDTH, pose=start, left_distance=left[0],
                                 right_distance=right[0], heading=gyro[0])
    half = 500
    poses = ours.run(left[1:half], right[1:half], dt=0.02, headings=gyro[1:half])
    expected = [theirs.update(Rotation2d(g), l, r)
                for l, r, g in zip(left[1:half], right[1:half], gyro[1:half])]
    # Mid-match re-localisation: both re-anchor the gyro and the encoders at the new pose.
    fix = (1.0, -2.0, 2.5)
    theirs.resetPosition(Rotation2d(gyro[half]), left[half], right[half],
                         Pose2d(fix[0], fix[1], Rotation2d(fix[2])))
    ours.reset(fix, left[half], right[half], gyro[half])
    poses = np.vstack([poses, ours.run(left[half + 1:], right[half + 1:], dt=0.02,
                                       headings=gyro[half + 1:])])
    expected += [theirs.update(Rotation2d(g), l, r)
                 for l, r, g in zip(left[half + 1:], right[half + 1:], gyro[half + 1:])]
    assert poses.shape == (len(expected), 3)
    for i, (row, theirs_pose) in enumerate(zip(poses, expected)):
        assert_same_pose(tread.Pose2(*row), theirs_pose, i)
