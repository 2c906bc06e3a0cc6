#!/usr/bin/env python3
"""Traces the failed trials of a ``bench envs`` run: who hit the robot and when, and whether
the contact could have been avoided by a robot that knew the agents' true future paths.

    python3 benchmarks/failure_classes.py RESULT.json [--env hospital] [--planner dgap+]
        [--robot holonomic] [--workers 2]

Each failed trial (an agent contact) is re-run in the simulator (trials are deterministic for
a seed and build). Printed per trial: the first contact's time and agent; the median error of
the planner's velocity estimate of that agent (the tracked surface nearest its centre) over
the 2 s before; and, from the robot's true state ``lead`` seconds before the contact, how many
escapes of a simple family avoid every agent (on its true future path) and every wall until
2 s after the contact time: straight at a constant target velocity (36 directions x 3 speeds
and a stop) and two-phase (36 first directions, held 0.5/1/1.5 s, then 18 second ones), each
driven within the robot's speed and acceleration limits (holonomic point model). None from
every lead is the physical bound; some from a lead the planner had is a planning failure.
The summary groups the contacts by agent and time (2 s bins): a cluster is one encounter of
the scenario that many start/goal pairs share; it also gives how far the constant-velocity
prediction of the agents near the robot, from their tracked surfaces, is from the truth 1 s
and 2 s later over these trials (what turning people cost the planner's model).
"""

import argparse
import collections
import json
import math
import sys
from multiprocessing import Pool

import numpy as np

from dynamic_gap.scenarios import load_scenario
from dynamic_gap.trial import make_simulator, run_trial, trial_config

#: Oracle integration step (s) and how long after the contact an escape must stay clear (s).
STEP = 0.05
AFTER = 2.0
LEADS = (0.5, 1.0, 1.5, 2.0)
#: How far ahead the constant-velocity prediction of the agents near the robot is checked (s).
PREDICTION_TIMES = (1.0, 2.0)


def escape_family(v_max: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """First and second target velocities (N x 2 each) and the switch time (N; inf: one phase)."""
    dirs = np.radians(np.arange(0, 360, 10))
    unit = np.stack([np.cos(dirs), np.sin(dirs)], axis=1)
    first, second, switch = [], [], []
    for u in unit:
        for s in (1.0, 0.7, 0.4):
            first.append(s * v_max * u), second.append(s * v_max * u), switch.append(math.inf)
    first.append(np.zeros(2)), second.append(np.zeros(2)), switch.append(math.inf)
    for u in unit:
        for w in unit[::2]:
            for tau in (0.5, 1.0, 1.5):
                first.append(v_max * u), second.append(v_max * w), switch.append(tau)
    return np.array(first), np.array(second), np.array(switch)


def surviving_escapes(position, velocity, agents_at, t0: float, t_end: float, robot_radius: float,
                      agent_radii: np.ndarray, wall_starts: np.ndarray, wall_ends: np.ndarray,
                      v_max: float, a_max: float) -> tuple[int, int]:
    """(one-phase, two-phase) escapes from (position, velocity) at t0 that touch no agent (at
    agents_at(t), K x 2) and no wall until t_end."""
    first, second, switch = escape_family(v_max)
    n = len(first)
    p = np.tile(np.asarray(position, float), (n, 1))
    v = np.tile(np.asarray(velocity, float), (n, 1))
    alive = np.ones(n, bool)
    e = wall_ends - wall_starts
    ee = np.maximum(np.einsum("ij,ij->i", e, e), 1e-12)
    t = t0
    while t < t_end - 1e-9 and alive.any():
        target = np.where((t - t0 < switch)[:, None], first, second)
        dv = target - v
        norm = np.linalg.norm(dv, axis=1, keepdims=True)
        limit = a_max * STEP
        v = v + np.where(norm > limit, dv * (limit / np.maximum(norm, 1e-12)), dv)
        p = p + v * STEP
        t += STEP
        gap = np.linalg.norm(p[:, None, :] - agents_at(t)[None, :, :], axis=2) - agent_radii[None, :] - robot_radius
        alive &= gap.min(axis=1) > 0.0
        if len(e):
            a = p[:, None, :] - wall_starts[None, :, :]
            s = np.clip(np.einsum("nsj,sj->ns", a, e) / ee[None, :], 0.0, 1.0)
            d = a - s[:, :, None] * e[None, :, :]
            alive &= np.sqrt(np.einsum("nsj,nsj->ns", d, d)).min(axis=1) > robot_radius
    one_phase = ~np.isfinite(switch)
    return int(alive[one_phase].sum()), int(alive[~one_phase].sum())


def trace(spec: tuple) -> tuple[tuple, dict | None]:
    """Re-runs one trial; the failure's class (None when it no longer fails)."""
    env, robot, planner, start, goal, seed, agents = spec
    scenario = load_scenario(env, agents)
    frames = []

    def observe(obs, out):
        x, y, yaw = obs.pose
        c, s = math.cos(yaw), math.sin(yaw)
        body = np.asarray(obs.odom_twist.linear_velocity, float).reshape(-1)[:2]
        surfaces = [(np.asarray(f.centroid, float).reshape(-1), np.asarray(f.velocity, float).reshape(-1))
                    for f in out.surfaces]
        frames.append((obs.time, np.array([x, y]), yaw, np.array([c * body[0] - s * body[1], s * body[0] + c * body[1]]),
                       obs.agent_positions.copy(), obs.agent_velocities.copy(), obs.agent_contacts, surfaces))

    run_trial(scenario, start, goal, planner, robot, seed, observer=observe)
    first = next((i for i, f in enumerate(frames) if f[6] > 0), None)
    if first is None:
        return spec, None
    contact = frames[first][0]
    radii = np.array([a.radius for a in scenario.agents])
    gaps = np.linalg.norm(frames[first][4] - frames[first][1], axis=1) - radii
    agent = int(np.argmin(gaps))
    # How well the planner knew that agent's motion: nearest tracked surface, robot frame.
    errors = []
    for time, pos, yaw, _, positions, velocities, _, surfaces in frames:
        if not (contact - 2.0 <= time <= contact) or not surfaces:
            continue
        c, s = math.cos(yaw), math.sin(yaw)
        to_body = np.array([[c, s], [-s, c]])
        centre = to_body @ (positions[agent] - pos)
        centroid, velocity = min(surfaces, key=lambda f: np.linalg.norm(f[0] - centre))
        if np.linalg.norm(centroid - centre) < radii[agent] + 0.1:
            errors.append(float(np.linalg.norm(velocity - to_body @ velocities[agent])))
    times = np.array([f[0] for f in frames])
    paths = np.array([f[4] for f in frames])
    prediction = prediction_errors(frames, times, radii)

    def agents_at(t):
        i = min(max(int(np.searchsorted(times, t)) - 1, 0), len(times) - 2)
        w = min(max((t - times[i]) / (times[i + 1] - times[i]), 0.0), 1.0)
        return paths[i] * (1.0 - w) + paths[i + 1] * w

    world = make_simulator(scenario, start, robot, trial_config(scenario, planner, robot), seed).world
    walls = world.segments
    avoidable = {}
    for lead in LEADS:
        k = int(np.argmin(np.abs(times - (contact - lead))))
        _, pos, _, vel, *_ = frames[k]
        avoidable[lead] = surviving_escapes(pos, vel, agents_at, times[k], contact + AFTER, scenario.robot.radius,
                                            radii, walls[:, 0, :], walls[:, 1, :],
                                            scenario.robot.max_linear_velocity, scenario.robot.max_linear_acceleration)
    return spec, dict(contact=round(contact, 1), agent=agent, seen=len(errors),
                      velocity_error=round(float(np.median(errors)), 2) if errors else None, escapes=avoidable,
                      prediction=prediction)


def prediction_errors(frames, times, radii, near: float = 3.0) -> dict:
    """Over the whole trial: for each agent within `near` m whose tracked surface is found, how
    far the constant-velocity prediction from that surface's velocity is from where the agent
    truly is PREDICTION_TIMES s later (m)."""
    out = {h: [] for h in PREDICTION_TIMES}
    for time, pos, yaw, _, positions, _, _, surfaces in frames:
        if not surfaces:
            continue
        c, s = math.cos(yaw), math.sin(yaw)
        to_world = np.array([[c, -s], [s, c]])
        for i, a in enumerate(positions):
            if np.linalg.norm(a - pos) > near:
                continue
            centre = to_world.T @ (a - pos)
            centroid, velocity = min(surfaces, key=lambda f: np.linalg.norm(f[0] - centre))
            if np.linalg.norm(centroid - centre) >= radii[i] + 0.1:
                continue
            for h in PREDICTION_TIMES:
                j = int(np.searchsorted(times, time + h - 1e-6))
                if j < len(frames):
                    out[h].append(float(np.linalg.norm(a + to_world @ velocity * h - frames[j][4][i])))
    return out


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("--env", default="hospital")
    ap.add_argument("--planner", default="dgap+")
    ap.add_argument("--robot", default="holonomic")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args(argv[1:])
    trials = json.loads(open(args.result).read())["trials"]
    specs = [(t["env"], t["robot"], t["planner"], t["start"], t["goal"], t["seed"], t["agents"]) for t in trials
             if t["env"] == args.env and t["planner"] == args.planner and t["robot"] == args.robot
             and t["agent_collisions"] > 0]
    classes = []
    with Pool(args.workers) as pool:
        for spec, info in pool.imap(trace, specs):
            shown = {k: v for k, v in info.items() if k != "prediction"} if info else info
            print(f"start {spec[3]} goal {spec[4]} seed {spec[5]}: {shown}", flush=True)
            if info:
                classes.append(info)
    print(f"\n{len(classes)} of {len(specs)} failures reproduced")
    clusters = collections.Counter((c["agent"], 2 * int(c["contact"] // 2)) for c in classes)
    print("first contacts by agent and time:",
          ", ".join(f"agent {a} at {t}-{t + 2} s: {n}" for (a, t), n in clusters.most_common()))
    for lead in LEADS:
        some = sum(1 for c in classes if sum(c["escapes"][lead]) > 0)
        print(f"avoidable from {lead} s before (an escape of the family clear of the true paths): {some} of {len(classes)}")
    errs = [c["velocity_error"] for c in classes if c["velocity_error"] is not None]
    if errs:
        print(f"median velocity error of the agent that hit, over the 2 s before: {np.median(errs):.2f} m/s "
              f"(per trial, median of medians; max {max(errs):.2f})")
    for h in PREDICTION_TIMES:
        e = np.concatenate([np.asarray(c["prediction"][h]) for c in classes]) if classes else np.zeros(0)
        if len(e):
            print(f"constant-velocity prediction of agents within 3 m, {h:.0f} s ahead (these trials): "
                  f"median error {np.median(e):.2f} m, 90th percentile {np.percentile(e, 90):.2f} m ({len(e)} cases)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
