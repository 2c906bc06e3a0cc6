"""Isolated returns (issue 12 item 4): a single spurious return must not make a pair of gaps
and new tracks. Rule (scan.isolated_jump): a return whose two neighbouring beams are both
farther than it by more than isolated_jump (no return counts as farther), or both nearer by
more than it, is an isolated return (a spike) and is replaced like an invalid reading (the nearer neighbour's range, or no return
when both neighbours are free). A real object wider than the beam spacing r * increment at
its range hits two beams or more and is never isolated: a table leg near the robot stays."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap import config as cfg
from scene_utils import Scene

N = 512
INC = 2 * math.pi / N
ROOM = Scene(segments=[(4.0, -4.0, 4.0, 4.0), (-4.0, -4.0, -4.0, 4.0), (-4.0, 4.0, 4.0, 4.0),
                       (-4.0, -4.0, 4.0, -4.0)])
OPEN_FRONT = Scene(segments=[(-2.0, 2.0, 1.0, 2.0), (-2.0, -2.0, 1.0, -2.0), (-2.0, -2.0, -2.0, 2.0)])


def beam_of(bearing):
    return int(round((bearing + math.pi) / INC)) % N


def with_return(scan, beam, r):
    ranges = list(scan.ranges)
    ranges[beam] = r
    return dg.LaserScan(scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max, ranges)


def perceive(scans, config=None):
    p = dg.GapPerception(config or dg.PerceptionConfig())
    out = None
    for k, s in enumerate(scans):
        out = p.update(dg.PerceptionInput(s, dg.EgoMotion(), 0.1 * k))
        assert out.status == dg.Status.OK, out.reason
    return out, p


def gap_beams(out):
    return sorted((g.right.beam, g.left.beam) for g in out.gaps)


def test_a_spurious_return_in_front_of_a_wall_makes_no_gap_and_no_track():
    clean = ROOM.full_scan(N)
    spurious = with_return(clean, beam_of(0.3), 1.5)  # the wall is 4.2 m away there
    before, p_before = perceive([clean, clean])
    after, p_after = perceive([clean, spurious])
    assert gap_beams(after) == gap_beams(before)
    assert p_after.track_count == p_before.track_count


def test_a_spurious_return_in_free_space_makes_no_gap_and_no_track():
    clean = OPEN_FRONT.full_scan(N)  # nothing within range ahead: one swept gap in front
    spurious = with_return(clean, beam_of(0.0), 2.5)
    before, p_before = perceive([clean, clean])
    after, p_after = perceive([clean, spurious])
    assert gap_beams(after) == gap_beams(before)
    assert p_after.track_count == p_before.track_count
    s = dg.PolarScan(spurious)
    assert s.kind(beam_of(0.0)) == dg.BeamKind.NO_RETURN


def test_an_isolated_return_takes_the_nearer_neighbour_range():
    scan = dg.LaserScan(-1.0, 0.1, 0.05, 5.0, [3.0, 3.0, 1.0, 3.2, 3.2])
    s = dg.PolarScan(scan)
    assert s.kind(2) == dg.BeamKind.FILLED and s.range(2) == pytest.approx(3.0)


def test_a_table_leg_near_the_robot_is_kept():
    # a 2 cm leg 0.5 m ahead spans 0.04 rad, three beams of 0.0123 rad: not isolated
    leg = Scene(discs=[(0.5, 0.0, 0.01)], segments=ROOM.segments)
    scan = leg.full_scan(N)
    hits = [i for i in range(N) if scan.ranges[i] < 1.0]
    assert len(hits) >= 2
    s = dg.PolarScan(scan)
    assert all(s.kind(i) == dg.BeamKind.HIT for i in hits)
    np.testing.assert_allclose([s.range(i) for i in hits], [scan.ranges[i] for i in hits])


def test_a_wall_at_a_grazing_angle_is_kept():
    # ranges rising by 0.5 m a beam: each differs from both neighbours by more than the jump,
    # but one is nearer and one farther: not a spike
    ranges = [1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
    s = dg.PolarScan(dg.LaserScan(-1.0, 0.1, 0.05, 5.0, ranges))
    assert [s.kind(i) for i in range(6)] == [dg.BeamKind.HIT] * 6
    np.testing.assert_array_equal(s.ranges, ranges)


def test_a_return_farther_than_both_neighbours_takes_the_nearer_one():
    s = dg.PolarScan(dg.LaserScan(-1.0, 0.1, 0.05, 5.0, [2.0, 2.0, 4.0, 2.1, 2.1]))
    assert s.kind(2) == dg.BeamKind.FILLED and s.range(2) == pytest.approx(2.0)


def test_two_adjacent_returns_close_in_range_are_kept():
    scan = dg.LaserScan(-1.0, 0.1, 0.05, 5.0, [math.inf, 1.0, 1.1, math.inf, math.inf])
    s = dg.PolarScan(scan)
    assert [s.kind(i) for i in (1, 2)] == [dg.BeamKind.HIT] * 2


def test_a_return_next_to_an_invalid_beam_or_a_partial_scan_end_is_kept():
    # an invalid neighbour says nothing about what is there: not "far"
    s = dg.PolarScan(dg.LaserScan(-1.0, 0.1, 0.05, 5.0, [math.inf, 1.0, math.nan, math.inf, math.inf]))
    assert s.kind(1) == dg.BeamKind.HIT
    s = dg.PolarScan(dg.LaserScan(-1.0, 0.1, 0.05, 5.0, [1.0, math.inf, math.inf, math.inf]))
    assert s.kind(0) == dg.BeamKind.HIT  # one neighbour only


def test_small_jumps_are_not_isolated_and_zero_turns_the_filter_off():
    ranges = [3.0, 3.0, 2.8, 3.0, 3.0]  # 0.2 m: within the default 0.3 m jump
    assert dg.PolarScan(dg.LaserScan(-1.0, 0.1, 0.05, 5.0, ranges)).kind(2) == dg.BeamKind.HIT
    off = cfg.apply(dg.ScanConfig(), {"isolated_jump": 0.0})
    spike = [3.0, 3.0, 1.0, 3.0, 3.0]
    assert dg.PolarScan(dg.LaserScan(-1.0, 0.1, 0.05, 5.0, spike), off).kind(2) == dg.BeamKind.HIT
    with pytest.raises(dg.InvalidConfig, match=r"^scan.isolated_jump must be finite and >= 0 \(got -1\)$"):
        cfg.apply(dg.ScanConfig(), {"isolated_jump": -1.0})


def test_full_circle_wraps_for_the_neighbours_of_beam_zero():
    ranges = [1.0] + [3.0] * (N - 1)
    s = dg.PolarScan(dg.LaserScan(-math.pi, INC, 0.05, 5.0, ranges))
    assert s.kind(0) == dg.BeamKind.FILLED and s.range(0) == pytest.approx(3.0)
