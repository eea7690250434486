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
