"""Faults in simulation: the canonical scenarios driven through the fault layer
(:mod:`dynamic_gap.sim.faults`), one variant per fault, against the same trials without
faults (``baseline``): same scenarios, robots, seeds.

Variants: dropped scans (single, and 0.5 s outages), scans delayed by 0.2 s, odometry jumps,
range noise, outliers, a 180 degree field of view, an agent appearing inside the robot's
inflation radius. Reported per variant: outcome counts (success / timeout / failed /
failed_timeout, see :mod:`dynamic_gap.metrics`), collision events, mean time to goal, the
change in successes against the baseline, contacts with the pop-up agent (also counted in
the agent collisions), planning cycles that did not run, and trials
that raised (``errors``: must be 0). JSON ``{"protocol", "results": [...], "trials": [...]}``.

Usage::

    python3 -m dynamic_gap bench faults                         # every variant, 1 seed
    python3 -m dynamic_gap bench faults --seeds 0-4             # seeds 0..4, one table
    python3 -m dynamic_gap bench faults --variants baseline popup_agent --trials 3
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
import traceback
from pathlib import Path

from dynamic_gap import bench_backend
from dynamic_gap.bench_envs import parse_seeds
from dynamic_gap.metrics import OUTCOMES, summarize, wilson_interval
from dynamic_gap.modes import PLANNERS, ROBOTS
from dynamic_gap.scenarios import CANONICAL, load_scenario
from dynamic_gap.sim.faults import (
    DelayScans,
    DropScans,
    FaultLayer,
    OdometryJumps,
    PartialFieldOfView,
    PopUpAgent,
    ScanNoise,
)
from dynamic_gap.trial import run_trial

#: name -> (description, factory of the fault list)
VARIANTS = {
    "baseline": ("no fault", lambda: []),
    "dropped_scans": ("30% of scans lost, command held", lambda: [DropScans(0.3, 1)]),
    "scan_outages": ("5% chance per cycle of a 0.5 s outage", lambda: [DropScans(0.05, 5)]),
    "delayed_scans": ("every input 2 cycles (0.2 s) late", lambda: [DelayScans(2)]),
    "odometry_jumps": ("odometry jumps 0.3 m / 0.2 rad every 3 s", lambda: [OdometryJumps(3.0, 0.3, 0.2)]),
    "scan_noise": ("range noise 5 cm", lambda: [ScanNoise(0.05, 0.0)]),
    "scan_outliers": ("5% of beams NaN / 0 / inf / spurious", lambda: [ScanNoise(0.01, 0.05)]),
    "partial_fov": ("only the front 180 degrees", lambda: [PartialFieldOfView(math.radians(180.0))]),
    "popup_agent": ("agent appears inside r_infl, 30 deg off the nose, at t = 3 s for 3 s",
                    lambda: [PopUpAgent(at_time=3.0, bearing=math.radians(30.0), duration=3.0)]),
    "popup_beside": ("agent appears inside r_infl, 90 deg left, at t = 3 s for 3 s",
                     lambda: [PopUpAgent(at_time=3.0, bearing=math.radians(90.0), duration=3.0)]),
}


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=list(VARIANTS), help="fault variants")
    p.add_argument("--scenarios", nargs="+", choices=CANONICAL, default=list(CANONICAL), help="scenarios")
    p.add_argument("--planners", nargs="+", choices=PLANNERS, default=["dgap+"], help="planner modes")
    p.add_argument("--robots", nargs="+", choices=list(ROBOTS), default=list(ROBOTS), help="robot models")
    p.add_argument("--trials", type=int, default=1, help="seeds per scenario, planner and robot")
    p.add_argument("--seed", type=int, default=0, help="base seed (simulator and fault layer)")
    p.add_argument("--seeds", type=parse_seeds, default=None,
                   help="several base seeds in one run and one table, e.g. 0-4 or 0,2,5 (replaces --seed); "
                        "each runs --trials consecutive seeds, a seed in two of them runs once")
    p.add_argument("--time-limit", type=float, default=None, help="seconds per trial (default the scenario's)")
    p.add_argument("--rate", type=float, default=10.0, help="planning rate (Hz)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="parallel processes")
    bench_backend.add_arguments(p)
    p.add_argument("--json", type=Path, default=Path("out/bench_faults.json"), help="result file")
    p.add_argument("--quiet", action="store_true", help="no progress lines")


def run_one(job: tuple) -> dict:
    """One trial of one variant; an exception is recorded, not raised (errors must be 0)."""
    variant, scenario_name, planner, robot, seed, time_limit, rate = job
    record = {"variant": variant, "scenario": scenario_name, "planner": planner, "robot": robot, "seed": seed}
    layer = FaultLayer(VARIANTS[variant][1](), seed=seed)
    try:
        scenario = load_scenario(scenario_name)
        metrics = run_trial(scenario, 0, 0, planner, robot, seed, time_limit, rate, faults=layer)
        record.update(metrics.to_dict(), error=None, skipped_cycles=layer.dropped,
                      popup_contacts=layer.popup_contacts)
    except Exception:  # noqa: BLE001 - the benchmark reports every failure
        record.update(outcome="error", error=traceback.format_exc(limit=5), skipped_cycles=layer.dropped,
                      popup_contacts=layer.popup_contacts)
    return record


def aggregate(records: list[dict]) -> list[dict]:
    """One row per variant; success_delta against the baseline's successes if it ran."""
    from dynamic_gap.metrics import TrialMetrics

    rows = []
    fields = set(TrialMetrics.__dataclass_fields__)
    for variant in dict.fromkeys(r["variant"] for r in records):
        mine = [r for r in records if r["variant"] == variant]
        ok = [TrialMetrics(**{k: v for k, v in r.items() if k in fields}) for r in mine if r["error"] is None]
        row = {"variant": variant, "description": VARIANTS[variant][0], **summarize(ok),
               "trials": len(mine), "errors": sum(r["error"] is not None for r in mine),
               "skipped_cycles": sum(r["skipped_cycles"] for r in mine),
               "popup_contacts": sum(r["popup_contacts"] for r in mine)}
        rows.append(row)
    base = next((r for r in rows if r["variant"] == "baseline"), None)
    for r in rows:
        r["success_delta"] = r["success"] - base["success"] if base else None
        r["success_interval"] = list(wilson_interval(r["success"], r["trials"]))
        # the target: every row but the pop-up >= 90 % of the baseline's success rate
        base_rate = base["success"] / base["trials"] if base and base["success"] else None
        r["success_ratio"] = (r["success"] / r["trials"]) / base_rate if base_rate else None
    return rows


def format_table(rows: list[dict]) -> str:
    head = (f"{'variant':<16}{'trials':>7}" + "".join(f"{k[:6]:>8}" for k in ("succ", "tout", "fail", "f+to"))
            + f"{'95% CI':>12}{'ratio':>7}"
            + f"{'coll':>6}{'into':>6}{'strk':>6}{'popup':>6}{'t_goal':>8}{'d_succ':>8}{'skipped':>9}{'errors':>7}"
            + "  description")
    lines = [head, "-" * len(head)]
    for r in rows:
        tg = f"{r['mean_time_to_goal']:.1f}" if r.get("mean_time_to_goal") is not None else "-"
        ds = f"{r['success_delta']:+d}" if r["success_delta"] is not None else "-"
        lo, hi = r["success_interval"]
        ratio = f"{r['success_ratio']:.2f}" if r["success_ratio"] is not None else "-"
        lines.append(f"{r['variant']:<16}{r['trials']:>7}" + "".join(f"{r.get(k, 0):>8}" for k in OUTCOMES)
                     + f"{f'{100 * lo:.0f}-{100 * hi:.0f}%':>12}{ratio:>7}"
                     + f"{r.get('collisions', 0):>6}{r.get('contacts_drove_into', 0):>6}"
                     + f"{r.get('contacts_struck', 0):>6}"
                     + f"{r['popup_contacts']:>6}{tg:>8}{ds:>8}"
                     + f"{r['skipped_cycles']:>9}{r['errors']:>7}  {r['description']}")
    lines.append("95% CI: Wilson interval of the success rate; ratio: success rate over the baseline's "
                 "(target >= 0.90 for every row but the pop-up)\n"
                 "coll: collision events (static + agent); into / strk: agent contacts the robot drove into / was "
                 "struck in (see bench envs); popup: of them, with the pop-up agent; d_succ: successes\n"
                 "minus the baseline's; skipped: planning cycles without a delivered scan")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    bad_limit = args.time_limit is not None and args.time_limit <= 0
    if args.trials < 1 or args.workers < 1 or args.rate <= 0 or bad_limit:
        print("--trials and --workers must be >= 1, --rate and --time-limit > 0", file=sys.stderr)
        return 2
    if error := bench_backend.validate(args):
        print(error, file=sys.stderr)
        return 2
    bases = args.seeds if args.seeds is not None else [args.seed]
    seeds = list(dict.fromkeys(b + k for b in bases for k in range(args.trials)))
    jobs = [(v, s, p, r, seed, args.time_limit, args.rate) for v in args.variants
            for s in args.scenarios for p in args.planners for r in args.robots for seed in seeds]
    for s in args.scenarios:  # plan the global paths once, before forking
        load_scenario(s).global_path(0, 0)
    t0 = time.monotonic()
    done = []

    def progress():
        done.append(1)
        if not args.quiet and (len(done) % max(1, len(jobs) // 10) == 0 or len(done) == len(jobs)):
            print(f"bench faults: {len(done)}/{len(jobs)}", file=sys.stderr)

    records = bench_backend.map_ordered(run_one, jobs, bench_backend.from_args(args), progress)
    rows = aggregate(records)
    print(format_table(rows))
    protocol = {"variants": args.variants, "scenarios": args.scenarios, "planners": args.planners,
                "robots": args.robots, "trials": args.trials, "seed": args.seed, "seeds": seeds,
                "time_limit": args.time_limit, "rate": args.rate, **bench_backend.from_args(args).describe(),
                "wall_time": time.monotonic() - t0}
    args.json.parent.mkdir(parents=True, exist_ok=True)
    with open(args.json, "w") as f:
        json.dump({"protocol": protocol, "results": rows, "trials": records}, f, indent=1)
    print(f"saved {args.json}")
    return 1 if any(r["errors"] for r in rows) else 0
