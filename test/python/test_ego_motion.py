"""Ego motion through the bindings: the arc chord of a turning robot, frame change, and the
inertial (centripetal) acceleration derived from successive twists."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from numeric import rk4


def rk4_twist(v, w, dt, steps=2000):
    def f(s):
        c, sn = math.cos(s[2]), math.sin(s[2])
        return np.array([c * v[0] - sn * v[1], sn * v[0] + c * v[1], w])

    return rk4(f, np.zeros(3), dt, steps)


def test_arc_chord():
    # 1 m/s, 0.5 rad/s for 2 s: 1 rad of a radius-2 circle; chord 2 r sin(0.5) at angle 0.5.
    d = dg.integrate_twist(np.array([1.0, 0.0]), 0.5, 2.0)
    assert d.rotation == pytest.approx(1.0, abs=1e-15)
    assert np.allclose(d.translation, [2 * math.sin(1.0), 2 * (1 - math.cos(1.0))], atol=1e-12)
    assert np.linalg.norm(d.translation) == pytest.approx(4 * math.sin(0.5), abs=1e-12)
    assert math.atan2(d.translation[1], d.translation[0]) == pytest.approx(0.5, abs=1e-12)


@pytest.mark.parametrize("turn", [0.0, 1e-9, 0.99e-6, 1.01e-6, 1e-3, 0.3, 2.0, 6.0])
def test_matches_rk4(turn):
    v, dt = np.array([1.3, -0.6]), 0.5
    d = dg.integrate_twist(v, turn / dt, dt)
    ref = rk4_twist(v, turn / dt, dt)
    assert np.linalg.norm(d.translation - ref[:2]) < 1e-12
    assert d.rotation == pytest.approx(ref[2], abs=1e-12)


def test_to_frame_after_by_hand():
    # 1 m forward then 90 deg left: the point (1, 1) is now straight ahead at 1 m.
    d = dg.integrate_twist(np.array([0.0, 0.0]), math.pi / 2, 1.0)  # pure rotation ...
    assert np.allclose(dg.to_frame_after(d, np.array([0.0, 1.0])), [1.0, 0.0], atol=1e-15)
    # ... and a full displacement (1, 0, 90 deg) composed from its closed form.
    d2 = dg.integrate_twist(np.array([math.pi / 4, -math.pi / 4]), math.pi / 2, 1.0)
    assert np.allclose(d2.translation, [1.0, 0.0], atol=1e-14)
    assert np.allclose(dg.to_frame_after(d2, np.array([1.0, 1.0])), [1.0, 0.0], atol=1e-14)


def test_circle_at_constant_speed_is_centripetal():
    v, r = 1.5, 3.0
    w = v / r
    est = dg.EgoAccelerationEstimator()
    a = est.start(np.array([v, 0.0]), w)
    for _ in range(100):
        a = est.update(0.04, np.array([v, 0.0]), w)
    # v^2 / r = 0.75 m/s^2 toward the centre, at (0, +r) in the body frame.
    assert np.allclose(a, [0.0, v * v / r], atol=1e-12)
    assert np.allclose(est.acceleration, a, atol=0)


def test_holonomic_circle_matches_world_differencing():
    vb, w, t, h = np.array([0.8, -0.6]), 1.2, 0.7, 1e-5

    def rot(a):
        return np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])

    aw = (rot(w * (t + h)) @ vb - rot(w * (t - h)) @ vb) / (2 * h)
    ab = rot(-w * t) @ aw
    cfg = dg.EgoAccelerationConfig()
    cfg.filter_time_constant = 0.0
    est = dg.EgoAccelerationEstimator(cfg)
    est.start(vb, w)
    a = est.update(0.05, vb, w)
    assert np.linalg.norm(a - ab) < 1e-8
    assert np.linalg.norm(a) == pytest.approx(np.dot(vb, vb) / (np.linalg.norm(vb) / w), abs=1e-12)


def test_low_pass_step_response():
    tau, dt = 0.1, 0.01
    alpha = dt / (tau + dt)
    cfg = dg.EgoAccelerationConfig()
    cfg.filter_time_constant = tau
    est = dg.EgoAccelerationEstimator(cfg)
    est.start(np.zeros(2), 0.0)
    for n in range(1, 31):
        a = est.update(dt, np.array([2.0 * n * dt, 0.0]), 0.0)
        assert a[0] == pytest.approx(2.0 * (1 - (1 - alpha) ** n), abs=1e-12)


def test_acceleration_property_is_a_copy():
    est = dg.EgoAccelerationEstimator()
    est.start(np.array([1.0, 0.0]), 0.5)
    before = est.acceleration
    held = before.copy()
    est.update(0.1, np.array([3.0, 0.0]), 0.5)
    assert np.array_equal(before, held)
    assert not np.array_equal(est.acceleration, held)


def test_invalid_config_and_dt():
    cfg = dg.EgoAccelerationConfig()
    cfg.filter_time_constant = -1.0
    message = r"ego_acceleration\.filter_time_constant must be finite and >= 0 \(got -1\)"
    with pytest.raises(dg.InvalidConfig, match=message):
        dg.EgoAccelerationEstimator(cfg)
    est = dg.EgoAccelerationEstimator()
    est.start(np.zeros(2), 0.0)
    for dt in (0.0, -0.1, math.nan):
        with pytest.raises(dg.InvalidInput, match=r"^dt must be finite and > 0"):
            est.update(dt, np.zeros(2), 0.0)
    with pytest.raises(dg.InvalidInput, match=r"ego\.linear_velocity"):
        dg.EgoMotion(np.array([math.nan, 0.0]), 0.0).validate()
