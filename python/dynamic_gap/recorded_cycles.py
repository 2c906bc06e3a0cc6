"""Recorded planner inputs as text, for the C++ tests that replay a real scene (issue 14's
allocation test) without Python: one file per recording, read by
test/cpp/recorded_cycles.hpp.

Format (whitespace-separated tokens, one record per line):

    dynamic_gap-cycles 1
    recipe <planner> <robot>
    scan <angle_min> <angle_increment> <range_min> <range_max> <beams>
    cycle <time> <x> <y> <yaw> <vx> <vy> <w> <path points> <px py ...>
    ranges <beams tokens: millimetres as integers, "i" = +inf, "-i" = -inf, "n" = NaN>
    ... (cycle + ranges per cycle)

Ranges are rounded to the millimetre, path points to 0.1 mm, and of the path only its
first PATH_KEPT_M metres and its goal are kept (about 3 kB a cycle), so a replay is the
recorded scene to 1 mm, not bit for bit; the scan geometry is the same on every cycle.

    python3 -m dynamic_gap.recorded_cycles OUT.txt [--cycles 200] [--seed 0]
records the Factory with 15 agents (DGap+, holonomic, the bench timing scene).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

FORMAT = "dynamic_gap-cycles 1"
PATH_KEPT_M = 3.0  # path kept per cycle (m along it): beyond goal.waypoint_distance (2 m)


def _range_token(r: float) -> str:
    if math.isnan(r):
        return "n"
    if math.isinf(r):
        return "i" if r > 0 else "-i"
    return str(int(round(r * 1000.0)))


def _range_value(token: str) -> float:
    special = {"n": math.nan, "i": math.inf, "-i": -math.inf}
    return special[token] if token in special else int(token) / 1000.0


def _near_part_and_goal(path, length: float = PATH_KEPT_M) -> list:
    """The path's points within `length` along it, and its last point (the goal): what the
    planner reads of it (p* at goal.waypoint_distance, the goal for goal checks)."""
    kept, along = [path[0]], 0.0
    for a, b in zip(path, path[1:]):
        along += math.dist(a, b)
        if along > length:
            break
        kept.append(b)
    return kept if kept[-1] is path[-1] else kept + [path[-1]]


def write(rec, out: Path) -> None:
    """Writes a bench_timing.Recording whose cycles share one scan geometry."""
    first = rec.cycles[0]["scan"]
    lines = [FORMAT, f"recipe {rec.recipe['planner']} {rec.recipe['robot']}",
             "scan " + " ".join(repr(float(v)) for v in first[:4]) + f" {len(first[4])}"]
    for c in rec.cycles:
        if tuple(c["scan"][:4]) != tuple(first[:4]) or len(c["scan"][4]) != len(first[4]):
            raise ValueError("recorded_cycles.write: the scan geometry changes between cycles")
        (v, w, _), (p, yaw) = c["ego"], c["pose"]
        path = _near_part_and_goal(c["path"])
        path_tokens = " ".join(f"{float(q[0]):.4f} {float(q[1]):.4f}" for q in path)
        lines.append(f"cycle {c['time']!r} {float(p[0])!r} {float(p[1])!r} {yaw!r} {float(v[0])!r} "
                     f"{float(v[1])!r} {w!r} {len(path)} {path_tokens}".rstrip())
        lines.append("ranges " + " ".join(_range_token(float(r)) for r in c["scan"][4]))
    Path(out).write_text("\n".join(lines) + "\n")


def read(path: Path) -> list[dict]:
    """The cycles of a file as dicts: time, pose (x, y, yaw), twist (vx, vy, w), path, ranges;
    the scan geometry under "scan" in each."""
    lines = Path(path).read_text().splitlines()
    if not lines or lines[0] != FORMAT:
        raise ValueError(f"{path}: not a recorded-cycles file (first line {lines[:1]})")
    scan = lines[2].split()
    geometry = tuple(float(x) for x in scan[1:5])
    beams = int(scan[5])
    cycles = []
    for head, ranges in zip(lines[3::2], lines[4::2]):
        h = [float(x) for x in head.split()[1:]]
        n = int(h[7])
        r = [_range_value(t) for t in ranges.split()[1:]]
        if len(r) != beams:
            raise ValueError(f"{path}: {len(r)} ranges in a cycle of a {beams}-beam scan")
        cycles.append({"time": h[0], "pose": tuple(h[1:4]), "twist": tuple(h[4:7]),
                       "path": [tuple(h[8 + 2 * k: 10 + 2 * k]) for k in range(n)], "ranges": r, "scan": geometry})
    return cycles


def main(argv: list[str] | None = None) -> int:
    from dynamic_gap.bench_timing import record_scenario

    p = argparse.ArgumentParser(prog="python3 -m dynamic_gap.recorded_cycles", description=__doc__.split("\n\n")[0])
    p.add_argument("out", type=Path)
    p.add_argument("--cycles", type=int, default=200)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    write(record_scenario("factory_15", "factory", 15, args.cycles, args.seed), args.out)
    print(f"saved {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
