"""Seeded outcome floors: a regression of the planner's behaviour fails CI.

The benchmark smoke tests check only the shape of the JSON; these run the planner in closed
loop on fixed, seeded trials and require at least a floor of successes. Each floor is what the
code achieved when it was set (recorded beside it) minus about two binomial standard deviations
(sqrt(n p (1 - p))), so that noise from an unrelated change does not fail CI and a real
regression does. The seeds are fixed in advance (0-3 and the first trials of seed 0), not
chosen to pass. Deselected under the sanitizers (scripts/sanitize.sh): there it would take
ten times longer and test the same code.
"""

import math

import pytest
from dynamic_gap.bench_envs import run_specs, trial_seed
from dynamic_gap.scenarios import CANONICAL, ENVIRONMENTS, load_scenario
from dynamic_gap.trial import TrialSpec

ROBOTS = ("holonomic", "diffdrive")
#: (start, goal) pairs of each environment used here: one per start, goals rotated
ENV_PAIRS = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0), (0, 3)]
# Successes when the floors were set: the release in which early evasion counts where a plan
# leaves the robot (issue 12), canonical scenarios of 16 trials per robot (floors 13 and 13),
# environments of 18 (floors 16 and 16). Its canonical failures: corridor_approaching seed 2
# (holonomic, a timeout) and closing_reopening seed 1 (diffdrive, a timeout). Before it the
# holonomic robot timed out in corridor_approaching in all of seeds 0-3 (12 of 16), backing
# down the corridor ahead of the person (test_escape_out_of_line.py).
CANONICAL_ACHIEVED = {"holonomic": 15, "diffdrive": 15}
ENVS_ACHIEVED = {"holonomic": 18, "diffdrive": 18}


def floor(achieved: int, trials: int) -> int:
    """``achieved`` minus two binomial standard deviations at the achieved rate (at least 1)."""
    p = achieved / trials
    return max(0, math.floor(achieved - 2.0 * max(1.0, math.sqrt(trials * p * (1.0 - p)))))


def successes(specs):
    results = run_specs(specs, workers=2, title="outcome floors", progress=False)
    return sum(m.outcome == "success" for _, m in results), [(s, m.outcome) for s, m in results]


@pytest.mark.parametrize("robot", ROBOTS)
def test_canonical_scenarios_over_seeds_0_to_3(robot):
    specs = [TrialSpec(name, None, 0, 0, "dgap+", robot, seed) for name in CANONICAL for seed in range(4)]
    achieved = CANONICAL_ACHIEVED[robot]
    got, outcomes = successes(specs)
    assert got >= floor(achieved, len(specs)), (got, [o for o in outcomes if o[1] != "success"])


@pytest.mark.parametrize("robot", ROBOTS)
def test_environments_with_15_agents(robot):
    for env in ENVIRONMENTS:
        assert set(ENV_PAIRS) <= set(load_scenario(env).trials())
    specs = [TrialSpec(env, 15, s, g, "dgap+", robot, trial_seed(0, s, g)) for env in ENVIRONMENTS
             for s, g in ENV_PAIRS]
    achieved = ENVS_ACHIEVED[robot]
    got, outcomes = successes(specs)
    assert got >= floor(achieved, len(specs)), (got, [o for o in outcomes if o[1] != "success"])


def test_floor_is_two_standard_deviations_below():
    assert floor(16, 16) == 14    # p = 1: the margin is at least 2 trials
    assert floor(15, 16) == 13    # sqrt(16 * 15/16 * 1/16) = 0.97 < 1 -> 15 - 2
    assert floor(16, 18) == 13    # sqrt(18 * 16/18 * 2/18) = 1.33 -> 16 - 2.67 = 13.33
    assert floor(10, 18) == 5     # sqrt(18 * 10/18 * 8/18) = 2.11 -> 10 - 4.22 = 5.78


# bench headon at seed 0 (dynamic_gap.head_on's 135 cases per robot, 80 of them escapable),
# the release that landed issue 12's evasion: escapable cases in which the robot was touched,
# 3 (holonomic) and 15 (diffdrive); the release before (19a25cd) had 3 and 20. The test's
# ceilings are these plus two binomial standard deviations: 7 and 22.
HEADON_TOUCHED = {"holonomic": 3, "diffdrive": 15}


def ceiling(achieved: int, trials: int) -> int:
    """``achieved`` plus two binomial standard deviations at the achieved rate (at least 1)."""
    p = achieved / trials
    return math.ceil(achieved + 2.0 * max(1.0, math.sqrt(trials * p * (1.0 - p))))


@pytest.mark.parametrize("robot", ROBOTS)
def test_head_on_cases_the_robot_could_escape(robot):
    from dynamic_gap.bench_backend import Backend, map_ordered
    from dynamic_gap.bench_headon import _run
    from dynamic_gap.head_on import default_cases, escape_exists

    tasks = [(c, robot, 0, "dgap+", escape_exists(c, robot)) for c in default_cases()]
    results = map_ordered(_run, tasks, Backend("local", 2))
    escapable = [r for r in results if r.escapable]
    touched = [r.case.name for r in escapable if r.touched]
    assert len(touched) <= ceiling(HEADON_TOUCHED[robot], len(escapable)), touched
