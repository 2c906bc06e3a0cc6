"""Coverage-guided fuzzing of Planner.update with atheris (libFuzzer for Python), on demand.

Not a pytest file (atheris is a PyPI package, CI installs from Debian only). The bytes
libFuzzer mutates become a run of planner cycles: scan geometry and ranges, time steps,
twist, odometry pose and path, each drawn from plausible values or from the nasty ones;
the invariants are those of the hypothesis tests (fuzz_support.py). libFuzzer's coverage
feedback sees the Python side only (the core is built by gcc, without -fsanitize=fuzzer),
so this complements the hypothesis tests with many more, cheaper random runs.

    python3 -m venv --system-site-packages /tmp/atheris && /tmp/atheris/bin/pip install atheris
    . install/setup.sh
    /tmp/atheris/bin/python test/python/atheris_planner.py -max_total_time=60
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import atheris

sys.path.insert(0, str(Path(__file__).resolve().parent))

with atheris.instrument_imports():
    import dynamic_gap as dg
    import numpy as np
    from fuzz_support import NASTY, assert_command_within_limits, assert_output_sane

PLANNERS = {}


def planner(model) -> dg.Planner:
    if model not in PLANNERS:
        config = dg.PlannerConfig()
        robot = config.robot
        robot.model = model
        config.robot = robot
        PLANNERS[model] = config
    return dg.Planner(PLANNERS[model])


def value(fdp, lo: float, hi: float) -> float:
    """Mostly in [lo, hi]; one time in eight a nasty value."""
    if fdp.ConsumeIntInRange(0, 7) == 0:
        return NASTY[fdp.ConsumeIntInRange(0, len(NASTY) - 1)]
    return lo + (hi - lo) * fdp.ConsumeProbability()


def one_input(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    model = [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE][fdp.ConsumeIntInRange(0, 1)]
    p = planner(model)
    t = 0.0
    for _ in range(fdp.ConsumeIntInRange(1, 6)):
        n = fdp.ConsumeIntInRange(0, 600)
        ranges = [value(fdp, 0.0, 6.0) for _ in range(min(n, 40))] * (n // 40 + 1)
        scan = dg.LaserScan(value(fdp, -4, 4), value(fdp, 0.0, 0.05), value(fdp, 0.0, 0.2),
                            value(fdp, 1.0, 30.0), ranges[:n])
        t += value(fdp, -0.1, 0.6)
        v = (value(fdp, -1, 1), value(fdp, -1, 1))
        w = value(fdp, -2, 2)
        pose = dg.Pose2(np.array([value(fdp, -50, 50), value(fdp, -50, 50)]), value(fdp, -4, 4))
        path = [np.array([value(fdp, -10, 10), value(fdp, -10, 10)]) for _ in range(fdp.ConsumeIntInRange(0, 3))]
        out = p.update(dg.PlannerInput(scan, dg.EgoMotion(np.array(v), w), pose, path, t))
        assert_output_sane(out)
        if all(math.isfinite(x) for x in (*v, w)):
            assert_command_within_limits(out, v, w, model, p.config.control)
        if not math.isfinite(t):
            t = 0.0


if __name__ == "__main__":
    atheris.Setup(sys.argv, one_input)
    atheris.Fuzz()
