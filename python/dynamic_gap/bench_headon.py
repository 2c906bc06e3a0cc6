"""A person walking straight at the robot (:mod:`dynamic_gap.head_on`): in the open, in a 3 m
corridor and through a doorway, from several bearings and speeds up to 1 m/s, each case
judged against its physical bound (can any manoeuvre within the robot's limits avoid the
person at all, after a reaction time?). Reported per setting and robot: cases, cases the
bound calls escapable, the escapable ones in which the robot was touched (the planner's
fault: 0 is the target), and contacts where the bound allows no escape (physics, reported).

Usage::

    python3 -m dynamic_gap bench headon                 # seed 0, both robots
    python3 -m dynamic_gap bench headon --seeds 0-4 --json out/bench_headon.json
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from dataclasses import asdict
from pathlib import Path

from dynamic_gap import bench_backend
from dynamic_gap.bench_envs import parse_seeds
from dynamic_gap.head_on import SETTINGS, HeadOnResult, default_cases, escape_exists, run_case
from dynamic_gap.metrics import wilson_interval
from dynamic_gap.modes import PLANNERS, ROBOTS


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seeds", type=parse_seeds, default=[0], help="simulator seeds (scan noise), e.g. 0-4")
    p.add_argument("--robots", nargs="+", choices=ROBOTS, default=list(ROBOTS))
    p.add_argument("--settings", nargs="+", choices=SETTINGS, default=list(SETTINGS))
    p.add_argument("--planner", choices=PLANNERS, default="dgap+")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (local backend)")
    p.add_argument("--json", type=Path, default=Path("out/bench_headon.json"), help="results file")
    bench_backend.add_arguments(p)


def _run(task) -> HeadOnResult:
    case, robot, seed, planner, escapable = task
    return run_case(case, robot, seed, planner, escapable)


def summarize(results: list[HeadOnResult]) -> list[dict]:
    """One row per setting and robot (in the order met)."""
    rows: dict = {}
    for r in results:
        row = rows.setdefault((r.case.setting, r.robot), {"setting": r.case.setting, "robot": r.robot, "trials": 0,
                                                          "escapable": 0, "touched_escapable": 0,
                                                          "touched_unescapable": 0, "touched_cases": []})
        row["trials"] += 1
        row["escapable"] += r.escapable
        if r.touched:
            row["touched_escapable" if r.escapable else "touched_unescapable"] += 1
            if r.escapable:
                row["touched_cases"].append(f"{r.case.name} seed {r.seed}")
    for row in rows.values():
        row["untouched_ci95"] = wilson_interval(row["escapable"] - row["touched_escapable"], row["escapable"])
    return list(rows.values())


def format_table(rows: list[dict]) -> str:
    lines = [f"{'setting':10} {'robot':10} {'trials':>6} {'escapable':>9} {'touched':>8} {'untouched 95% CI':>17} "
             f"{'touched, no escape':>18}"]
    for r in rows:
        lo, hi = r["untouched_ci95"]
        lines.append(f"{r['setting']:10} {r['robot']:10} {r['trials']:6d} {r['escapable']:9d} "
                     f"{r['touched_escapable']:8d} {f'{100 * lo:.0f}-{100 * hi:.0f} %':>17} "
                     f"{r['touched_unescapable']:18d}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    error = bench_backend.validate(args)
    if error:
        print(error, file=sys.stderr)
        return 2
    cases = [c for c in default_cases() if c.setting in args.settings]
    bound = {(c, r): escape_exists(c, r) for c in cases for r in args.robots}  # per case, not per seed
    tasks = [(c, r, s, args.planner, bound[(c, r)]) for c in cases for r in args.robots for s in args.seeds]
    results = bench_backend.map_ordered(_run, tasks, bench_backend.from_args(args))
    rows = summarize(results)
    print(format_table(rows))
    for r in rows:
        for name in r["touched_cases"]:
            print(f"touched although escapable: {r['robot']} {name}")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    trials = [{**asdict(r), "case": {**asdict(r.case), "name": r.case.name}} for r in results]
    args.json.write_text(json.dumps({"planner": args.planner, "seeds": args.seeds, "results": rows,
                                     "trials": trials}, indent=1))
    return 0
