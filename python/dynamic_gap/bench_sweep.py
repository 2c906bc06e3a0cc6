"""``bench sweep PARAM=v1,v2,... [PARAM=...]``: ``bench envs``' trials once per combination
of planner parameter values (the Cartesian product, in the order given), one table with a
row per combination (and environment, agents, planner, robot, as ``bench envs``) and its
Wilson interval, and the JSON of ``bench envs`` with each row's and trial's ``overrides``.

PARAM is a dotted planner parameter (``python3 -m dynamic_gap params`` lists them), each
value is read as YAML (``0.5``, ``true``, ``dynamic_gap_plus``) and set on top of the
planner mode's configuration with :func:`dynamic_gap.config.apply`, as a YAML file of
parameters would be; the simulated robot takes its acceleration limits from that
configuration too. A bad name or value is one error line and exit code 2 before any trial.

Usage::

    python3 -m dynamic_gap bench sweep control.max_linear_acceleration=0.5,1.0 \\
        --envs factory --agents 15 --planners dgap+ --robots holonomic --seeds 0-4
"""

from __future__ import annotations

import argparse
import itertools
import sys
import time

import yaml

from dynamic_gap import bench_backend
from dynamic_gap.bench_envs import add_arguments as add_envs_arguments
from dynamic_gap.bench_envs import aggregate, base_seeds, format_table, make_specs, run_specs, save_json, validate_common
from dynamic_gap.config import InvalidConfig
from dynamic_gap.scenarios import load_scenario
from dynamic_gap.trial import trial_config


class SweepError(ValueError):
    """A PARAM=values argument that cannot be swept; the message names it."""


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("sweep", nargs="+", metavar="PARAM=v1,v2,...",
                   help="a dotted planner parameter and the values to run it at (several: every combination)")
    add_envs_arguments(p, "out/bench_sweep.json")


def parse_sweep(texts: list[str]) -> list[tuple[str, list]]:
    """``["a.b=1,2", "c=true"]`` -> ``[("a.b", [1, 2]), ("c", [True])]`` (values as YAML)."""
    sweep: list[tuple[str, list]] = []
    for text in texts:
        name, sep, values = text.partition("=")
        name = name.strip()
        if not sep or not name:
            raise SweepError(f"bench sweep: expected PARAM=v1,v2,... (got {text!r})")
        if name in (n for n, _ in sweep):
            raise SweepError(f"bench sweep: {name} is swept twice (got {text!r})")
        parsed = []
        for value in values.split(","):
            if not value.strip():
                raise SweepError(f"bench sweep: {name} has an empty value (got {text!r})")
            try:
                parsed.append(yaml.safe_load(value))
            except yaml.YAMLError:
                raise SweepError(f"bench sweep: {name}={value} is not a value (got {text!r})") from None
        sweep.append((name, parsed))
    return sweep


def combinations(sweep: list[tuple[str, list]]) -> list[tuple]:
    """Every combination of the values, as overrides (((name, value), ...)), first parameter slowest."""
    names = [n for n, _ in sweep]
    return [tuple(zip(names, values)) for values in itertools.product(*(v for _, v in sweep))]


def check_overrides(sweep: list[tuple[str, list]], args) -> None:
    """Builds every trial's configuration once, so that a bad name or value (alone, or a
    combination the config's validation rejects) stops the run before any trial."""
    cases = [(load_scenario(env, agents), planner, robot) for env in args.envs for agents in args.agents
             for planner in args.planners for robot in args.robots]
    for name, values in sweep:
        for value in values:
            for scenario, planner, robot in cases:
                try:
                    trial_config(scenario, planner, robot, ((name, value),))
                except InvalidConfig as e:
                    raise SweepError(f"bench sweep: {name}={value}: {e}") from None
    if len(sweep) > 1:
        for overrides in combinations(sweep):
            for scenario, planner, robot in cases:
                try:
                    trial_config(scenario, planner, robot, overrides)
                except InvalidConfig as e:
                    given = ", ".join(f"{n}={v}" for n, v in overrides)
                    raise SweepError(f"bench sweep: {given}: {e}") from None


def run(args: argparse.Namespace) -> int:
    error = validate_common(args)
    if error is None and any(a < 0 for a in args.agents):
        error = f"--agents must be >= 0 (got {args.agents})"
    try:
        if error:
            raise SweepError(error)
        sweep = parse_sweep(args.sweep)
        check_overrides(sweep, args)
    except SweepError as e:
        print(e, file=sys.stderr)
        return 2
    specs = [spec for overrides in combinations(sweep) for spec in make_specs(args.envs, args.agents, args, overrides)]
    t0 = time.monotonic()
    results = run_specs(specs, args.workers, "bench sweep", not args.quiet, bench_backend.from_args(args))
    rows = aggregate(results)
    print(format_table(rows))
    protocol = {"sweep": dict(sweep), "envs": args.envs, "agents": args.agents, "planners": args.planners,
                "robots": args.robots, "agent_models": args.agent_models, "trials": args.trials,
                "seeds": base_seeds(args), "time_limit": args.time_limit, "rate": args.rate,
                **bench_backend.from_args(args).describe(), "wall_time": time.monotonic() - t0}
    save_json(rows, results, args.json, protocol)
    return 0
