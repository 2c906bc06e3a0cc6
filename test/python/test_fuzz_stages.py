"""Hypothesis fuzzing of the pipeline's stages as Python exposes them (scan cleaning,
detection, perception, manipulation, propagation, feasibility, rollout, scan propagation,
scoring, tracking, projection): each either returns finite values or refuses with an
InvalidInput/InvalidConfig naming the field; it never crashes, raises anything else, or
returns NaN. Degenerate gaps (zero width, coincident points, points on the robot) and
thousands of gaps are drawn on purpose. Profiles and invariants: fuzz_support.py."""

from __future__ import annotations

import math

import dynamic_gap as dg
import numpy as np
from fuzz_support import (
    assert_cost_sane,
    assert_gap_finite,
    assert_named_error,
    assert_trajectory_finite,
    finite,
    laser_scans,
    nasty_float,
)
from hypothesis import given
from hypothesis import strategies as st


def attempt(fn, *args, **kwargs):
    """fn(*args) or None when the core refused the input with a named error."""
    try:
        return fn(*args, **kwargs)
    except ValueError as err:
        assert_named_error(err)
        return None


@st.composite
def gap_points(draw, allow_nasty=False):
    nasty = st.one_of(st.floats(-100, 100), nasty_float) if allow_nasty else st.floats(-100, 100)
    r = draw(st.one_of(st.floats(0.0, 8.0), st.sampled_from([0.0, 1e-12, 1e6])))
    b = draw(st.floats(-math.pi, math.pi))
    p = dg.GapPoint()
    p.range, p.bearing = r, b
    p.position = np.array([r * math.cos(b), r * math.sin(b)])
    p.velocity = np.array([draw(st.one_of(st.floats(-2, 2), nasty)), draw(st.floats(-2, 2))])
    p.relative_velocity = p.velocity.copy()
    p.beam = draw(st.integers(0, 511))
    p.track_id = draw(st.integers(-1, 50))
    return p


@st.composite
def gaps(draw, allow_nasty=False):
    g = dg.Gap()
    g.kind = draw(st.sampled_from([dg.GapKind.RADIAL, dg.GapKind.SWEPT]))
    right = draw(gap_points(allow_nasty))
    shape = draw(st.sampled_from(["any", "coincident", "same_bearing", "zero_range"]))
    if shape == "coincident":  # both ends one point: zero width
        left = dg.GapPoint()
        left.range, left.bearing, left.position = right.range, right.bearing, right.position.copy()
        left.velocity = right.velocity.copy()
    else:
        left = draw(gap_points(allow_nasty))
        if shape == "same_bearing":
            left.bearing = right.bearing
            left.position = left.range * np.array([math.cos(right.bearing), math.sin(right.bearing)])
        elif shape == "zero_range":
            left.range, left.position = 0.0, np.zeros(2)
    g.right, g.left = right, left
    return g


@given(scan=laser_scans(max_beams=900))
def test_scan_cleaning_and_detection(scan):
    clean = attempt(dg.PolarScan, scan, dg.ScanConfig())
    if clean is None:
        return
    assert finite(clean.ranges) and len(clean) == len(scan.ranges)
    assert all(clean.range_min <= r <= clean.range_max for r in clean.ranges)
    raw = dg.detect_gaps(clean, dg.DetectionConfig())
    simple = dg.simplify_gaps(clean, raw, dg.DetectionConfig())
    for g in [*raw, *simple]:
        assert_gap_finite(g)
        assert 0.0 < g.angular_span <= 2 * math.pi + 1e-12
    ungaps = dg.detect_ungaps(simple, clean.full_circle, dg.UngapConfig())
    for u in ungaps:
        for side in (dg.Side.RIGHT, dg.Side.LEFT):
            assert 0 <= u.point(side).gap < len(simple)


@given(scans=st.lists(laser_scans(max_beams=300, valid_geometry=True), min_size=1, max_size=5),
       dts=st.lists(st.one_of(st.floats(-1.0, 2.0), nasty_float), min_size=5, max_size=5),
       speeds=st.lists(st.one_of(st.floats(-1e6, 1e6), nasty_float), min_size=5, max_size=5))
def test_perception_sequences(scans, dts, speeds):
    perception = dg.GapPerception(dg.PerceptionConfig())
    t = 0.0
    for scan, dt, s in zip(scans, dts, speeds):
        t += dt
        out = perception.update(dg.PerceptionInput(scan, dg.EgoMotion(np.array([s, 0.0]), 0.1), t))
        if out.status != dg.Status.OK:
            assert out.reason.strip()
            if not math.isfinite(t):
                t = 0.0
            continue
        assert finite(out.ego_acceleration)
        for g in [*out.raw_gaps, *out.gaps]:
            assert_gap_finite(g)
        # One track per distinct return: two gap points share a track exactly when they are
        # the same beam (a return ending two gaps).
        beam_ids = {(g.point(s).beam, g.point(s).track_id) for g in out.gaps for s in (dg.Side.RIGHT, dg.Side.LEFT)}
        assert len({b for b, _ in beam_ids}) == len(beam_ids) == len({i for _, i in beam_ids})
        assert min((i for _, i in beam_ids), default=0) >= 0


@given(gs=st.lists(gaps(), max_size=12), waypoint=st.tuples(st.floats(-10, 10), st.floats(-10, 10)),
       full_circle=st.booleans())
def test_manipulation_propagation_feasibility_rollout(gs, waypoint, full_circle):
    wp = np.array(waypoint)
    manip = attempt(dg.manipulate_gaps, gs, [], dg.ManipulationConfig(), None, wp)
    if manip is None:
        return
    for m in manip.gaps:
        assert_gap_finite(m.gap)
    tubes = attempt(dg.propagate_gaps, [m.gap for m in manip.gaps], full_circle, dg.PropagationConfig())
    if tubes is None:
        return
    for tube in tubes:
        for seg in tube.segments:
            assert_gap_finite(seg.gap)
            assert math.isfinite(seg.start) and math.isfinite(seg.lifespan)
    results = dg.evaluate_tubes(tubes, 0.4, wp, dg.FeasibilityConfig())
    assert len(results) == len(tubes)
    for tube, res in zip(tubes, results):
        assert math.isfinite(res.start_time) and finite(res.start_position)
        if not res.feasible:
            assert res.reason.strip()
            continue
        traj = attempt(dg.rollout_tube, tube, dg.RolloutConfig(), wp)
        if traj is not None:
            assert_trajectory_finite(traj)


@given(gs=st.lists(gaps(allow_nasty=True), min_size=1, max_size=6))
def test_non_finite_gap_velocities_are_refused_or_contained(gs):
    tubes = attempt(dg.propagate_gaps, gs, True, dg.PropagationConfig())
    if tubes is not None:
        for tube in tubes:
            for seg in tube.segments:
                assert_gap_finite(seg.gap)


@given(scan=laser_scans(max_beams=400, valid_geometry=True), gs=st.lists(gaps(), max_size=8),
       speed=st.floats(0.0, 1.0), heading=st.floats(-math.pi, math.pi))
def test_scan_propagation_and_scoring(scan, gs, speed, heading):
    clean = dg.PolarScan(scan, dg.ScanConfig())
    points = [g.point(s) for g in gs for s in (dg.Side.RIGHT, dg.Side.LEFT)]
    scans = attempt(dg.propagate_scan, clean, points, dg.ScanPropagationConfig())
    if scans is None:
        return
    for k in range(scans.steps):
        assert finite(scans.ranges(k))
    scorer = dg.TrajectoryScorer(dg.ScoringConfig())
    wp = np.array([3.0, 0.0])
    scorer.prepare(scans, wp)
    goal = dg.GapGoal()
    goal.position = 2.0 * np.array([math.cos(heading), math.sin(heading)])
    goal.velocity = speed * np.array([math.cos(heading), math.sin(heading)])
    goal.kappa = 0.5
    traj = attempt(dg.rollout_goal, goal, dg.RolloutConfig())
    if traj is not None:
        assert_trajectory_finite(traj)
        assert_cost_sane(scorer.score(traj))


@given(px=st.one_of(st.floats(-5, 5), nasty_float), vx=st.one_of(st.floats(-5, 5), nasty_float),
       w=st.one_of(st.floats(-5, 5), nasty_float), t=st.one_of(st.floats(-1, 10), nasty_float),
       model=st.sampled_from([dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE]))
def test_tracking_and_projection(px, vx, w, t, model):
    rollout = dg.RolloutConfig()
    rollout.model = model
    goal = dg.GapGoal()
    goal.position, goal.velocity, goal.kappa = np.array([2.0, 1.0]), np.zeros(2), 0.5
    traj = dg.rollout_goal(goal, rollout)
    state = dg.RobotState()
    state.position = np.array([px, 0.0])
    state.velocity = np.array([vx, 0.0])
    state.angular_velocity = w
    control = dg.ControlConfig()
    control.model = model
    cmd = attempt(dg.track, traj, t, state, control)
    if cmd is None:
        return
    assert finite(cmd.linear_velocity) and math.isfinite(cmd.angular_velocity)
    assert np.linalg.norm(cmd.linear_velocity) <= control.max_linear_velocity + 1e-9
    wall = [np.array([0.3, y]) for y in np.linspace(-1, 1, 41)]
    res = dg.project_command(cmd, wall, model, dg.ProjectionConfig())
    assert finite(res.command.linear_velocity)
    assert np.linalg.norm(res.command.linear_velocity) <= np.linalg.norm(cmd.linear_velocity) + 1e-12
    assert res.command.angular_velocity == cmd.angular_velocity


@given(prev=st.lists(st.tuples(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3)), max_size=30),
       cur=st.lists(st.tuples(st.one_of(st.floats(-1e3, 1e3), nasty_float), st.floats(-1e3, 1e3)),
                    max_size=30))
def test_association(prev, cur):
    result = attempt(dg.associate_points, [np.array(p) for p in prev], [np.array(c) for c in cur],
                     dg.AssociationConfig())
    if result is None:
        return
    matched = [i for i in result.previous_of_current if i >= 0]
    assert len(matched) == len(set(matched)) and all(i < len(prev) for i in matched)


def many_gaps_config() -> dg.DetectionConfig:
    """Detection that keeps millimetre-wide gaps, so a dense comb of edges gives thousands."""
    config = dg.DetectionConfig()
    config.min_gap_width = 1e-3
    return config


def test_thousands_of_gaps_through_every_stage():
    n = 6000
    r = np.where(np.arange(n) % 3 == 0, np.inf, 1.0 + 0.5 * (np.arange(n) % 2))
    clean = dg.PolarScan(dg.LaserScan(-math.pi, 2 * math.pi / n, 0.05, 5.0, r.tolist()), dg.ScanConfig())
    raw = dg.detect_gaps(clean, many_gaps_config())
    assert len(raw) >= 1000
    manip = dg.manipulate_gaps(raw, [], dg.ManipulationConfig(), clean, np.array([3.0, 0.0]))
    tubes = dg.propagate_gaps([m.gap for m in manip.gaps], True, dg.PropagationConfig())
    for res in dg.evaluate_tubes(tubes, 0.4, np.array([3.0, 0.0]), dg.FeasibilityConfig()):
        assert math.isfinite(res.start_time)
