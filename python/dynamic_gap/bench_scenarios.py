"""Experiment Two [paper: Canonical Scenarios] as a benchmark: closing and re-opening gap,
receding corridor (trail the agent through the ungap), approaching corridor, four-way
intersection; each planner mode on each robot, ``--trials`` seeds each (scan noise).
Same table, JSON and plots as ``bench envs`` (``env`` is the scenario's name).

Usage::

    python3 -m dynamic_gap bench scenarios --trials 3
"""

from __future__ import annotations

import argparse
import sys
import time

from dynamic_gap import bench_backend
from dynamic_gap.bench_envs import (
    add_common_arguments,
    aggregate,
    base_seeds,
    format_table,
    run_specs,
    validate_common,
    write_outputs,
)
from dynamic_gap.scenarios import CANONICAL
from dynamic_gap.trial import TrialSpec


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scenarios", nargs="+", choices=CANONICAL, default=list(CANONICAL), help="canonical scenarios")
    add_common_arguments(p, "out/bench_scenarios.json", 1)


def run(args: argparse.Namespace) -> int:
    error = validate_common(args)
    if error:
        print(error, file=sys.stderr)
        return 2
    # one start and one goal per scenario: the trials are repetitions with different seeds
    # (base + k for each base seed; `--seeds 0-7` alone is the seeds 0 to 7)
    seeds = list(dict.fromkeys(base + k for base in base_seeds(args) for k in range(args.trials)))
    specs = [TrialSpec(name, None, 0, 0, planner, robot, seed, args.time_limit, args.rate, model)
             for name in args.scenarios for model in args.agent_models for planner in args.planners
             for robot in args.robots for seed in seeds]
    t0 = time.monotonic()
    results = run_specs(specs, args.workers, "bench scenarios", not args.quiet, bench_backend.from_args(args))
    rows = aggregate(results)
    print(format_table(rows))
    protocol = {"scenarios": args.scenarios, "planners": args.planners, "robots": args.robots,
                "agent_models": args.agent_models, "trials": args.trials, "seeds": seeds,
                "time_limit": args.time_limit, "rate": args.rate,
                **bench_backend.from_args(args).describe(), "wall_time": time.monotonic() - t0}
    write_outputs(rows, results, args, protocol)
    return 0
