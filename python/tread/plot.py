"""Plots people would rather look at than read: paths colored by curvature, and more."""

from __future__ import annotations

import numpy as np


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")  # files only: works with no display
    import matplotlib.pyplot as plt

    return plt


def plot_paths(paths: dict, title: str = "", length_unit: str = "m"):
    """Figure of each path's trace colored by curvature (top) and curvature against arc length.

    paths: name -> tread.Path. length_unit: "m" or "in" for the axes (the data is in meters).
    Returns the matplotlib Figure.
    """
    from matplotlib.collections import LineCollection

    plt = _pyplot()
    scale = 1.0 if length_unit == "m" else 1.0 / 0.0254
    fig, (ax_xy, ax_k) = plt.subplots(2, 1, figsize=(8.0, 9.0), height_ratios=[3, 1.3])
    all_k = np.concatenate([np.abs(p.curvature) for p in paths.values()]) if paths else np.zeros(1)
    k_max = max(float(np.percentile(all_k, 99.5)), 1e-6)
    norm = plt.Normalize(-k_max, k_max)
    line = None
    for name, path in paths.items():
        x, y, k = path.x * scale, path.y * scale, path.curvature
        segments = np.stack([np.column_stack([x[:-1], y[:-1]]), np.column_stack([x[1:], y[1:]])], axis=1)
        line = LineCollection(segments, cmap="coolwarm", norm=norm, linewidths=3)
        line.set_array(0.5 * (k[:-1] + k[1:]))
        ax_xy.add_collection(line)
        knots = [path.sample(s) for s in path.knot_s]
        if knots:
            ax_xy.plot([q.x * scale for q in knots], [q.y * scale for q in knots], "ko", ms=4)
        ax_xy.annotate(("◀ " if path.reversed else "") + name, (x[0], y[0]), textcoords="offset points",
                       xytext=(4, 6), fontsize=9)
        ax_k.plot(path.s * scale, k, label=name)
    ax_xy.autoscale()
    ax_xy.set_aspect("equal", adjustable="datalim")
    ax_xy.set_xlabel(f"x ({length_unit})")
    ax_xy.set_ylabel(f"y ({length_unit})")
    ax_xy.grid(alpha=0.3)
    if line is not None:
        fig.colorbar(line, ax=ax_xy, label="curvature (1/m)", shrink=0.8)
    ax_k.set_xlabel(f"arc length s ({length_unit})")
    ax_k.set_ylabel("curvature (1/m)")
    ax_k.grid(alpha=0.3)
    ax_k.legend(fontsize=8)
    fig.suptitle(title or "paths")
    fig.tight_layout()
    return fig


def close(fig) -> None:
    """Release a figure's memory."""
    _pyplot().close(fig)


def plot_trajectory(samples: dict, title: str = ""):
    """Velocity, acceleration, curvature and wheel speeds against time.

    samples: dict of equal-length float64 arrays with keys t, velocity, acceleration, curvature,
    left_velocity, right_velocity (as Trajectory.sample_many returns). Returns the Figure.
    """
    plt = _pyplot()
    fig, axes = plt.subplots(4, 1, figsize=(8.0, 9.0), sharex=True)
    t = samples["t"]
    axes[0].plot(t, samples["velocity"], color="tab:blue")
    axes[0].set_ylabel("velocity (m/s)")
    axes[1].plot(t, samples["acceleration"], color="tab:orange")
    axes[1].set_ylabel("acceleration (m/s²)")
    axes[2].plot(t, samples["curvature"], color="tab:green")
    axes[2].set_ylabel("curvature (1/m)")
    axes[3].plot(t, samples["left_velocity"], label="left")
    axes[3].plot(t, samples["right_velocity"], label="right")
    axes[3].set_ylabel("wheel speed (m/s)")
    axes[3].legend(fontsize=8)
    axes[3].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(title or "trajectory")
    fig.tight_layout()
    return fig


def plot_simulation(path, telemetry: dict, title: str = "", lookahead_every: int = 10, markers=()):
    """A closed-loop run: the path, the driven trace (true pose) and the lookahead points, the
    cross-track error, and target against measured wheel speeds over time.

    telemetry: a tread.simulate result's telemetry (keys time, true_x, true_y,
    true_cross_track_error, left/right_target_velocity, left/right_measured_velocity and, from
    tread's follower, lookahead_x, lookahead_y). markers: (name, time s, ...) of each event
    marker fired (tread.cli.marker_firings), drawn where the robot was and as lines in time.
    Returns the Figure.
    """
    plt = _pyplot()
    fig = plt.figure(figsize=(9.0, 10.0))
    grid = fig.add_gridspec(3, 1, height_ratios=[2.2, 1, 1])
    ax_xy = fig.add_subplot(grid[0])
    ax_xy.plot(path.x, path.y, color="0.6", lw=5, alpha=0.5, label="path")
    ax_xy.plot(telemetry["true_x"], telemetry["true_y"], color="tab:red", lw=1.2, label="driven (truth)")
    if "lookahead_x" in telemetry:
        lx = telemetry["lookahead_x"][::lookahead_every]
        ly = telemetry["lookahead_y"][::lookahead_every]
        ax_xy.plot(lx, ly, ".", color="tab:purple", ms=3, label="lookahead points")
    ax_xy.plot(telemetry["true_x"][:1], telemetry["true_y"][:1], "o", color="tab:red", ms=5)
    import numpy as np

    marker_ticks = [(name, min(int(np.searchsorted(telemetry["time"], when)), len(telemetry["time"]) - 1), when)
                    for name, when, *_ in markers]
    for k, (name, tick, _) in enumerate(marker_ticks):
        x, y = telemetry["true_x"][tick], telemetry["true_y"][tick]
        ax_xy.plot([x], [y], "D", color="tab:orange", ms=6, label="event markers" if k == 0 else None)
        ax_xy.annotate(name, (x, y), textcoords="offset points", xytext=(5, 5), fontsize=8, color="tab:orange")
    ax_xy.set_aspect("equal", adjustable="datalim")
    ax_xy.set_xlabel("x (m)")
    ax_xy.set_ylabel("y (m)")
    ax_xy.grid(alpha=0.3)
    ax_xy.legend(fontsize=8)
    t = telemetry["time"]
    ax_e = fig.add_subplot(grid[1])
    ax_e.plot(t, 100.0 * telemetry["true_cross_track_error"], color="tab:red")
    ax_e.axhline(0.0, color="0.5", lw=0.8)
    ax_e.set_ylabel("cross-track error (cm)")
    ax_e.grid(alpha=0.3)
    ax_w = fig.add_subplot(grid[2], sharex=ax_e)
    for side, color in (("left", "tab:blue"), ("right", "tab:green")):
        ax_w.plot(t, telemetry[f"{side}_target_velocity"], "--", color=color, lw=1, label=f"{side} target")
        ax_w.plot(t, telemetry[f"{side}_measured_velocity"], color=color, lw=1, label=f"{side} measured")
    for _, _, when in marker_ticks:
        for axis in (ax_e, ax_w):
            axis.axvline(when, color="tab:orange", lw=0.8, ls=":")
    ax_w.set_ylabel("wheel speed (m/s)")
    ax_w.set_xlabel("time (s)")
    ax_w.grid(alpha=0.3)
    ax_w.legend(fontsize=7, ncol=2)
    fig.suptitle(title or "simulation")
    fig.tight_layout()
    return fig


_TARGET_STEPS = ("move_to_point", "move_to_pose", "turn_to_point")


def _routine_targets(ax, steps, scale: float) -> None:
    """Number each motion step's target where it is on the field (points, poses with an arrow)."""
    import math

    from .route_routine import walk

    for index, step in enumerate(walk(steps)):
        fields = step.fields
        if step.step not in _TARGET_STEPS:
            continue
        x, y = fields["x"] * scale, fields["y"] * scale
        ax.plot([x], [y], "x" if step.step == "turn_to_point" else "o", color="tab:purple", ms=6)
        if "heading" in fields:
            length = 0.15 * scale
            ax.annotate("", (x + length * math.cos(fields["heading"]), y + length * math.sin(fields["heading"])),
                        (x, y), arrowprops={"arrowstyle": "->", "color": "tab:purple"})
        ax.annotate(f"{index} {step.step}", (x, y), textcoords="offset points", xytext=(5, -10), fontsize=7,
                    color="tab:purple")


def plot_routine_plans(plans: dict, steps, start, title: str = "", length_unit: str = "m"):
    """A routine's plans on the field: each followed path's trajectory in routine order, colored
    by planned speed and labelled with its order, the start pose, and the targets of the motions
    planned when they start (move_to_point, move_to_pose, turn_to_point), numbered by step
    (depth first, as RoutineRecord.steps). plans: name -> tread.route_run.FollowPlan. Returns the Figure."""
    import math

    from matplotlib.collections import LineCollection

    plt = _pyplot()
    scale = 1.0 if length_unit == "m" else 1.0 / 0.0254
    fig, ax = plt.subplots(figsize=(9.0, 7.5))
    sampled = {name: plan.trajectory.sample_many(np.linspace(0.0, plan.trajectory.duration, 400))
               for name, plan in plans.items()}
    top = max([float(np.max(np.abs(s["velocity"]))) for s in sampled.values()] + [1e-6])
    norm = plt.Normalize(0.0, top)
    line = None
    for order, (name, plan) in enumerate(plans.items(), start=1):
        samples = sampled[name]
        x, y, v = samples["x"] * scale, samples["y"] * scale, np.abs(samples["velocity"])
        segments = np.stack([np.column_stack([x[:-1], y[:-1]]), np.column_stack([x[1:], y[1:]])], axis=1)
        line = LineCollection(segments, cmap="viridis", norm=norm, linewidths=3)
        line.set_array(0.5 * (v[:-1] + v[1:]))
        ax.add_collection(line)
        ax.annotate(f"{order}. {name} ({plan.trajectory.duration:.2f} s)", (x[0], y[0]), textcoords="offset points",
                    xytext=(4, 6), fontsize=8)
    sx, sy, sh = start
    ax.plot([sx * scale], [sy * scale], "s", color="black", ms=7, label="start")
    ax.annotate("", (sx * scale + 0.2 * scale * math.cos(sh), sy * scale + 0.2 * scale * math.sin(sh)),
                (sx * scale, sy * scale), arrowprops={"arrowstyle": "->", "color": "black"})
    _routine_targets(ax, steps, scale)
    ax.autoscale()
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(f"x ({length_unit})")
    ax.set_ylabel(f"y ({length_unit})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    if line is not None:
        fig.colorbar(line, ax=ax, label="planned speed (m/s)", shrink=0.8)
    fig.suptitle(title or "routine plans")
    fig.tight_layout()
    return fig


def plot_routine_run(run, steps, title: str = "", length_unit: str = "m"):
    """A simulated routine (tread.route_run.RoutineRun): the followed paths, the driven trace
    (truth) and the estimate with each event where it fired (top); each step's span in time by
    depth with the events (middle); the wheel voltages (bottom). Returns the Figure."""
    import math

    plt = _pyplot()
    scale = 1.0 if length_unit == "m" else 1.0 / 0.0254
    telemetry, record = run.telemetry, run.record
    fig = plt.figure(figsize=(9.0, 11.0))
    grid = fig.add_gridspec(3, 1, height_ratios=[2.4, 1.1, 0.9])
    ax = fig.add_subplot(grid[0])
    for k, plan in enumerate(run.plans.values()):
        ax.plot(np.asarray(plan.path.x) * scale, np.asarray(plan.path.y) * scale, color="0.6", lw=5, alpha=0.5,
                label="followed paths" if k == 0 else None)
    ax.plot(telemetry["true_x"] * scale, telemetry["true_y"] * scale, color="tab:red", lw=1.3, label="driven (truth)")
    ax.plot(telemetry["x"] * scale, telemetry["y"] * scale, color="tab:blue", lw=0.8, ls="--", label="estimate")
    ax.plot([run.start[0] * scale], [run.start[1] * scale], "s", color="black", ms=6, label="start")
    times = telemetry["time"]
    for k, event in enumerate(record.events):
        tick = min(int(np.searchsorted(times, event.time)), len(times) - 1) if len(times) else 0
        if not len(times):
            break
        x, y = telemetry["true_x"][tick] * scale, telemetry["true_y"][tick] * scale
        ax.plot([x], [y], "D", color="tab:orange", ms=5, label="events" if k == 0 else None)
        ax.annotate(record.event_name(event), (x, y), textcoords="offset points", xytext=(5, 5), fontsize=7,
                    color="tab:orange")
    _routine_targets(ax, steps, scale)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(f"x ({length_unit})")
    ax.set_ylabel(f"y ({length_unit})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax_steps = fig.add_subplot(grid[1])
    end = float(times[-1]) if len(times) else 0.0
    for row, step in enumerate(record.steps):
        if math.isnan(step.started):
            continue
        finished = end if math.isnan(step.finished) else step.finished
        ax_steps.barh(row, max(finished - step.started, end * 0.003), left=step.started, height=0.7,
                      color="tab:green" if step.name not in ("wait", "wait_until", "wait_until_done", "command",
                                                             "parallel", "cancel_all") else "0.7")
        ax_steps.annotate("  " * step.depth + f"{step.index} {step.name}", (step.started, row), fontsize=6,
                          va="center", xytext=(2, 0), textcoords="offset points")
    for event in record.events:
        ax_steps.axvline(event.time, color="tab:orange", lw=0.8, ls=":")
    ax_steps.invert_yaxis()
    ax_steps.set_yticks([])
    ax_steps.set_ylabel("steps")
    ax_steps.grid(alpha=0.3, axis="x")
    ax_v = fig.add_subplot(grid[2], sharex=ax_steps)
    ax_v.plot(times, telemetry["left_voltage"], color="tab:blue", lw=0.8, label="left")
    ax_v.plot(times, telemetry["right_voltage"], color="tab:green", lw=0.8, label="right")
    ax_v.set_ylabel("voltage (V)")
    ax_v.set_xlabel("time (s)")
    ax_v.grid(alpha=0.3)
    ax_v.legend(fontsize=7)
    fig.suptitle(title or "routine")
    fig.tight_layout()
    return fig
