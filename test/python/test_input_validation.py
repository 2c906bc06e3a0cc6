"""The "Input validation" catalogue of docs/design.md, row by row, through Planner.update: what is
rejected (status, reason naming the field, zero command), what is repaired and how, and
what the planner does next. Each test is named after its row."""

from __future__ import annotations

import math

import dynamic_gap as dg
import numpy as np
import pytest

INF, NAN = math.inf, math.nan


def room_ranges(n: int = 360) -> np.ndarray:
    """A 6 x 6 m room seen from its centre (ranges 3 - 4.24 m)."""
    b = -math.pi + 2 * math.pi / n * np.arange(n)
    return 3.0 / np.maximum(np.abs(np.cos(b)), np.abs(np.sin(b)))


def scan(ranges=None, angle_min=-math.pi, increment=None, range_min=0.05, range_max=5.0):
    r = room_ranges() if ranges is None else np.asarray(ranges, float)
    inc = 2 * math.pi / len(r) if increment is None else increment
    return dg.LaserScan(angle_min, inc, range_min, range_max, list(map(float, r)))


def step(planner, t, s=None, v=(0.0, 0.0), w=0.0, pose=(0.0, 0.0, 0.0), path=((2.5, 0.0),), acc=None):
    ego = dg.EgoMotion(np.array(v, float), float(w)) if acc is None else \
        dg.EgoMotion(np.array(v, float), float(w), np.array(acc, float))
    return planner.update(dg.PlannerInput(scan() if s is None else s, ego,
                                          dg.Pose2(np.array(pose[:2], float), float(pose[2])),
                                          [np.array(p, float) for p in path], float(t)))


def assert_refused(out, status, *words):
    assert out.status == status, (out.status, out.reason)
    for word in words:
        assert word in out.reason, (word, out.reason)
    assert np.all(np.asarray(out.command.linear_velocity) == 0.0) and out.command.angular_velocity == 0.0


@pytest.fixture
def planner():
    p = dg.Planner()
    assert step(p, 0.0).status == dg.Status.OK
    return p


# ---------------------------------------------------------------- scan: rejected
@pytest.mark.parametrize("kwargs, words", [
    (dict(ranges=[1.0]), ["scan.ranges.size()", "got 1"]),
    (dict(ranges=[], increment=0.01), ["scan.ranges.size()", "got 0"]),
    (dict(angle_min=NAN), ["scan.angle_min", "nan"]),
    (dict(increment=0.0), ["scan.angle_increment", "got 0"]),
    (dict(increment=-0.01), ["scan.angle_increment", "got -0.01"]),
    (dict(increment=INF), ["scan.angle_increment", "inf"]),
    (dict(range_min=-0.1), ["scan.range_min", "got -0.1"]),
    (dict(range_max=0.05), ["scan.range_max", "got 0.05"]),
    (dict(range_max=INF), ["scan.range_max", "inf"]),
    (dict(increment=0.1), ["field of view", "got 35.9"]),
])
def test_scan_rejected_then_next_good_scan_works(planner, kwargs, words):
    assert_refused(step(planner, 0.1, scan(**kwargs)), dg.Status.INVALID_SCAN, *words)
    assert step(planner, 0.2).status == dg.Status.OK


# ---------------------------------------------------------------- scan: repaired
def clean(ranges, **kw):
    return dg.PolarScan(scan(ranges, **kw), dg.ScanConfig())


def test_scan_no_return_and_huge_values_are_free_to_range_max():
    c = clean([1.0, INF, 1e300, 7.0, 1.0, 1.0])
    assert [c.range(i) for i in range(1, 4)] == [5.0, 5.0, 5.0]
    assert all(c.kind(i) == dg.BeamKind.NO_RETURN for i in range(1, 4))


def test_scan_minus_inf_is_an_obstacle_at_range_min():
    c = clean([1.0, -INF, 1.0, 1.0])
    assert c.range(1) == 0.05 and c.kind(1) == dg.BeamKind.TOO_CLOSE


def test_scan_short_invalid_runs_take_the_nearer_neighbour():
    # NaN, a negative value and a value below range_min: three invalid beams, one run.
    c = clean([2.0, 1.5, NAN, -3.0, 0.01, 2.5, 2.0, 2.0])
    assert [c.range(i) for i in (2, 3, 4)] == [1.5, 1.5, 1.5]
    assert all(c.kind(i) == dg.BeamKind.FILLED for i in (2, 3, 4))


def test_scan_long_invalid_runs_are_obstacles_at_range_min():
    c = clean([2.0, NAN, NAN, NAN, NAN, 2.0, 2.0, 2.0])
    assert [c.range(i) for i in range(1, 5)] == [0.05] * 4
    assert all(c.kind(i) == dg.BeamKind.BLOCKED for i in range(1, 5))


def test_scan_all_invalid_blocks_everything_and_the_planner_stops_or_escapes(planner):
    c = clean([NAN] * 16)
    assert all(c.kind(i) == dg.BeamKind.BLOCKED for i in range(16))
    out = step(planner, 0.1, scan([NAN] * 360))
    assert out.status == dg.Status.NO_SAFE_TRAJECTORY and "none without collision" in out.reason
    assert np.all(np.asarray(out.command.linear_velocity) == 0.0)


def test_scan_partial_field_of_view_is_planned_on(planner):
    r = room_ranges()[90:270]  # the front 180 degrees
    out = step(planner, 0.1, scan(r, angle_min=-math.pi / 2, increment=2 * math.pi / 360))
    assert out.status == dg.Status.OK, out.reason
    assert np.linalg.norm(out.command.linear_velocity) > 0.0


# ---------------------------------------------------------------- time
@pytest.mark.parametrize("t, words", [(0.0, ["time must increase", "dt = 0"]),
                                      (-5.0, ["time must increase", "dt = -5"]),
                                      (NAN, ["time must be finite", "nan"]),
                                      (INF, ["time must be finite", "inf"])])
def test_time_rejected_then_next_good_scan_works(planner, t, words):
    assert_refused(step(planner, t), dg.Status.INVALID_TIME, *words)
    assert step(planner, 0.1).status == dg.Status.OK


def test_time_jump_beyond_max_scan_interval_resets_tracks_and_plans():
    perception = dg.GapPerception(dg.PerceptionConfig())
    ego = dg.EgoMotion(np.zeros(2), 0.0)
    door = room_ranges()
    door[170:191] = INF  # an opening ahead: a gap whose two points are tracked
    first = perception.update(dg.PerceptionInput(scan(door), ego, 0.0))
    assert first.gaps
    out = perception.update(dg.PerceptionInput(scan(door), ego, 1e6))
    assert out.status == dg.Status.OK and out.tracks_reset
    assert "perception.max_scan_interval" in out.reason
    assert min(g.right.track_id for g in out.gaps) > max(g.left.track_id for g in first.gaps)
    p = dg.Planner()
    step(p, 0.0)
    assert step(p, 1e6).status == dg.Status.OK


# ---------------------------------------------------------------- odometry
@pytest.mark.parametrize("kwargs, words", [
    (dict(v=(NAN, 0.0)), ["ego.linear_velocity", "nan"]),
    (dict(w=-INF), ["ego.angular_velocity", "-inf"]),
    (dict(acc=(0.0, INF)), ["ego.linear_acceleration", "inf"]),
    (dict(pose=(NAN, 0.0, 0.0)), ["odom_pose", "finite"]),
    (dict(pose=(0.0, 0.0, INF)), ["odom_pose", "finite"]),
    (dict(v=(1e307, 0.0), w=1e307), ["ego acceleration", "inf"]),
])
def test_odometry_rejected_then_next_good_scan_works(planner, kwargs, words):
    assert_refused(step(planner, 0.1, **kwargs), dg.Status.INVALID_EGO_MOTION, *words)
    assert step(planner, 0.2).status == dg.Status.OK


def test_odometry_faster_than_the_limits_is_accepted_and_the_command_clamped(planner):
    limits = planner.config.control
    out = step(planner, 0.1, v=(50.0, -30.0), w=40.0)
    assert out.status == dg.Status.OK
    assert np.linalg.norm(out.command.linear_velocity) <= limits.max_linear_velocity + 1e-12
    assert abs(out.command.angular_velocity) <= limits.max_angular_velocity + 1e-12


def test_odometry_pose_jump_is_accepted_and_the_trajectory_re_expressed(planner):
    out = step(planner, 0.1, pose=(100.0, -40.0, 2.0))
    assert out.status == dg.Status.OK, out.reason
    assert all(math.isfinite(x) for p in out.chosen.points for x in p.position)


# ---------------------------------------------------------------- path / goal
@pytest.mark.parametrize("path, words", [
    ((), ["no global path or goal"]),
    (((NAN, 0.0),), ["path point must be finite", "nan"]),
    (((2.0, 0.0), (1e300, 0.0)), ["path point must be finite and within 1e6 m"]),
    (((2.0e6, 0.0),), ["within 1e6 m"]),
])
def test_path_rejected_then_next_good_path_works(planner, path, words):
    assert_refused(step(planner, 0.1, path=path), dg.Status.NO_PATH, *words)
    assert step(planner, 0.2).status == dg.Status.OK


def test_goal_within_tolerance_is_reached_and_stops(planner):
    out = step(planner, 0.1, path=[(0.1, 0.05)])
    assert_refused(out, dg.Status.GOAL_REACHED, "within goal.xy_tolerance")


def test_far_goal_beyond_range_uses_the_first_point_past_the_waypoint_distance(planner):
    out = step(planner, 0.1, path=[(0.5, 0.0), (2.5, 0.0), (4000.0, 0.0)])
    assert out.status == dg.Status.OK
    assert np.allclose(out.waypoint, (2.5, 0.0))


# ---------------------------------------------------------------- parameters
@pytest.mark.parametrize("field, value, words", [
    ("robot.radius", 0.0, ["robot.radius must be finite and > 0", "got 0"]),
    ("robot.inflation_ratio", 0.5, ["robot.inflation_ratio must be finite and >= 1"]),
    ("horizon.step", 9.0, ["horizon.step must be <= horizon.horizon"]),
    ("control.max_linear_acceleration", NAN, ["control.max_linear_acceleration", "nan"]),
    ("projection.zero_radius", 0.1, ["projection.zero_radius must be > projection.unsafe_radius"]),
    ("scan.max_fill_beams", -1, ["scan.max_fill_beams must be >= 0"]),
])
def test_parameters_rejected_by_the_constructor(field, value, words):
    from dynamic_gap.config import apply

    key = field if not field.startswith("scan.") else "perception." + field
    with pytest.raises(dg.InvalidConfig) as err:
        dg.Planner(apply(dg.PlannerConfig(), {key: value}))
    for word in words:
        assert word in str(err.value), str(err.value)


@pytest.mark.parametrize("values, words", [({"robot.radiuss": 0.3}, ["unknown parameter 'robot.radiuss'"]),
                                           ({"robot.radius": "big"}, ["robot.radius must be a number"])])
def test_parameters_rejected_by_name_or_type(values, words):
    from dynamic_gap.config import apply

    with pytest.raises(dg.InvalidConfig) as err:
        apply(dg.PlannerConfig(), values)
    for word in words:
        assert word in str(err.value)


def test_parameters_shared_fields_overwrite_stage_copies():
    config = dg.PlannerConfig()
    control = config.control
    control.max_linear_velocity = 99.0  # ignored: robot.max_linear_velocity wins
    config.control = control
    assert dg.Planner(config).config.control.max_linear_velocity == config.robot.max_linear_velocity


# ---------------------------------------------------------------- the command
def test_command_keeps_the_acceleration_limits_of_the_measured_twist(planner):
    limits = planner.config.control
    v, w = np.array([0.0, 0.0]), 0.0
    for k in range(1, 15):
        out = step(planner, 0.1 * k, v=v, w=w, path=[(2.5, 1.0)])
        assert out.status == dg.Status.OK
        cmd = np.asarray(out.command.linear_velocity)
        if not out.projection_active:
            assert np.linalg.norm(cmd - v) <= limits.max_linear_acceleration * limits.control_period + 1e-9
        assert abs(out.command.angular_velocity - w) <= limits.max_angular_acceleration * limits.control_period + 1e-9
        v, w = cmd, out.command.angular_velocity
    assert np.linalg.norm(v) > 0.2  # it did accelerate, within the limits


def test_command_safety_filter_may_brake_harder_than_the_acceleration_limit():
    p = dg.Planner()
    limits = p.config.control
    r = room_ranges()
    # Something 0.75 m ahead of a robot driving at full speed: close enough for the projection
    # operator, far enough that a trajectory remains. Nearer than 0.7 m nothing remains: every
    # escape, rolled out from the present 0.4 m/s toward it, comes within the reach of the new
    # object's unconverged tracks, and the planner refuses and stops.
    r[170:191] = 0.75
    step(p, 0.0)
    dt = 0.1  # the acceleration step uses the measured time between the two cycles
    out = step(p, dt, scan(r), v=(limits.max_linear_velocity, 0.0), path=[(2.5, 0.0)])
    assert out.status == dg.Status.OK, out.reason
    assert out.projection_active
    cmd = np.asarray(out.command.linear_velocity)
    assert cmd[0] < limits.max_linear_velocity - limits.max_linear_acceleration * dt
