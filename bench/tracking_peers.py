"""WPILib's path followers (robotpy-wpimath) as Python controllers for tread.simulate, which calls
them back from its C++ wheel loop (tread.run_tracking_loop) every tick.

They get the same information as tread's trackers: the reference pose at t, the speed
feedforward at t + lead, and the trajectory's acceleration feedforward (a and
alpha = a kappa + v |v| dkappa/ds), as tread.ReferenceTracker gives its LtvUnicycle and Ramsete.

Benchmark and test helper only: WPILib is never a runtime dependency of tread.
"""

from __future__ import annotations

import tread


def _pose2d(x, y, heading):
    from wpimath.geometry import Pose2d, Rotation2d

    return Pose2d(x, y, Rotation2d(heading))


def _controller(calculate, path, trajectory, lead: float):
    sign = -1.0 if path.reversed else 1.0

    def command(t, pose, ref):
        ff = trajectory.sample(t + lead)
        speeds = calculate(_pose2d(pose.x, pose.y, pose.heading), _pose2d(ref.x, ref.y, ref.heading),
                           ff.velocity, ff.angular_velocity)
        dkappa = path.sample_at_distance(ff.s).dcurvature
        alpha = ff.acceleration * ff.curvature + ff.velocity * abs(ff.velocity) * sign * dkappa
        return tread.ChassisCommand(speeds.vx, speeds.omega, acceleration=ff.acceleration, angular_acceleration=alpha,
                                    done=t >= trajectory.duration)

    return command


def ramsete(path, trajectory, lead: float = 0.0, b: float = 2.0, zeta: float = 0.7):
    """WPILib's RamseteController (b rad²/m², zeta 1/rad) tracking trajectory."""
    import warnings

    from wpimath.controller import RamseteController

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        controller = RamseteController(b, zeta)
    return _controller(controller.calculate, path, trajectory, lead)


def ltv_unicycle(path, trajectory, dt: float, lead: float = 0.0, max_velocity: float = 9.0):
    """WPILib's LTVUnicycleController with its default tolerances, discretized at dt."""
    from wpimath.controller import LTVUnicycleController

    controller = LTVUnicycleController(dt, max_velocity)
    return _controller(controller.calculate, path, trajectory, lead)
