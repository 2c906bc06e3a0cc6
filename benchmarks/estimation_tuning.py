#!/usr/bin/env python3
"""Sweeps estimation.process_noise on the perception demo scene and prints, per value, how
still static gap points look and how well moving disc edges are tracked; writes JSON.

    python3 benchmarks/estimation_tuning.py [--json out/estimation_tuning.json]

Static points should stay under ungap.min_speed (else static corners form false ungaps);
moving edges should converge to the disc velocity. Both come from the same run: the demo
scene has two walking discs, one standing disc and walls, with the robot driving and turning.
"""

import argparse
import json
import math
import os
from dataclasses import replace

import dynamic_gap as dg
import numpy as np
from dynamic_gap.perception_demo import disc_of_point, run_perception
from dynamic_gap.scene import ScanGeometry, demo_scene


def measure(q, noise, seeds, settle=1.0):
    static_speeds, moving_errors, false_ungaps, frames = [], [], 0, 0
    for seed in seeds:
        config = dg.PerceptionConfig()
        config.estimation.process_noise = q
        scene = demo_scene()
        still = replace(scene, discs=tuple(replace(d, velocity=(0.0, 0.0)) for d in scene.discs))
        for world, is_static in ((scene, False), (still, True)):
            run = run_perception(world, ScanGeometry.full_circle(512), 4.0, 25.0, noise, seed, config)
            for step in run.steps:
                if step.frame.time < settle:
                    continue
                frames += is_static
                if is_static:
                    false_ungaps += sum(u.receding for u in step.output.ungaps)
                for gap in step.output.gaps:
                    for p in (gap.right, gap.left):
                        disc = disc_of_point(np.asarray(p.position), step.frame)
                        if is_static:
                            static_speeds.append(float(np.linalg.norm(p.velocity)))
                        elif disc >= 0:
                            truth = step.frame.disc_velocities[disc]
                            moving_errors.append(float(np.linalg.norm(np.asarray(p.velocity) - truth)))
    s = np.asarray(static_speeds)
    m = np.asarray(moving_errors)
    return {
        "process_noise": q,
        "static_speed_p50": float(np.median(s)),
        "static_speed_p95": float(np.percentile(s, 95)),
        "static_above_v_min": float(np.mean(s >= dg.UngapConfig().min_speed)),
        "false_receding_ungaps_per_frame": false_ungaps / max(frames, 1),
        "moving_edge_error_mean": float(np.mean(m)) if m.size else math.nan,
        "moving_edge_error_p95": float(np.percentile(m, 95)) if m.size else math.nan,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--values", type=float, nargs="+", default=[0.01, 0.05, 0.1, 0.2, 0.5, 1.0])
    ap.add_argument("--noise", type=float, default=0.01, help="range noise std of the scans (m)")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--json", default="out/estimation_tuning.json")
    args = ap.parse_args()
    rows = [measure(q, args.noise, range(args.seeds)) for q in args.values]
    keys = list(rows[0])
    print("  ".join(f"{k:>12.12s}" for k in keys))
    for r in rows:
        print("  ".join(f"{r[k]:12.3f}" for k in keys))
    os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
    with open(args.json, "w") as f:
        json.dump({"noise": args.noise, "rows": rows}, f, indent=2)
    print(f"saved {args.json}")


if __name__ == "__main__":
    main()
