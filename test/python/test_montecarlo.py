"""Experiment One (python/dynamic_gap/montecarlo.py): a small seeded batch."""

import json
import math
from collections import Counter

import numpy as np
import pytest

import dynamic_gap as dg  # noqa: F401 - the core must import before the benchmark
from dynamic_gap import montecarlo


def test_small_batch_counts():
    res = montecarlo.run_montecarlo(300, seed=0, details=True)
    assert res["trials"] == 300
    assert sum(res[k] for k in montecarlo.OUTCOMES) == 300
    assert res["passed"] > res["infeasible"] > 0


def _stressed_gap(rng):
    """A gap in the region where Experiment One's rare failures live: one point just above
    r_infl = 0.3 m (0.3-0.39 m) (inflation near its degenerate limit), the other anywhere in the paper's
    range, and a reflex span (the two points close together in bearing)."""
    near = rng.uniform(0.3, 0.39)
    other = rng.uniform(0.25, 1.0)
    b_r = rng.uniform(-math.pi, math.pi)
    b_l = b_r + rng.uniform(5.4, 2.0 * math.pi)
    r_r, r_l = (near, other) if rng.uniform() < 0.5 else (other, near)

    def velocity():
        return rng.uniform(0.0, 1.0) * np.array([math.cos(h := rng.uniform(-math.pi, math.pi)), math.sin(h)])

    return (r_r * np.array([math.cos(b_r), math.sin(b_r)]), velocity(),
            r_l * np.array([math.cos(b_l), math.sin(b_l)]), velocity())


def _outcomes(gaps, safety_check):
    config = dg.ManipulationConfig()
    return Counter(montecarlo.run_trial(*g, config, safety_check=safety_check) for g in gaps)


def _theorem_holds(counts, safety_check):
    """Theorem 1 [paper: Proof of Collision-Free Passage]: PN toward the goal of a feasible
    manipulated gap meets the goal between the points; the robot never goes round a point.
    The theorem promises passage, not clearance: bare PN may touch a point (see the module
    doc); the planner's scoring check removes those too."""
    bad = {k: v for k, v in counts.items() if k[0] == "collisions" and (safety_check or k[1] != "contact")}
    assert not bad, f"{'safety-checked' if safety_check else 'bare'} PN: {bad}"


@pytest.mark.parametrize("safety_check", [True, False])
def test_theorem_one_over_many_seeds(safety_check):
    # The paper's sampling, 16 seeds x 1,000 trials (not one picked seed).
    gaps = [montecarlo.sample_gap(rng) for seed in range(16)
            for rng in [np.random.default_rng(seed)] for _ in range(1000)]
    _theorem_holds(_outcomes(gaps, safety_check), safety_check)


@pytest.mark.parametrize("safety_check", [True, False])
def test_theorem_one_near_degenerate_inflation(safety_check):
    # The stressed region, 4 seeds x 500 trials.
    gaps = [_stressed_gap(rng) for seed in range(4) for rng in [np.random.default_rng(seed)] for _ in range(500)]
    counts = _outcomes(gaps, safety_check)
    _theorem_holds(counts, safety_check)
    assert counts[("passed", "passed")] > 0  # the region is not simply dropped as a whole


def test_seeded_runs_repeat():
    assert montecarlo.run_montecarlo(100, seed=5) == montecarlo.run_montecarlo(100, seed=5)


def test_main_writes_json(tmp_path, capsys):
    out = tmp_path / "mc.json"
    montecarlo.main(["--trials", "50", "--seed", "1", "--json", str(out)])
    data = json.loads(out.read_text())
    assert set(data) == {"trials", "passed", "infeasible", "closed", "collisions"}
    assert data["trials"] == 50
    assert "passed" in capsys.readouterr().out


def _paper_trial(seed, index):
    rng = np.random.default_rng(seed)
    for _ in range(index + 1):
        gap = montecarlo.sample_gap(rng)
    return gap


def test_reflex_gap_line_swept_across_the_robot_is_not_going_round_a_point():
    # Seed 30, trial 2301 of the paper's sampling: a reflex gap (span 6.01 rad), right point at
    # 0.3006 m. Its inflation is degenerate (alpha = 86.4 deg, h = 4.7 m): dropped by default.
    gap = _paper_trial(30, 2301)
    config = dg.ManipulationConfig()
    assert montecarlo.run_trial(*gap, config, safety_check=True) == ("infeasible", "inflation:inflation_degenerate")
    # Inflated anyway, the robot drives +x for 1.78 s with >= 0.30 m clearance; the line through
    # the two points (0.1 m apart, below the robot, rotating as they move) crosses its path at
    # x = 1.68 m, six segment lengths beyond the left point: free space, not an obstacle.
    config.max_inflation_angle = 1.55
    assert montecarlo.run_trial(*gap, config, safety_check=True) == ("passed", "passed")
