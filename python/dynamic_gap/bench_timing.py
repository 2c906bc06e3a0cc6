"""Timing benchmark [issue 6]: the core's own stage timers over recorded cycles of the
standard scenes, sweeps of beams, gaps, horizon and agents, and an optional comparison with
another build of the core.

The Planner's output carries per-stage wall-clock durations measured in C++
(``PlannerOutput.timings``, ms), so Python and binding overhead is excluded. Scenes are
recorded first (closed loop in the embedded simulator: every cycle's PlannerInput is kept),
then replayed open loop into a fresh Planner ``--repeats`` times; each cycle's time is the
minimum over the repeats (the least disturbed by the other processes of a shared machine),
and the median and 95th percentile are taken over cycles.

    scan stage     = perception (detection, simplification, ungaps, association, estimation)
    planning cycle = total - perception (manipulation through control)

Scenes: the Factory with 15 agents (dgap+, holonomic, start 0 to goal 0), the canonical
scenarios, and a wall ring with N notches (2 N + 2 gaps: a scene whose gap count is set;
N = 3 gives about 6 gaps, the paper's 5.8). Sweeps: beams 256-2048 and agents 0-15 (Factory,
re-simulated), horizon 1-10 s (the Factory recording replayed with another horizon) and
gaps (the ring with 1-15 notches, about 3.5-30 gaps).

Writes JSON ``{"scan_stage_us": {"median", "p95"}, "plan_cycle_us": {"median", "p95"},
"gaps_mean", "beams", "horizon_s", "stages": {stage: {"median", "p95"}}, "scenes": {...},
"sweeps": {...}, "baseline": {...}}`` (the top level is the Factory scene) and plots
``<stem>_<sweep>.png`` next to it.

``--baseline-core PATH`` (a ``_core*.so`` of another build, e.g. the commit before the
speed-ups built in /tmp) replays the same recordings with that core in a subprocess,
alternating with this one, and reports the ratio of medians and whether both cores made
the same decisions (status, command, chosen trajectory) on every cycle.

Usage::

    python3 -m dynamic_gap bench timing --json out/bench_timing.json
    python3 -m dynamic_gap bench timing --quick                     # CI smoke run
    python3 -m dynamic_gap bench timing --baseline-core /tmp/base/_core.cpython-311-x86_64-linux-gnu.so
"""

from __future__ import annotations

import argparse
import json
import math
import pickle
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

STAGES = ("perception", "manipulation", "propagation", "feasibility", "rollout", "scan_propagation", "scoring",
          "control", "total")

#: The paper's loop times [paper: Experiment Three, i9-12900K, about 5.8 gaps per cycle] (us).
PAPER_SCAN_LOOP_US = 7000.0
PAPER_PLAN_LOOP_US = 16000.0


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", type=Path, default=Path("out/bench_timing.json"), help="result file; plots next to it")
    p.add_argument("--quick", action="store_true", help="few cycles and sweep points (CI smoke run, ~20 s)")
    p.add_argument("--cycles", type=int, default=None, help="recorded cycles of the Factory scene (default 300)")
    p.add_argument("--repeats", type=int, default=None, help="replays per recording; min per cycle (default 3)")
    p.add_argument("--seed", type=int, default=0, help="seed of the simulator (agents' speed noise, scan noise)")
    p.add_argument("--baseline-core", type=Path, default=None,
                   help="a _core*.so of another build: replay the same recordings with it and report ratios")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")


# ---------------------------------------------------------------------------- recordings
@dataclass
class Recording:
    """The inputs of every cycle of one scene, as plain data (picklable for a subprocess
    that loads another core), and how to build its PlannerConfig."""

    name: str
    recipe: dict                      # see make_config
    cycles: list[dict] = field(default_factory=list)


def make_config(recipe: dict):
    """PlannerConfig of a recording: a scenario's (trial_config) or the defaults, with the
    planner mode, robot and horizon of the recipe."""
    from dynamic_gap.modes import planner_config

    if recipe.get("scenario"):
        from dynamic_gap.scenarios import load_scenario
        from dynamic_gap.trial import trial_config

        config = trial_config(load_scenario(recipe["scenario"], recipe.get("agents")), recipe["planner"],
                              recipe["robot"])
    else:
        from dynamic_gap.parameter_overrides import apply_overrides

        config = apply_overrides(planner_config(recipe["planner"], recipe["robot"]))
    if recipe.get("horizon") is not None:
        h = config.horizon
        h.horizon = float(recipe["horizon"])
        config.horizon = h
    config.validate()
    return config


def _cycle_data(scan, ego, pose, path, time: float) -> dict:
    acc = ego.linear_acceleration
    return {"scan": (scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max, list(scan.ranges)),
            "ego": (np.asarray(ego.linear_velocity, float).copy(), float(ego.angular_velocity),
                    None if acc is None else np.asarray(acc, float).copy()),
            "pose": (np.asarray(pose.position, float).copy(), float(pose.yaw)),
            "path": [np.asarray(p, float).copy() for p in path], "time": float(time)}


def _planner_input(c: dict):
    from dynamic_gap._core import EgoMotion, LaserScan, PlannerInput, Pose2

    v, w, a = c["ego"]
    return PlannerInput(LaserScan(*c["scan"]), EgoMotion(v, w, a), Pose2(*c["pose"]), c["path"], c["time"])


def record_scenario(name: str, scenario: str, agents: int | None, cycles: int, seed: int, beams: int = 512,
                    planner: str = "dgap+", robot: str = "holonomic", start: int = 0, goal: int = 0) -> Recording:
    """Closed loop as in trial.run_trial (10 Hz), keeping every cycle's input; stops after
    `cycles` cycles or at the goal."""
    from dynamic_gap._core import Planner, PlannerInput, Status
    from dynamic_gap.scenarios import load_scenario
    from dynamic_gap.scenarios.global_path import PathFollower
    from dynamic_gap.sim import Lidar
    from dynamic_gap.trial import make_simulator

    recipe = {"scenario": scenario, "agents": agents, "planner": planner, "robot": robot}
    config = make_config(recipe)
    sc = load_scenario(scenario, agents)
    sim = make_simulator(sc, start, robot, config, seed)
    if beams != sim.lidar.beams:
        old = sim.lidar
        sim.lidar = Lidar(beams, old.angle_min, 2.0 * math.pi / beams, old.range_min, old.range_max, old.noise_std,
                          old.mount)
        sim.reset(seed)
    follower = PathFollower(sc.global_path(start, goal))
    plan = Planner(config)
    rec = Recording(name, recipe)
    obs = sim.observe()
    for _ in range(cycles):
        path = follower.remaining(*obs.pose)
        rec.cycles.append(_cycle_data(obs.scan, obs.odom_twist, obs.odom_pose, path, obs.time))
        out = plan.update(PlannerInput(obs.scan, obs.odom_twist, obs.odom_pose, path, obs.time))
        if out.status == Status.GOAL_REACHED:
            break
        obs = sim.step(out.command, 0.1)
    return rec


def ring_scene(notches: int):
    """A wall ring 2 m around the robot with `notches` narrow notches 3.5 m deep, and one
    disc walking 1.2 m out. A notch is too narrow (0.2 m) for its two edges to merge into
    one gap, so it makes two radial gaps; the disc makes two more against the wall behind
    it: 2 notches + 2 gaps, the count the gap sweep controls."""
    from dynamic_gap.scene import Disc, Pose, Scene, Wall

    half = 0.05  # notch half-width (rad): 0.2 m at 2 m
    centres = [2.0 * math.pi * (k + 0.5) / max(notches, 1) for k in range(notches)]
    # Wall arcs between notches (the whole circle without notches), as short chords.
    edges = sorted([(c - half, c + half) for c in centres]) or [(0.0, 0.0)]
    walls = []
    for (_, a0), (a1, _) in zip(edges, edges[1:] + [(edges[0][0] + 2.0 * math.pi, 0.0)]):
        arc = np.linspace(a0, a1, max(3, int((a1 - a0) / 0.2) + 1))
        pts = [(2.0 * math.cos(a), 2.0 * math.sin(a)) for a in arc]
        walls += [Wall(pts[i], pts[i + 1]) for i in range(len(pts) - 1)]
    for c in centres:  # the notch: two side walls and a back wall at 3.5 m
        a0, a1 = c - half, c + half
        p0, p1 = (2.0 * math.cos(a0), 2.0 * math.sin(a0)), (2.0 * math.cos(a1), 2.0 * math.sin(a1))
        q0, q1 = (3.5 * math.cos(a0), 3.5 * math.sin(a0)), (3.5 * math.cos(a1), 3.5 * math.sin(a1))
        walls += [Wall(p0, q0), Wall(q0, q1), Wall(q1, p1)]
    disc = Disc((1.2 * math.cos(0.3), 1.2 * math.sin(0.3)), 0.2, (-0.3 * math.sin(0.3), 0.3 * math.cos(0.3)))
    return Scene(walls=tuple(walls), discs=(disc,), start=Pose(0.0, 0.0, 0.0))


def record_ring(notches: int, cycles: int, beams: int = 512) -> Recording:
    """The ring scene with the robot held still, goal 4 m ahead, scans at 10 Hz."""
    from dynamic_gap.scene import ScanGeometry

    scene = ring_scene(notches)
    geometry = ScanGeometry.full_circle(beams)
    rec = Recording(f"ring_{notches}", {"planner": "dgap+", "robot": "holonomic"})
    twist = scene.twist_at(0.0).ego_motion()
    for k in range(cycles):
        t = 0.1 * k
        rec.cycles.append(_cycle_data(scene.scan(scene.start, t, geometry), twist,
                                      _pose2(scene.start), [np.array([4.0, 0.0])], t))
    return rec


def _pose2(pose):
    from dynamic_gap._core import Pose2

    return Pose2(pose.position, pose.yaw)


# ---------------------------------------------------------------------------- replay
def replay(rec: Recording, repeats: int) -> dict:
    """Stage times (us, min over repeats per cycle), gaps and a decision digest per cycle."""
    from dynamic_gap._core import Planner

    config = make_config(rec.recipe)
    inputs = [_planner_input(c) for c in rec.cycles]
    best = {s: np.full(len(inputs), np.inf) for s in STAGES}
    gaps, decisions = [], []
    for r in range(repeats):
        plan = Planner(config)
        for i, inp in enumerate(inputs):
            out = plan.update(inp)
            for s in STAGES:
                best[s][i] = min(best[s][i], getattr(out.timings, s) * 1000.0)
            if r == 0:
                gaps.append(len(out.gaps))
                cmd = out.command
                decisions.append((str(out.status), tuple(np.asarray(cmd.linear_velocity, float).tolist()),
                                  float(cmd.angular_velocity), str(out.chosen.source), int(out.chosen.index),
                                  len(out.candidates)))
    return {"times": {s: v.tolist() for s, v in best.items()}, "gaps": gaps, "decisions": decisions,
            "beams": len(rec.cycles[0]["scan"][4]), "horizon_s": config.horizon.horizon}


def python_overhead(rec: Recording, repeats: int) -> dict:
    """What scripting the core from Python costs over the core's own cycle timer: per cycle the
    wall time of building the PlannerInput from numpy arrays (as the simulator hands them
    over), update() and reading the command and status, against out.timings.total (medians
    over cycles, min over repeats; issue 14 asks for at most 1.5x)."""
    from dynamic_gap._core import EgoMotion, LaserScan, Planner, PlannerInput, Pose2

    config = make_config(rec.recipe)
    arrays = [(c["scan"][:4], np.asarray(c["scan"][4], float), c["ego"], c["pose"],
               np.asarray(c["path"], float).reshape(-1, 2), c["time"]) for c in rec.cycles]
    wall = np.full(len(arrays), np.inf)
    core = np.full(len(arrays), np.inf)
    for _ in range(repeats):
        plan = Planner(config)
        for i, (geometry, ranges, (v, w, a), pose, path, t) in enumerate(arrays):
            t0 = time.perf_counter()
            out = plan.update(PlannerInput(LaserScan(*geometry, ranges), EgoMotion(v, w, a), Pose2(*pose), path, t))
            _ = (out.command.linear_velocity, out.command.angular_velocity, out.status)
            wall[i] = min(wall[i], (time.perf_counter() - t0) * 1e6)
            core[i] = min(core[i], out.timings.total * 1e3)
    return {"python_us": float(np.median(wall)), "core_us": float(np.median(core)),
            "ratio": float(np.median(wall) / np.median(core))}


def _stats(values) -> dict:
    v = np.asarray(values, float)
    return {"median": float(np.median(v)), "p95": float(np.percentile(v, 95))}


def summarize(result: dict) -> dict:
    """The issue's JSON block of one replay."""
    t = {s: np.asarray(v) for s, v in result["times"].items()}
    return {"scan_stage_us": _stats(t["perception"]), "plan_cycle_us": _stats(t["total"] - t["perception"]),
            "gaps_mean": float(np.mean(result["gaps"])), "beams": result["beams"], "horizon_s": result["horizon_s"],
            "cycles": len(result["gaps"]), "stages": {s: _stats(v) for s, v in t.items()}}


def _replay_in_subprocess(recordings: list[Recording], repeats: int, core: Path | None) -> dict[str, dict]:
    """Replays in a fresh interpreter that loads `core` (None: this package's) as
    dynamic_gap._core before anything imports it."""
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "recordings.pkl", Path(tmp) / "replayed.pkl"
        src.write_bytes(pickle.dumps((recordings, repeats)))
        preload = ""
        if core is not None:
            preload = ("import importlib.util, sys\n"
                       f"spec = importlib.util.spec_from_file_location('dynamic_gap._core', {str(core)!r})\n"
                       "m = importlib.util.module_from_spec(spec); sys.modules['dynamic_gap._core'] = m\n"
                       "spec.loader.exec_module(m)\n")
        code = preload + ("from dynamic_gap.bench_timing import replay_file\n"
                          f"replay_file({str(src)!r}, {str(dst)!r})\n")
        subprocess.run([sys.executable, "-c", code], check=True)
        return pickle.loads(dst.read_bytes())


def replay_file(src: str, dst: str) -> None:
    recordings, repeats = pickle.loads(Path(src).read_bytes())
    Path(dst).write_bytes(pickle.dumps({r.name: replay(r, repeats) for r in recordings}))


def compare(recordings: list[Recording], repeats: int, core: Path, rounds: int = 2) -> dict:
    """Alternates baseline and current replays `rounds` times; per cycle the min of all."""
    merged = {"baseline": {}, "current": {}}
    for _ in range(rounds):
        for key, which in (("baseline", core), ("current", None)):
            for name, res in _replay_in_subprocess(recordings, repeats, which).items():
                prev = merged[key].get(name)
                if prev is not None:
                    for s in STAGES:
                        res["times"][s] = np.minimum(prev["times"][s], res["times"][s]).tolist()
                merged[key][name] = res
    scenes = {}
    for r in recordings:
        b, c = summarize(merged["baseline"][r.name]), summarize(merged["current"][r.name])
        same = merged["baseline"][r.name]["decisions"] == merged["current"][r.name]["decisions"]
        scenes[r.name] = {
            "decisions_equal": same, "cycles": c["cycles"], "gaps_mean": c["gaps_mean"],
            "baseline": {k: b[k] for k in ("scan_stage_us", "plan_cycle_us")} | {"stages": b["stages"]},
            "current": {k: c[k] for k in ("scan_stage_us", "plan_cycle_us")} | {"stages": c["stages"]},
            "speedup_scan": b["scan_stage_us"]["median"] / c["scan_stage_us"]["median"],
            "speedup_plan": b["plan_cycle_us"]["median"] / c["plan_cycle_us"]["median"],
            "speedup_stages": {s: b["stages"][s]["median"] / max(c["stages"][s]["median"], 1e-9) for s in STAGES},
        }
    return {"core": str(core), "scenes": scenes}


# ---------------------------------------------------------------------------- the run
@dataclass(frozen=True)
class Plan:
    cycles: int
    repeats: int
    scenario_cycles: int
    ring_cycles: int
    beams: tuple[int, ...]
    notches: tuple[int, ...]
    horizons: tuple[float, ...]
    agents: tuple[int, ...]
    sweep_cycles: int
    scenarios: tuple[str, ...]


def make_plan(args) -> Plan:
    from dynamic_gap.scenarios import CANONICAL

    if args.quick:
        p = Plan(30, 1, 20, 10, (256, 1024), (1, 4), (2.0, 5.0), (0, 15), 15, CANONICAL[:1])
    else:
        p = Plan(300, 3, 150, 40, (256, 512, 1024, 2048), (1, 2, 4, 6, 9, 12, 15),
                 (1.0, 2.5, 5.0, 7.5, 10.0), (0, 5, 10, 15), 100, CANONICAL)
    return Plan(**{**p.__dict__, "cycles": args.cycles or p.cycles, "repeats": args.repeats or p.repeats})


def _line(name: str, s: dict) -> str:
    return (f"{name:28s} scan {s['scan_stage_us']['median']:8.1f} us (p95 {s['scan_stage_us']['p95']:8.1f})   "
            f"plan {s['plan_cycle_us']['median']:8.1f} us (p95 {s['plan_cycle_us']['p95']:8.1f})   "
            f"{s['gaps_mean']:5.1f} gaps  {s['beams']} beams")


def run(args: argparse.Namespace) -> int:
    if (args.cycles is not None and args.cycles < 1) or (args.repeats is not None and args.repeats < 1):
        print("--cycles and --repeats must be >= 1", file=sys.stderr)
        return 2
    if args.baseline_core is not None and not args.baseline_core.is_file():
        print(f"--baseline-core: no such file {args.baseline_core}", file=sys.stderr)
        return 2
    plan = make_plan(args)
    factory = record_scenario("factory_15", "factory", 15, plan.cycles, args.seed)
    scenes = [factory] + [record_scenario(s, s, None, plan.scenario_cycles, args.seed) for s in plan.scenarios]
    # About 6 gaps (the paper's 5.8) and the most gaps of the sweep.
    scenes += [record_ring(n, plan.ring_cycles) for n in sorted({3, max(plan.notches)})]

    result: dict = {}
    summaries = {r.name: summarize(replay(r, plan.repeats)) for r in scenes}
    result.update(summaries["factory_15"])
    result["scene"] = "factory_15"
    result["paper"] = {"scan_loop_us": PAPER_SCAN_LOOP_US, "plan_loop_us": PAPER_PLAN_LOOP_US, "gaps_mean": 5.8,
                       "cpu": "i9-12900K"}
    result["scenes"] = summaries
    print("scenes (median and p95 over cycles of the core's stage timers):")
    for name, s in summaries.items():
        print(_line(name, s))

    sweeps: dict[str, list[dict]] = {"beams": [], "gaps": [], "horizon": [], "agents": []}
    for n in plan.beams:
        rec = record_scenario(f"factory_15_{n}", "factory", 15, plan.sweep_cycles, args.seed, beams=n)
        sweeps["beams"].append({"x": n} | summarize(replay(rec, plan.repeats)))
    for n in plan.notches:
        sweeps["gaps"].append({"x": n} | summarize(replay(record_ring(n, plan.ring_cycles), plan.repeats)))
    for h in plan.horizons:
        rec = Recording(f"factory_15_h{h}", factory.recipe | {"horizon": h}, factory.cycles[: plan.sweep_cycles])
        sweeps["horizon"].append({"x": h} | summarize(replay(rec, plan.repeats)))
    for a in plan.agents:
        rec = record_scenario(f"factory_{a}", "factory", a, plan.sweep_cycles, args.seed)
        sweeps["agents"].append({"x": a} | summarize(replay(rec, plan.repeats)))
    result["sweeps"] = sweeps
    ring_3 = next(r for r in scenes if r.name == "ring_3")
    result["python_overhead"] = {r.name: python_overhead(r, plan.repeats) for r in (factory, ring_3)}
    print("Python scripting (PlannerInput from numpy arrays + update() + reading the command):")
    for name, o in result["python_overhead"].items():
        print(f"  {name:26s} {o['python_us']:8.1f} us vs the core's {o['core_us']:8.1f} us (x{o['ratio']:.2f})")
    for name, rows in sweeps.items():
        print(f"sweep over {name}:")
        for r in rows:
            print(_line(f"  {name} = {r['x']}", r))

    if args.baseline_core is not None:
        result["baseline"] = compare(scenes, plan.repeats, args.baseline_core)
        print(f"baseline core {args.baseline_core} (same recordings, alternating replays):")
        for name, s in result["baseline"]["scenes"].items():
            print(f"{name:28s} scan {s['baseline']['scan_stage_us']['median']:8.1f} -> "
                  f"{s['current']['scan_stage_us']['median']:7.1f} us (x{s['speedup_scan']:.2f})   plan "
                  f"{s['baseline']['plan_cycle_us']['median']:8.1f} -> {s['current']['plan_cycle_us']['median']:7.1f} "
                  f"us (x{s['speedup_plan']:.2f})   same decisions: {s['decisions_equal']}")

    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=1))
    print(f"saved {args.json}")
    if not args.no_plots:
        for path in save_plots(sweeps, args.json.with_suffix("")):
            print(f"saved {path}")
    return 0


def save_plots(sweeps: dict[str, list[dict]], stem: Path) -> list[Path]:
    """<stem>_<sweep>.png: median scan-stage and planning-cycle time and the dominant
    stages against the swept quantity (gaps: against the measured mean gap count)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = {"beams": "beams of the 360 degree scan", "gaps": "gaps per cycle (mean)", "horizon": "horizon (s)",
              "agents": "agents in the Factory"}
    paths = []
    for name, rows in sweeps.items():
        if not rows:
            continue
        x = [r["gaps_mean"] if name == "gaps" else r["x"] for r in rows]
        fig, ax = plt.subplots(figsize=(6.0, 3.8))
        ax.plot(x, [r["plan_cycle_us"]["median"] for r in rows], "o-", label="planning cycle", lw=2)
        ax.plot(x, [r["scan_stage_us"]["median"] for r in rows], "s-", label="scan stage (perception)", lw=2)
        for s in ("propagation", "rollout", "scan_propagation", "scoring"):
            ax.plot(x, [r["stages"][s]["median"] for r in rows], ".--", label=s, lw=1)
        ax.set_xlabel(labels[name])
        ax.set_ylabel("median time per cycle (us)")
        ax.set_title(f"Planner stage times vs {name} (one core)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        path = Path(f"{stem}_{name}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths
