"""WPILib's path followers (robotpy-wpimath) as chassis-speed controllers for tread.simulate.

Benchmark and test helper only: WPILib is never a runtime dependency of tread.
"""

from __future__ import annotations


def _pose2d(x, y, heading):
    from wpimath.geometry import Pose2d, Rotation2d

    return Pose2d(x, y, Rotation2d(heading))


def ramsete(b: float = 2.0, zeta: float = 0.7):
    """WPILib's RamseteController (b rad²/m², zeta 1/rad) tracking tread's reference states."""
    import warnings

    from wpimath.controller import RamseteController

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        controller = RamseteController(b, zeta)

    def command(t, pose, ref):
        speeds = controller.calculate(_pose2d(pose.x, pose.y, pose.heading),
                                      _pose2d(ref.x, ref.y, ref.heading), ref.velocity, ref.angular_velocity)
        return speeds.vx, speeds.omega

    return command


def ltv_unicycle(dt: float, max_velocity: float = 9.0):
    """WPILib's LTVUnicycleController with its default tolerances, discretized at dt."""
    from wpimath.controller import LTVUnicycleController

    controller = LTVUnicycleController(dt, max_velocity)

    def command(t, pose, ref):
        speeds = controller.calculate(_pose2d(pose.x, pose.y, pose.heading),
                                      _pose2d(ref.x, ref.y, ref.heading), ref.velocity, ref.angular_velocity)
        return speeds.vx, speeds.omega

    return command
