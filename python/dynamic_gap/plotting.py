"""Figures of the pipeline's state, drawn in the robot frame (matplotlib, Agg backend).

The figure is for people checking that perception makes sense: the scan, the true
obstacles, every gap as a shaded wedge with its two end points, the tracked gap-only
velocities next to the true disc velocities, and the ungaps.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 - the backend must be chosen first
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from dynamic_gap._core import GapKind  # noqa: E402

GAP_COLOURS = {"radial": "tab:orange", "swept": "tab:green"}
ARROW_SECONDS = 1.0  # a velocity arrow shows the displacement over this long (m per m/s)


def wedge_outline(right: np.ndarray, left: np.ndarray, samples: int = 40) -> np.ndarray:
    """Outline of the free region of a gap: robot, right point, counter-clockwise arc with
    the range interpolated to the left point. Works for spans above pi, unlike a triangle."""
    rb, lb = math.atan2(right[1], right[0]), math.atan2(left[1], left[0])
    span = (lb - rb) % (2.0 * math.pi)
    s = np.linspace(0.0, 1.0, samples)
    ranges = (1.0 - s) * np.linalg.norm(right) + s * np.linalg.norm(left)
    ang = rb + s * span
    arc = np.stack([ranges * np.cos(ang), ranges * np.sin(ang)], axis=1)
    return np.vstack([[0.0, 0.0], arc])


def _draw_world(ax, scene, frame) -> None:
    for w in scene.walls:
        ends = frame.pose.to_body(np.array([w.start, w.end], dtype=float))
        ax.plot(ends[:, 0], ends[:, 1], color="0.35", lw=2.5, solid_capstyle="round", zorder=2)
    for c, r in zip(frame.disc_centers, frame.disc_radii):
        ax.add_patch(Circle(c, r, fc="0.85", ec="0.35", lw=1.5, zorder=2))


def _draw_scan(ax, frame) -> None:
    s = frame.scan
    r = np.asarray(s.ranges)
    b = s.angle_min + s.angle_increment * np.arange(len(r))
    hit = np.isfinite(r) & (r < s.range_max)
    ax.scatter(r[hit] * np.cos(b[hit]), r[hit] * np.sin(b[hit]), s=3, c="tab:blue", zorder=3, label="scan returns")
    ax.add_patch(Circle((0.0, 0.0), s.range_max, fill=False, ls=":", ec="0.6", lw=1.0))


def _draw_gaps(ax, gaps) -> None:
    labelled = set()
    for k, gap in enumerate(gaps):
        kind = "radial" if gap.kind == GapKind.RADIAL else "swept"
        colour = GAP_COLOURS[kind]
        right, left = np.asarray(gap.right.position), np.asarray(gap.left.position)
        label = None if kind in labelled else f"{kind} gap"
        labelled.add(kind)
        ax.add_patch(Polygon(wedge_outline(right, left), closed=True, fc=colour, alpha=0.15, ec="none", zorder=1))
        ax.plot(*np.stack([right, left]).T, color=colour, lw=2.0, zorder=4, label=label)
        ax.plot(*right, marker="v", color="tab:red", ms=8, zorder=5)
        ax.plot(*left, marker="^", color="tab:purple", ms=8, zorder=5)
        for p in (gap.right, gap.left):
            _label_point(ax, np.asarray(p.position), f"#{p.track_id}")
        mid = 0.5 * (right + left)
        ax.annotate(f"g{k}", mid, fontsize=10, color=colour, fontweight="bold", ha="center", va="center",
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec=colour, alpha=0.85), zorder=9)


def _label_point(ax, position: np.ndarray, text: str) -> None:
    """Track id just outside the point (away from the robot), where the scan does not hide it."""
    out = position + 0.25 * position / max(np.linalg.norm(position), 1e-9)
    ax.annotate(text, out, fontsize=7, color="0.2", ha="center", va="center", zorder=9)


def _draw_velocities(ax, gaps, frame) -> None:
    pts = [(np.asarray(p.position), np.asarray(p.velocity)) for g in gaps for p in (g.right, g.left)]
    if pts:
        pos, vel = (np.array(x) for x in zip(*pts))
        ax.quiver(pos[:, 0], pos[:, 1], vel[:, 0], vel[:, 1], angles="xy", scale_units="xy",
                  scale=1.0 / ARROW_SECONDS, color="black", width=0.004, zorder=6,
                  label=f"tracked gap-only velocity ({ARROW_SECONDS:g} s)")
    if len(frame.disc_centers):
        c, v = frame.disc_centers, frame.disc_velocities
        ax.quiver(c[:, 0], c[:, 1], v[:, 0], v[:, 1], angles="xy", scale_units="xy",
                  scale=1.0 / ARROW_SECONDS, color="tab:cyan", width=0.006, zorder=6,
                  label="true disc velocity")


def _draw_ungaps(ax, gaps, ungaps) -> None:
    for i, u in enumerate(ungaps):
        a = np.asarray(gaps[u.right.gap].point(u.right.side).position)
        b = np.asarray(gaps[u.left.gap].point(u.left.side).position)
        colour = "crimson" if u.receding else "darkgoldenrod"
        label = "receding ungap" if u.receding else "ungap (not receding)"
        ax.plot(*np.stack([a, b]).T, color=colour, lw=6, alpha=0.6, solid_capstyle="round", zorder=4,
                label=label if i == 0 else None)


def _draw_robot(ax) -> None:
    ax.add_patch(Circle((0.0, 0.0), 0.2, fc="white", ec="black", lw=1.5, zorder=7))
    ax.arrow(0.0, 0.0, 0.35, 0.0, width=0.03, color="black", zorder=8)


def plot_perception(scene, frame, output, path: str | Path, title: str | None = None, note: str = "") -> Path:
    """Saves a PNG of one frame in the robot frame (x forward, y left) and returns its path.
    ``note`` is printed under the legend (e.g. the velocity check of the run)."""
    fig, ax = plt.subplots(figsize=(12.5, 9), dpi=100)
    _draw_world(ax, scene, frame)
    _draw_scan(ax, frame)
    _draw_gaps(ax, output.gaps)
    _draw_ungaps(ax, output.gaps, output.ungaps)
    _draw_velocities(ax, output.gaps, frame)
    _draw_robot(ax)
    ax.plot([], [], "v", color="tab:red", label="right gap point")
    ax.plot([], [], "^", color="tab:purple", label="left gap point")
    lim = frame.scan.range_max * 1.08
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.set_xlabel("x, robot forward (m)")
    ax.set_ylabel("y, robot left (m)")
    n_gaps, n_ungaps = len(output.gaps), len(output.ungaps)
    ax.set_title(title or f"perception at t = {frame.time:.2f} s: {n_gaps} gap(s), {n_ungaps} ungap(s), robot frame")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=9, borderaxespad=0.0)
    if note:
        ax.text(1.02, 0.45, note, transform=ax.transAxes, fontsize=8, family="monospace", va="top")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path)
    plt.close(fig)
    return path
