"""Experiment Three [paper: Simulation Benchmarking]: the planner modes in the Empty,
Factory and Hospital environments, with and without agents, in the embedded simulator.

Each trial pairs one of an environment's five starts with one of its five goals (25 trials),
drives the robot with one planner mode and robot model for at most the time limit (180 s),
and classifies the outcome as success, timeout, failed (reached the goal but collided) or
failed_timeout (see :mod:`dynamic_gap.metrics`). The trial seed depends on the environment's
start and goal and ``--seed`` only, so every planner and robot meets the same agents and the
same scan noise. With no options this is the whole protocol: 3 environments x {0, 15}
agents x 4 planners x 2 robots x 25 trials = 1,200 trials, on every core.

Writes JSON ``{"results": [{"env", "agents", "planner", "robot", "trials", "success",
"timeout", "failed", "failed_timeout", "collisions", "mean_time_to_goal",
"time_in_personal_space", ...}], "trials": [...]}`` (counts are trials, ``collisions``
too: trials with at least one contact; ``collision_events`` counts the contacts; times in
seconds, means over successful trials) and PNG plots next to it.

Usage::

    python3 -m dynamic_gap bench envs                       # the whole protocol
    python3 -m dynamic_gap bench envs --envs factory --agents 15 --planners dgap+ --robots holonomic
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

from dynamic_gap import bench_backend
from dynamic_gap.metrics import OUTCOMES, summarize
from dynamic_gap.modes import PLANNERS, ROBOTS
from dynamic_gap.scenarios import ENVIRONMENTS, load_scenario
from dynamic_gap.sim.reactive import AGENT_MODELS
from dynamic_gap.trial import TrialSpec, run_spec


def add_common_arguments(p: argparse.ArgumentParser, default_json: str, default_trials: int | None) -> None:
    """Options shared by ``bench envs`` and ``bench scenarios``."""
    p.add_argument("--planners", nargs="+", choices=PLANNERS, default=list(PLANNERS), help="planner modes")
    p.add_argument("--robots", "--robot", nargs="+", choices=list(ROBOTS), default=list(ROBOTS), help="robot models")
    p.add_argument("--trials", type=int, default=default_trials,
                   help="trials per environment (the first N start/goal pairs; default all)")
    p.add_argument("--seed", type=int, default=0, help="base seed of agents' speed noise and scan noise")
    p.add_argument("--seeds", type=parse_seeds, default=None,
                   help="several base seeds in one run and one table, e.g. 0-4 or 0,2,5 (replaces --seed)")
    p.add_argument("--agent-models", nargs="+", choices=AGENT_MODELS, default=["open_loop"],
                   help="open_loop: agents walk their routes whatever the robot does (the paper's protocol); "
                        "reacting: they see the robot and give way (social force, dynamic_gap.sim.reactive)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="parallel processes (default every core)")
    bench_backend.add_arguments(p)
    p.add_argument("--time-limit", type=float, default=None, help="seconds per trial (default the scenario's)")
    p.add_argument("--rate", type=float, default=10.0, help="planning rate (Hz)")
    p.add_argument("--json", type=Path, default=Path(default_json), help="result file; plots are saved next to it")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def add_arguments(p: argparse.ArgumentParser, default_json: str = "out/bench_envs.json") -> None:
    p.add_argument("--envs", nargs="+", choices=ENVIRONMENTS, default=list(ENVIRONMENTS), help="environments")
    p.add_argument("--agents", nargs="+", type=int, default=[0, 15], help="agent counts (first N of the scenario's)")
    add_common_arguments(p, default_json, None)


def parse_seeds(text: str) -> list[int]:
    """``0-4`` -> [0, 1, 2, 3, 4]; ``0,2,5`` -> [0, 2, 5]; ranges and lists combine (``0-2,7``)."""
    seeds: list[int] = []
    try:
        for part in text.split(","):
            lo, sep, hi = part.strip().partition("-")
            first, last = int(lo), int(hi) if sep else int(lo)
            if last < first:
                raise ValueError
            seeds.extend(s for s in range(first, last + 1) if s not in seeds)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seeds must be like 0-4 or 0,2,5 (got {text!r})") from None
    return seeds


def base_seeds(args) -> list[int]:
    """The base seeds of a run: ``--seeds`` when given, else ``--seed``."""
    return args.seeds if args.seeds is not None else [args.seed]


def trial_seed(base: int, start: int, goal: int) -> int:
    """The same for every planner and robot on a given start and goal."""
    return base * 10007 + 100 * start + goal


def make_specs(scenarios: list[str], agent_counts: list[int | None], args, overrides: tuple = ()) -> list[TrialSpec]:
    """The trials of a run; `overrides` (((dotted parameter, value), ...)) go into every spec."""
    specs = []
    for name in scenarios:
        for agents in agent_counts:
            scenario = load_scenario(name, agents)
            pairs = scenario.trials()[: args.trials] if args.trials is not None else scenario.trials()
            for model in args.agent_models:
                for planner in args.planners:
                    for robot in args.robots:
                        for base in base_seeds(args):
                            for s, g in pairs:
                                specs.append(TrialSpec(name, agents, s, g, planner, robot, trial_seed(base, s, g),
                                                       args.time_limit, args.rate, model, overrides))
    return specs


class Progress:
    """A plain-text progress bar on stderr (redrawn in place on a terminal, a line per
    tenth otherwise)."""

    def __init__(self, total: int, title: str, enabled: bool = True, width: int = 30):
        self.total, self.title, self.enabled, self.width = total, title, enabled, width
        self.done, self.start = 0, time.monotonic()
        self.tty = sys.stderr.isatty()
        self._last_tenth = -1
        self.draw()

    def draw(self) -> None:
        if not self.enabled:
            return
        frac = self.done / self.total if self.total else 1.0
        elapsed = time.monotonic() - self.start
        eta = elapsed / self.done * (self.total - self.done) if self.done else 0.0
        bar = "#" * int(round(frac * self.width))
        line = (f"{self.title} [{bar:<{self.width}}] {self.done}/{self.total} trials, "
                f"{_clock(elapsed)} elapsed, {_clock(eta)} left")
        if self.tty:
            sys.stderr.write("\r" + line)
            sys.stderr.flush()
        elif int(frac * 10) != self._last_tenth:
            self._last_tenth = int(frac * 10)
            sys.stderr.write(line + "\n")

    def step(self) -> None:
        self.done += 1
        self.draw()

    def close(self) -> None:
        if self.enabled and self.tty:
            sys.stderr.write("\n")


def _clock(seconds: float) -> str:
    m, s = divmod(int(seconds), 60)
    h, m = divmod(m, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


def _preload(specs: list[TrialSpec]) -> None:
    """Loads every scenario and plans every global path in this process, so forked workers
    inherit them instead of each re-running A*."""
    for spec in {(s.scenario, s.agents, s.start, s.goal) for s in specs}:
        load_scenario(spec[0], spec[1]).global_path(spec[2], spec[3])


def run_specs(specs: list[TrialSpec], workers: int, title: str, progress: bool = True,
              backend: bench_backend.Backend | None = None) -> list:
    """Runs the trials on `backend` (default: `workers` local processes); returns
    (spec, metrics) in spec order."""
    backend = backend or bench_backend.Backend("local", workers)
    if backend.name == "local":
        _preload(specs)  # Dask workers plan their own paths (the same: A* is deterministic)
    bar = Progress(len(specs), title, progress)
    try:
        return bench_backend.map_ordered(run_spec, specs, backend, bar.step)
    finally:
        bar.close()


def aggregate(results: list, env_label=lambda s: s.scenario) -> list[dict]:
    """One row per (config overrides, env, agents, agent model, planner, robot), in
    first-seen order; rows of overridden trials carry their ``overrides``."""
    groups: dict = {}
    for spec, metrics in results:
        key = (spec.overrides, env_label(spec), spec.agents, spec.agent_model, spec.planner, spec.robot)
        groups.setdefault(key, []).append(metrics)
    rows = []
    for (overrides, env, agents, model, planner, robot), trials in groups.items():
        agents_count = agents if agents is not None else _agent_count(env)
        rows.append({**({"overrides": dict(overrides)} if overrides else {}),
                     "env": env, "agents": agents_count, "agent_model": model, "planner": planner, "robot": robot,
                     **summarize(trials)})
    return rows


def _agent_count(name: str) -> int:
    return len(load_scenario(name).agents)


def format_table(rows: list[dict]) -> str:
    """The result table; rows with config overrides get a column per overridden parameter first."""
    params = list(dict.fromkeys(k for r in rows for k in r.get("overrides", {})))
    shown = {p: [_value_text(r.get("overrides", {}).get(p, "-")) for r in rows] for p in params}
    widths = {p: max(len(p), *(len(v) for v in shown[p])) + 2 for p in params}
    head = ("".join(f"{p:<{widths[p]}}" for p in params) + f"{'env':<22}{'agents':>6}  {'model':<10}{'planner':<12}{'robot':<10}{'trials':>6}"
            f"{'succ':>6}{'95% CI':>12}{'tout':>6}{'fail':>6}{'f+to':>6}{'hits':>6}{'into':>6}{'strk':>6}"
            f"{'t_goal':>8}{'t_ps':>7}"
            f"{'plan ms':>8}")
    lines = [head, "-" * len(head)]
    for i, r in enumerate(rows):
        tg = f"{r['mean_time_to_goal']:.1f}" if r["mean_time_to_goal"] is not None else "-"
        ps = f"{r['time_in_personal_space']:.1f}" if r["time_in_personal_space"] is not None else "-"
        pm = f"{1e3 * r['mean_planner_time']:.1f}" if r["mean_planner_time"] is not None else "-"
        lo, hi = r["success_ci95"]
        ci = f"{100 * lo:.0f}-{100 * hi:.0f}%"
        lead = "".join(f"{shown[p][i]:<{widths[p]}}" for p in params)
        lines.append(lead + f"{r['env']:<22}{r['agents']:>6}  {r['agent_model']:<10}{r['planner']:<12}{r['robot']:<10}"
                     + f"{r['trials']:>6}"
                     + f"{r['success']:>6}{ci:>12}" + "".join(f"{r[k]:>6}" for k in OUTCOMES[1:])
                     + f"{r['collision_events']:>6}{r['contacts_drove_into']:>6}{r['contacts_struck']:>6}"
                     + f"{tg:>8}{ps:>7}{pm:>8}")
    lines.append("succ/tout/fail/f+to: trials succeeded / timed out / reached with collisions / "
                 "timed out with collisions; 95% CI: Wilson interval of the success rate; "
                 "hits: contact events over all trials; into / strk: agent contacts at whose onset the "
                 "robot drove toward the agent faster than 0.1 m/s / did not (was struck); "
                 "t_goal, t_ps: means over successes (s)")
    return "\n".join(lines)


def _value_text(value) -> str:
    return str(value).lower() if isinstance(value, bool) else str(value)


def save_json(rows: list[dict], results: list, path: Path, protocol: dict) -> None:
    """``{"protocol", "results": rows, "trials": [one record per trial, in spec order]}``."""
    trials = [{**({"overrides": dict(s.overrides)} if s.overrides else {}),
               "env": s.scenario, "agents": s.agents, "agent_model": s.agent_model, "planner": s.planner,
               "robot": s.robot, "start": s.start, "goal": s.goal, "seed": s.seed, **m.to_dict()} for s, m in results]
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        json.dump({"protocol": protocol, "results": rows, "trials": trials}, f, indent=1)
    print(f"saved {path}")


def write_outputs(rows: list[dict], results: list, args, protocol: dict) -> None:
    save_json(rows, results, args.json, protocol)
    if not args.no_plots and rows:
        from dynamic_gap.bench_plots import save_plots

        for path in save_plots(rows, args.json.with_suffix("")):
            print(f"saved {path}")


def validate_common(args) -> str | None:
    if args.trials is not None and args.trials < 1:
        return f"--trials must be >= 1 (got {args.trials})"
    if args.workers < 1:
        return f"--workers must be >= 1 (got {args.workers})"
    if args.time_limit is not None and args.time_limit <= 0:
        return f"--time-limit must be > 0 (got {args.time_limit})"
    if args.rate <= 0:
        return f"--rate must be > 0 (got {args.rate})"
    return bench_backend.validate(args)


def run(args: argparse.Namespace) -> int:
    error = validate_common(args)
    if error is None and any(a < 0 for a in args.agents):
        error = f"--agents must be >= 0 (got {args.agents})"
    if error:
        print(error, file=sys.stderr)
        return 2
    specs = make_specs(args.envs, args.agents, args)
    t0 = time.monotonic()
    results = run_specs(specs, args.workers, "bench envs", not args.quiet, bench_backend.from_args(args))
    rows = aggregate(results)
    print(format_table(rows))
    protocol = {"envs": args.envs, "agents": args.agents, "planners": args.planners, "robots": args.robots,
                "agent_models": args.agent_models, "trials": args.trials, "seeds": base_seeds(args),
                "time_limit": args.time_limit, "rate": args.rate,
                **bench_backend.from_args(args).describe(), "wall_time": time.monotonic() - t0}
    write_outputs(rows, results, args, protocol)
    return 0
