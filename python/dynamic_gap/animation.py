"""GIF of a ``run``: the world, the agents, the scan, the gaps, the gap tubes (present and
predicted), the gap goals, the candidate and chosen trajectories, like the paper's figures.

Drawn with matplotlib (Agg) one frame at a time into Pillow images, so the GIF's palette,
frame duration and loop are under our control and no ffmpeg/imagemagick is needed.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 - the backend must be chosen first
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402
from PIL import Image  # noqa: E402

from dynamic_gap.run_frames import RunFrame  # noqa: E402

COLOURS = {
    "wall": "0.3", "agent": "tab:red", "robot": "k", "scan": "tab:blue", "gap": "tab:orange",
    "raw_gap": "0.55", "tube_open": "tab:green", "tube_closed": "tab:red", "ungap": "tab:purple",
    "goal": "gold", "candidate": "0.5", "chosen": "tab:orange", "waypoint": "tab:cyan", "path": "0.6",
    "surface": "tab:brown",
}


#: Colours per GIF frame: 64 merged the legend's purple and grey; 128 keeps them apart.
PALETTE_COLOURS = 128


def _bounds(segments: np.ndarray, frames: list[RunFrame], margin: float = 0.6):
    pts = [segments[:, :2], segments[:, 2:]] if len(segments) else []
    pts += [np.array([f.pose[:2] for f in frames])]
    allp = np.vstack(pts)
    lo, hi = allp.min(axis=0) - margin, allp.max(axis=0) + margin
    return lo, hi


def _legend_handles():
    c = COLOURS
    return [
        Line2D([], [], color=c["scan"], marker=".", ls="none", label="scan"),
        Line2D([], [], color=c["gap"], lw=2.5, label="gap (manipulated)"),
        Line2D([], [], color=c["tube_open"], lw=1.2, label="predicted gap (open)"),
        Line2D([], [], color=c["tube_closed"], lw=1.2, ls="--", label="predicted gap (closed)"),
        Line2D([], [], color=c["ungap"], lw=2.5, label="receding ungap"),
        Line2D([], [], color=c["goal"], marker="*", mec="k", ls="none", ms=9, label="gap goal"),
        Line2D([], [], color=c["candidate"], lw=0.9, label="candidates"),
        Line2D([], [], color=c["chosen"], lw=2.2, label="chosen"),
        Line2D([], [], color=c["surface"], marker=r"$\rightarrow$", ms=10, ls="none",
               label="moving surface (velocity x 1 s)"),
    ]


def draw_frame(ax, frame: RunFrame, segments: np.ndarray, global_path: np.ndarray, goal, title: str) -> None:
    """One frame on a cleared axis (world frame)."""
    c = COLOURS
    ax.add_collection(LineCollection(segments.reshape(-1, 2, 2), colors=c["wall"], linewidths=2.0))
    if len(global_path):
        ax.plot(global_path[:, 0], global_path[:, 1], ls=":", color=c["path"], lw=1.0)
    ax.plot(*goal, marker="*", ms=16, color=c["goal"], mec="k", ls="none", zorder=6)
    if len(frame.scan_points):
        ax.scatter(frame.scan_points[:, 0], frame.scan_points[:, 1], s=1.5, c=c["scan"], zorder=3, lw=0)
    for p, r in zip(frame.agents, frame.agent_radii):
        ax.add_patch(Circle(p, r, fc=c["agent"], alpha=0.45, ec=c["agent"], zorder=4))
    # predicted gaps: later ones fainter, closed ones dashed red
    for tube in frame.predicted:
        horizon = max((g.time for g in tube), default=1.0) or 1.0
        for g in tube[1:]:
            alpha = 0.65 * (1.0 - 0.8 * g.time / horizon)
            colour = c["tube_open"] if g.available else c["tube_closed"]
            ax.plot([g.right[0], g.left[0]], [g.right[1], g.left[1]], color=colour, lw=1.0, alpha=alpha,
                    ls="-" if g.available else "--", zorder=3)
    for right, left in frame.gaps:
        ax.plot([right[0], left[0]], [right[1], left[1]], color=c["raw_gap"], lw=1.0, zorder=4)
    for right, left in frame.manipulated:
        ax.plot([right[0], left[0]], [right[1], left[1]], color=c["gap"], lw=2.5, zorder=5)
        ax.plot(*right, "o", color="tab:green", ms=4, zorder=6)
        ax.plot(*left, "o", color="tab:red", ms=4, zorder=6)
    for a, b, receding in frame.ungaps:
        if receding:
            ax.plot([a[0], b[0]], [a[1], b[1]], color=c["ungap"], lw=2.5, zorder=5)
    for centroid, velocity in frame.moving_surfaces:
        ax.annotate("", xy=centroid + velocity, xytext=centroid, zorder=6,
                    arrowprops=dict(arrowstyle="->", color=c["surface"], lw=1.6))
    for cand in frame.candidates:
        ax.plot(cand[:, 0], cand[:, 1], color=c["candidate"], lw=0.9, alpha=0.8, zorder=5)
    if len(frame.chosen):
        ax.plot(frame.chosen[:, 0], frame.chosen[:, 1], color=c["chosen"], lw=2.2, zorder=7)
    for g in frame.goals:
        ax.plot(*g, marker="*", ms=9, color=c["goal"], mec="k", mew=0.5, ls="none", zorder=7)
    ax.plot(*frame.waypoint, marker="x", ms=7, color=c["waypoint"], mew=2, zorder=7)
    x, y, yaw = frame.pose
    ax.add_patch(Circle((x, y), 0.2, fc="none" if not frame.in_contact else "tab:red",
                        ec=c["robot"], lw=1.6, zorder=8))
    ax.plot([x, x + 0.3 * np.cos(yaw)], [y, y + 0.3 * np.sin(yaw)], color=c["robot"], lw=1.6, zorder=8)
    ax.set_title(f"{title}\nt = {frame.time:5.1f} s   {frame.status}   contacts: "
                 f"{frame.static_contacts} static, {frame.agent_contacts} agent", fontsize=9)


def render_gif(frames: list[RunFrame], segments, global_path, goal, path: str | Path, title: str,
               frame_seconds: float, width_inches: float = 9.0, dpi: int = 72) -> Path:
    """Writes the GIF; each frame lasts ``frame_seconds`` (real-time playback when that is
    the simulated time between frames)."""
    if not frames:
        raise ValueError("render_gif needs at least one frame")
    segments = np.asarray(segments, dtype=float).reshape(-1, 4)
    global_path = np.asarray(global_path, dtype=float).reshape(-1, 2)
    lo, hi = _bounds(segments, frames)
    aspect = (hi[1] - lo[1]) / max(hi[0] - lo[0], 1e-6)
    height = min(max(width_inches * aspect + 1.6, 3.2), 9.0)
    fig, ax = plt.subplots(figsize=(width_inches, height))
    images = []
    for frame in frames:
        ax.cla()
        draw_frame(ax, frame, segments, global_path, goal, title)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.legend(handles=_legend_handles(), loc="upper center", bbox_to_anchor=(0.5, -0.04), ncol=4,
                  fontsize=7, frameon=False)
        if not images:
            fig.tight_layout()
        fig.canvas.draw()
        rgba = np.asarray(fig.canvas.buffer_rgba())
        images.append(Image.fromarray(rgba[:, :, :3]).quantize(colors=PALETTE_COLOURS))
    plt.close(fig)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    images[0].save(path, save_all=True, append_images=images[1:], duration=int(round(1000 * frame_seconds)),
                   loop=0, optimize=True)
    return path
