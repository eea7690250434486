"""Draws the figures of docs/tuning.md with tread's own controllers.

Every curve comes from tread.Pid / tread.MotorFeedforward closed around a small plant simulated
here, so the figures show what the library does, not what a textbook says it should do.

    PYTHONPATH=build/dev/python python examples/tuning_plots.py [output_dir]

writes tuning_*.png into output_dir (default: docs/images next to this file's parent).
"""

from __future__ import annotations

import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import tread  # noqa: E402
from tread.io import atomic_save_figure  # noqa: E402

DT = 0.01  # controller period, s (a VEX V5 / FRC loop)


class LaggedPlant:
    """The saturating plant every PID figure uses.

    An actuator that saturates at |u| <= max_input and lags by lag_time, driving a first-order
    process: dx/dt = (u_sat - x) / lag_time, dy/dt = (gain * x - y) / time_constant. At the
    setpoint y = r it needs a steady input u = r / gain, which only an integral supplies; its two
    lags make a high-gain P loop ring, which is what D is for.
    """

    def __init__(self, max_input=2.0, gain=1.0, lag_time=0.1, time_constant=0.5):
        self.max_input, self.gain = max_input, gain
        self.lag_time, self.time_constant = lag_time, time_constant
        self.x = self.y = 0.0

    def step(self, u, dt, substeps=10):
        u = max(-self.max_input, min(self.max_input, u))
        h = dt / substeps
        for _ in range(substeps):
            self.x += (u - self.x) * h / self.lag_time
            self.y += (self.gain * self.x - self.y) * h / self.time_constant
        return self.y


def save(fig, axes, path):
    """Grid every axis, lay the figure out, write it atomically and free it."""
    for ax in np.ravel(axes):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    atomic_save_figure(fig, path, dpi=90)
    plt.close(fig)


def run(pid, plant, duration=3.0, setpoint=1.0, step_at=0.1):
    """Closes pid around plant for a setpoint step; returns t, setpoint, y, u, integral term."""
    n = int(round(duration / DT))
    t = np.arange(n) * DT
    r = np.where(t >= step_at, setpoint, 0.0)
    y, u, i = np.empty(n), np.empty(n), np.empty(n)
    for k in range(n):
        u[k] = pid.update(r[k], plant.y, DT)
        i[k] = pid.terms.i
        y[k] = plant.step(u[k], DT)
    return t, r, y, u, i


def step_figure(title, curves, path, *, show_input=True):
    """curves: list of (label, t, r, y, u)."""
    rows = 2 if show_input else 1
    fig, axes = plt.subplots(rows, 1, figsize=(7.0, 2.2 + 1.8 * rows), sharex=True,
                             squeeze=False, gridspec_kw={"height_ratios": [2, 1][:rows]})
    top = axes[0, 0]
    top.plot(curves[0][1], curves[0][2], color="0.6", lw=1.0, ls="--", label="setpoint")
    for label, t, _, y, u in curves:
        line, = top.plot(t, y, lw=1.6, label=label)
        if show_input:
            axes[1, 0].plot(t, u, lw=1.2, color=line.get_color())
    top.set_ylabel("measurement")
    top.set_title(title, fontsize=11)
    top.legend(fontsize=8, loc="lower right")
    if show_input:
        axes[1, 0].set_ylabel("controller output")
    axes[-1, 0].set_xlabel("time (s)")
    save(fig, axes, path)


def figure_p(out):
    curves = []
    for kp in (1.0, 4.0, 16.0):
        pid = tread.Pid(kp=kp, output_min=-2.0, output_max=2.0)
        curves.append((f"kp = {kp:g}", *run(pid, LaggedPlant())[:4]))
    step_figure("P only: more kp, less steady-state error, more ringing", curves,
                out / "tuning_p.png")


def figure_d(out):
    curves = []
    for kd in (0.0, 0.4, 1.0):
        pid = tread.Pid(kp=16.0, kd=kd, output_min=-2.0, output_max=2.0, derivative_filter_time=0.01)
        curves.append((f"kp = 16, kd = {kd:g}", *run(pid, LaggedPlant())[:4]))
    step_figure("Add D against the ringing (derivative on measurement)", curves,
                out / "tuning_d.png")


def figure_i(out):
    curves = []
    for ki in (0.0, 10.0, 40.0, 200.0):
        pid = tread.Pid(kp=16.0, ki=ki, kd=1.0, output_min=-2.0, output_max=2.0,
                        derivative_filter_time=0.01, anti_windup="clamping")
        curves.append((f"kp = 16, kd = 1, ki = {ki:g}", *run(pid, LaggedPlant())[:4]))
    step_figure("Add I for the steady-state error; too much I overshoots", curves,
                out / "tuning_i.png")


MODE_STYLES = {
    "none": {"ls": "-", "lw": 1.5},
    "clamping": {"ls": "--", "lw": 2.2},
    "back_calculation": {"ls": "-", "lw": 1.5},
    "unwind": {"ls": ":", "lw": 2.2},
}


def anti_windup_figure(title, make_pid, make_plant, duration, path):
    fig, axes = plt.subplots(3, 1, figsize=(7.0, 7.0), sharex=True,
                             gridspec_kw={"height_ratios": [2, 1, 1]})
    t = r = None
    for mode, style in MODE_STYLES.items():
        t, r, y, u, i = run(make_pid(mode), make_plant(), duration=duration)
        line, = axes[0].plot(t, y, label=mode, **style)
        axes[1].plot(t, u, color=line.get_color(), **style)
        axes[2].plot(t, i, color=line.get_color(), **style)
    axes[0].plot(t, r, color="0.6", lw=1.0, ls="--", label="setpoint")
    axes[0].set_title(title, fontsize=11)
    axes[0].set_ylabel("measurement")
    axes[0].legend(fontsize=8, loc="lower right")
    axes[1].set_ylabel("output")
    axes[2].set_ylabel("I term")
    axes[2].set_xlabel("time (s)")
    save(fig, axes, path)


def figure_anti_windup(out):
    # A tight actuator (1.25 where 1.0 is needed at the setpoint): the rise runs on the limit.
    anti_windup_figure(
        "Anti-windup on the lagged plant (PI, output limited to +-1.25)",
        lambda mode: tread.Pid(kp=3.0, ki=6.0, output_min=-1.25, output_max=1.25, anti_windup=mode,
                               unwind_tolerance=0.002),
        lambda: LaggedPlant(max_input=1.25), 6.0, out / "tuning_anti_windup.png")


class DrivePlant:
    """Driving to a distance: the wheel speed lags the clamped command, the position integrates
    it. Needs no steady command at the target, unlike LaggedPlant."""

    def __init__(self, max_input=1.0, lag_time=0.2):
        self.max_input, self.lag_time = max_input, lag_time
        self.v = self.y = 0.0

    def step(self, u, dt, substeps=10):
        u = max(-self.max_input, min(self.max_input, u))
        h = dt / substeps
        for _ in range(substeps):
            self.v += (u - self.v) * h / self.lag_time
            self.y += self.v * h
        return self.y


def figure_anti_windup_drive(out):
    anti_windup_figure(
        "Anti-windup driving 1 m (PI, speed command limited to +-1 m/s)",
        lambda mode: tread.Pid(kp=2.0, ki=1.0, output_min=-1.0, output_max=1.0, anti_windup=mode,
                               unwind_tolerance=0.005),
        DrivePlant, 6.0, out / "tuning_anti_windup_drive.png")


def figure_derivative_kick(out):
    # A small step (0.1) so that P alone stays inside the limits and the kick is what saturates.
    fig, axes = plt.subplots(3, 1, figsize=(7.0, 6.4), sharex=True,
                             gridspec_kw={"height_ratios": [2, 1, 1]})
    t = r = None
    for where, style in (("error", {"ls": "-", "lw": 1.5}), ("measurement", {"ls": "--", "lw": 2.0})):
        pid = tread.Pid(kp=16.0, ki=5.0, kd=1.0, output_min=-2.0, output_max=2.0,
                        derivative_on=where, derivative_filter_time=0.01)
        plant = LaggedPlant()
        n = 100
        t = np.arange(n) * DT
        r = np.where(t >= 0.1, 0.1, 0.0)
        y, u, d = np.empty(n), np.empty(n), np.empty(n)
        for k in range(n):
            u[k] = pid.update(r[k], plant.y, DT)
            d[k] = pid.terms.d
            y[k] = plant.step(u[k], DT)
        line, = axes[0].plot(t, y, label=f"derivative on {where}", **style)
        axes[1].plot(t, u, color=line.get_color(), **style)
        axes[2].plot(t, d, color=line.get_color(), **style)
    axes[0].plot(t, r, color="0.6", lw=1.0, ls="--", label="setpoint")
    axes[0].set_title("Derivative kick: D on the error spikes the output at a setpoint step",
                      fontsize=11)
    axes[0].set_ylabel("measurement")
    axes[0].legend(fontsize=8, loc="lower right")
    axes[1].set_ylabel("output")
    axes[2].set_ylabel("D term")
    axes[2].set_xlabel("time (s)")
    save(fig, axes, out / "tuning_derivative_kick.png")


class DriveSide:
    """One drive side: V = ks*sign(v) + kv*v + ka*a exactly, |V| <= 12, sticks while |V| <= ks."""

    def __init__(self, ks=0.6, kv=2.0, ka=0.4):
        self.ks, self.kv, self.ka = ks, kv, ka
        self.v = 0.0

    def step(self, volts, dt, substeps=10):
        volts = max(-12.0, min(12.0, volts))
        h = dt / substeps
        for _ in range(substeps):
            if self.v == 0.0 and abs(volts) <= self.ks:
                continue
            direction = math.copysign(1.0, self.v if self.v != 0.0 else volts)
            a = (volts - self.ks * direction - self.kv * self.v) / self.ka
            v_new = self.v + a * h
            self.v = 0.0 if v_new * self.v < 0.0 else v_new  # friction stops, never reverses
        return self.v


def velocity_profile(n, v_max=1.5, a_max=3.0, rest_at_end=0.3):
    """A trapezoid velocity reference and its acceleration, sampled every DT."""
    t = np.arange(n) * DT
    stop = t[-1] - rest_at_end
    v = np.clip(np.minimum(a_max * t, a_max * (stop - t)), 0.0, v_max)
    a = np.where(v < v_max, np.where(t < stop / 2, a_max, -a_max), 0.0)
    a[v <= 0.0] = 0.0
    return t, v, a


def figure_feedforward(out):
    n = 250
    t, v_ref, a_ref = velocity_profile(n)
    # The feedforward model is 10% off the true plant, as a real characterization would be.
    model = tread.MotorFeedforward(ks=0.55, kv=1.8, ka=0.36)
    cases = {
        "P only (kp = 8)": (tread.Pid(kp=8.0, output_min=-12, output_max=12), False),
        "feedforward only": (None, True),
        "feedforward + P (kp = 8)": (tread.Pid(kp=8.0, output_min=-12, output_max=12), True),
    }
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 5.6), sharex=True,
                             gridspec_kw={"height_ratios": [2, 1]})
    axes[0].plot(t, v_ref, color="0.6", lw=1.0, ls="--", label="reference")
    for label, (pid, use_ff) in cases.items():
        side = DriveSide()
        v = np.empty(n)
        for k in range(n):
            ff = model.calculate(v_ref[k], a_ref[k]) if use_ff else 0.0
            volts = pid.update(v_ref[k], side.v, DT, feedforward=ff) if pid else ff
            v[k] = side.step(volts, DT)
        line, = axes[0].plot(t, v, lw=1.5, label=label)
        axes[1].plot(t, v_ref - v, lw=1.1, color=line.get_color())
    axes[0].set_title("Velocity loop: feedforward does the work, P corrects the model error",
                      fontsize=11)
    axes[0].set_ylabel("velocity (m/s)")
    axes[0].legend(fontsize=8, loc="upper right")
    axes[1].set_ylabel("error (m/s)")
    axes[1].set_xlabel("time (s)")
    save(fig, axes, out / "tuning_feedforward.png")


def anti_windup_table():
    """Markdown table of overshoot and 2% settling time per anti-windup mode on both plants."""
    plants = {
        "lagged plant, limit 1.25": (
            lambda mode: tread.Pid(kp=3.0, ki=6.0, output_min=-1.25, output_max=1.25, anti_windup=mode,
                                   unwind_tolerance=0.002),
            lambda: LaggedPlant(max_input=1.25)),
        "drive 1 m, limit 1 m/s": (
            lambda mode: tread.Pid(kp=2.0, ki=1.0, output_min=-1.0, output_max=1.0, anti_windup=mode,
                                   unwind_tolerance=0.005),
            DrivePlant),
    }
    lines = ["| plant | mode | overshoot | settling time (2 %) |", "|---|---|---|---|"]
    for name, (make_pid, make_plant) in plants.items():
        for mode in MODE_STYLES:
            t, r, y, _, _ = run(make_pid(mode), make_plant(), duration=6.0)
            outside = np.nonzero(np.abs(y - 1.0) > 0.02)[0]
            if len(outside) and outside[-1] == len(y) - 1:
                settle = "not within 6 s"
            else:
                settle = f"{t[outside[-1]] + DT - 0.1:.2f} s" if len(outside) else "0 s"
            lines.append(f"| {name} | {mode} | {100 * max(0.0, y.max() - 1.0):.1f} % | {settle} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    out = pathlib.Path(argv[0]) if argv else pathlib.Path(__file__).resolve().parents[1] / "docs" / "images"
    out.mkdir(parents=True, exist_ok=True)
    for draw in (figure_p, figure_d, figure_i, figure_anti_windup, figure_anti_windup_drive,
                 figure_derivative_kick, figure_feedforward):
        draw(out)
    for png in sorted(out.glob("tuning_*.png")):
        print(f"{png} {png.stat().st_size // 1024} KB")
    print()
    print(anti_windup_table())
    return 0


if __name__ == "__main__":
    sys.exit(main())
