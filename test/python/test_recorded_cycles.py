"""The recorded-cycles text format the C++ replay tests read (recorded_cycles.py)."""
import math
from pathlib import Path

import numpy as np
import pytest

from dynamic_gap import recorded_cycles
from dynamic_gap.bench_timing import Recording

ROOT = Path(__file__).resolve().parents[2]


def _cycle(t, ranges, path):
    return {"scan": (-math.pi, 2 * math.pi / len(ranges), 0.05, 5.0, ranges),
            "ego": (np.array([0.25, -0.5]), 0.125, None), "pose": (np.array([1.0, 2.0]), 0.5),
            "path": [np.array(p) for p in path], "time": t}


def test_round_trip_to_the_millimetre_with_special_ranges(tmp_path):
    path = [(0.0, 0.0), (1.0, 0.0), (2.5, 0.0), (3.5, 0.0), (9.0, 1.0)]
    rec = Recording("x", {"planner": "dgap+", "robot": "holonomic"},
                    [_cycle(0.0, [1.2344, math.inf, -math.inf, math.nan], path),
                     _cycle(0.1, [0.0506, 4.9996, 2.0, 3.0], path)])
    out = tmp_path / "c.txt"
    recorded_cycles.write(rec, out)
    cycles = recorded_cycles.read(out)
    assert len(cycles) == 2
    r = cycles[0]["ranges"]
    assert r[0] == 1.234 and r[1] == math.inf and r[2] == -math.inf and math.isnan(r[3])
    assert cycles[1]["ranges"][:2] == [0.051, 5.0]
    assert cycles[1]["time"] == 0.1
    assert cycles[0]["pose"] == (1.0, 2.0, 0.5) and cycles[0]["twist"] == (0.25, -0.5, 0.125)
    # The first 3 m of the path (the points up to 2.5 m along it) and its goal.
    assert cycles[0]["path"] == [(0.0, 0.0), (1.0, 0.0), (2.5, 0.0), (9.0, 1.0)]
    assert cycles[0]["scan"] == (-math.pi, 2 * math.pi / 4, 0.05, 5.0)


def test_a_changing_scan_geometry_is_refused(tmp_path):
    a, b = _cycle(0.0, [1.0, 2.0], [(0, 0), (1, 0)]), _cycle(0.1, [1.0, 2.0, 3.0], [(0, 0), (1, 0)])
    with pytest.raises(ValueError, match="geometry"):
        recorded_cycles.write(Recording("x", {"planner": "dgap+", "robot": "holonomic"}, [a, b]), tmp_path / "c.txt")


def test_the_committed_recording_is_a_v1_file_of_200_cycles():
    cycles = recorded_cycles.read(ROOT / "test/data/factory_15_cycles.txt")
    assert len(cycles) == 200
    assert all(len(c["ranges"]) == 512 for c in cycles)
