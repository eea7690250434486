"""03_pid: a flywheel velocity loop, PIDF on top of a motor feedforward, with anti-windup and
exit conditions, on a simulated flywheel written here. Twin of 03_pid.cpp.
    python examples/03_pid.py
"""

import tread


class Flywheel:
    """The real flywheel: V = ks sign(w) + kv w + ka dw/dt (w in rad/s). Its figures are what the
    controller does not know exactly."""

    ks, kv, ka = 0.3, 0.03, 0.01  # V, V/(rad/s), V/(rad/s^2)

    def __init__(self):
        self.speed = 0.0  # rad/s

    def step(self, volts: float, dt: float) -> None:
        for _ in range(10):  # 10 Euler steps per controller tick
            friction = self.ks if self.speed > 0.0 else min(max(volts, -self.ks), self.ks)
            self.speed += (volts - friction - self.kv * self.speed) / self.ka * (dt / 10.0)


def spin_up(anti_windup: str, label: str) -> None:
    dt = 0.01  # s, the 10 ms loop of a VEX V5 or FRC robot
    setpoint = 300.0  # rad/s
    # The characterized model is a little off (ks 0.3, kv 0.03, ka 0.01 really); the PID fixes the rest.
    feedforward = tread.MotorFeedforward(0.25, 0.028, 0.009)
    pid = tread.Pid(kp=0.1, ki=0.5, output_min=-12.0, output_max=12.0, anti_windup=anti_windup)
    # Done when within 3 rad/s for 0.2 s; stuck when the speed changes less than 5 rad/s^2 for
    # 0.5 s; give up after 3 s.
    exit_conditions = tread.ExitConditions(tread.ErrorExit(3.0, 0.2), tread.SpeedExit(5.0, 0.5),
                                           tread.TimeoutExit(3.0))
    flywheel = Flywheel()
    peak = settled_at = 0.0
    for tick in range(1, 301):
        before = flywheel.speed
        volts = pid.update(setpoint, flywheel.speed, dt, feedforward=feedforward.calculate(setpoint))
        flywheel.step(volts, dt)
        peak = max(peak, flywheel.speed)
        acceleration = (flywheel.speed - before) / dt
        if not exit_conditions.done:  # the reason latches: stop asking once it is set
            exit_conditions.update(setpoint - flywheel.speed, acceleration, dt)
            settled_at = tick * dt
    print(f"{label:<17} {exit_conditions.reason.name} at {settled_at:.2f} s, "
          f"overshoot {peak - setpoint:5.1f} rad/s, error after 3 s {setpoint - flywheel.speed:+.3f} rad/s, "
          f"integral {pid.terms.i:.3f} V")


def main() -> int:
    feedforward = tread.MotorFeedforward(0.25, 0.028, 0.009)
    print(f"flywheel to 300 rad/s: feedforward {feedforward.calculate(300.0):.2f} V, "
          f"the real flywheel needs {0.3 + 0.03 * 300.0:.2f} V")
    # kp = 0.1 V per rad/s asks for 30 V at the start: the output saturates at 12 V while the
    # flywheel spins up, and without anti-windup the integral piles up and overshoots.
    spin_up("none", "no anti-windup:")
    spin_up("clamping", "clamping:")
    spin_up("back_calculation", "back-calculation:")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
