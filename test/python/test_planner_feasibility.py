"""The planner's feasibility stage judges tubes for the robot as it is now (issue 11, item 3):
from its present velocity, within its acceleration limit, with its own kinematics."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap import config as cfg
from dynamic_gap.scene import Pose, Scene, ScanGeometry, Wall, box

DOORWAY = box(-1.5, -2.5, 6.0, 2.5) + (Wall((2.0, -2.5), (2.0, -0.5)), Wall((2.0, 0.5), (2.0, 2.5)))
MODELS = [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE]


def test_resolved_config_gives_the_rollout_the_control_limits():
    c = dg.PlannerConfig()
    control = c.control
    control.max_linear_acceleration, control.max_angular_acceleration = 0.7, 1.3
    c.control = control
    r = c.resolved()
    assert r.rollout.max_linear_acceleration == 0.7 and r.rollout.max_angular_acceleration == 1.3


@pytest.mark.parametrize("model", MODELS, ids=["holonomic", "diffdrive"])
def test_doorway_is_reached_later_from_rest_than_at_speed(model):
    # The doorway's goal straight ahead, d metres away, static: at 1 m/s from the start the
    # robot needs d / 1; from rest at 1 m/s^2 it first spends 1 s reaching 1 m/s over 0.5 m,
    # i.e. v / (2 a) = 0.5 s more.
    config = cfg.apply(dg.PlannerConfig(), {"robot": {"model": model, "max_linear_velocity": 1.0}})
    scan = Scene(walls=DOORWAY, discs=(), start=Pose(0.0, 0.0, 0.0)).scan(
        Pose(0.0, 0.0, 0.0), 0.0, ScanGeometry.full_circle(512))
    reach = {}
    for speed in (0.0, 1.0):
        planner = dg.Planner(config)
        ego = dg.EgoMotion(np.array([speed, 0.0]), 0.0)
        out = planner.update(dg.PlannerInput(scan, ego, dg.Pose2(np.zeros(2), 0.0), [np.array([4.5, 0.0])], 0.0))
        # The planner skips the rollouts that cannot change a verdict (out.feasibility then has
        # no reach_time for them): the same stage on the planner's tubes, with its config and
        # the robot's motion, sets every reach_time.
        resolved = planner.config
        verdicts = dg.evaluate_tubes(out.tubes, resolved.rollout, dg.StartMotion(ego.linear_velocity, 0.0),
                                     out.waypoint, resolved.feasibility)
        assert [r.feasible for r in verdicts] == [r.feasible for r in out.feasibility]
        ahead = [(r, t) for r, t in zip(verdicts, out.tubes)
                 if r.feasible and abs(math.atan2(r.goal.position[1], r.goal.position[0])) < 0.05]
        assert ahead, [r.reason for r in out.feasibility]
        r = ahead[0][0]
        assert r.reach_time is not None and np.allclose(r.goal.velocity, 0.0)
        reach[speed] = (r.reach_time, float(np.linalg.norm(r.goal.position)))
    (t_rest, d), (t_moving, d2) = reach[0.0], reach[1.0]
    assert d == pytest.approx(d2)
    assert t_moving == pytest.approx(d / 1.0, abs=1e-6)
    assert t_rest - t_moving == pytest.approx(0.5, abs=1e-6)
