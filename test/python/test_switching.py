"""Event-based switching through the bindings (mirrors test/cpp/test_switching.cpp)."""

import math

import dynamic_gap as dg
import pytest

R = dg.SwitchReason


def tracking(elapsed):
    c = dg.CurrentTrajectory()
    c.trajectory = dg.Trajectory([dg.TrajectoryPoint(0.5 * k, [0.25 * k, 0.0], 0.0, [0.5, 0.0])
                                  for k in range(9)])
    c.elapsed = elapsed
    c.robot_position = [0.5 * elapsed, 0.0]
    c.cost = 1.2
    c.feasible = True
    return c


def test_keep():
    d = dg.decide_switch(tracking(1.0))
    assert not d.switch_trajectory and d.reason == R.KEEP


def test_no_current():
    assert dg.decide_switch(None).reason == R.NO_CURRENT
    assert dg.decide_switch(dg.CurrentTrajectory()).reason == R.NO_CURRENT  # empty


def test_finished_by_time():
    c = tracking(4.0)
    c.robot_position = [1.0, 0.0]
    assert dg.decide_switch(c).reason == R.FINISHED_TIME
    c.elapsed = 3.9
    assert dg.decide_switch(c).reason == R.KEEP
    cfg = dg.SwitchingConfig()
    cfg.finish_time_margin = 0.2
    assert dg.decide_switch(c, cfg).reason == R.FINISHED_TIME


def test_finished_by_distance():
    c = tracking(2.0)
    c.robot_position = [1.95, 0.0]
    assert dg.decide_switch(c).reason == R.FINISHED_DISTANCE
    c.robot_position = [1.85, 0.0]
    assert dg.decide_switch(c).reason == R.KEEP


@pytest.mark.parametrize("cost, reason", [(math.inf, R.COLLISION_COURSE), (math.nan, R.COLLISION_COURSE),
                                          (1e6, R.KEEP)])
def test_collision_course(cost, reason):
    c = tracking(1.0)
    c.cost = cost
    d = dg.decide_switch(c)
    assert d.reason == reason and d.switch_trajectory == (reason != R.KEEP)


def test_infeasible():
    c = tracking(1.0)
    c.feasible = False
    d = dg.decide_switch(c)
    assert d.switch_trajectory and d.reason == R.INFEASIBLE
    assert dg.switch_reason_name(d.reason) == "infeasible"


def test_invalid_config():
    cfg = dg.SwitchingConfig()
    cfg.finish_distance = -0.1
    with pytest.raises(dg.InvalidConfig) as e:
        dg.decide_switch(None, cfg)
    assert str(e.value) == "switching.finish_distance must be finite and >= 0 (got -0.1)"
