"""tread.PurePursuit against WPILib's LTVUnicycleController (robotpy-wpimath), side by side in one
run, on the reference tracking setting of scenarios.json: a kinematic drive whose wheel speeds
follow their commands through a first-order lag (wheel_time_constant), the reference paths, the
same tread trajectory for both controllers, with and without the scenarios' initial offsets."""

import math

import numpy as np
import pytest

import tread

wpimath = pytest.importorskip("wpimath")
from wpimath.controller import LTVUnicycleController  # noqa: E402
from wpimath.geometry import Pose2d, Rotation2d  # noqa: E402


class LaggedDrive:
    """Wheel speeds follow their targets through exp(-t/tau), clamped to max_wheel_speed."""

    def __init__(self, pose, track_width, tau, max_wheel_speed, substeps=5):
        self.x, self.y, self.heading = pose
        self.w, self.tau, self.vmax, self.substeps = track_width, tau, max_wheel_speed, substeps
        self.left = self.right = 0.0

    def step(self, left, right, dt):
        h = dt / self.substeps
        f = 1.0 - math.exp(-h / self.tau)
        for _ in range(self.substeps):
            self.left = min(max(self.left + (left - self.left) * f, -self.vmax), self.vmax)
            self.right = min(max(self.right + (right - self.right) * f, -self.vmax), self.vmax)
            v, omega = (self.left + self.right) / 2, (self.right - self.left) / self.w
            pose = tread.Pose2(self.x, self.y, self.heading).exp(tread.Twist2(v * h, 0.0, omega * h))
            self.x, self.y, self.heading = pose.x, pose.y, pose.heading

    @property
    def stopped(self):
        return max(abs(self.left), abs(self.right)) < 0.01


def desaturate(left, right, vmax):
    m = max(abs(left), abs(right))
    return (left * vmax / m, right * vmax / m) if m > vmax else (left, right)


def track(case, tracking, controller, use_offset):
    c = case["constraints"]
    path = tread.Path.quintic([tuple(p) for p in case["poses"]])
    trajectory = tread.Trajectory.generate(path, tread.Constraints(**c))
    start = trajectory.start_state.pose
    offset = tracking["initial_offsets"][case["id"]] if use_offset else (0.0, 0.0, 0.0)
    drive = LaggedDrive((start.x + offset[0], start.y + offset[1], start.heading + offset[2]),
                        c["track_width"], tracking["wheel_time_constant"], tracking["max_wheel_speed"])
    dt, duration = tracking["dt"], trajectory.duration
    errors, t, finish = [], 0.0, None
    while t < duration + tracking["settle_time_max"]:
        left, right, done = controller(t, drive, trajectory)
        drive.step(*desaturate(left, right, tracking["max_wheel_speed"]), dt)
        t += dt
        errors.append(path.closest(drive.x, drive.y).cross_track_error)
        if done and finish is None:
            finish = t
        if (done or t >= duration) and drive.stopped:
            break
    goal = trajectory.end_state.pose
    return {
        "rms": math.sqrt(np.mean(np.square(errors))),
        "final": math.hypot(drive.x - goal.x, drive.y - goal.y),
        "finish_excess": (finish if finish is not None else t) - duration,
    }


def tread_controller(case, tracking):
    config = tread.PurePursuitConfig(track_width=case["constraints"]["track_width"],
                                     max_wheel_speed=tracking["max_wheel_speed"],
                                     time_lead=tracking["wheel_time_constant"])
    state = {}

    def command(t, drive, trajectory):
        if "pursuit" not in state:
            state["pursuit"] = tread.PurePursuit(trajectory, config)
        out = state["pursuit"].update((drive.x, drive.y, drive.heading), tracking["dt"])
        return out.left_velocity, out.right_velocity, out.done

    return command


def ltv_controller(case, tracking):
    ltv = LTVUnicycleController(tracking["dt"])
    w = case["constraints"]["track_width"]

    def command(t, drive, trajectory):
        ref = trajectory.sample(t)
        speeds = ltv.calculate(Pose2d(drive.x, drive.y, Rotation2d(drive.heading)),
                               Pose2d(ref.x, ref.y, Rotation2d(ref.heading)), ref.velocity, ref.angular_velocity)
        return speeds.vx - speeds.omega * w / 2, speeds.vx + speeds.omega * w / 2, t >= trajectory.duration

    return command


@pytest.mark.parametrize("use_offset", [False, True], ids=["on_the_path", "with_initial_offsets"])
def test_tracks_tighter_than_ltv_unicycle_and_finishes_on_time(scenarios, use_offset):
    tracking = scenarios["tracking"]
    ours, theirs = [], []
    for case in scenarios["paths"]:
        ours.append(track(case, tracking, tread_controller(case, tracking), use_offset))
        theirs.append(track(case, tracking, ltv_controller(case, tracking), use_offset))
    mean = lambda rows, key: float(np.mean([r[key] for r in rows]))  # noqa: E731
    assert mean(ours, "rms") < mean(theirs, "rms"), (ours, theirs)
    assert mean(ours, "final") < mean(theirs, "final"), (ours, theirs)
    assert max(r["finish_excess"] for r in ours) < 0.2, ours
    if not use_offset:
        # The reference figures of scenarios.json for LTV on this setting: 0.80 cm and 0.59 cm.
        assert mean(theirs, "rms") == pytest.approx(0.0080, abs=0.001)
        assert mean(ours, "rms") < 0.5 * 0.0080
        assert mean(ours, "final") < 0.0059
