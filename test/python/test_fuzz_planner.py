"""Hypothesis fuzzing of Planner.update: whatever the scan, odometry, path and clock do, a
cycle returns (never raises), every number in its output is finite, a refusal carries a
reason and a zero command, and the command keeps the configured speed and acceleration
limits. Profiles and invariants: fuzz_support.py."""

from __future__ import annotations

import math

import dynamic_gap as dg
import numpy as np
import pytest
from fuzz_support import (
    NASTY,
    assert_command_within_limits,
    assert_output_sane,
    laser_scans,
    nasty_float,
)
from hypothesis import given
from hypothesis import strategies as st

MODELS = [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE]


def make_planner(model, min_gap_width: float | None = None) -> dg.Planner:
    config = dg.PlannerConfig()
    robot = config.robot
    robot.model = model
    config.robot = robot
    if min_gap_width is not None:  # keeps millimetre gaps: a dense comb gives thousands
        perception = config.perception
        detection = perception.detection
        detection.min_gap_width = min_gap_width
        perception.detection = detection
        config.perception = perception
    return dg.Planner(config)


def room_scan(n: int = 360) -> dg.LaserScan:
    """A valid full scan: a 6 x 6 m room seen from its centre."""
    b = -math.pi + 2 * math.pi / n * np.arange(n)
    r = 3.0 / np.maximum(np.abs(np.cos(b)), np.abs(np.sin(b)))
    return dg.LaserScan(-math.pi, 2 * math.pi / n, 0.05, 5.0, np.minimum(r, 4.9).tolist())


def cycle(planner, scan, v=(0.0, 0.0), w=0.0, pose=((0.0, 0.0), 0.0), path=((2.0, 0.5),), t=0.0):
    inp = dg.PlannerInput(scan, dg.EgoMotion(np.array(v, float), float(w)),
                          dg.Pose2(np.array(pose[0], float), float(pose[1])),
                          [np.array(p, float) for p in path], float(t))
    return planner.update(inp)


def check(planner, out, v=(0.0, 0.0), w=0.0) -> None:
    assert_output_sane(out)
    if all(math.isfinite(x) for x in (*v, w)):
        assert_command_within_limits(out, v, w, planner.config.robot.model, planner.config.control)


@pytest.mark.parametrize("model", MODELS)
@given(scan=laser_scans())
def test_any_scan_gives_a_sane_cycle(model, scan):
    planner = make_planner(model)
    out = cycle(planner, scan)
    check(planner, out)
    if out.status == dg.Status.INVALID_SCAN:
        assert "scan" in out.reason, out.reason


@st.composite
def cycles(draw):
    """A run of cycles in which time, odometry and the path misbehave."""
    steps = []
    for _ in range(draw(st.integers(1, 8))):
        dt = draw(st.one_of(st.just(0.1), st.sampled_from([0.0, -0.05, -1e9, 1e-9, 0.5, 5.0, 1e9]),
                            nasty_float))
        speed = draw(st.one_of(st.floats(-0.5, 0.5), st.floats(-1e6, 1e6), nasty_float))
        v = (speed, draw(st.one_of(st.floats(-0.5, 0.5), nasty_float)))
        w = draw(st.one_of(st.floats(-1.0, 1.0), st.floats(-1e6, 1e6), nasty_float))
        jump = draw(st.one_of(st.just((0.0, 0.0, 0.0)),
                              st.tuples(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3), st.floats(-10, 10)),
                              st.tuples(nasty_float, nasty_float, nasty_float)))
        n_path = draw(st.integers(0, 4))
        path = [(draw(st.one_of(st.floats(-10, 10), nasty_float)), draw(st.floats(-10, 10)))
                for _ in range(n_path)]
        scan = draw(st.one_of(st.just(None), laser_scans(max_beams=400, valid_geometry=True)))
        steps.append((dt, v, w, jump, path, scan))
    return steps


@pytest.mark.parametrize("model", MODELS)
@given(run=cycles())
def test_misbehaving_clock_odometry_and_path(model, run):
    planner = make_planner(model)
    t, pose = 0.0, np.zeros(3)
    statuses = []
    for dt, v, w, jump, path, scan in run:
        t += dt
        with np.errstate(invalid="ignore"):  # inf - inf: a NaN pose is one of the inputs
            pose = pose + np.array(jump)
        out = cycle(planner, scan if scan is not None else room_scan(), v, w,
                    ((pose[0], pose[1]), pose[2]), path, t)
        check(planner, out, v, w)
        statuses.append(out.status)
        if not math.isfinite(t):
            assert out.status == dg.Status.INVALID_TIME and "time" in out.reason
            t = 0.0 if math.isnan(t) else t  # keep going from a sane clock
        if not all(map(math.isfinite, (*v, w))) and out.status == dg.Status.INVALID_EGO_MOTION:
            assert "velocity" in out.reason or "finite" in out.reason, out.reason


@pytest.mark.parametrize("model", MODELS)
def test_time_backwards_or_repeated_is_refused_and_recovers(model):
    planner = make_planner(model)
    scan = room_scan()
    assert cycle(planner, scan, t=10.0).status == dg.Status.OK
    for bad in (10.0, 9.9, -1e9):
        out = cycle(planner, scan, t=bad)
        assert out.status == dg.Status.INVALID_TIME and "time must increase" in out.reason
    assert cycle(planner, scan, t=10.1).status == dg.Status.OK
    # A jump far forward is accepted with the tracks reset (perception.max_scan_interval).
    out = cycle(planner, scan, t=1e9)
    assert out.status == dg.Status.OK
    assert_output_sane(out)


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("speed", [1e3, 1e300, -1e300])
def test_extreme_measured_velocity_gives_a_command_within_the_speed_limit(model, speed):
    planner = make_planner(model)
    out = cycle(planner, room_scan(), v=(speed, speed), w=speed)
    check(planner, out, (speed, speed), speed)
    if abs(speed) < 1e6:
        assert out.status == dg.Status.OK, out.reason
    else:  # finite, but the derived ego acceleration overflows: refused, state kept
        assert out.status == dg.Status.INVALID_EGO_MOTION and "ego acceleration" in out.reason
        assert cycle(planner, room_scan(), t=0.1).status == dg.Status.OK


@pytest.mark.parametrize("model", MODELS)
def test_thousands_of_gaps(model):
    # 4000 beams alternating between a near return and no return: 2000 radial edges.
    n = 4000
    r = np.where(np.arange(n) % 4 < 2, 1.5, np.inf)
    scan = dg.LaserScan(-math.pi, 2 * math.pi / n, 0.05, 5.0, r.tolist())
    planner = make_planner(model, min_gap_width=1e-3)
    perception = dg.GapPerception(planner.config.perception)
    for k in range(3):
        out = cycle(planner, scan, t=0.1 * k, path=[(4.0, 0.0)])
        check(planner, out)
        seen = perception.update(dg.PerceptionInput(scan, dg.EgoMotion(np.zeros(2), 0.0), 0.1 * k))
        assert len(seen.raw_gaps) >= 1000, len(seen.raw_gaps)  # simplification merges them


@given(values=st.lists(st.sampled_from(NASTY), min_size=2, max_size=50))
def test_scan_of_only_nasty_values(values):
    planner = make_planner(dg.RobotModel.HOLONOMIC)
    scan = dg.LaserScan(-math.pi, 2 * math.pi / len(values), 0.05, 5.0, values)
    check(planner, cycle(planner, scan))
