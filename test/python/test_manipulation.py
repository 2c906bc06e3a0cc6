"""Gap manipulation through the bindings: mirrors test/cpp/test_manipulation.cpp."""

import math

import dynamic_gap as dg
import numpy as np
import pytest


def pt(r, b, v=(0.0, 0.0)):
    p = dg.GapPoint()
    p.range, p.bearing = r, b
    p.position = np.array([r * math.cos(b), r * math.sin(b)])
    p.velocity = np.array(v, dtype=float)
    return p


def gap(right, left, kind=dg.GapKind.SWEPT):
    g = dg.Gap()
    g.right, g.left, g.kind = right, left, kind
    return g


def mirror_point(p):
    q = pt(p.range, -p.bearing, (p.velocity[0], -p.velocity[1]))
    q.position = np.array([p.position[0], -p.position[1]])
    return q


def test_config_defaults_and_messages():
    c = dg.ManipulationConfig()
    c.validate()
    assert (c.robot_radius, c.inflation_ratio, c.radial_conversion_angle) == (0.2, 1.5, 1.0)
    assert c.inflated_radius == pytest.approx(0.3)
    c.inflation_ratio = 0.9
    with pytest.raises(dg.InvalidConfig, match=r"manipulation.inflation_ratio must be finite and >= 1 \(got 0.9\)"):
        c.validate()


def test_inflate_point_hand_derived():
    alpha = math.asin(0.15)
    h = 0.3 / math.cos(alpha)
    right = dg.inflate_point(pt(2.0, 0.0, (0.1, 0.2)), dg.Side.RIGHT, 0.3)
    assert np.allclose(right.position, [2.0, h], atol=1e-15)
    assert right.bearing == pytest.approx(alpha, abs=1e-15)
    assert right.range == pytest.approx(2.0 / math.cos(alpha), abs=1e-15)
    assert np.array_equal(right.velocity, [0.1, 0.2])
    left = dg.inflate_point(pt(2.0, 0.0), dg.Side.LEFT, 0.3)
    assert np.allclose(left.position, [2.0, -h], atol=1e-15)
    with pytest.raises(dg.InvalidInput):
        dg.inflate_point(pt(0.3, 0.0), dg.Side.RIGHT, 0.3)


def test_inflate_gap_and_mirror():
    g = gap(pt(2.0, -0.4, (0.3, 0.1)), pt(1.2, 0.9, (-0.1, -0.2)))
    m = dg.inflate_gap(g)
    assert isinstance(m, dg.ManipulatedGap) and not m.reduced
    assert m.gap.right.bearing == pytest.approx(-0.4 + math.asin(0.3 / 2.0), abs=1e-14)
    assert m.gap.left.bearing == pytest.approx(0.9 - math.asin(0.3 / 1.2), abs=1e-14)
    mm = dg.inflate_gap(gap(mirror_point(g.left), mirror_point(g.right)))
    assert np.allclose(mm.gap.right.position, mirror_point(m.gap.left).position, atol=1e-12)
    assert np.allclose(mm.gap.left.velocity, mirror_point(m.gap.right).velocity, atol=1e-12)


def test_drops_with_reasons():
    gaps = [gap(pt(0.25, -0.5), pt(2.0, 0.5)), gap(pt(2.0, -0.1), pt(2.0, 0.1)),
            gap(pt(2.0, -0.5), pt(2.0, 0.5))]
    r = dg.manipulate_gaps(gaps)
    assert [m.source for m in r.gaps] == [2]
    assert [(d.source, d.reason) for d in r.dropped] == [
        (0, dg.DropReason.POINT_TOO_CLOSE), (1, dg.DropReason.SIDES_CROSS)]
    assert dg.inflate_gap(gaps[1]) == dg.DropReason.SIDES_CROSS
    assert all(np.all(np.isfinite(m.gap.left.position)) for m in r.gaps)


def test_reflex_gap_reduced_to_convex():
    g = gap(pt(2.0, -2.0), pt(2.0, 2.0))
    m = dg.inflate_gap(g)
    assert m.reduced
    assert m.gap.angular_span == pytest.approx(3.0, abs=1e-12)
    assert m.gap.right.bearing == pytest.approx(-1.5, abs=1e-12)
    m = dg.inflate_gap(g, preferred_bearing=0.2)
    assert m.gap.right.bearing == pytest.approx(-1.3, abs=1e-12)
    assert m.gap.left.bearing == pytest.approx(1.7, abs=1e-12)


def test_radial_conversion_and_ungap_exclusion():
    g = gap(pt(1.0, 0.0, (0.2, 0.1)), pt(3.0, 0.05), dg.GapKind.RADIAL)
    c, converted = dg.convert_radial_gap(g)
    assert converted and c.kind == dg.GapKind.SWEPT
    d = g.left.position - g.right.position
    rot = np.array([[math.cos(1.0), -math.sin(1.0)], [math.sin(1.0), math.cos(1.0)]])
    assert np.allclose(c.left.position, g.right.position + rot @ d, atol=1e-14)
    assert np.array_equal(c.left.velocity, [0.2, 0.1])
    r = dg.manipulate_gaps([g])
    assert r.gaps[0].converted


def test_ranges_just_above_inflated_radius_never_blow_up():
    # Mirrors Inflation.RangesJustAboveInflatedRadiusNeverBlowUp: h = r_infl / cos(alpha) has no
    # bound as ||p_s|| -> r_infl (0.3001 m gives 11.6 m); kept gaps stay within
    # r_infl / cos(max_inflation_angle) (2.92 r_infl at 70 deg), the others are dropped with a reason.
    rng = np.random.default_rng(20261217)
    r_infl = dg.ManipulationConfig().inflated_radius
    h_max = r_infl / math.cos(dg.ManipulationConfig().max_inflation_angle)
    kept = dropped = 0
    for i in range(500):
        r = r_infl * (1.0 + 10.0 ** rng.uniform(-9.0, 0.0))
        b = rng.uniform(-0.6, 0.6)
        if i % 2 == 0:
            g = gap(pt(r, b - 1.5), pt(2.0, b + 1.5))
        else:
            g = gap(pt(2.0, b - 1.5), pt(r, b + 1.5))
        res = dg.manipulate_gaps([g])
        assert len(res.gaps) + len(res.dropped) == 1
        if res.dropped:
            dropped += 1
            assert res.dropped[0].reason == dg.DropReason.INFLATION_DEGENERATE
            assert "inflation_degenerate" in res.dropped[0].detail
            continue
        kept += 1
        for side, p in ((dg.Side.RIGHT, g.right), (dg.Side.LEFT, g.left)):
            assert np.all(np.isfinite(getattr(res.gaps[0].gap, side.name.lower()).position))
            offset = np.linalg.norm(dg.inflate_point(p, side, r_infl).position - p.position)
            assert offset <= h_max + 1e-12, f"range {r} m: inflated {offset} m from the real point"
    assert kept > 0 and dropped > 0
