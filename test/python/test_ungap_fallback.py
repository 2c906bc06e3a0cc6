"""Ungap trajectories are the planner's fallback [paper: ungaps are planned within "in
situations where no gaps exist"]: a switch never takes an ungap trajectory while a gap or
waypoint trajectory is safe, and in a corridor too narrow to pass a receding person the
robot trails it through the ungap to the goal."""

import dynamic_gap as dg
import pytest
from dynamic_gap.scenarios import load_scenario
from dynamic_gap.trial import run_trial

GAP_SOURCES = (dg.TrajectorySource.GAP_TUBE, dg.TrajectorySource.WAYPOINT)


def _watch(scenario_name, time_limit, trial=0, agents=None):
    scenario = load_scenario(scenario_name, agents)
    start, goal = scenario.trials()[trial]
    seen = {"switches_to_ungap": 0, "ungap_over_safe_gap": 0, "sources": set()}

    def observer(obs, out):
        if out.status != dg.Status.OK:
            return
        seen["sources"].add(out.chosen.source)
        if out.switched and out.chosen.source == dg.TrajectorySource.UNGAP:
            seen["switches_to_ungap"] += 1
            if any(c.source in GAP_SOURCES and cost.safe for c, cost in zip(out.candidates, out.costs)):
                seen["ungap_over_safe_gap"] += 1

    metrics = run_trial(scenario, start, goal, "dgap+", "holonomic", seed=0, time_limit=time_limit,
                        observer=observer)
    return metrics, seen


def test_receding_corridor_is_passed_by_trailing_through_the_ungap():
    metrics, seen = _watch("corridor_receding", 60.0)
    assert metrics.outcome == "success"
    assert dg.TrajectorySource.UNGAP in seen["sources"]
    assert seen["ungap_over_safe_gap"] == 0


@pytest.mark.parametrize("trial", [0, 6, 12])
def test_no_switch_prefers_an_ungap_to_a_safe_gap_among_people(trial):
    _, seen = _watch("empty", 40.0, trial=trial, agents=15)
    assert seen["ungap_over_safe_gap"] == 0
