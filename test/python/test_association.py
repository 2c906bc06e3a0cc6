"""associate_points and compensate_ego_motion through the bindings: gating by tau,
permutations, and a robot that moved too much between scans for raw matching."""

import math

import dynamic_gap as dg
import numpy as np
import pytest


def pose_after(v, w, dt, steps=20000):
    """World pose (x, y, theta) after holding body twist (v, w) for dt, by midpoint steps."""
    x = np.zeros(2)
    th = 0.0
    h = dt / steps
    for _ in range(steps):
        mid = th + 0.5 * w * h
        c, s = math.cos(mid), math.sin(mid)
        x = x + h * np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])
        th += w * h
    return x, th


def seen_from(pose, world):
    x, th = pose
    c, s = math.cos(th), math.sin(th)
    d = np.asarray(world) - x
    return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])


def cfg(tau):
    c = dg.AssociationConfig()
    c.max_distance = tau
    return c


def test_permutation_recovered():
    prev = [np.array(p) for p in [(1.0, 0.0), (0.0, 2.0), (-3.0, 1.0), (2.0, -2.0)]]
    perm = [2, 0, 3, 1]
    cur = [prev[i] + np.array([0.1, -0.05]) for i in perm]
    a = dg.associate_points(prev, cur)
    assert list(a.previous_of_current) == perm
    assert np.allclose(a.distance, math.hypot(0.1, 0.05), atol=1e-12)


def test_gating_by_tau():
    prev = [np.array([0.0, 0.0]), np.array([5.0, 0.0])]
    cur = [np.array([0.2, 0.0]), np.array([5.0, 1.5])]
    a = dg.associate_points(prev, cur, cfg(1.0))
    assert list(a.previous_of_current) == [0, -1]
    assert a.distance[0] == pytest.approx(0.2, abs=1e-12)
    assert a.distance[1] == math.inf
    b = dg.associate_points(prev, cur, cfg(2.0))
    assert list(b.previous_of_current) == [0, 1]


def test_far_unrelated_points_do_not_break_a_valid_match():
    # Raw minimum total distance would pair (0,0) with (0,-50) and (0,50) with (0.5,0)
    # (50 + 50.0025 < 0.5 + 100) and gate both away; the 0.5 m match must survive.
    prev = [np.array([0.0, 0.0]), np.array([0.0, 50.0])]
    cur = [np.array([0.5, 0.0]), np.array([0.0, -50.0])]
    a = dg.associate_points(prev, cur)
    assert list(a.previous_of_current) == [0, -1]


def test_invalid_config_and_input():
    message = r"association\.max_distance must be finite and > 0 \(got -1\)"
    with pytest.raises(dg.InvalidConfig, match=message):
        dg.associate_points([np.zeros(2)], [np.zeros(2)], cfg(-1.0))
    with pytest.raises(dg.InvalidInput, match=r"previous\[0\]"):
        dg.associate_points([np.array([math.nan, 0.0])], [np.zeros(2)])


def test_compensation_needed_for_pure_rotation():
    # Five points 6 m away, 0.25 rad apart; the robot turns 0.25 rad in place: each point
    # now sits where its neighbour was and 1.50 m (> tau) from its own old place.
    world = [6.0 * np.array([math.cos(0.25 * k), math.sin(0.25 * k)]) for k in range(-2, 3)]
    w, dt = 1.25, 0.2
    pose = pose_after((0.0, 0.0), w, dt)
    cur = [seen_from(pose, p) for p in world]
    raw = dg.associate_points(world, cur)
    assert list(raw.previous_of_current) == [-1, 0, 1, 2, 3]  # a mismatch
    comp = dg.associate_points(dg.compensate_ego_motion(world, np.zeros(2), w, dt), cur)
    assert list(comp.previous_of_current) == [0, 1, 2, 3, 4]
    assert max(comp.distance) < 1e-8


def test_compensation_needed_for_translation_and_rotation():
    rng = np.random.default_rng(7)
    ranges, bearings = rng.uniform(2, 5, 8), rng.uniform(-math.pi, math.pi, 8)
    world = [r * np.array([math.cos(b), math.sin(b)]) for r, b in zip(ranges, bearings)]
    v, w, dt = np.array([1.2, 0.3]), 0.9, 0.8
    pose = pose_after(v, w, dt)
    cur = [seen_from(pose, p) for p in world]
    assert all(np.linalg.norm(c - p) > 1.0 for c, p in zip(cur, world))  # setup: each moved > tau
    raw = dg.associate_points(world, cur)
    assert list(raw.previous_of_current) != list(range(8))
    comp = dg.associate_points(dg.compensate_ego_motion(world, v, w, dt), cur)
    assert list(comp.previous_of_current) == list(range(8))
    assert max(comp.distance) < 1e-7


def test_speed_gate_tightens_tau():
    c = dg.AssociationConfig()
    assert dg.gate_distance(c, 0.04) == pytest.approx(0.15 + 3.0 * 0.04)
    assert dg.gate_distance(c, 1.0) == pytest.approx(c.max_distance)
    c.max_point_speed = 0.0
    assert dg.gate_distance(c, 0.04) == pytest.approx(c.max_distance)
    c.max_point_speed = -2.0
    with pytest.raises(dg.InvalidConfig, match=r"association.max_point_speed must be finite and >= 0 \(got -2\)"):
        c.validate()
