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
# Successes when the floors were set (the release that landed issue 11's scan propagation,
# uncertainty reach, tracking feedback, measured control period and kinematic feasibility):
# canonical scenarios of 16 trials per robot, environments of 18. Floors 8, 11, 10, 9.
# corridor_approaching fails every holonomic trial of seeds 0-3 here (3 of 4 succeeded on the
# release before); over seeds 0-19 both releases succeed in 6 of 20 (holonomic) and 7 vs 8
# of 20 (diffdrive): the scenario's weak evasion (issue 12), not this change, and seeds 0-3
# were the old release's luck.
CANONICAL_ACHIEVED = {"holonomic": 12, "diffdrive": 14}
ENVS_ACHIEVED = {"holonomic": 14, "diffdrive": 13}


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
