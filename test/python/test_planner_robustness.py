"""Seeded random abuse of the Planner: whatever the scan, odometry and path, it returns a
status, never raises, and commands only finite velocities within the configured limits."""

import math

import dynamic_gap as dg
import numpy as np
import pytest

SPECIALS = [math.nan, math.inf, -math.inf, -1.0, 0.0, 1e9, 1e-9]


def random_scan(rng):
    n = int(rng.integers(2, 900))
    fov = float(rng.choice([2 * math.pi, rng.uniform(0.1, 2 * math.pi)]))
    ranges = rng.uniform(0.0, 8.0, n)
    mask = rng.random(n) < rng.uniform(0.0, 0.6)
    ranges[mask] = rng.choice(SPECIALS, int(mask.sum()))
    return dg.LaserScan(float(rng.uniform(-4, 4)), fov / n, 0.05, 5.0, ranges.tolist())


@pytest.mark.parametrize("model", [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE])
def test_random_inputs_give_safe_commands(model):
    rng = np.random.default_rng(7)
    config = dg.PlannerConfig()
    robot = config.robot
    robot.model = model
    config.robot = robot
    planner = dg.Planner(config)
    limits = planner.config.control
    t = 0.0
    statuses = set()
    for _ in range(250):
        t += float(rng.choice([0.1, 0.04, 0.0, -0.05, 2.0]))  # some steps repeat or go back
        v = rng.normal(0, 0.5, 2) * (1e6 if rng.random() < 0.05 else 1.0)
        path = [rng.normal(0, 3, 2) for _ in range(int(rng.integers(0, 4)))]
        out = planner.update(dg.PlannerInput(random_scan(rng), dg.EgoMotion(v, float(rng.normal(0, 1))),
                                             dg.Pose2(rng.normal(0, 1, 2), float(rng.normal())), path, t))
        statuses.add(out.status)
        cmd = np.asarray(out.command.linear_velocity)
        assert np.all(np.isfinite(cmd)) and math.isfinite(out.command.angular_velocity)
        assert np.linalg.norm(cmd) <= limits.max_linear_velocity + 1e-9
        assert abs(out.command.angular_velocity) <= limits.max_angular_velocity + 1e-9
        if out.status != dg.Status.OK:
            assert out.reason and np.allclose(cmd, 0.0) and out.command.angular_velocity == 0.0
        if model == dg.RobotModel.DIFFERENTIAL_DRIVE:
            assert cmd[1] == 0.0
    # Every scan is new, so every track is unconverged (sigma_v 0.7-1 m/s) and could reach
    # the robot (scan_propagation.uncertainty_gain): a safe plan among random clutter is
    # found for the holonomic robot, not for the differential-drive one, which cannot side-step.
    assert len(statuses) >= 3, statuses
    if model == dg.RobotModel.HOLONOMIC:
        assert dg.Status.OK in statuses, statuses
