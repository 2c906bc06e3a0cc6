"""Gap trajectory rollout through the bindings: mirrors test/cpp/test_rollout.cpp."""

import math

import dynamic_gap as dg
import numpy as np
import pytest


def goal(p, v=(0.0, 0.0)):
    g = dg.GapGoal()
    g.position = np.array(p, dtype=float)
    g.velocity = np.array(v, dtype=float)
    return g


def config(model=dg.RobotModel.HOLONOMIC):
    c = dg.RolloutConfig()
    c.model = model
    return c


def point_at(traj, t):
    hits = [p for p in traj.points if abs(p.time - t) < 1e-9]
    assert hits, f"no point at t={t}"
    return hits[0]


def test_static_goal_is_a_straight_line_reached_at_r_over_v():
    u = np.array([math.cos(0.7), math.sin(0.7)])
    t = dg.rollout_goal(goal(1.2 * u), config())
    assert [p.time for p in t.points] == pytest.approx([0.5 * k for k in range(9)] + [4.25])
    for p in t.points:
        assert np.allclose(p.position, 0.4 * p.time * u, atol=1e-12)
    assert np.allclose(point_at(t, 3.0).position, 1.2 * u)  # r / v = 1.2 / 0.4


def test_crossing_goal_is_met_at_the_intercept_time():
    # sin(theta_e) = 0.24 / 0.4 = 0.6, t = 1.2 / (0.4 * 0.8) = 3.75 s at (1.2, 0.9).
    t = dg.rollout_goal(goal((1.2, 0.0), (0.0, 0.24)), config())
    assert np.allclose(point_at(t, 3.75).position, [1.2, 0.9], atol=1e-9)
    assert t.duration == pytest.approx(5.0)


def test_ungap_trails_the_receding_obstacle():
    t = dg.rollout_ungap(goal((0.6, 0.0), (0.2, 0.0)), config())
    assert t.source == dg.TrajectorySource.UNGAP
    assert np.allclose(point_at(t, 3.0).position, [1.2, 0.0], atol=1e-9)
    assert np.allclose(t.points[-1].position, [1.6, 0.0], atol=1e-9)


@pytest.mark.parametrize("model", [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE])
def test_closed_then_reopened_tube_idles_during_the_closure(model):
    tube = dg.GapTube([dg.TubeSegment(start=0.0, lifespan=2.0, available=False),
                       dg.TubeSegment(start=2.0, lifespan=3.0)])
    t = dg.rollout_tube(tube, [dg.GapGoal(), goal((0.8, 0.0))], config(model))
    for p in t.points:
        if p.time <= 2.0 + 1e-9:
            assert np.allclose(p.position, 0.0)
    assert np.allclose(point_at(t, 4.0).position, [0.8, 0.0], atol=1e-9)


def test_unicycle_never_exceeds_the_turn_rate():
    c = config(dg.RobotModel.DIFFERENTIAL_DRIVE)
    rng = np.random.default_rng(7)
    for _ in range(100):
        t = dg.rollout_goal(goal(rng.uniform(-1.5, 1.5, 2), rng.uniform(-0.2, 0.2, 2)), c)
        for a, b in zip(t.points, t.points[1:]):
            dt = b.time - a.time
            turn = (b.heading - a.heading + math.pi) % (2 * math.pi) - math.pi
            assert abs(turn) <= c.max_angular_velocity * dt + 1e-9
            assert np.linalg.norm(b.position - a.position) <= c.max_speed * dt + 1e-8


@pytest.mark.parametrize("model", [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE])
def test_mirror(model):
    rng = np.random.default_rng(11)
    for _ in range(30):
        p, v = rng.uniform(-1.5, 1.5, 2), rng.uniform(-0.3, 0.3, 2)
        a = dg.rollout_goal(goal(p, v), config(model))
        b = dg.rollout_goal(goal(p * [1, -1], v * [1, -1]), config(model))
        assert len(a) == len(b)
        for pa, pb in zip(a.points, b.points):
            assert np.allclose(pa.position, pb.position * [1, -1], atol=1e-6)


def test_idle_and_validation():
    t = dg.idle_trajectory()
    assert t.source == dg.TrajectorySource.IDLE and len(t) == 11
    c = dg.RolloutConfig()
    c.step = 0.0
    with pytest.raises(dg.InvalidConfig, match="rollout.step"):
        c.validate()
