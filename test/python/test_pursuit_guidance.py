"""Parallel navigation through the bindings: mirrors test/cpp/test_pursuit_guidance.cpp."""

import math

import dynamic_gap as dg
import numpy as np
import pytest


def test_static_goal():
    p = 2.0 * np.array([math.cos(0.7), math.sin(0.7)])
    i = dg.parallel_navigation(p, np.zeros(2), 0.5)
    assert i.feasible and i.heading == pytest.approx(0.7) and i.time == pytest.approx(4.0)


def test_crossing_goal():
    i = dg.parallel_navigation(np.array([3.0, 0.0]), np.array([0.0, 0.6]), 1.0)
    assert math.sin(i.theta_e) == pytest.approx(0.6)
    assert i.time == pytest.approx(3.75)
    assert np.allclose(i.point, [3.0, 2.25])


def test_infeasible_goals():
    assert not dg.parallel_navigation(np.array([2.0, 0.0]), np.array([1.5, 0.0]), 1.0)
    assert not dg.parallel_navigation(np.array([2.0, 0.0]), np.array([0.0, 1.2]), 1.0)
    with pytest.raises(dg.InvalidInput):
        dg.parallel_navigation(np.array([1.0, 0.0]), np.zeros(2), 0.0)


def test_mirror_and_intercept():
    rng = np.random.default_rng(3)
    for _ in range(200):
        p, v = rng.uniform(-3, 3, 2), rng.uniform(-1.5, 1.5, 2)
        a = dg.parallel_navigation(p, v, 1.0)
        b = dg.parallel_navigation(p * [1, -1], v * [1, -1], 1.0)
        assert a.feasible == b.feasible
        if a.feasible:
            assert b.heading == pytest.approx(-a.heading, abs=1e-12)
            robot = a.time * np.array([math.cos(a.heading), math.sin(a.heading)])
            assert np.allclose(robot, p + v * a.time, atol=1e-9)


def test_passes_between():
    r, l, vr, vl = np.array([2.0, -0.5]), np.array([2.0, 0.5]), np.zeros(2), np.array([0.0, -1.0])
    g = 0.5 * (r + l)
    i = dg.parallel_navigation(g, 0.5 * (vr + vl), 1.0)
    assert not dg.passes_between(g, r, vr, l, vl, i.time)
    assert dg.passes_between(g, r, vr, l, vl, 0.9)
