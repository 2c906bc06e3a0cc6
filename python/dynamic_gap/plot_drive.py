"""Figure of a closed-loop drive, in the world frame: walls, the agents' tracks, the robot's
path coloured by time, and at a few instants the candidate and chosen trajectories."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 - the backend must be chosen first
import numpy as np  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def plot_drive(scene, result, goal, path: str | Path, rate: float, snapshots: int = 3,
               title: str = "") -> Path:
    fig, ax = plt.subplots(figsize=(10, 7))
    for w in scene.walls:
        ends = np.array([w.start, w.end], dtype=float)
        ax.plot(ends[:, 0], ends[:, 1], color="0.3", lw=2.5, solid_capstyle="round")
    route = np.array([(x, y) for x, y, _ in result.path])
    times = np.arange(len(route)) / rate
    sc = ax.scatter(route[:, 0], route[:, 1], c=times, cmap="viridis", s=8, zorder=4, label="robot path")
    fig.colorbar(sc, ax=ax, label="time (s)")
    picks = np.linspace(0, len(route) - 1, snapshots + 2)[1:-1].astype(int)
    for disc in scene.discs:
        track = np.array([disc.center_at(t) for t in times])
        ax.plot(track[:, 0], track[:, 1], ls="--", color="tab:red", lw=1, alpha=0.6)
        for k in picks:
            ax.add_patch(Circle(disc.center_at(times[k]), disc.radius, fc="tab:red", alpha=0.25, ec="tab:red"))
    for n, k in enumerate(picks):
        for c in result.candidates[k]:
            ax.plot(c[:, 0], c[:, 1], color="tab:gray", lw=0.8, alpha=0.7,
                    label="candidates" if n == 0 and c is result.candidates[k][0] else None)
        ch = result.chosen[k]
        if len(ch):
            ax.plot(ch[:, 0], ch[:, 1], color="tab:orange", lw=2, label="chosen" if n == 0 else None)
        x, y, _ = result.path[k]
        ax.add_patch(Circle((x, y), 0.2, fill=False, ec="k", lw=1.2))
        ax.annotate(f"t={times[k]:.1f}s", (x, y), textcoords="offset points", xytext=(6, 8), fontsize=8)
    ax.plot(*goal, marker="*", ms=16, color="gold", mec="k", ls="none", label="goal")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    outcome = "reached" if result.reached else "not reached"
    ax.set_title(title or f"{outcome} in {result.time:.1f} s, {result.collisions} contacts, "
                 f"min clearance {result.min_clearance:.2f} m")
    ax.legend(loc="upper left", fontsize=8)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path
