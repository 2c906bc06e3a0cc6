"""The gap-point EKF through the bindings: closed-form transition against an RK4 of the
rotating-frame ODE, polar measurement covariance, convergence on simulated scans, covariance
health, and error reporting."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from numeric import rk4


def rot(a):
    return np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])


def cross_z(w, p):
    return np.array([-w * p[1], w * p[0]])


def rk4_model(x, dt, w, a, steps=2000):
    """p' = v - w x p, v' = -a - w x v."""

    def f(s):
        return np.concatenate([s[2:] - cross_z(w, s[:2]), -a - cross_z(w, s[2:])])

    return rk4(f, x, dt, steps)


def pose_at(v, w, t):
    """World pose of a robot holding body twist (v, w) from the origin for t seconds."""
    th = w * t
    if abs(w) < 1e-12:
        return np.asarray(v) * t, 0.0
    s, c = math.sin(th) / w, (1 - math.cos(th)) / w
    return np.array([s * v[0] - c * v[1], c * v[0] + s * v[1]]), th


def in_robot_frame(pose, world):
    x, th = pose
    return rot(-th) @ (np.asarray(world) - x)


def simulate(q0, u, v, w, scans, cfg, rng=None, prior=None, rate=25.0):
    """World-velocity error per scan of one point q0 + u t seen from a robot at twist (v, w)."""
    q0, u, v = (np.asarray(z, dtype=float) for z in (q0, u, v))
    dt = 1.0 / rate
    a_e = cross_z(w, v)

    def measure(t):
        z = in_robot_frame(pose_at(v, w, t), q0 + u * t)
        if rng is None:
            return z
        r = np.linalg.norm(z) + cfg.range_noise * rng.standard_normal()
        b = math.atan2(z[1], z[0]) + cfg.bearing_noise * rng.standard_normal()
        return np.array([r * math.cos(b), r * math.sin(b)])

    f = dg.GapPointFilter(measure(0.0), v if prior is None else np.asarray(prior, float), cfg)
    errors = [np.linalg.norm(f.world_velocity(v) - rot(0.0) @ u)]
    for k in range(1, scans):
        f.predict(dt, w, a_e)
        f.update(measure(k * dt))
        errors.append(np.linalg.norm(f.world_velocity(v) - rot(-w * k * dt) @ u))
    return np.array(errors), f


@pytest.mark.parametrize(
    "dt,w", [(0.04, 0.0), (0.04, 2.4e-3), (0.04, 2.6e-3), (0.2, -2.0), (0.5, 5.0), (1.0, -3.0)]
)
def test_transition_matches_rk4(dt, w):
    rng = np.random.default_rng(int(1000 * dt + 10 * w) % 2**31)
    a = rng.uniform(-2, 2, 2)
    x = rng.uniform(-2, 2, 4)
    f, u = dg.transition(dt, w, a)
    ref = rk4_model(x, dt, w, a)
    assert np.linalg.norm(f @ x + u - ref) < 1e-10 * (1 + np.linalg.norm(ref))
    for i in range(4):
        e = np.eye(4)[i]
        assert np.linalg.norm(f @ e - rk4_model(e, dt, w, np.zeros(2))) < 1e-10


def test_measurement_covariance_is_polar():
    c = dg.EstimationConfig()
    c.range_noise, c.bearing_noise = 0.05, 0.01
    r = 4.0
    for b in (0.0, math.pi / 2, 0.3, -2.7):
        radial = np.array([math.cos(b), math.sin(b)])
        tangential = np.array([-math.sin(b), math.cos(b)])
        m = dg.measurement_covariance(r * radial, c)
        assert m[0, 1] == m[1, 0]
        assert np.allclose(m @ radial, 0.05**2 * radial, atol=1e-15)
        assert np.allclose(m @ tangential, (r * 0.01) ** 2 * tangential, atol=1e-15)


def test_noise_free_static_world_stays_exact():
    errors, _ = simulate((3.0, 1.0), (0.0, 0.0), (1.0, 0.0), 1.2, 100, dg.EstimationConfig())
    assert errors.max() < 1e-9


def test_static_world_converges_from_wrong_prior():
    # Robot translating (0.8, 0.3) m/s and rotating 0.6 rad/s, prior ego velocity zero (error
    # 0.85 m/s), default measurement noise at 25 Hz, process noise 0.001 (a static world):
    # world velocity < 0.05 m/s after 50 scans for every point and seed.
    c = dg.EstimationConfig()
    c.process_noise = 0.001
    finals = []
    for seed in range(10):
        rng = np.random.default_rng(seed)
        for q in [(3.0, 1.0), (-2.0, 2.5), (1.0, -4.0), (4.0, -0.5)]:
            errors, _ = simulate(q, (0, 0), (0.8, 0.3), 0.6, 50, c, rng, prior=(0.0, 0.0))
            assert errors[0] == pytest.approx(math.hypot(0.8, 0.3), abs=1e-12)
            finals.append(errors[-1])
    assert max(finals) < 0.05
    assert np.mean(finals) < 0.025


def test_moving_obstacle_converges_to_its_velocity():
    # Obstacle at 1 m/s world velocity (-0.6, 0.8), robot on a circle (0.5 m/s, -0.8 rad/s),
    # static-world prior (error 1 m/s), default config.
    c = dg.EstimationConfig()
    clean, _ = simulate((4.0, -1.0), (-0.6, 0.8), (0.5, 0.0), -0.8, 100, c)
    assert clean[0] == pytest.approx(1.0, abs=1e-12)
    assert clean[6] < 0.05 and clean[12] < 0.01 and clean[-1] < 1e-9
    tail = []
    for seed in range(20):
        rng = np.random.default_rng(seed)
        errors, _ = simulate((4.0, -1.0), (-0.6, 0.8), (0.5, 0.0), -0.8, 100, c, rng)
        tail.extend(errors[50:])
    assert np.mean(tail) < 0.2


def test_covariance_stays_symmetric_positive_definite():
    rng = np.random.default_rng(321)
    for trial in range(30):
        c = dg.EstimationConfig()
        c.process_noise = 0.0 if trial % 5 == 0 else 10 ** rng.uniform(-4, 1)
        c.range_noise = 10 ** rng.uniform(-5, 0)
        c.bearing_noise = 10 ** rng.uniform(-5, 0)
        c.initial_position_std = 10 ** rng.uniform(-4, 1)
        c.initial_velocity_std = 10 ** rng.uniform(-4, 1)

        def point():
            r, b = rng.uniform(0.05, 10), rng.uniform(-math.pi, math.pi)
            return np.array([r * math.cos(b), r * math.sin(b)])

        f = dg.GapPointFilter(point(), rng.uniform(-2, 2, 2), c)
        for _ in range(200):
            u = rng.uniform()
            if u < 0.8:
                f.predict(rng.uniform(1e-3, 0.5), rng.uniform(-3, 3), rng.uniform(-2, 2, 2))
            if u > 0.1:
                f.update(point())
            p = f.covariance
            assert np.array_equal(p, p.T)
            assert np.linalg.eigvalsh(p).min() > 0.0
            assert np.all(np.isfinite(f.state))


def test_state_and_covariance_are_copies():
    f = dg.GapPointFilter(np.array([2.0, 0.0]), np.array([0.5, 0.0]))
    x, p = f.state, f.covariance
    x0, p0 = x.copy(), p.copy()
    f.predict(0.1, 0.3, np.zeros(2))
    f.update(np.array([2.1, 0.1]))
    assert np.array_equal(x, x0) and np.array_equal(p, p0)
    assert not np.array_equal(f.state, x0)


@pytest.mark.parametrize(
    "field,rule",
    [
        ("range_noise", "finite and > 0"),
        ("bearing_noise", "finite and > 0"),
        ("initial_position_std", "finite and > 0"),
        ("initial_velocity_std", "finite and > 0"),
        ("process_noise", "finite and >= 0"),
    ],
)
def test_invalid_config_names_field_and_value(field, rule):
    c = dg.EstimationConfig()
    setattr(c, field, -1.0)
    with pytest.raises(dg.InvalidConfig) as e:
        dg.GapPointFilter(np.array([1.0, 0.0]), np.zeros(2), c)
    assert str(e.value) == f"estimation.{field} must be {rule} (got -1)"
    setattr(c, field, math.inf)
    with pytest.raises(dg.InvalidConfig):
        c.validate()


def test_invalid_inputs():
    f = dg.GapPointFilter(np.array([1.0, 1.0]), np.zeros(2))
    for dt in (0.0, -0.04, math.nan):
        with pytest.raises(dg.InvalidInput, match=r"^dt must be finite and > 0"):
            f.predict(dt, 0.0, np.zeros(2))
    with pytest.raises(dg.InvalidInput):
        f.update(np.array([math.nan, 0.0]))
    with pytest.raises(dg.InvalidInput):
        f.predict(0.04, math.nan, np.zeros(2))
    assert np.array_equal(f.position, [1.0, 1.0])
