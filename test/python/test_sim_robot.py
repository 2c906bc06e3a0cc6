"""Robot models: limits step to step, exact SE(2) integration, diff-drive ignores vy."""

import math

import numpy as np
import pytest
from dynamic_gap.sim import Robot, integrate_se2


@pytest.mark.parametrize("model", ["holonomic", "diffdrive"])
def test_acceleration_and_velocity_limits_step_to_step(model):
    robot = Robot(model, max_linear_velocity=1.0, max_angular_velocity=1.0,
                  max_linear_acceleration=0.5, max_angular_acceleration=2.0)
    rng = np.random.default_rng(7)
    dt = 0.1
    prev = np.zeros(3)
    reached_limit = False
    cmd = np.array([5.0, 5.0, 5.0])
    for k in range(300):
        if k % 30 == 29:  # hold each command 3 s: long enough to saturate at 0.5 m/s^2
            cmd = rng.uniform(-3, 3, 3)
        tw = np.array(robot.step(cmd, dt))
        assert math.hypot(tw[0], tw[1]) <= 1.0 + 1e-12
        assert abs(tw[2]) <= 1.0 + 1e-12
        assert math.hypot(*(tw[:2] - prev[:2])) <= 0.5 * dt + 1e-12
        assert abs(tw[2] - prev[2]) <= 2.0 * dt + 1e-12
        reached_limit |= math.hypot(tw[0], tw[1]) > 0.99
        prev = tw
    assert reached_limit


def test_ramp_up_takes_v_over_a():
    robot = Robot("holonomic", max_linear_acceleration=1.0)
    speeds = [robot.step((1.0, 0.0, 0.0), 0.1)[0] for _ in range(12)]
    np.testing.assert_allclose(speeds[:10], 0.1 * np.arange(1, 11), atol=1e-12)
    assert speeds[11] == pytest.approx(1.0)


def test_diffdrive_ignores_vy():
    robot = Robot("diffdrive", max_linear_acceleration=10.0)
    for _ in range(20):
        tw = robot.step((0.0, 1.0, 0.0), 0.1)
        assert tw[1] == 0.0
    assert robot.pose == pytest.approx((0.0, 0.0, 0.0))
    holo = Robot("holonomic", max_linear_acceleration=10.0)
    for _ in range(20):
        holo.step((0.0, 1.0, 0.0), 0.1)
    assert holo.pose[1] == pytest.approx(2.0)


def test_exact_se2_integration_on_a_circle():
    # v = 1, w = 1 for pi seconds: half a circle of radius 1 -> (0, 2, pi)
    n = 7
    pose = (0.0, 0.0, 0.0)
    for _ in range(n):
        pose = integrate_se2(pose, 1.0, 0.0, 1.0, math.pi / n)
    assert pose[0] == pytest.approx(0.0, abs=1e-12)
    assert pose[1] == pytest.approx(2.0, abs=1e-12)
    assert abs(pose[2]) == pytest.approx(math.pi, abs=1e-12)


def test_holonomic_lateral_with_rotation_is_exact():
    # body velocity (0, 1) with w = 1: a circle of radius 1 about (-1, 0), a quarter turn ends at (-1, 1)
    pose = integrate_se2((0.0, 0.0, 0.0), 0.0, 1.0, 1.0, math.pi / 2)
    assert pose[:2] == pytest.approx((-1.0, 1.0), abs=1e-12)


def test_invalid_model_and_limits_are_named():
    with pytest.raises(ValueError, match="model"):
        Robot("ackermann")
    with pytest.raises(ValueError, match="max_linear_acceleration"):
        Robot(max_linear_acceleration=0.0)
