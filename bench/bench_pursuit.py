"""Pure pursuit variants side by side with WPILib's LTVUnicycleController, and the closest-point
search cost against path length.

    .venv/bin/python bench/bench_pursuit.py [--quick]

1. The reference tracking setting of tests/data/scenarios.json: a kinematic drive whose
   wheel speeds follow their commands through a first-order lag (wheel_time_constant 0.05 s),
   dt 0.005 s, the 8 reference paths, one tread trajectory per path for every controller; with
   the robot on the path at the start and with the scenarios' initial offsets. Rows: tread's
   default pursuit (feedforward steering, temporal timing, time_lead = the lag), the same with
   spatial timing, classic adaptive pure pursuit, classic fixed 0.5 m pure pursuit, tread's LTV
   and Ramsete (C++, to WPILib's equations) and WPILib's LTVUnicycleController and
   RamseteController (robotpy-wpimath) in the same process. Every controller is told the lag
   (tread's pursuit as time_lead, the others as a speed feedforward sampled that much later than
   the reference pose), and then none is: the two tables compare equal information.
2. tread's Follower on tread.DrivetrainSim (FRC kit-of-parts preset, exact model feedforward,
   wheel kp 2 V/(m/s), dt 0.01 s, IMU heading) through run_closed_loop, from the initial offsets.
3. Closest-point segments projected per tick (PursuitOutput.visited_segments) on straight paths of
   100 to 100,000 samples, against a full scan (size - 1).

Figures are means over the paths (RMS and max of the true lateral error, final position error,
finish time minus the trajectory's duration); accuracy does not vary between runs.
"""

from __future__ import annotations

import math
import pathlib
import sys

import numpy as np

import tread

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from data_dir import scenarios as reference_scenarios  # noqa: E402


class LaggedDrive:
    def __init__(self, pose, track_width, tau, max_wheel_speed, substeps=5):
        self.x, self.y, self.heading = pose
        self.w, self.tau, self.vmax, self.substeps = track_width, tau, max_wheel_speed, substeps
        self.left = self.right = 0.0

    def step(self, left, right, dt):
        m = max(abs(left), abs(right))
        if m > self.vmax:
            left, right = left * self.vmax / m, right * self.vmax / m
        h = dt / self.substeps
        f = 1.0 - math.exp(-h / self.tau)
        for _ in range(self.substeps):
            self.left += (left - self.left) * f
            self.right += (right - self.right) * f
            v, omega = (self.left + self.right) / 2, (self.right - self.left) / self.w
            pose = tread.Pose2(self.x, self.y, self.heading).exp(tread.Twist2(v * h, 0.0, omega * h))
            self.x, self.y, self.heading = pose.x, pose.y, pose.heading


def kinematic_run(case, tracking, make_controller, use_offset):
    c = case["constraints"]
    path = tread.Path.quintic([tuple(p) for p in case["poses"]])
    trajectory = tread.Trajectory.generate(path, tread.Constraints(**c))
    start = trajectory.start_state.pose
    off = tracking["initial_offsets"][case["id"]] if use_offset else (0.0, 0.0, 0.0)
    drive = LaggedDrive((start.x + off[0], start.y + off[1], start.heading + off[2]), c["track_width"],
                        tracking["wheel_time_constant"], tracking["max_wheel_speed"])
    controller = make_controller(path, trajectory, c["track_width"], tracking)
    dt, duration = tracking["dt"], trajectory.duration
    errors, t, finish = [], 0.0, None
    while t < duration + tracking["settle_time_max"]:
        left, right, done = controller(t, drive)
        drive.step(left, right, dt)
        t += dt
        errors.append(path.closest(drive.x, drive.y).cross_track_error)
        if done and finish is None:
            finish = t
        if (done or t >= duration) and max(abs(drive.left), abs(drive.right)) < tracking["stop_wheel_speed"]:
            break
    goal = trajectory.end_state.pose
    e = np.asarray(errors)
    return (math.sqrt(np.mean(e**2)), float(np.max(np.abs(e))), math.hypot(drive.x - goal.x, drive.y - goal.y),
            (finish if finish is not None else t) - duration)


def tread_pursuit(**fields):
    def make(path, trajectory, track_width, tracking):
        config = tread.PurePursuitConfig(track_width=track_width, max_wheel_speed=tracking["max_wheel_speed"],
                                         **fields)
        pursuit = tread.PurePursuit(path, trajectory, config)

        def command(t, drive):
            out = pursuit.update((drive.x, drive.y, drive.heading), tracking["dt"])
            return out.left_velocity, out.right_velocity, out.done

        return command

    return make


def _wheels(v, omega, track_width):
    return v - omega * track_width / 2, v + omega * track_width / 2


def wpilib_peer(kind, lead):
    """WPILib's LTVUnicycleController or RamseteController (robotpy-wpimath): the reference pose at
    t and the speed feedforward at t + lead (the same lead tread's pursuit is given)."""

    def make(path, trajectory, track_width, tracking):
        import warnings

        from wpimath.controller import LTVUnicycleController, RamseteController
        from wpimath.geometry import Pose2d, Rotation2d

        if kind == "ltv":
            controller = LTVUnicycleController(tracking["dt"])
        else:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", DeprecationWarning)
                controller = RamseteController(2.0, 0.7)

        def command(t, drive):
            ref, ff = trajectory.sample(t), trajectory.sample(t + lead)
            s = controller.calculate(Pose2d(drive.x, drive.y, Rotation2d(drive.heading)),
                                     Pose2d(ref.x, ref.y, Rotation2d(ref.heading)), ff.velocity, ff.angular_velocity)
            return (*_wheels(s.vx, s.omega, track_width), t >= trajectory.duration)

        return command

    return make


def tread_reference(kind, lead):
    """tread's LtvUnicycle or Ramsete (C++, WPILib's equations) in a ReferenceTracker with the lead."""

    def make(path, trajectory, track_width, tracking):
        law = tread.LtvUnicycle(tread.LtvUnicycleConfig(dt=tracking["dt"])) if kind == "ltv" else tread.Ramsete()
        tracker = tread.ReferenceTracker(path, trajectory, law, time_lead=lead)

        def command(t, drive):
            c = tracker.update((drive.x, drive.y, drive.heading), t, dt=tracking["dt"])
            return (*_wheels(c.v, c.omega, track_width), c.done)

        return command

    return make


def follower_run(case, use_offset, tracking, **pursuit_fields):
    robot = tread.DrivetrainParams.frc_kitbot()
    c = dict(case["constraints"], track_width=robot.track_width)
    path = tread.Path.quintic([tuple(p) for p in case["poses"]])
    trajectory = tread.Trajectory.generate(path, tread.Constraints(**c))
    start = trajectory.start_state.pose
    off = tracking["initial_offsets"][case["id"]] if use_offset else (0.0, 0.0, 0.0)
    pose = tread.Pose2(start.x + off[0], start.y + off[1], start.heading + off[2])
    config = tread.FollowerConfig(track_width=robot.track_width, feedforward=tread.model_feedforward(robot),
                                  wheel_pid=tread.PidGains(kp=2.0),
                                  pursuit=dict(max_wheel_speed=c["max_wheel_speed"], **pursuit_fields))
    sim = tread.DrivetrainSim(robot, tread.SensorParams(), pose)
    first = sim.step(0.0, 0.0, 0.0).sensors
    follower = tread.Follower(path, trajectory, config, initial_pose=pose, left_distance=first.left_distance,
                              right_distance=first.right_distance, heading=first.heading)
    out = tread.run_closed_loop(follower, sim, 0.01, trajectory.duration + 4.0)
    e = out["true_cross_track_error"]
    goal = trajectory.end_state.pose
    done = np.flatnonzero(out["done"])
    finish = out["time"][done[0]] if len(done) else out["time"][-1]
    return (math.sqrt(np.mean(e**2)), float(np.max(np.abs(e))),
            math.hypot(out["true_x"][-1] - goal.x, out["true_y"][-1] - goal.y), finish - trajectory.duration)


def row(name, results, reference=None):
    r = np.asarray(results)
    rms, mx, final, excess = r[:, 0].mean(), r[:, 1].mean(), r[:, 2].mean(), r[:, 3].max()
    ratio = f"{rms / reference:.2f}" if reference else "1.00"
    return (f"| {name} | {100 * rms:.3f} | {100 * mx:.2f} | {100 * final:.3f} | {excess:+.3f} | {ratio} |",
            rms)


def main(argv):
    quick = "--quick" in argv
    scenarios = reference_scenarios()
    tracking, cases = scenarios["tracking"], scenarios["paths"]
    if quick:
        cases = cases[:4]
    lag = tracking["wheel_time_constant"]
    print("## Pursuit tracking\n")
    print(f"Paths: {', '.join(c['id'] for c in cases)}. Means over the paths; finish is the worst "
          "(done time - trajectory duration). Every controller gets the same information: either all "
          f"are told the drive's lag ({lag} s: tread's pursuit as its time_lead, LTV and Ramsete as a "
          "speed feedforward sampled that much later than the reference pose) or none is. "
          "`python bench/bench_pursuit.py`\n")
    for use_offset in (False, True):
        title = "scenarios' initial offsets" if use_offset else "robot on the path at the start"
        for lead in (lag, 0.0):
            told = f"lead {lead} s for every controller" if lead else "no lead for any controller"
            print(f"### Kinematic drive, {lag} s wheel lag, dt {tracking['dt']} s; {title}; {told}\n")
            print("| controller | RMS cross-track (cm) | max (cm) | final error (cm) | finish (s) | RMS / LTV |")
            print("|---|---|---|---|---|---|")
            ltv = [kinematic_run(c, tracking, wpilib_peer("ltv", lead), use_offset) for c in cases]
            ltv_row, ltv_rms = row("WPILib LTVUnicycleController (robotpy-wpimath)", ltv)
            variants = [
                ("tread feedforward pursuit, temporal (default)", tread_pursuit(time_lead=lead)),
                ("tread feedforward pursuit, spatial", tread_pursuit(time_lead=lead, timing="spatial")),
                ("tread classic adaptive pure pursuit", tread_pursuit(time_lead=lead, steering="pure")),
                ("tread classic fixed 0.5 m pure pursuit", tread_pursuit(
                    time_lead=lead, steering="pure",
                    lookahead=tread.LookaheadConfig(distance=0.5, min_distance=0.5, max_distance=0.5))),
                ("tread LtvUnicycle (C++, WPILib's equations)", tread_reference("ltv", lead)),
                ("tread Ramsete (C++, b 2, zeta 0.7)", tread_reference("ramsete", lead)),
                ("WPILib RamseteController (b 2, zeta 0.7)", wpilib_peer("ramsete", lead)),
            ]
            for name, make in variants:
                print(row(name, [kinematic_run(c, tracking, make, use_offset) for c in cases], ltv_rms)[0])
            print(ltv_row + "\n")
    print("### tread Follower on DrivetrainSim (FRC kitbot, model feedforward, kp 2, dt 0.01 s)\n")
    print("| pursuit | offsets | RMS cross-track (cm) | max (cm) | final error (cm) | finish (s) |")
    print("|---|---|---|---|---|---|")
    for name, fields in [("feedforward, temporal (default)", {}), ("feedforward, spatial", dict(timing="spatial")),
                         ("classic adaptive", dict(steering="pure"))]:
        for use_offset in (False, True):
            r = np.asarray([follower_run(c, use_offset, tracking, **fields) for c in cases])
            print(f"| {name} | {'yes' if use_offset else 'no'} | {100 * r[:, 0].mean():.3f} | "
                  f"{100 * r[:, 1].mean():.2f} | {100 * r[:, 2].mean():.3f} | {r[:, 3].max():+.3f} |")
    print("\n### Closest-point search cost per tick\n")
    print("| path samples | visited segments per tick (worst) | full scan |")
    print("|---|---|---|")
    for n in (100, 1_000, 10_000, 100_000):
        s = np.arange(n) * 0.005
        z = np.zeros(n)
        path = tread.Path.from_samples(s, s, z, z, z)
        trajectory = tread.Trajectory.generate(path, tread.Constraints(max_velocity=2.0, max_acceleration=2.0))
        pursuit = tread.PurePursuit(path, trajectory, tread.PurePursuitConfig(track_width=0.5))
        pose, worst = tread.Pose2(0.0, 0.01, 0.0), 0
        for _ in range(100):
            out = pursuit.update(pose, 0.01)
            worst = max(worst, out.visited_segments)
            pose = pose.exp(tread.Twist2(out.v * 0.01, 0.0, out.omega * 0.01))
        print(f"| {n} | {worst} | {n - 1} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
