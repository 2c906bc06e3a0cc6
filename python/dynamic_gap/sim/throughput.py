"""Simulator throughput: steps per second with the planner excluded.

``python3 -m dynamic_gap bench sim`` builds a factory-sized hall (38 x 19 m, tables and
pillars) unless ``--map`` names a map_server YAML, puts 15 agents in it, drives the robot
on a circle and times ``Simulator.step`` with a 512-beam 360 degree scan. Prints a table
and writes JSON; the issue's target is >= 1,000 steps/s.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

from dynamic_gap.sim.agents import SocialForceAgent, WaypointAgent
from dynamic_gap.sim.lidar import Lidar
from dynamic_gap.sim.robot import Robot
from dynamic_gap.sim.simulator import Simulator
from dynamic_gap.sim.world import World, load_map

TARGET = 1000.0  # steps/s


def rectangle(cx: float, cy: float, w: float, h: float) -> list:
    return [(cx - w / 2, cy - h / 2), (cx + w / 2, cy - h / 2), (cx + w / 2, cy + h / 2), (cx - w / 2, cy + h / 2)]


def factory_hall() -> World:
    """A 38 x 19 m hall: outer walls, 18 tables (1.6 x 0.8 m) in three rows and 10 pillars
    (0.5 x 0.5 m) between them; aisles stay at least 2 m wide."""
    polygons = [rectangle(19.0, 9.5, 38.0, 19.0)]
    for y in (3.0, 9.5, 16.0):
        for x in (3.5, 9.5, 15.5, 22.5, 28.5, 34.5):
            polygons.append(rectangle(x, y, 1.6, 0.8))
    for y in (6.25, 12.75):
        for x in (6.5, 12.5, 19.0, 25.5, 31.5):
            polygons.append(rectangle(x, y, 0.5, 0.5))
    return World.from_polygons(polygons)


def factory_agents(count: int, model: str, seed: int = 0) -> list:
    """``count`` agents walking the aisles: waypoint loops, social-force goal tours, or
    alternating (``mixed``). Placement is drawn from ``seed``."""
    rng = np.random.default_rng(seed)
    aisles_y = (1.2, 6.25 + 1.5, 12.75 - 1.5, 17.8)
    agents = []
    for i in range(count):
        y0 = aisles_y[i % len(aisles_y)]
        x0, x1 = rng.uniform(1.5, 12.0), rng.uniform(26.0, 36.5)
        speed = rng.uniform(0.5, 1.0)
        social = model == "social" or (model == "mixed" and i % 2 == 1)
        if social:
            y1 = aisles_y[(i + 1) % len(aisles_y)]
            agents.append(SocialForceAgent([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], speed))
        else:
            agents.append(WaypointAgent([(x0, y0), (x1, y0)], speed, loop=False, offset=rng.uniform(0.0, 10.0)))
    return agents


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--steps", type=int, default=3000, help="timed steps")
    p.add_argument("--dt", type=float, default=0.1, help="step (s)")
    p.add_argument("--agents", type=int, default=15, help="number of agents")
    p.add_argument("--agent-model", choices=["waypoint", "social", "mixed"], default="mixed")
    p.add_argument("--beams", type=int, default=512, help="beams of the 360 degree scan")
    p.add_argument("--range-max", type=float, default=5.0, help="laser range_max (m)")
    p.add_argument("--map", type=Path, help="map_server YAML instead of the procedural factory hall")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", type=Path, default=Path("out/bench_sim.json"), help="where to write the result")


def run(args: argparse.Namespace) -> int:
    world = load_map(args.map) if args.map else factory_hall()
    agents = factory_agents(args.agents, args.agent_model, args.seed)
    robot = Robot("holonomic", pose=(19.0, 4.5, 0.0))
    lidar = Lidar(args.beams, -math.pi, 2.0 * math.pi / args.beams, 0.05, args.range_max, 0.01)
    sim = Simulator(world, agents, robot, lidar, seed=args.seed)
    command = (0.5, 0.0, 0.1)  # a 5 m circle through the tables
    for _ in range(20):  # warm-up: caches and first allocations
        sim.step(command, args.dt)
    t0 = time.perf_counter()
    for _ in range(args.steps):
        obs = sim.step(command, args.dt)
    elapsed = time.perf_counter() - t0
    rate = args.steps / elapsed
    result = {
        "steps": args.steps, "dt": args.dt, "agents": args.agents, "agent_model": args.agent_model,
        "beams": args.beams, "range_max": args.range_max, "map": str(args.map) if args.map else "factory_hall",
        "segments": len(world), "seconds": elapsed, "steps_per_second": rate,
        "ms_per_step": 1e3 * elapsed / args.steps, "target_steps_per_second": TARGET,
        "contacts": obs.contacts,
    }
    print(f"{'map':<16}{'segments':>9}{'agents':>8}{'model':>10}{'beams':>7}{'steps/s':>10}{'ms/step':>9}")
    print(f"{result['map'][:15]:<16}{len(world):>9}{args.agents:>8}{args.agent_model:>10}{args.beams:>7}"
          f"{rate:>10.0f}{result['ms_per_step']:>9.3f}")
    print(f"{rate:.0f} steps/s ({'meets' if rate >= TARGET else 'BELOW'} the {TARGET:.0f} steps/s target)")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=2) + "\n")
    print(f"saved {args.json}")
    return 0


__all__ = ["add_arguments", "run", "factory_hall", "factory_agents"]
