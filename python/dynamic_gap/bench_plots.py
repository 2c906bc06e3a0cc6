"""Figures of the environment and scenario benchmarks, like the paper's (Experiment Three
and Five): stacked outcome bars per planner per environment, collision counts of the trials
that had collisions, time to goal of successful trials, time in personal space against
success rate."""

from __future__ import annotations

from pathlib import Path

import numpy as np

COLORS = {"success": "#2ca02c", "timeout": "#f1c40f", "failed": "#ff7f0e", "failed_timeout": "#d62728"}
LABELS = {"success": "success", "timeout": "time out", "failed": "failure", "failed_timeout": "failure and time out"}


def _groups(rows: list[dict]) -> list[tuple[str, int]]:
    seen = []
    for r in rows:
        if (r["env"], r["agents"]) not in seen:
            seen.append((r["env"], r["agents"]))
    return seen


def _label(r: dict) -> str:
    model = r.get("agent_model", "open_loop")
    return f"{r['planner']}\n{r['robot']}" + ("" if model == "open_loop" else f"\n{model}")


def _grid(plt, n: int, height: float = 3.2):
    cols = min(n, 2)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, height * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def save_plots(rows: list[dict], stem: Path) -> list[Path]:
    """Writes <stem>_outcomes.png, _collisions.png, _time_to_goal.png, _personal_space.png."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    groups = _groups(rows)
    saved = []

    def finish(fig, name):
        fig.tight_layout()
        path = stem.with_name(f"{stem.name}_{name}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        saved.append(path)

    # outcomes: stacked percentages
    fig, axes = _grid(plt, len(groups))
    for ax, (env, agents) in zip(axes, groups):
        sel = [r for r in rows if r["env"] == env and r["agents"] == agents]
        x = np.arange(len(sel))
        bottom = np.zeros(len(sel))
        for k in COLORS:
            pct = np.array([100.0 * r[k] / max(r["trials"], 1) for r in sel])
            ax.bar(x, pct, bottom=bottom, color=COLORS[k], label=LABELS[k], width=0.7)
            bottom += pct
        ax.set_xticks(x, [_label(r) for r in sel], fontsize=7)
        ax.set_ylim(0, 100)
        ax.set_ylabel("trials (%)")
        ax.set_title(f"{env}, {agents} agents")
    axes[0].legend(fontsize=7, loc="lower left")
    finish(fig, "outcomes")

    # collision counts among trials with collisions
    fig, axes = _grid(plt, len(groups))
    for ax, (env, agents) in zip(axes, groups):
        sel = [r for r in rows if r["env"] == env and r["agents"] == agents]
        for i, r in enumerate(sel):
            c = r.get("collisions_per_failed_trial", [])
            if c:
                ax.boxplot([c], positions=[i], widths=0.5)
                ax.plot(np.full(len(c), i) + np.linspace(-0.15, 0.15, len(c)), c, ".", color="#d62728", alpha=0.6)
        ax.set_xticks(np.arange(len(sel)), [_label(r) for r in sel], fontsize=7)
        ax.set_xlim(-0.6, len(sel) - 0.4)
        ax.set_ylabel("collisions per failed trial")
        ax.set_title(f"{env}, {agents} agents")
    finish(fig, "collisions")

    # time to goal of successful trials
    fig, axes = _grid(plt, len(groups))
    for ax, (env, agents) in zip(axes, groups):
        sel = [r for r in rows if r["env"] == env and r["agents"] == agents]
        t = [r["mean_time_to_goal"] if r["mean_time_to_goal"] is not None else 0.0 for r in sel]
        ax.bar(np.arange(len(sel)), t, color="#1f77b4", width=0.7)
        ax.set_xticks(np.arange(len(sel)), [_label(r) for r in sel], fontsize=7)
        ax.set_ylabel("mean time to goal, successes (s)")
        ax.set_title(f"{env}, {agents} agents")
    finish(fig, "time_to_goal")

    # time in personal space against success rate (trials with agents)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    markers = dict(zip(sorted({r["env"] for r in rows}), "osD^v<>"))
    for r in rows:
        if r["agents"] == 0 or r["time_in_personal_space"] is None:
            continue
        rate = 100.0 * r["success"] / max(r["trials"], 1)
        ax.scatter(rate, r["time_in_personal_space"], marker=markers[r["env"]], s=40)
        ax.annotate(f"{r['planner']} {r['robot'][:4]} ({r['env']})", (rate, r["time_in_personal_space"]),
                    fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("success rate (%)")
    ax.set_ylabel("time in personal space, successes (s)")
    ax.set_xlim(-5, 105)
    ax.set_title("time in personal space (0.5 m) vs success")
    finish(fig, "personal_space")
    return saved
