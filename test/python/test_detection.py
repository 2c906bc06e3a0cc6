"""Gap detection and simplification through the bindings (mirrors test/cpp/test_detection.cpp).

Expected values are derived here from the scan or scene geometry.
"""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from scene_utils import Scene, full, keys, make_scan

INF = math.inf


def chord(r1, r2, dtheta):
    """Distance between polar points (r1, 0) and (r2, dtheta)."""
    return math.sqrt(r1 * r1 + r2 * r2 - 2 * r1 * r2 * math.cos(dtheta))


def keep_every_return():
    """A scan config that keeps single-beam returns: the tests below use a lone return as an
    obstacle, which the default scan config would take for a spurious one (scan.isolated_jump)."""
    c = dg.ScanConfig()
    c.isolated_jump = 0.0
    return c


def detect(scan, config=None, scan_config=None):
    config = config or dg.DetectionConfig()
    p = dg.PolarScan(scan, scan_config or dg.ScanConfig())
    raw = dg.detect_gaps(p, config)
    return p, raw, dg.simplify_gaps(p, raw, config)


# --- configuration ---------------------------------------------------------------------


@pytest.mark.parametrize(
    "field_name, value, message",
    [
        ("min_gap_width", -1.0, "detection.min_gap_width must be finite and > 0 (got -1)"),
        ("min_gap_width", 0.0, "detection.min_gap_width must be finite and > 0 (got 0)"),
        ("min_gap_width", math.nan, "detection.min_gap_width must be finite and > 0 (got nan)"),
        ("keep_swept_span", 7.0, "detection.keep_swept_span must be in (0, 2*pi] (got 7)"),
        ("keep_swept_span", 0.0, "detection.keep_swept_span must be in (0, 2*pi] (got 0)"),
    ],
)
def test_invalid_config_names_field_and_value(field_name, value, message):
    c = dg.DetectionConfig()
    setattr(c, field_name, value)
    with pytest.raises(dg.InvalidConfig) as e:
        c.validate()
    assert str(e.value) == message
    with pytest.raises(ValueError):  # InvalidConfig is a ValueError
        dg.detect_gaps(dg.PolarScan(make_scan([1, 1, 3], 0.0, 0.1)), c)


def test_defaults_are_valid_and_keep_swept_span_may_be_two_pi():
    c = dg.DetectionConfig()
    c.validate()
    c.keep_swept_span = 2 * math.pi
    c.validate()


# --- radial gaps -----------------------------------------------------------------------


def test_radial_gap_at_a_range_jump():
    inc, amin = 0.1, -0.5
    _, raw, _ = detect(make_scan([1, 1, 1, 3, 3, 3, 3], amin, inc))
    assert keys(raw) == [("R", 2, 3)]
    g = raw[0]
    assert g.near_side == dg.Side.RIGHT
    assert g.left.range == pytest.approx(3.0)
    np.testing.assert_allclose(g.left.position, 3.0 * np.array([math.cos(-0.2), math.sin(-0.2)]))
    assert g.width == pytest.approx(chord(1, 3, inc))


def test_min_gap_width_is_the_range_jump():
    # 1.0 m -> 1.5 m: a 0.5 m range discontinuity (the points are ~0.51 m apart).
    scan = make_scan([1, 1, 1.5, 1.5], 0.0, 0.1)
    c = dg.DetectionConfig()
    c.min_gap_width = 0.5 - 1e-6
    assert keys(detect(scan, c)[1]) == [("R", 1, 2)]
    c.min_gap_width = 0.5 + 1e-6
    assert detect(scan, c)[1] == []


def test_coarse_scan_of_a_plain_wall_makes_no_gap():
    inc = math.radians(9.0)
    scene = Scene(discs=[], segments=[(4, -10, 4, 10)])
    scan = scene.scan(5, -2 * inc, inc, range_max=10.0)
    p = [4.0 / math.cos(-2 * inc + k * inc) for k in range(5)]
    assert chord(p[1], p[2], inc) > 0.6  # the points are farther apart than min_gap_width
    assert detect(scan)[1] == []


def test_disc_in_front_of_a_wall_from_tangent_angles():
    d, r, phi, amin, inc, n = 2.0, 0.4, 0.2035, -1.0, 0.01, 201
    scene = Scene(discs=[(d * math.cos(phi), d * math.sin(phi), r)], segments=[(4, -10, 4, 10)])
    alpha = math.asin(r / d)
    fr, fl = (phi - alpha - amin) / inc, (phi + alpha - amin) / inc
    assert 0.2 < fr % 1 < 0.8 and 0.2 < fl % 1 < 0.8  # no beam grazes a tangent
    ir, il = math.floor(fr), math.floor(fl)
    _, raw, simp = detect(scene.scan(n, amin, inc, range_max=10.0))
    assert keys(raw) == [("R", ir, ir + 1), ("R", il, il + 1)]
    assert raw[0].right.range == pytest.approx(4 / math.cos(amin + inc * ir))
    assert raw[0].near_side == dg.Side.LEFT and raw[1].near_side == dg.Side.RIGHT
    assert keys(simp) == keys(raw)


def test_radial_pair_across_the_seam_only_on_a_full_scan():
    r = [1.0] * 180 + [3.0] * 180
    assert sorted(keys(detect(full(r))[1])) == [("R", 179, 180), ("R", 359, 0)]
    assert keys(detect(make_scan(r, -math.pi, 2 * math.pi / 400))[1]) == [("R", 179, 180)]


# --- swept gaps ------------------------------------------------------------------------


def test_bounded_run_and_keep_swept_span():
    inc = 0.2
    _, raw, _ = detect(make_scan([2, 2, INF, INF, INF, INF, 2, 2], -0.7, inc))
    assert keys(raw) == [("S", 1, 6)]
    assert raw[0].angular_span == pytest.approx(5 * inc)
    assert raw[0].width == pytest.approx(4 * math.sin(0.5))
    narrow = make_scan([0.3, 0.3, INF, INF, INF, INF, 0.3, 0.3], -0.7, inc)
    assert detect(narrow)[1] == []  # entrance 0.6 sin(0.5) < 0.6 m
    c = dg.DetectionConfig()
    c.keep_swept_span = 1.0 - 1e-9
    assert keys(detect(narrow, c)[1]) == [("S", 1, 6)]


def test_runs_at_the_edges_of_a_partial_field_of_view():
    _, raw, _ = detect(make_scan([INF, INF, INF, 2, 2, 2], -0.3, 0.1))
    assert keys(raw) == [("S", 0, 3)]
    assert raw[0].right.fov_edge and not raw[0].left.fov_edge
    assert raw[0].right.range == 5.0
    _, raw, _ = detect(make_scan([2, 2, INF, INF], -0.3, 0.1))
    assert keys(raw) == [("S", 1, 3)]
    assert raw[0].left.fov_edge and not raw[0].right.fov_edge


def test_all_free_scans():
    _, raw, _ = detect(make_scan([INF] * 101, -0.5, 0.01))
    assert keys(raw) == [("S", 0, 100)]
    assert raw[0].right.fov_edge and raw[0].left.fov_edge
    _, raw, _ = detect(full([INF] * 360))
    assert keys(raw) == [("S", 0, 359)]
    assert not raw[0].right.fov_edge and not raw[0].left.fov_edge


def test_run_across_the_seam_is_one_gap():
    r = [INF] * 60 + [1.0] * 240 + [INF] * 60
    _, raw, _ = detect(full(r))
    assert keys(raw) == [("S", 299, 60)]
    assert raw[0].angular_span == pytest.approx(121 * 2 * math.pi / 360)


def test_lone_return_on_a_full_scan_leaves_the_whole_circle_free():
    r = [INF] * 360
    r[90] = 3.0
    _, raw, _ = detect(full(r), scan_config=keep_every_return())
    assert keys(raw) == [("S", 90, 90)]
    assert raw[0].angular_span == pytest.approx(2 * math.pi)


# --- simplification --------------------------------------------------------------------

INC, AMIN = 0.05, -0.6


def two_obstacles():
    """Wall at 4 m, obstacle A on beams 5-7 and B on beams 17-19 at 2 m."""
    r = [4.0] * 25
    for i in (5, 6, 7, 17, 18, 19):
        r[i] = 2.0
    return r


def test_two_near_edges_with_free_space_between_merge():
    p, raw, simp = detect(make_scan(two_obstacles(), AMIN, INC))
    assert keys(raw) == [("R", 4, 5), ("R", 7, 8), ("R", 16, 17), ("R", 19, 20)]
    assert keys(simp) == [("R", 4, 5), ("S", 7, 17), ("R", 19, 20)]
    assert simp[1].width == pytest.approx(4 * math.sin(10 * INC / 2))
    assert dg.segment_is_free(p, raw[1].right, raw[2].left)


def test_obstacle_between_the_points_prevents_the_merge():
    r = two_obstacles()
    r[12] = 1.0  # nearer than the segment A-B there (2 cos 0.25 = 1.94 m)
    p, raw, simp = detect(make_scan(r, AMIN, INC), scan_config=keep_every_return())
    assert not dg.segment_is_free(p, raw[1].right, raw[4].left)
    assert keys(simp) == [("R", 4, 5), ("S", 7, 12), ("S", 12, 17), ("R", 19, 20)]


def test_narrow_merged_entrance_is_not_merged():
    r = [1.0 if x < 3 else x for x in two_obstacles()]  # entrance 2 sin(0.25) = 0.49 m
    _, raw, simp = detect(make_scan(r, AMIN, INC))
    assert keys(simp) == keys(raw)


def test_merge_across_the_seam_of_a_full_scan():
    # Round room at 4 m, pillars at 2 m on both sides of +/-pi; and the room turned round.
    for shift in (0, 180, 17):
        r = [4.0] * 360
        for i in (*range(340, 346), *range(14, 20)):
            r[(i + shift) % 360] = 2.0

        def b(i, shift=shift):
            return (i + shift) % 360

        _, _, simp = detect(full(r))
        assert set(keys(simp)) == {("R", b(19), b(20)), ("R", b(339), b(340)), ("S", b(345), b(14))}


# --- mirror ----------------------------------------------------------------------------


def mirrored_keys(gaps, mirror):
    return {(k, mirror(left), mirror(right)) for k, right, left in keys(gaps)}


def test_mirror_swaps_right_and_left():
    # Off-centre round room, three pillars ahead (nested, not competing, openings: see the C++
    # test for why competing merges are not mirror-determined).
    scene = Scene(discs=[(0.3, -0.2, 4.5), (2.0, 0.8, 0.3), (1.6, -0.7, 0.25), (2.8, -1.6, 0.35)])
    n, a = 271, 0.75 * math.pi
    inc = 2 * a / (n - 1)
    for sa, sb, mirror in [
        (scene.scan(n, -a, inc), scene.mirrored().scan(n, -a, inc), lambda i: n - 1 - i),
        (scene.full_scan(360), scene.mirrored().full_scan(360), lambda i: (360 - i) % 360),
    ]:
        _, ra, simpa = detect(sa)
        _, rb, simpb = detect(sb)
        assert len(ra) == 5 and len(simpa) < len(ra)
        assert set(keys(rb)) == mirrored_keys(ra, mirror)
        assert set(keys(simpb)) == mirrored_keys(simpa, mirror)


# --- seeded property test --------------------------------------------------------------


def random_scene(rng):
    discs = []
    for _ in range(rng.integers(0, 7)):
        r = 0.01 if rng.random() < 0.15 else 0.1 + 0.5 * rng.random()
        d, th = r + 0.15 + 4.5 * rng.random(), rng.uniform(-math.pi, math.pi)
        discs.append((d * math.cos(th), d * math.sin(th), r))
    segments = []
    for _ in range(rng.integers(0, 4)):
        a, b = rng.uniform(-4.5, 4.5, 2), rng.uniform(-4.5, 4.5, 2)
        t = np.clip(-a @ (b - a) / ((b - a) @ (b - a)), 0, 1)
        if np.linalg.norm(a + t * (b - a)) > 0.15:
            segments.append((*a, *b))
    return Scene(discs, segments)


def beam_beyond_segment(p, i, a, b):
    """Solve t u = a + s (b - a); the beam is clear when it ends beyond t."""
    u = np.array([math.cos(p.bearing(i)), math.sin(p.bearing(i))])
    t, s = np.linalg.solve(np.column_stack([u, a - b]), a)
    return 0 < s < 1 and t > 0 and p.range(i) > t


def test_random_scenes_property():
    rng = np.random.default_rng(1234)
    merged = 0
    for k in range(100):
        scene = random_scene(rng)
        if k % 2 == 0:
            scan = scene.full_scan(360, range_max=3 + 3 * rng.random())
        else:
            fov, n = (0.5 + rng.random()) * math.pi, int(rng.integers(181, 541))
            scan = scene.scan(n, -fov / 2, fov / (n - 1))
        p, raw, simp = detect(scan)
        n = len(p)
        raw_keys = set(keys(raw))
        assert len(simp) <= len(raw)
        # Counter-clockwise, disjoint: offsets from the first right end never go back.
        cursor, origin = 0, simp[0].right.beam if simp and p.full_circle else 0
        for g in simp:
            for pt in (g.right, g.left):  # end points are scan beams
                assert 0 <= pt.beam < n
                assert pt.range == p.range(pt.beam)
                np.testing.assert_allclose(pt.position, p.point(pt.beam), atol=1e-12)
            span = (g.left.beam - g.right.beam) % n if p.full_circle else g.left.beam - g.right.beam
            span = span or n
            r = (g.right.beam - origin) % n if p.full_circle else g.right.beam
            assert r >= cursor and r + span <= (n if p.full_circle else n - 1), (k, keys(simp))
            cursor = r + span
            if keys([g])[0] in raw_keys:
                continue
            merged += 1
            assert g.kind == dg.GapKind.SWEPT
            assert g.angular_span < math.pi and g.width >= 0.6
            i = (g.right.beam + 1) % n
            while i != g.left.beam:
                assert beam_beyond_segment(p, i, g.right.position, g.left.position), (k, i)
                i = (i + 1) % n
    assert merged > 10


def test_merge_needs_what_lies_between_to_be_beyond_both_ends():
    # Walls at 3 m (beams 0-1, 15-16), free runs 2-6 and 10-14, an obstacle on beams 7-9.
    def scan(middle):
        return make_scan([3, 3] + [INF] * 5 + [middle] * 3 + [INF] * 5 + [3, 3], -0.7, 0.1)

    # At 2.5 m the segment from beam 1 to 15 clears it (3 cos 0.7 = 2.29 m) but it is nearer
    # than the ends: no merge.
    _, _, simp = detect(scan(2.5))
    assert keys(simp) == [("S", 1, 7), ("S", 9, 15)]
    _, _, simp = detect(scan(4.0))
    assert keys(simp) == [("S", 1, 15)]
