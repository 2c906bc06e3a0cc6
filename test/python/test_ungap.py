"""Ungap detection through the bindings (mirrors test/cpp/test_ungap.cpp)."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from scene_utils import full

LEFT, RIGHT = dg.Side.LEFT, dg.Side.RIGHT


def pt(rng, bearing, velocity=(0.0, 0.0)):
    p = dg.GapPoint()
    p.range, p.bearing = rng, bearing
    p.position = [rng * math.cos(bearing), rng * math.sin(bearing)]
    p.velocity = list(velocity)
    return p


def gap(right, left):
    g = dg.Gap()
    g.right, g.left = right, left
    return g


def pair_of_gaps(v_left_of_0, v_right_of_1):
    """Gaps [-0.6, -0.2] and [0.2, 0.6] rad at 2 m; the candidate is (left of 0, right of 1)."""
    return [gap(pt(2, -0.6), pt(2, -0.2, v_left_of_0)), gap(pt(2, 0.2, v_right_of_1), pt(2, 0.6))]


def refs(u):
    return (u.right.gap, u.right.side, u.left.gap, u.left.side)


@pytest.mark.parametrize(
    "value, message",
    [
        (-1.0, "ungap.min_speed must be finite and >= 0 (got -1)"),
        (math.nan, "ungap.min_speed must be finite and >= 0 (got nan)"),
        (math.inf, "ungap.min_speed must be finite and >= 0 (got inf)"),
    ],
)
def test_invalid_min_speed(value, message):
    c = dg.UngapConfig()
    c.min_speed = value
    with pytest.raises(dg.InvalidConfig) as e:
        dg.detect_ungaps([], False, c)
    assert str(e.value) == message


def test_moving_together_away_is_a_receding_ungap():
    (u,) = dg.detect_ungaps(pair_of_gaps((0.5, 0), (0.5, 0)), False)
    assert refs(u) == (0, LEFT, 1, RIGHT)
    assert u.receding


def test_min_speed():
    assert dg.detect_ungaps(pair_of_gaps((0.09, 0), (0.5, 0)), False) == []
    assert dg.detect_ungaps(pair_of_gaps((0.5, 0), (0, 0.09)), False) == []
    assert len(dg.detect_ungaps(pair_of_gaps((0.06, 0.08), (0.08, 0.06)), False)) == 1  # = v_min
    c = dg.UngapConfig()
    c.min_speed = 0.05
    assert len(dg.detect_ungaps(pair_of_gaps((0.09, 0), (0.09, 0)), False, c)) == 1


def test_same_direction():
    assert dg.detect_ungaps(pair_of_gaps((0.5, 0), (0, 0.5)), False) == []  # <v_i, v_j> = 0
    assert dg.detect_ungaps(pair_of_gaps((0.5, 0), (-0.5, 0.1)), False) == []
    v = (0.5 * math.cos(1.3963), 0.5 * math.sin(1.3963))  # 80 degrees apart
    assert len(dg.detect_ungaps(pair_of_gaps((0.5, 0), v), False)) == 1


@pytest.mark.parametrize("vi, vj", [((1.0, 0.0), (0.3, -2.0)), ((-0.1, 1.0), (1.0, 1.0))])
def test_receding_is_per_point_not_the_mean(vi, vj):
    pi = 2 * np.array([math.cos(-0.2), math.sin(-0.2)])
    pj = 2 * np.array([math.cos(0.2), math.sin(0.2)])
    vi_, vj_ = np.array(vi), np.array(vj)
    assert vi_ @ vj_ > 0
    assert min(pi @ vi_, pj @ vj_) < 0 < max(pi @ vi_, pj @ vj_)  # one approaches, one recedes
    assert (pi + pj) / 2 @ ((vi_ + vj_) / 2) > 0  # the mean recedes
    (u,) = dg.detect_ungaps(pair_of_gaps(vi, vj), False)
    assert not u.receding


def test_same_gap_is_no_ungap():
    gaps = [gap(pt(2, -0.3, (0.5, 0)), pt(2, 0.3, (0.5, 0)))]
    assert dg.detect_ungaps(gaps, False) == [] and dg.detect_ungaps(gaps, True) == []


def test_wrap_pair_only_on_full_scans():
    v = (-0.4, 0.0)
    gaps = [gap(pt(3, -2.9, v), pt(3, -1.0)), gap(pt(3, 1.0), pt(3, 2.9, v))]
    assert dg.detect_ungaps(gaps, False) == []
    (u,) = dg.detect_ungaps(gaps, True)
    assert refs(u) == (1, LEFT, 0, RIGHT)
    assert u.receding


def test_shared_point_of_two_gaps_is_no_ungap():
    # The two gaps share one point: no obstacle space between them, so no ungap.
    v = (0.5, 0.1)
    gaps = [gap(pt(1.5, 0.0, v), pt(3.0, 0.02, v)), gap(pt(1.5, -1.0, v), pt(1.5, 0.0, v))]
    assert dg.detect_ungaps(gaps, False) == []


def test_from_detected_gaps_of_a_full_scan():
    # Open behind, wall at 1 m on beams 60-299, recess at 3 m on beams 61-120 (see C++ test).
    r = [math.inf] * 60 + [1.0] * 240 + [math.inf] * 60
    r[61:121] = [3.0] * 60
    keep = dg.ScanConfig()
    keep.isolated_jump = 0.0  # beam 60 alone is wall between free space and the recess: a spike
    p = dg.PolarScan(full(r), keep)
    gaps = dg.simplify_gaps(p, dg.detect_gaps(p))
    assert [(g.right.beam, g.left.beam) for g in gaps] == [(60, 121), (299, 60)]
    moving = []
    for g in gaps:
        a, b = g.right, g.left
        a.velocity = b.velocity = [0.3, 0.2]
        g.right, g.left = a, b
        moving.append(g)
    got = sorted(refs(u) for u in dg.detect_ungaps(moving, True))
    assert got == [(0, LEFT, 1, RIGHT)]  # the wall; the shared beam 60 bounds no obstacle
