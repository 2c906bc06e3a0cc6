"""``python3 -m dynamic_gap run SCENARIO``: one trial in the embedded simulator, its metrics
printed, optionally a GIF of what the planner saw and chose each cycle.

Usage::

    python3 -m dynamic_gap run closing_reopening --gif out/closing_reopening.gif
    python3 -m dynamic_gap run factory --trial 7 --robot diffdrive --seed 3
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from dynamic_gap.modes import PLANNERS, ROBOTS
from dynamic_gap.scenarios import ScenarioError, list_scenarios, load_scenario
from dynamic_gap.sim.sensors import SENSORS


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenario", help=f"scenario name ({', '.join(list_scenarios())}) or path to a scenario YAML")
    p.add_argument("--robot", choices=list(ROBOTS), default="holonomic")
    p.add_argument("--planner", choices=PLANNERS, default="dgap+")
    p.add_argument("--trial", type=int, default=0, help="index into the scenario's start x goal pairs")
    p.add_argument("--agents", type=int, default=None, help="use only the first N agents (default: all)")
    p.add_argument("--seed", type=int, default=0, help="seed of the scan noise and the agents' speed noise")
    p.add_argument("--time-limit", type=float, default=None, help="s (default: the scenario's)")
    p.add_argument("--rate", type=float, default=10.0, help="planning rate (Hz)")
    p.add_argument("--sensor", choices=list(SENSORS), default="lidar",
                   help="sensor profile: " + "; ".join(f"{k}: {v.description}" for k, v in SENSORS.items()))
    p.add_argument("--gif", type=Path, default=None, help="write an animation of the run here")
    p.add_argument("--gif-every", type=int, default=2, help="draw every Nth planning cycle into the GIF")
    p.add_argument("--json", type=Path, default=None, help="also write the metrics as JSON")


def _validate(args: argparse.Namespace, trials: int) -> str | None:
    if not 0 <= args.trial < trials:
        return f"--trial must be in 0..{trials - 1} (got {args.trial})"
    if args.rate <= 0:
        return f"--rate must be > 0 (got {args.rate})"
    if args.time_limit is not None and args.time_limit <= 0:
        return f"--time-limit must be > 0 (got {args.time_limit})"
    if args.gif_every < 1:
        return f"--gif-every must be >= 1 (got {args.gif_every})"
    return None


def format_metrics(m) -> list[str]:
    ttg = f"{m.time_to_goal:.1f} s" if m.time_to_goal is not None else "-"
    dmin = f"{m.min_agent_distance:.2f} m" if m.min_agent_distance is not None else "- (no agents)"
    return [
        f"outcome                 {m.outcome}",
        f"time to goal            {ttg}   (trial ended at {m.time:.1f} s)",
        f"collisions              {m.collisions}  ({m.static_collisions} static, {m.agent_collisions} agent)",
        f"path length             {m.path_length:.2f} m",
        f"time in personal space  {m.time_in_personal_space:.1f} s  (within 0.5 m of an agent)",
        f"min distance to agents  {dmin}",
        f"planner time per cycle  {1e3 * m.mean_planner_time:.2f} ms mean, {1e3 * m.max_planner_time:.2f} ms max "
        f"({m.cycles} cycles)",
    ]


def run(args: argparse.Namespace) -> int:
    from dynamic_gap.run_frames import FrameRecorder
    from dynamic_gap.trial import run_trial

    try:
        scenario = load_scenario(args.scenario, args.agents)
    except (ScenarioError, FileNotFoundError) as e:
        print(f"run: {e}", file=sys.stderr)
        return 2
    trials = scenario.trials()
    error = _validate(args, len(trials))
    if error:
        print(f"run: {error}", file=sys.stderr)
        return 2
    start, goal = trials[args.trial]
    recorder = FrameRecorder(SENSORS[args.sensor].make(), every=args.gif_every) if args.gif else None
    metrics = run_trial(scenario, start, goal, args.planner, args.robot, args.seed, args.time_limit, args.rate,
                        observer=recorder, sensor=args.sensor)
    print(f"{scenario.name}, trial {args.trial} (start {start}, goal {goal}), {args.planner} on {args.robot}, "
          f"seed {args.seed}, {len(scenario.agents)} agents, sensor {args.sensor}")
    print("\n".join(format_metrics(metrics)))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"scenario": scenario.name, "trial": args.trial, "planner": args.planner,
                                         "robot": args.robot, "seed": args.seed, "sensor": args.sensor,
                                         **metrics.to_dict()}, indent=1))
    if recorder is not None:
        from dynamic_gap.animation import render_gif

        title = f"{scenario.name}: {args.planner} on {args.robot} ({metrics.outcome})"
        path = render_gif(recorder.frames, scenario.segments, scenario.global_path(start, goal),
                          scenario.goals[goal], args.gif, title, args.gif_every / args.rate)
        print(f"saved {path} ({len(recorder.frames)} frames)")
    return 0
