"""Gap tube feasibility through the bindings: mirrors test/cpp/test_feasibility.cpp."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from test_propagation import fine, gap, passing_agents, polar, pt


def static_front():
    return gap(pt(polar(2, -0.3)), pt(polar(2, 0.3)))


def test_static_gap_in_front_is_feasible():
    (tube,) = dg.propagate_gaps([static_front()], True)
    r = dg.evaluate_tube(tube, 0.5)
    assert r and r.failure == dg.Infeasibility.NONE and r.segment == 0
    assert r.interception.time == pytest.approx(2 * math.cos(0.3) / 0.5)
    assert r.interception.heading == pytest.approx(0.0, abs=1e-12)


def test_closing_gap_is_infeasible_with_reason():
    g = gap(pt(polar(2, -0.3), (0, 0.5)), pt(polar(2, 0.3), (0, -0.5)))
    (tube,) = dg.propagate_gaps([g], False, fine())
    r = dg.evaluate_tube(tube, 0.5)
    assert not r and r.failure == dg.Infeasibility.CLOSES_FIRST
    assert "closes at t=1.18" in r.reason
    assert dg.evaluate_tube(tube, 2.0).feasible


def test_receding_gap_is_infeasible():
    v = (1.0, 0.0)
    (tube,) = dg.propagate_gaps([gap(pt(polar(2, -0.3), v), pt(polar(2, 0.3), v))], True)
    r = dg.evaluate_tube(tube, 0.5)
    assert r.failure == dg.Infeasibility.KINEMATIC and "recedes" in r.reason


def test_reopened_gap_after_waiting():
    a = dg.propagate_gaps(passing_agents(), False, fine())[1]
    strict = dg.FeasibilityConfig()
    strict.reject_beyond_horizon = True
    r = dg.evaluate_tube(a, 1.0, None, strict)
    assert r.feasible and r.segment == 3 and r.start_time == pytest.approx(7 / 3, abs=1e-6)
    assert r.arrival_time <= 5.0
    assert not dg.evaluate_tube(a, 0.4, None, strict).feasible


def test_config_and_prune():
    c = dg.FeasibilityConfig()
    c.lifespan_margin = -1.0
    with pytest.raises(dg.InvalidConfig, match="feasibility.lifespan_margin"):
        c.validate()
    with pytest.raises(dg.InvalidInput):
        dg.evaluate_tube(dg.GapTube(), 0.0)
    v = (1.0, 0.0)
    fleeing = gap(pt(polar(2, 1.0), v), pt(polar(2, 1.5), v))
    tubes = [dg.GapTube([dg.TubeSegment(g, 0.0, 5.0, True)], i)
             for i, g in enumerate([static_front(), fleeing, static_front()])]
    results = dg.evaluate_tubes(tubes, 0.5, np.array([5.0, 0.0]))
    kept = dg.prune_infeasible(tubes, results)
    assert [k.tube.source for k in kept] == [0, 2]
    with pytest.raises(dg.InvalidInput):
        dg.prune_infeasible(tubes, results[:1])
    assert dg.evaluate_tube(dg.GapTube(), 1.0).failure == dg.Infeasibility.NO_AVAILABLE_SEGMENT


def test_intercept_beyond_the_horizon_is_rejected():
    # Issue 11: the last segment accepted a 191 s intercept against a 5 s horizon.
    v = (0.99, 0.0)
    (tube,) = dg.propagate_gaps([gap(pt(polar(2, -0.3), v), pt(polar(2, 0.3), v))], True)
    strict = dg.FeasibilityConfig()
    strict.reject_beyond_horizon = True  # off by default, see FeasibilityConfig
    r = dg.evaluate_tube(tube, 1.0, None, strict)
    assert r.interception.time == pytest.approx(2 * math.cos(0.3) / 0.01)
    assert not r and r.failure == dg.Infeasibility.CLOSES_FIRST and "reaches the horizon" in r.reason
    old = dg.FeasibilityConfig()
    old.reject_beyond_horizon = False
    assert dg.evaluate_tube(tube, 1.0, None, old).feasible


def robot(model, max_speed=1.0):
    c = dg.RolloutConfig()
    c.model, c.max_speed, c.max_angular_velocity = model, max_speed, 1.0
    c.max_linear_acceleration, c.max_angular_acceleration = 1.0, 2.0
    return c


def test_acceleration_from_rest_misses_a_gap_that_full_speed_makes():
    # Closes at 1.182 s; 2 m/s PN from t = 0: 0.955 s. From rest at 1 m/s^2: 1.955 s.
    g = gap(pt(polar(2, -0.3), (0, 0.5)), pt(polar(2, 0.3), (0, -0.5)))
    (tube,) = dg.propagate_gaps([g], False, fine())
    assert dg.evaluate_tube(tube, 2.0).feasible
    holo = robot(dg.RobotModel.HOLONOMIC, 2.0)
    rest = dg.evaluate_tube(tube, holo, dg.StartMotion())
    assert not rest and rest.failure == dg.Infeasibility.UNREACHABLE
    moving = dg.evaluate_tube(tube, holo, dg.StartMotion(np.array([2.0, 0.0])))
    assert moving and moving.reach_time == pytest.approx(math.cos(0.3), abs=1e-6)


def test_differential_drive_facing_away_cannot_turn_in_time():
    pr, pl = np.array(polar(1.6, 2.3)), np.array(polar(1.6, 2.9))
    c = 0.5 * (pr + pl)
    (tube,) = dg.propagate_gaps([gap(pt(pr, (c - pr) / 2.5), pt(pl, (c - pl) / 2.5))], True, fine())[:1]
    assert dg.evaluate_tube(tube, 1.0).feasible
    holo = dg.evaluate_tube(tube, robot(dg.RobotModel.HOLONOMIC), dg.StartMotion())
    assert holo and holo.reach_time == pytest.approx(1.0 + np.linalg.norm(c) - 0.5, abs=1e-6)
    diff = dg.evaluate_tube(tube, robot(dg.RobotModel.DIFFERENTIAL_DRIVE), dg.StartMotion())
    assert not diff and diff.failure == dg.Infeasibility.UNREACHABLE
