"""The reviewer's hairpin from Python (issue 9, part 2): shoved 0.31 m toward its return leg, the
pursuit drives the U-turn instead of re-acquiring the return leg and skipping it. The C++ suite
(tests/cpp/pursuit/recovery_test.cpp) sweeps the shoves and the other routes."""

import math

import numpy as np

import tread


def hairpin(spacing=0.005):
    """3 m out along +x, a left U-turn of radius 0.25 m, 3 m back: exact samples."""
    leg = np.arange(0.0, 3.0, spacing)
    phi = np.arange(0.0, math.pi, spacing / 0.25)
    back = np.arange(0.0, 3.0 + spacing / 2, spacing)
    turn_s = 3.0 + 0.25 * phi
    s = np.concatenate([leg, turn_s, 3.0 + 0.25 * math.pi + back])
    x = np.concatenate([leg, 3.0 + 0.25 * np.sin(phi), 3.0 - back])
    y = np.concatenate([np.zeros_like(leg), 0.25 - 0.25 * np.cos(phi), np.full_like(back, 0.5)])
    heading = np.concatenate([np.zeros_like(leg), phi, np.full_like(back, math.pi)])
    curvature = np.concatenate([np.zeros_like(leg), np.full_like(phi, 4.0), np.zeros_like(back)])
    return tread.Path.from_samples(s, x, y, heading, curvature)


def test_a_hairpin_shoved_toward_its_return_leg_drives_the_u_turn():
    path = hairpin()
    plan = tread.Trajectory.generate(path, tread.Constraints(
        max_velocity=1.0, max_acceleration=2.0, max_centripetal_acceleration=2.0,
        track_width=0.5, max_wheel_speed=2.0))
    pursuit = tread.PurePursuit(path, plan, tread.PurePursuitConfig(track_width=0.5))
    pose = plan.start_state.pose
    progress, nearest_tip = [], math.inf
    for tick in range(int((plan.duration + 4.0) / 0.01)):
        if tick == 150:  # t = 1.5 s, 1.25 m along the first leg: 0.31 m to the left
            pose = tread.Pose2(pose.x, pose.y + 0.31, pose.heading)
        out = pursuit.update(pose, dt=0.01)
        progress.append(out.closest.s)
        nearest_tip = min(nearest_tip, math.hypot(pose.x - 3.25, pose.y - 0.25))
        if out.done:
            break
        pose = pose.exp(tread.Twist2(out.v * 0.01, 0.0, out.omega * 0.01))
    assert pursuit.exit_reason == tread.ExitReason.error_within_tolerance
    assert np.max(np.diff(progress)) < 0.1  # no jump to the return leg (it was 4.3 m)
    assert nearest_tip < 0.05  # the U-turn was driven
