"""Planner.perceive() + Planner.plan() through the bindings: the split the ROS node uses
gives exactly what update() gives at the same time, and refuses plan-before-scan."""

import dynamic_gap as dg
import numpy as np
from dynamic_gap.scene import Disc, Pose, ScanGeometry, Scene, box

SCENE = Scene(walls=box(-1.5, -2.5, 6.0, 2.5), discs=(Disc((2.5, -2.0), 0.25, (0.0, 0.5)),))
GOAL = np.array([5.0, 0.0])


def inputs(cycles=20):
    geometry = ScanGeometry.full_circle(360)
    for k in range(cycles):
        t = 0.1 * k
        pose = Pose(0.25 * t, 0.0, 0.0)
        scan = SCENE.scan(pose, t, geometry)
        ego = dg.EgoMotion()
        ego.linear_velocity = np.array([0.25, 0.0])
        yield scan, ego, dg.Pose2(pose.position, 0.0), [GOAL - pose.position], t


def test_perceive_then_plan_equals_update():
    whole, split = dg.Planner(), dg.Planner()
    moving = 0
    for scan, ego, pose, path, t in inputs():
        a = whole.update(dg.PlannerInput(scan, ego, pose, path, t))
        seen = split.perceive(scan, ego, t)
        assert seen.status == dg.Status.OK
        b = split.plan(pose, path, t)
        assert (a.status, a.reason) == (b.status, b.reason)
        assert np.array_equal(a.command.linear_velocity, b.command.linear_velocity)
        assert a.command.angular_velocity == b.command.angular_velocity
        assert [g.left.track_id for g in a.gaps] == [g.left.track_id for g in b.gaps]
        assert len(b.raw_gaps) >= len(b.gaps) > 0
        moving += np.linalg.norm(a.command.linear_velocity) > 0.0
    assert moving > 10


def test_plan_before_any_scan_and_earlier_than_the_scan_refuse():
    p = dg.Planner()
    out = p.plan(dg.Pose2(), [GOAL], 0.0)
    assert out.status == dg.Status.INVALID_SCAN and "no scan perceived yet" in out.reason
    assert p.perceived is None
    scan, ego, pose, path, _ = next(inputs(1))
    p.perceive(scan, ego, 2.0)
    assert p.perceived is not None and p.perceived.status == dg.Status.OK
    out = p.plan(pose, path, 1.5)
    assert out.status == dg.Status.INVALID_TIME and "plan time" in out.reason
    assert np.allclose(out.command.linear_velocity, 0.0)
