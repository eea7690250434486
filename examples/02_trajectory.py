"""02_trajectory: time-optimal speed along a path under the robot's limits, and 1-D profiles.

Twin of 02_trajectory.cpp; both print the same figures.
    python examples/02_trajectory.py
"""

import numpy as np

import tread


def main() -> int:
    path = tread.Path.quintic([(0.0, 0.0, 0.0), (1.5, 0.8, 0.6), (3.0, 1.0, 0.0)])

    # The limits of a VEX V5 drive (SI units). Every limit holds at every instant, not only at
    # stored points: centripetal v²|κ| bounds the speed in turns, and the wheel limit keeps the
    # outer wheel under its top speed (|v (1 ± κ w/2)| <= max_wheel_speed).
    limits = tread.Constraints(max_velocity=1.5, max_acceleration=2.5, max_centripetal_acceleration=2.0,
                               track_width=0.30, max_wheel_speed=1.6)
    trajectory = tread.Trajectory.generate(path, limits)
    print(f"trajectory: {trajectory.length:.4f} m in {trajectory.duration:.4f} s")

    # sample(t) is exact at any t and clamps outside [0, duration].
    for fraction in (0.0, 0.25, 0.5, 0.75, 1.0):
        state = trajectory.sample(fraction * trajectory.duration)
        print(f"  t {state.t:.3f} s: s {state.s:.3f} m, ({state.pose.x:.3f}, {state.pose.y:.3f}), "
              f"v {state.velocity:.3f} m/s, omega {state.angular_velocity:+.3f} rad/s, "
              f"wheels {state.left_velocity:.3f} / {state.right_velocity:.3f} m/s")
    ticks = np.arange(int(trajectory.duration / 0.01) + 1) * 0.01  # what a 10 ms loop would see
    states = trajectory.sample_many(ticks)  # a dict of float64 arrays
    peak_wheel = max(np.max(np.abs(states["left_velocity"])), np.max(np.abs(states["right_velocity"])))
    peak_lateral = np.max(states["velocity"] ** 2 * np.abs(states["curvature"]))
    print(f"peak wheel speed {peak_wheel:.4f} m/s (limit 1.6), "
          f"peak lateral acceleration {peak_lateral:.4f} m/s^2 (limit 2)")

    # A 1-D move of 1 m, e.g. a lift or a straight drive: trapezoid (velocity and acceleration
    # limited) and S-curve (also jerk limited, smoother on the mechanism).
    trapezoid = tread.TrapezoidProfile(1.5, 2.5, start=(0.0, 0.0), goal=(1.0, 0.0))
    accelerate, cruise, decelerate = trapezoid.phase_durations
    print(f"trapezoid: {trapezoid.duration:.4f} s (accelerate {accelerate:.4f}, cruise {cruise:.4f}, "
          f"decelerate {decelerate:.4f})")
    # The time from the start until the profile first reaches a position (None if never).
    print(f"trapezoid reaches 0.5 m at {trapezoid.time_left_until(0.5):.4f} s")

    scurve = tread.SCurveProfile(1.5, 2.5, 15.0, start=(0.0, 0.0, 0.0), goal=(1.0, 0.0, 0.0))
    half = scurve.sample(0.5 * scurve.duration)
    print(f"s-curve: {scurve.duration:.4f} s in {len(scurve.segments)} pieces; at half time "
          f"position {half.position:.4f} m, velocity {half.velocity:.4f} m/s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
