"""In a corridor too narrow to pass a receding person [paper: Canonical Scenario 2], the
robot trails it through the ungap to the goal without contact; the earlier version (no
ungap trajectories) never tracks one."""

import dynamic_gap as dg
import pytest
from dynamic_gap.scenarios import load_scenario
from dynamic_gap.trial import run_trial


def _sources(planner):
    scenario = load_scenario("corridor_receding")
    sources = set()

    def observer(obs, out):
        if out.status == dg.Status.OK:
            sources.add(out.chosen.source)

    metrics = run_trial(scenario, 0, 0, planner, "holonomic", seed=0, time_limit=60.0, observer=observer)
    return metrics, sources


def test_dgap_plus_trails_the_receding_person_through_the_ungap():
    metrics, sources = _sources("dgap+")
    assert metrics.outcome == "success" and metrics.collisions == 0
    assert dg.TrajectorySource.UNGAP in sources


@pytest.mark.parametrize("planner", ["dgap", "static-gap"])
def test_modes_without_ungaps_never_track_one(planner):
    _, sources = _sources(planner)
    assert dg.TrajectorySource.UNGAP not in sources
