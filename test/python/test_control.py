"""Trajectory tracking through the bindings: mirrors test/cpp/test_control.cpp."""

import math

import dynamic_gap as dg
import numpy as np
import pytest

MODELS = [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE]


def straight(speed, duration, dt=0.5):
    n = int(round(duration / dt))
    pts = [dg.TrajectoryPoint(k * dt, np.array([speed * k * dt, 0.0]), 0.0, np.array([speed, 0.0]))
           for k in range(n + 1)]
    return dg.Trajectory(pts)


def arc(r, speed, angle, dt=0.1):
    w = speed / r
    n = int(angle / w / dt + 1e-9)
    pts = []
    for k in range(n + 1):
        a = w * k * dt
        pts.append(dg.TrajectoryPoint(k * dt, np.array([r * math.sin(a), r * (1 - math.cos(a))]), a,
                                      speed * np.array([math.cos(a), math.sin(a)])))
    return dg.Trajectory(pts)


def config(model):
    c = dg.ControlConfig()
    c.model = model
    return c


def track_as_planner(plan, t, x, c):
    """What the Planner does every cycle: the plan in the robot's current frame from its own
    time base, tracked at time 0 from the origin with the measured twist."""
    now = dg.remaining_in_robot_frame(plan, t, np.asarray(x.position, dtype=float), x.yaw)
    return dg.track(now, 0.0, dg.RobotState(velocity=np.asarray(x.velocity, dtype=float),
                                            angular_velocity=x.angular_velocity), c)


def simulate(traj, c, until, x=None):
    """Perfect actuation; checks every limit; returns the visited (t, state) pairs."""
    x = x or dg.RobotState()
    out, T = [], c.control_period
    for k in range(int(round(until / T))):
        cmd = track_as_planner(traj, k * T, x, c)
        v, w = np.array(cmd.linear_velocity), cmd.angular_velocity
        assert np.linalg.norm(v) <= c.max_linear_velocity + 1e-12
        assert abs(w) <= c.max_angular_velocity + 1e-12
        assert np.linalg.norm(v - x.velocity) <= c.max_linear_acceleration * T + 1e-12
        assert abs(w - x.angular_velocity) <= c.max_angular_acceleration * T + 1e-12
        if c.model == dg.RobotModel.DIFFERENTIAL_DRIVE:
            assert v[1] == 0.0 and v[0] >= 0.0
        if abs(w) > 1e-12:
            s, q = math.sin(w * T) / w, (1 - math.cos(w * T)) / w
            d = np.array([s * v[0] - q * v[1], q * v[0] + s * v[1]])
        else:
            d = v * T
        cy, sy = math.cos(x.yaw), math.sin(x.yaw)
        pos = x.position + np.array([cy * d[0] - sy * d[1], sy * d[0] + cy * d[1]])
        x = dg.RobotState(pos, x.yaw + w * T, v, w)
        out.append(((k + 1) * T, x))
    return out


def test_reference_uses_the_chord_velocity():
    t = dg.Trajectory([dg.TrajectoryPoint(0.0, np.zeros(2), 0.0, np.array([9.0, 9.0])),
                       dg.TrajectoryPoint(1.0, np.array([0.4, 0.2]), 0.5)])
    r = dg.reference_at(t, 0.25)
    assert np.allclose(r.position, [0.1, 0.05]) and np.allclose(r.velocity, [0.4, 0.2])
    assert r.yaw_rate == pytest.approx(0.5)
    assert np.allclose(dg.reference_at(t, 5.0).velocity, 0.0)
    with pytest.raises(dg.InvalidInput):
        dg.reference_at(dg.Trajectory(), 0.0)


def test_remaining_plan_starts_where_the_plan_says_the_robot_should_be():
    plan = straight(0.3, 5.0)
    now = dg.remaining_in_robot_frame(plan, 0.7, np.array([0.2, 0.05]), 0.1)
    c, s = math.cos(0.1), math.sin(0.1)
    assert len(now.points) == 10 and now.points[0].time == 0.0
    assert np.allclose(now.points[0].position, [c * 0.01 + s * -0.05, -s * 0.01 + c * -0.05], atol=1e-12)
    assert now.points[0].heading == pytest.approx(-0.1)
    assert now.points[1].time == pytest.approx(0.3)
    assert len(dg.remaining_in_robot_frame(plan, 9.0, np.zeros(2), 0.0).points) == 1


def test_holonomic_body_frame_feedback():
    c = config(dg.RobotModel.HOLONOMIC)
    c.max_linear_acceleration, c.heading_gain = 10.0, 0.0
    cmd = track_as_planner(straight(0.3, 5), 2.0, dg.RobotState(np.array([1.0, 0.1]), math.pi / 2), c)
    assert np.allclose(cmd.linear_velocity, [-0.1, 0.1], atol=1e-12)


def test_diff_drive_rotates_in_place_when_behind():
    pts = [dg.TrajectoryPoint(0.5 * k, np.array([-0.15 * k, 0.0]), math.pi) for k in range(11)]
    cmd = track_as_planner(dg.Trajectory(pts), 0.0, dg.RobotState(), config(dg.RobotModel.DIFFERENTIAL_DRIVE))
    assert np.allclose(cmd.linear_velocity, 0.0) and cmd.angular_velocity == pytest.approx(0.4)


@pytest.mark.parametrize("model", MODELS)
def test_straight_line_converges(model):
    traj = straight(0.3, 12.0)
    visited = simulate(traj, config(model), 10.0, dg.RobotState(np.array([0.0, 0.3])))
    late = [np.linalg.norm(x.position - dg.reference_at(traj, t).position) for t, x in visited if t >= 8.0]
    assert max(late) < 0.02


@pytest.mark.parametrize("model", MODELS)
def test_quarter_circle_converges(model):
    traj = arc(1.0, 0.3, math.pi / 2)
    visited = simulate(traj, config(model), 8.0)
    end = visited[-1][1]
    assert np.linalg.norm(end.position - traj.points[-1].position) < 0.03
    assert abs((end.yaw - traj.points[-1].heading + math.pi) % (2 * math.pi) - math.pi) < 0.1


def test_unicycle_rollout_removes_the_model_mismatch():
    g = dg.GapGoal()
    g.position = np.array([0.0, 1.2])
    c = config(dg.RobotModel.DIFFERENTIAL_DRIVE)
    worst = {}
    for m in MODELS:
        rc = dg.RolloutConfig()
        rc.model = m
        traj = dg.rollout_goal(g, rc)
        worst[m] = max(np.linalg.norm(x.position - dg.reference_at(traj, t).position)
                       for t, x in simulate(traj, c, traj.duration))
    assert worst[dg.RobotModel.HOLONOMIC] > 0.3
    assert worst[dg.RobotModel.DIFFERENTIAL_DRIVE] < 0.08


def test_validation():
    c = dg.ControlConfig()
    c.control_period = -0.1
    with pytest.raises(dg.InvalidConfig, match="control.control_period"):
        c.validate()
