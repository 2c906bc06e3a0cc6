"""The projection operator through the bindings: mirrors test/cpp/test_projection.cpp."""

import math

import dynamic_gap as dg
import numpy as np
import pytest

MODELS = [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE]


def wall(a, b):
    a, b = np.array(a, float), np.array(b, float)
    n = int(math.ceil(np.linalg.norm(b - a) / 0.02))
    return np.array([a + (b - a) * k / n for k in range(n + 1)])


def cmd(vx, vy=0.0, w=0.0):
    return dg.Command(np.array([vx, vy]), w)


def test_potential():
    assert dg.projection_potential(0.35) == pytest.approx(1.0)
    assert dg.projection_potential(1.0) == pytest.approx(0.0, abs=1e-15)
    assert dg.projection_potential(0.5) == pytest.approx(0.35 / 0.65)


@pytest.mark.parametrize("model", MODELS)
def test_straight_at_a_wall_inside_ru_is_stopped(model):
    r = dg.project_command(cmd(0.4, 0.0, 0.3), wall((0.3, -2), (0.3, 2)), model)
    assert r.active and np.allclose(r.command.linear_velocity, 0.0) and r.command.angular_velocity == 0.3


@pytest.mark.parametrize("model", MODELS)
def test_parallel_to_a_wall_is_unaffected(model):
    r = dg.project_command(cmd(0.4), wall((-2, -0.3), (2, -0.3)), model)
    assert not r.active and np.allclose(r.command.linear_velocity, [0.4, 0.0])


@pytest.mark.parametrize("model", MODELS)
def test_beyond_rz_is_unaffected(model):
    r = dg.project_command(cmd(0.4), wall((1.2, -2), (1.2, 2)), model)
    assert not r.active and r.psi < 0.0


def test_soft_zone_scales_the_approach_rate():
    lam = 0.35 / 0.65
    pts = wall((0.5, -2), (0.5, 2))
    r = dg.project_command(cmd(0.4, 0.3), pts, dg.RobotModel.HOLONOMIC)
    assert np.allclose(r.command.linear_velocity, [0.4 * (1 - lam), 0.3])
    r = dg.project_command(cmd(0.4), pts, dg.RobotModel.DIFFERENTIAL_DRIVE)
    assert r.command.linear_velocity[0] == pytest.approx(0.4 * (1 - lam))


def test_corner_is_not_entered():
    pts = np.vstack([wall((0.3, -1), (0.3, 0.3)), wall((0.3, 0.3), (-1, 0.3))[1:]])
    c = dg.ProjectionConfig()
    r = dg.project_command(cmd(0.1, 0.4), pts, dg.RobotModel.HOLONOMIC, c)
    moved = np.array(r.command.linear_velocity) * c.check_time
    assert dg.scan_distance(pts, moved, c) >= 0.3 - 1e-9


def test_validation():
    c = dg.ProjectionConfig()
    c.zero_radius = 0.3
    with pytest.raises(dg.InvalidConfig, match="projection.zero_radius"):
        c.validate()
    with pytest.raises(dg.InvalidInput):
        dg.project_command(cmd(0.1), np.zeros((3, 3)), dg.RobotModel.HOLONOMIC)
