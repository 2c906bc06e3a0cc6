"""Escapes leave a person's line: a robot met by a person walking down a corridor at it steps
aside and lets them pass, rather than backing down the corridor in front of them.

corridor_approaching: a 2 m corridor, a person walking down its centre at the robot at
0.8 m/s. Stepping aside passes the person at about 0.5 m (the corridor leaves no more), less
than early evasion's wanted 0.6 m; backing away at 1 m/s keeps more over the 2 s lookahead.
Ranked by that alone, the holonomic robot backed 5-10 m down the corridor with the person on
its heels (median 9.3 m over seeds 0-19) and timed out in 15 of 20 trials. Ranked also by
what an escape keeps where it stops (MovingObstacles::clearance_at_rest), with clearances
within switching.evasion_tolerance alike, it steps aside (median 0.35 m, 1 timeout). Seeds
0-19, as bench scenarios runs them; the floor is the successes when it was set (19) less two
binomial standard deviations (test_outcome_floors.floor).
"""

from __future__ import annotations

import statistics

from dynamic_gap.scenarios import load_scenario
from dynamic_gap.trial import run_trial

from test_outcome_floors import floor

SEEDS = range(20)
ACHIEVED = 19


def retreat_before_passing(obs_log) -> float:
    """Largest distance (m) the robot backed down the corridor (toward x = 0) from the
    farthest it had come, before the person passed it."""
    farthest, retreat = -float("inf"), 0.0
    for robot_x, person_x in obs_log:
        if person_x < robot_x:
            break
        farthest = max(farthest, robot_x)
        retreat = max(retreat, farthest - robot_x)
    return retreat


def test_the_holonomic_robot_steps_aside_and_lets_the_person_pass():
    scenario = load_scenario("corridor_approaching")
    successes, retreats, contacts = 0, [], 0
    for seed in SEEDS:
        log = []
        metrics = run_trial(scenario, 0, 0, "dgap+", "holonomic", seed,
                            observer=lambda obs, out: log.append((obs.pose[0], obs.agent_positions[0][0])))
        successes += metrics.outcome == "success"
        contacts += metrics.agent_collisions
        retreats.append(retreat_before_passing(log))
    assert contacts == 0
    assert successes >= floor(ACHIEVED, len(SEEDS)), (successes, retreats)
    assert statistics.median(retreats) < 1.0, retreats


def test_escapes_stop_short_of_the_inflated_radius_from_the_walls():
    """An escape run to r_infl from a wall's nearest return ended inside r_infl of the true
    wall (by up to 1 cm: the returns sample the wall at whole beams), collided when re-scored
    against the next scan, was dropped, and the robot flipped between escapes cycle after
    cycle. Escapes now stop 5 cm short along their direction (planner.cpp,
    kEvasiveStopMargin): every one ends outside r_infl of the corridor's true walls (the
    rectangle 0 <= x <= 14, |y| <= 1). Failed first: -0.010 m."""
    import math

    import dynamic_gap as dg
    from dynamic_gap.trial import trial_config

    scenario = load_scenario("corridor_approaching")
    inflated = trial_config(scenario, "dgap+", "holonomic").manipulation.inflated_radius
    nearest = []

    def observe(obs, out):
        x, y, yaw = obs.pose
        for t in out.candidates:
            if t.source != dg.TrajectorySource.EVASIVE:
                continue
            ex, ey = t.points[-1].position
            wx = x + math.cos(yaw) * ex - math.sin(yaw) * ey
            wy = y + math.sin(yaw) * ex + math.cos(yaw) * ey
            nearest.append(min(1.0 - abs(wy), wx, 14.0 - wx) - inflated)

    run_trial(scenario, 0, 0, "dgap+", "holonomic", 0, observer=observe)
    assert len(nearest) > 100
    assert min(nearest) > 0.0, sorted(nearest)[:5]
