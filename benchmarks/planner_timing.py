#!/usr/bin/env python3
"""Per-stage time of the Planner's cycle, from the core's own stage timers (Python overhead
excluded), over 150 cycles of a doorway scene with two walking people, robot held still.

    python3 benchmarks/planner_timing.py [--beams 512] [--cycles 150]

A first look before the timing benchmark of the performance issue; prints median and p95.
"""

import argparse

import numpy as np

import dynamic_gap as dg
from dynamic_gap.scene import Disc, Pose, ScanGeometry, Scene, Wall, box

STAGES = ("perception", "manipulation", "propagation", "feasibility", "rollout", "scan_propagation",
          "scoring", "control", "total")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--beams", type=int, default=512)
    ap.add_argument("--cycles", type=int, default=150)
    args = ap.parse_args()
    walls = box(-1.5, -2.5, 6.0, 2.5) + (Wall((2.0, -2.5), (2.0, -0.5)), Wall((2.0, 0.5), (2.0, 2.5)))
    discs = (Disc((3.5, -2.2), 0.25, (0.0, 0.25)), Disc((1.0, 2.0), 0.25, (0.2, -0.3)))
    scene = Scene(walls=walls, discs=discs, start=Pose(0.0, -1.5, 0.5))
    planner = dg.Planner(dg.PlannerConfig())
    geometry = ScanGeometry.full_circle(args.beams)
    pose = scene.start
    goal = pose.to_body(np.array([[4.5, 0.0]]))[0]
    times = {s: [] for s in STAGES}
    gaps = []
    for k in range(args.cycles):
        t = 0.04 * k
        out = planner.update(dg.PlannerInput(scene.scan(pose, t, geometry), path=[goal],
                                             odom_pose=dg.Pose2(pose.position, pose.yaw), time=t))
        gaps.append(len(out.gaps))
        for s in STAGES:
            times[s].append(getattr(out.timings, s) * 1000.0)  # ms -> us
    print(f"{args.beams} beams, {np.mean(gaps):.1f} gaps on average, {args.cycles} cycles")
    for s in STAGES:
        v = np.asarray(times[s])
        print(f"{s:18s} median {np.median(v):8.1f} us   p95 {np.percentile(v, 95):8.1f} us")


if __name__ == "__main__":
    main()
