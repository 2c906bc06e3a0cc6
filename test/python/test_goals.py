"""Gap goal placement through the bindings: mirrors test/cpp/test_goals.cpp."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from test_manipulation import gap, pt


def test_midpoint_without_waypoint():
    g = gap(pt(2.0, -0.5, (0.2, 0.0)), pt(1.0, 0.5, (0.0, 0.4)))
    goal = dg.place_gap_goal(g)
    assert goal.kappa == 0.5
    assert np.allclose(goal.velocity, [0.1, 0.2])


def test_waypoint_bearing_hand_derived():
    g = gap(pt(2.0, -0.5), pt(1.0, 0.5))
    goal = dg.place_gap_goal(g, np.array([5.0, 0.0]))
    assert goal.kappa == pytest.approx(2.0 / 3.0, abs=1e-15)
    assert np.allclose(goal.position, [4.0 / 3.0 * math.cos(0.5), 0.0], atol=1e-15)


@pytest.mark.parametrize("bearing,kappa", [(0.9, 1.0), (-1.2, 0.0), (2.9, 1.0), (-2.9, 0.0)])
def test_outside_waypoint_clamps(bearing, kappa):
    g = gap(pt(2.0, -0.5), pt(2.0, 0.5))
    wp = 3.0 * np.array([math.cos(bearing), math.sin(bearing)])
    assert dg.place_gap_goal(g, wp).kappa == kappa


def test_mirror():
    g = gap(pt(1.3, -0.9, (0.1, 0.3)), pt(2.6, 0.7, (-0.4, 0.1)))
    from test_manipulation import mirror_point
    m = gap(mirror_point(g.left), mirror_point(g.right))
    a = dg.place_gap_goal(g, np.array([4.0, 0.8]))
    b = dg.place_gap_goal(m, np.array([4.0, -0.8]))
    assert b.kappa == pytest.approx(1.0 - a.kappa, abs=1e-12)
    assert np.allclose(b.position, [a.position[0], -a.position[1]], atol=1e-12)


def test_reflex_gap_refused_and_ungap_goal():
    with pytest.raises(dg.InvalidInput):
        dg.place_gap_goal(gap(pt(2.0, -2.0), pt(2.0, 2.0)))
    goal = dg.place_ungap_goal(pt(2.0, -0.125, (0.5, 0)), pt(2.0, 0.125, (0.5, 0)), 0.3)
    assert goal.position[0] == pytest.approx(2.0 * math.cos(0.125) - 0.3 - 2.0 * math.sin(0.125))
    assert np.allclose(goal.velocity, [0.5, 0.0])
    assert dg.place_ungap_goal(pt(0.4, -0.3), pt(0.4, 0.3), 0.3) is None
