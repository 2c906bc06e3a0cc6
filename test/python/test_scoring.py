"""Trajectory scoring through the bindings (mirrors test/cpp/test_scoring.cpp)."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from scene_utils import Scene, run_edges


def straight(v, dt=0.5, duration=4.0):
    n = round(duration / dt)
    return dg.Trajectory([dg.TrajectoryPoint(k * dt, [v[0] * k * dt, v[1] * k * dt],
                                             math.atan2(v[1], v[0]), list(v)) for k in range(n + 1)])


def static_scans(scene, beams=1440):
    return dg.propagate_scan(dg.PolarScan(scene.full_scan(beams)), [])


def test_invalid_config():
    c = dg.ScoringConfig()
    c.max_distance = 0.3
    with pytest.raises(dg.InvalidConfig) as e:
        dg.TrajectoryScorer(c)
    assert str(e.value) == "scoring.max_distance must be finite and > scoring.inflated_radius (got 0.3)"


def test_obstacle_cost_hand_values():
    assert dg.obstacle_cost(0.3) == math.inf          # d = r_infl
    assert dg.obstacle_cost(0.4) == pytest.approx(math.exp(-0.5))   # r_infl + 0.1
    assert dg.obstacle_cost(0.45) == pytest.approx(math.exp(-0.75))
    assert dg.obstacle_cost(0.5) == 0.0 and dg.obstacle_cost(3.0) == 0.0


def test_straight_trajectory_past_wall():
    s = static_scans(Scene(segments=[(-5, 0.4, 5, 0.4)]))
    scorer = dg.TrajectoryScorer()
    scorer.prepare(s, [3.0, 0.0])
    c = scorer.score(straight((0.25, 0.0)))
    assert c.terminal == pytest.approx(2.0)
    assert c.obstacle == pytest.approx(math.exp(-0.5), abs=1e-3)
    assert c.total == pytest.approx(2.0 + math.exp(-0.5), abs=1e-3)
    assert c.first_collision == -1 and c.safe


def test_first_collision():
    s = static_scans(Scene(segments=[(0.6, 0.25, 5, 0.25)]))
    scorer = dg.TrajectoryScorer()
    scorer.prepare(s, [3.0, 0.0])
    c = scorer.score(straight((0.25, 0.0)))
    assert c.first_collision == 4 and c.total == math.inf and not c.safe


def test_moving_obstacle_scored_at_future_position():
    scan = dg.PolarScan(Scene(discs=[(1.0, 1.2, 0.2)]).full_scan(1440))
    scorer = dg.TrajectoryScorer()
    scorer.prepare(dg.propagate_scan(scan, run_edges(scan, (0.0, -0.4))), [3.0, 0.0])
    assert scorer.score(straight((0.25, 0.0))).first_collision == 5
    scorer.prepare(dg.propagate_scan(scan, run_edges(scan, (0.0, 0.0))), [3.0, 0.0])
    assert scorer.score(straight((0.25, 0.0))).obstacle == 0.0


def test_score_all_and_best():
    s = static_scans(Scene(segments=[(0.6, 0.25, 5, 0.25)]))
    scorer = dg.TrajectoryScorer()
    scorer.prepare(s, [2.0, 0.0])
    costs = scorer.score_all([straight((0.25, 0.0)), straight((0.0, -0.25)), straight((0.25, -0.1))])
    assert costs[0].total == math.inf
    assert dg.TrajectoryScorer.best(costs) == int(np.argmin([c.total for c in costs]))


def test_relative_velocity_cost_by_hand():
    assert dg.relative_velocity_cost([0, 0], [1, 0], [2, 0], [1, 0]) == pytest.approx(0.5)
    assert dg.relative_velocity_cost([0, 0], [1, 0], [2, 0], [-1, 0]) == pytest.approx(2.5)
    assert dg.relative_velocity_cost([0, 0], [1, 0], [-2, 0], [-1, 0]) == pytest.approx(0.5)


def test_social_off_by_default_and_head_on_costs_more():
    def social(agent_v, weight):
        c = dg.ScoringConfig()
        c.social_weight, c.social_radius = weight, 1.5
        scan = dg.PolarScan(Scene(discs=[(1.2, 0.0, 0.2)]).full_scan(1440))
        scorer = dg.TrajectoryScorer(c)
        scorer.prepare(dg.propagate_scan(scan, run_edges(scan, agent_v)), [2.0, 0.0])
        return scorer.score(straight((0.5, 0.0), 0.5, 0.5)).social

    assert social((-0.5, 0.0), 0.0) == 0.0
    # Following: 0.5 / 1.0; head-on: (0.5 + 0.5) / 0.5 (see the C++ test).
    assert social((0.5, 0.0), 3.0) == pytest.approx(1.5, abs=1e-6)
    assert social((-0.5, 0.0), 3.0) == pytest.approx(6.0, abs=1e-6)


def test_scorer_objects():
    s = static_scans(Scene(segments=[(-5, 0.4, 5, 0.4)]))
    p = dg.PoseWiseScorer()
    assert p.name == "pose_wise" and dg.SocialScorer().name == "social"
    p.prepare(s, [3.0, 0.0])
    c = p.score(straight((0.25, 0.0)))
    assert c.terminal == pytest.approx(2.0) and c.total == 0.0


def test_scan_distance_equals_brute_force():
    scene = Scene(discs=[(1.0, -1.0, 0.3), (-0.5, 0.8, 0.2)], segments=[(-3, 1.5, 3, 1.5)])
    rng = np.random.default_rng(7)
    for laser in (scene.full_scan(512), scene.scan(181, -math.pi / 2, math.pi / 180)):
        s = dg.propagate_scan(dg.PolarScan(laser), [])
        pts = s.points(0)
        for p in rng.uniform(-2.5, 2.5, size=(300, 2)):
            d = np.hypot(*(pts - p).T)
            brute = d[d < 0.5].min() if (d < 0.5).any() else math.inf
            assert dg.scan_distance(s, 0, p, 0.5) == pytest.approx(brute, abs=1e-12)
