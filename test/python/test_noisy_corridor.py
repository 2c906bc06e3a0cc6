"""A robot with a noisy laser follows a person through a corridor it fits.

corridor_receding with 5 cm range noise (bench faults' scan_noise row): the 0.8 m corridor
leaves 0.1 m between the robot's inflated radius and each wall, and the nearest of many noisy
wall returns lies 10-15 cm inside the wall. Every plan along the corridor collided with one of
them when re-scored against the next scan; the robot stood 1 m before the corridor's end,
switching between plans forward and back, until the person walked back and into it: 8 of 20
successes over seeds 0-9 and both robots (dbe3ed8). With noisy scans smoothed along their
surfaces (scan.smoothing_beams, scan_smoothing.cpp) the robot drives through: 20 of 20. The
floor is that less two binomial standard deviations (test_outcome_floors.floor).
"""

from __future__ import annotations

from dynamic_gap.bench_faults import run_one

from test_outcome_floors import floor

SEEDS = range(10)
ROBOTS = ("holonomic", "diffdrive")
ACHIEVED = 20


def test_a_noisy_laser_does_not_block_a_corridor_the_robot_fits():
    outcomes = []
    for robot in ROBOTS:
        for seed in SEEDS:
            record = run_one(("scan_noise", "corridor_receding", "dgap+", robot, seed, None, 10.0))
            assert record["error"] is None, record["error"]
            outcomes.append((robot, seed, record["outcome"], record["agent_collisions"]))
    successes = sum(outcome == "success" for _, _, outcome, _ in outcomes)
    assert successes >= floor(ACHIEVED, len(outcomes)), outcomes

