#!/usr/bin/env python3
"""Checks that two runs of ``bench envs`` or ``bench scenarios`` made the same decisions:
every trial field equal (outcome, times, path length, closest approach, contacts, cycles),
except the planner's wall-clock time, which is what a speed-up changes.

    python3 benchmarks/same_outcomes.py before.json after.json

Prints the number of trials compared and every difference; exit status 1 if any.
"""

import json
import sys

#: Wall-clock fields: measured, not decided.
TIMING = {"mean_planner_time", "max_planner_time", "mean_planner_ms", "max_planner_ms"}


def differences(a: dict, b: dict) -> list[str]:
    out = []
    if len(a["trials"]) != len(b["trials"]):
        return [f"{len(a['trials'])} trials vs {len(b['trials'])}"]
    for i, (ta, tb) in enumerate(zip(a["trials"], b["trials"])):
        for key in sorted(set(ta) | set(tb)):
            if key in TIMING:
                continue
            if ta.get(key) != tb.get(key):
                out.append(f"trial {i} ({ta.get('env')}, {ta.get('planner')}, {ta.get('robot')}, "
                           f"{ta.get('start')}->{ta.get('goal')}): {key} {ta.get(key)!r} vs {tb.get(key)!r}")
    return out


def main(argv: list[str]) -> int:
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    a, b = (json.loads(open(p).read()) for p in argv[1:])
    diff = differences(a, b)
    print(f"{len(a['trials'])} trials compared, {len(diff)} differences")
    for d in diff:
        print("  " + d)
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
