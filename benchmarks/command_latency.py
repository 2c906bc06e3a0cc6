#!/usr/bin/env python3
"""How the planner copes with the command latency a ROS graph adds: closed-loop trials in the
embedded simulator (0.02 s physics step, scans and planning at 10 Hz), the command of each
cycle applied only `delay` after its scan, as when it travels scan -> dynamic_gap_node ->
cmd_vel -> sim_node. Prints the trials that reach the goal without contact, per latency.

    python3 benchmarks/command_latency.py [--scenario intersection] [--robot diffdrive] [--runs 8]

Latencies: none (the benchmarks' synchronous loop), fixed 1..5 physics steps, and a jitter of
1..4 steps drawn per cycle (seeded), which is what sim_node + dynamic_gap_node show.
"""

import argparse
import math

import dynamic_gap as dg
import numpy as np
from dynamic_gap.scenarios import load_scenario
from dynamic_gap.scenarios.global_path import PathFollower
from dynamic_gap.trial import make_simulator, trial_config

STEP = 0.02           # s, sim_node's physics step
STEPS_PER_CYCLE = 5   # 10 Hz scans and planning
TIME_LIMIT = 40.0     # s, as the end-to-end rostest


def run(scenario, robot, delay_steps, seed):
    """One trial; delay_steps(rng) gives the latency of each cycle's command (steps)."""
    rng = np.random.default_rng(seed)
    config = trial_config(scenario, "dgap+", robot)
    sim = make_simulator(scenario, 0, robot, config, seed)
    follower = PathFollower(scenario.global_path(0, 0))
    planner = dg.Planner(config)
    obs = sim.observe()
    pending, command = [], (0.0, 0.0, 0.0)
    for k in range(int(math.ceil(TIME_LIMIT / STEP))):
        if k % STEPS_PER_CYCLE == 0:
            x, y, yaw = obs.pose
            out = planner.update(dg.PlannerInput(obs.scan, obs.odom_twist, obs.odom_pose,
                                                 follower.remaining(x, y, yaw), obs.time))
            if out.status == dg.Status.GOAL_REACHED:
                return obs.contacts == 0, obs.time
            v = np.asarray(out.command.linear_velocity).reshape(-1)
            pending.append((k + delay_steps(rng), (float(v[0]), float(v[1]), float(out.command.angular_velocity))))
        while pending and pending[0][0] <= k:
            command = pending.pop(0)[1]
        obs = sim.step(command, STEP)
    return False, obs.time


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="intersection", help="scenario name or YAML path")
    ap.add_argument("--robot", default="diffdrive", choices=("holonomic", "diffdrive"))
    ap.add_argument("--runs", type=int, default=8, help="seeds per latency")
    args = ap.parse_args()
    scenario = load_scenario(args.scenario)
    cases = [("none", lambda rng: 0)] + [(f"{n * STEP:.2f} s", lambda rng, n=n: n) for n in range(1, 6)]
    cases.append((f"jitter {STEP:.2f}-{4 * STEP:.2f} s", lambda rng: int(rng.integers(1, 5))))
    print(f"{scenario.name}, {args.robot}, dgap+: goal without contact within {TIME_LIMIT:g} s, of {args.runs} seeds")
    for name, delay in cases:
        results = [run(scenario, args.robot, delay, seed) for seed in range(args.runs)]
        ok = sum(r[0] for r in results)
        times = [t for good, t in results if good]
        mean = f"{np.mean(times):5.1f} s" if times else "    -"
        print(f"  latency {name:22s} {ok:3d} / {args.runs}   mean time {mean}")


if __name__ == "__main__":
    main()
