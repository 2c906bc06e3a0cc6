"""Long run: many short simulated trials back to back in this one process, cycling through
the canonical scenarios, both robots, every planner mode and every fault variant of
``bench faults``. Reports crashes (trials that raised: must be 0; a crash of the process
itself ends the command with a signal), resident memory (VmRSS from /proc/self/status) at
the start, after a warm-up, every ``--sample-every`` trials and at the end, and the outcome
counts. Memory is flat when the end is within a few MB of the warm-up value; the growth
per 1,000 trials is printed.

Usage::

    python3 -m dynamic_gap bench soak                       # 1,000 trials of 5 s
    python3 -m dynamic_gap bench soak --trials 20 --time-limit 2
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
import traceback
from pathlib import Path

from dynamic_gap.metrics import OUTCOMES
from dynamic_gap.modes import PLANNERS, ROBOTS
from dynamic_gap.scenarios import CANONICAL, load_scenario
from dynamic_gap.sim.faults import FaultLayer
from dynamic_gap.trial import run_trial

#: Trials before the "warm" memory reading (caches, allocator arenas, imported modules).
WARMUP = 10


def resident_kb() -> int:
    """VmRSS of this process (kB), from /proc/self/status; -1 where there is no /proc."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return -1


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--trials", type=int, default=1000, help="trials, back to back")
    p.add_argument("--time-limit", type=float, default=5.0, help="simulated seconds per trial")
    p.add_argument("--rate", type=float, default=10.0, help="planning rate (Hz)")
    p.add_argument("--seed", type=int, default=0, help="base seed")
    p.add_argument("--no-faults", action="store_true", help="only fault-free trials")
    p.add_argument("--sample-every", type=int, default=100, help="memory sample period (trials)")
    p.add_argument("--json", type=Path, default=Path("out/bench_soak.json"), help="result file")
    p.add_argument("--quiet", action="store_true", help="no progress lines")


def trial_plan(args):
    """The endless rotation (scenario, robot, planner, fault variant) the soak walks."""
    from dynamic_gap.bench_faults import VARIANTS

    variants = ["baseline"] if args.no_faults else list(VARIANTS)
    return itertools.cycle(itertools.product(CANONICAL, list(ROBOTS), PLANNERS, variants))


def run(args: argparse.Namespace) -> int:
    from dynamic_gap.bench_faults import VARIANTS

    if args.trials < 1 or args.time_limit <= 0 or args.rate <= 0 or args.sample_every < 1:
        print("--trials and --sample-every must be >= 1, --time-limit and --rate > 0", file=sys.stderr)
        return 2
    scenarios = {name: load_scenario(name) for name in CANONICAL}
    for s in scenarios.values():
        s.global_path(0, 0)
    rss_start = resident_kb()
    samples = [(0, rss_start)]
    outcomes = dict.fromkeys((*OUTCOMES, "error"), 0)
    crashes = []
    cycles = 0
    t0 = time.monotonic()
    plan = trial_plan(args)
    rss_warm = rss_start
    for i in range(args.trials):
        name, robot, planner, variant = next(plan)
        seed = args.seed + i
        try:
            layer = FaultLayer(VARIANTS[variant][1](), seed=seed)
            m = run_trial(scenarios[name], 0, 0, planner, robot, seed, args.time_limit, args.rate, faults=layer)
            outcomes[m.outcome] += 1
            cycles += m.cycles
        except Exception:  # noqa: BLE001 - a crash is what this benchmark counts
            outcomes["error"] += 1
            crashes.append({"trial": i, "scenario": name, "robot": robot, "planner": planner,
                            "variant": variant, "seed": seed, "error": traceback.format_exc(limit=5)})
        done = i + 1
        if done == min(WARMUP, args.trials):
            rss_warm = resident_kb()
        if done % args.sample_every == 0 or done == args.trials:
            samples.append((done, resident_kb()))
            if not args.quiet:
                print(f"bench soak: {done}/{args.trials} trials, {time.monotonic() - t0:.0f} s, "
                      f"RSS {samples[-1][1] / 1024:.1f} MB, errors {outcomes['error']}", file=sys.stderr)
    rss_end = resident_kb()
    wall = time.monotonic() - t0
    after_warmup = max(args.trials - WARMUP, 1)
    growth_per_1000 = (rss_end - rss_warm) / after_warmup * 1000.0
    result = {
        "trials": args.trials, "crashes": len(crashes), "outcomes": outcomes, "cycles": cycles,
        "rss_kb": {"start": rss_start, "after_warmup": rss_warm, "end": rss_end, "samples": samples},
        "rss_growth_kb_per_1000_trials_after_warmup": growth_per_1000,
        "wall_time": wall, "protocol": {"time_limit": args.time_limit, "rate": args.rate, "seed": args.seed,
                                        "faults": not args.no_faults, "warmup": WARMUP},
        "crash_details": crashes[:20],
    }
    print(f"soak: {args.trials} trials ({cycles} planning cycles) in {wall:.0f} s, crashes {len(crashes)}")
    print("outcomes: " + ", ".join(f"{k} {v}" for k, v in outcomes.items()))
    print(f"RSS: start {rss_start / 1024:.1f} MB, after {min(WARMUP, args.trials)} trials "
          f"{rss_warm / 1024:.1f} MB, end {rss_end / 1024:.1f} MB "
          f"({growth_per_1000:+.0f} kB per 1000 trials after warm-up)")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    with open(args.json, "w") as f:
        json.dump(result, f, indent=1)
    print(f"saved {args.json}")
    return 1 if crashes else 0
