"""Per-trial metrics on hand-made trial records (no simulator)."""

import math

import numpy as np
import pytest
from dynamic_gap.metrics import OUTCOMES, TrialRecorder, classify, summarize


@pytest.mark.parametrize("reached, collisions, outcome", [
    (True, 0, "success"), (False, 0, "timeout"), (True, 2, "failed"), (False, 1, "failed_timeout")])
def test_outcome_classes(reached, collisions, outcome):
    assert classify(reached, collisions) == outcome


def _pass_by_agent():
    """Robot radius 0.2 drives x = 0 .. 4 m along y = 0 at 1 m/s, cycles of 0.1 s, past an
    agent of radius 0.25 standing at (2, 0.5). In personal space while |p - a| < 0.5 + 0.2,
    i.e. |x - 2| < sqrt(0.7^2 - 0.5^2) = 0.49: the cycles at x = 1.6 .. 2.4 (9 of them)."""
    rec = TrialRecorder(robot_radius=0.2, agent_radii=np.array([0.25]))
    for k in range(41):
        t = 0.1 * k
        rec.record(t, (t, 0.0), [[2.0, 0.5]], static_contacts=0, agent_contacts=0, planner_time=0.01)
    return rec


def test_time_in_personal_space_on_a_pass_by():
    m = _pass_by_agent().finish(reached=True, time=4.0)
    assert m.time_in_personal_space == pytest.approx(0.9, abs=1e-9)  # 9 cycles of 0.1 s
    assert abs(m.time_in_personal_space - 2 * math.sqrt(0.49 - 0.25)) < 0.1  # continuous: 0.98 s
    assert m.min_agent_distance == pytest.approx(0.5 - 0.2 - 0.25)
    assert m.path_length == pytest.approx(4.0)
    assert m.outcome == "success" and m.time_to_goal == pytest.approx(4.0)
    assert m.mean_planner_time == pytest.approx(0.01) and m.cycles == 41


def test_far_agent_and_no_agents():
    rec = TrialRecorder(0.2, np.array([0.25]))
    rec.record(0.0, (0, 0), [[5.0, 5.0]])
    rec.record(1.0, (1, 0), [[5.0, 5.0]])
    assert rec.finish(False, 1.0).time_in_personal_space == 0.0
    rec = TrialRecorder(0.2, np.zeros(0))
    rec.record(0.0, (0, 0), np.zeros((0, 2)))
    m = rec.finish(False, 180.0)
    assert m.min_agent_distance is None and m.outcome == "timeout" and m.time_to_goal is None


def test_collisions_split_and_classified():
    rec = TrialRecorder(0.2, np.array([0.25]))
    rec.record(0.0, (0, 0), [[3, 0]], static_contacts=0, agent_contacts=0)
    rec.record(0.1, (0.1, 0), [[3, 0]], static_contacts=1, agent_contacts=0)
    rec.record(0.2, (0.2, 0), [[3, 0]], static_contacts=1, agent_contacts=2)  # cumulative counts
    m = rec.finish(reached=True, time=0.2)
    assert (m.static_collisions, m.agent_collisions, m.collisions) == (1, 2, 3)
    assert m.outcome == "failed"
    assert rec.finish(reached=False, time=0.2).outcome == "failed_timeout"


def test_summary_counts_trials_and_averages_successes():
    ok = _pass_by_agent().finish(True, 4.0)
    slow = TrialRecorder(0.2, np.zeros(0))
    slow.record(0.0, (0, 0))
    timeout = slow.finish(False, 180.0)
    hit = TrialRecorder(0.2, np.zeros(0))
    hit.record(0.0, (0, 0), static_contacts=3)
    failed = hit.finish(True, 10.0)
    row = summarize([ok, timeout, failed])
    assert row["trials"] == 3 and sum(row[k] for k in OUTCOMES) == 3
    assert (row["success"], row["timeout"], row["failed"], row["failed_timeout"]) == (1, 1, 1, 0)
    assert row["collisions"] == 1 and row["static_collisions"] == 1 and row["agent_collisions"] == 0  # trials
    assert row["collision_events"] == 3 and row["static_collision_events"] == 3 and row["agent_collision_events"] == 0
    assert row["mean_time_to_goal"] == pytest.approx(4.0)  # successes only
    assert row["time_in_personal_space"] == pytest.approx(0.9)
    assert row["collisions_per_failed_trial"] == [3]
