"""Dynamic scan propagation through the bindings (mirrors test/cpp/test_scan_propagation.cpp)."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from scene_utils import Scene, at_beam, make_scan, run_edges

DEG = math.pi / 180


@pytest.mark.parametrize(
    "field, value, message",
    [
        ("step", 0.0, "scan_propagation.step must be finite and > 0 (got 0)"),
        ("horizon", -1.0, "scan_propagation.horizon must be finite and >= 0 (got -1)"),
        ("min_speed", -0.1, "scan_propagation.min_speed must be finite and >= 0 (got -0.1)"),
        ("moving_extent", -1.0, "scan_propagation.moving_extent must be finite and >= 0 (got -1)"),
        ("unknown_depth", -1.0, "scan_propagation.unknown_depth must be finite and >= 0 (got -1)"),
    ],
)
def test_invalid_config(field, value, message):
    c = dg.ScanPropagationConfig()
    setattr(c, field, value)
    scan = dg.PolarScan(Scene(discs=[(2.0, 0.0, 0.3)]).full_scan(360))
    with pytest.raises(dg.InvalidConfig) as e:
        dg.propagate_scan(scan, [], c)
    assert str(e.value) == message


def test_times_and_index_at():
    s = dg.propagate_scan(dg.PolarScan(Scene(discs=[(2.0, 0.0, 0.3)]).full_scan(360)), [])
    assert s.steps == 11
    np.testing.assert_allclose(s.times, np.arange(11) * 0.5)
    assert s.index_at(0.74) == 1 and s.index_at(0.76) == 2 and s.index_at(99.0) == 10


def test_neighbours_and_polar_rates():
    scan = dg.PolarScan(Scene(discs=[(0.0, 0.0, 2.0)]).full_scan(360))  # returns at 2 m
    d = dg.assign_scan_dynamics(scan, [at_beam(scan, 200, (0, 0.5)), at_beam(scan, 100, (0, 0.5))])
    assert (d[150].right_neighbour, d[150].left_neighbour) == (1, 0)
    assert (d[250].right_neighbour, d[250].left_neighbour) == (0, 1)  # wraps round
    # Beam 180: (2, 0) with v = (0, 0.5): r-dot 0, beta-dot 0.25 rad/s.
    assert d[180].dynamic and d[180].range_rate == pytest.approx(0.0, abs=1e-12)
    assert d[180].bearing_rate == pytest.approx(0.25)


@pytest.mark.parametrize("v_left, dynamic", [((0.1, 0), True), ((0.09, 0), False),
                                             ((-0.3, 0), False), ((0, 0.3), False)])
def test_are_similar(v_left, dynamic):
    scan = dg.PolarScan(Scene(discs=[(0.0, 0.0, 2.0)]).full_scan(360))
    d = dg.assign_scan_dynamics(scan, [at_beam(scan, 100, (0.3, 0)), at_beam(scan, 200, v_left)])
    assert d[150].dynamic == dynamic


def test_static_scan_identical_at_every_step():
    scene = Scene(discs=[(2.0, 0.5, 0.3)], segments=[(-3, 2, 3, 2), (3, -3, 3, 2)])
    scan = dg.PolarScan(scene.full_scan(512))
    s = dg.propagate_scan(scan, run_edges(scan, (0.0, 0.0)))
    assert s.dynamic_beams == 0
    for k in range(s.steps):
        np.testing.assert_array_equal(s.ranges(k), scan.ranges)


def test_tangential_point_lands_in_later_beam():
    r = [math.inf] * 360
    r[180] = r[181] = r[182] = 2.0
    scan = dg.PolarScan(make_scan(r, -math.pi, DEG))
    c = dg.ScanPropagationConfig()
    c.step, c.horizon = 1.0, 1.0
    s = dg.propagate_scan(scan, [at_beam(scan, 180, (0, 0.35)), at_beam(scan, 182, (0, 0.35))], c)
    # Hand values in test_scan_propagation.cpp: on-axis crossings of the moved surface.
    assert s.range(1, 190) == pytest.approx(2.030830, abs=1e-6)
    assert s.range(1, 191) == pytest.approx(2.037022, abs=1e-6)
    assert s.range(1, 192) == pytest.approx(2.042391, abs=1e-6)
    # The vacated beams hold the background: nothing beside them, so unknown, taken as an
    # obstacle where the points were (static).
    for b in (180, 181, 182):
        assert s.background(1, b) and s.range(1, b) == 2.0 and tuple(s.velocity(1, b)) == (0.0, 0.0)
    for b in (189, 193):
        assert not s.occupied(1, b) and s.range(1, b) == 5.0


@pytest.mark.parametrize("disc, v", [((3.0, 0.4, 0.3), (-0.3, -0.04)), ((1.5, -0.5, 0.3), (0.4, -0.1)),
                                     ((3.0, 0.0, 0.3), (0.0, 0.1))])
def test_moving_disc_matches_ray_cast(disc, v):
    n = 512
    scan = dg.PolarScan(Scene(discs=[disc]).full_scan(n))
    s = dg.propagate_scan(scan, run_edges(scan, v))
    for k in range(s.steps):
        t = s.time(k)
        cx, cy = disc[0] + v[0] * t, disc[1] + v[1] * t
        truth = dg.PolarScan(Scene(discs=[(cx, cy, disc[2])]).full_scan(n))
        hit_true = np.array([not truth.is_free(b) for b in range(n)])
        back = s.background_mask(k)  # vacated: the disc's old range (nothing beside it)
        np.testing.assert_array_equal(s.ranges(k)[back], scan.ranges[back])
        hit_prop = s.occupied_mask(k) & ~back
        idx_t, idx_p = np.flatnonzero(hit_true), np.flatnonzero(hit_prop)
        assert abs(idx_t[0] - idx_p[0]) <= 1 and abs(idx_t[-1] - idx_p[-1]) <= 1
        inner = np.arange(idx_t[0] + 1, idx_t[-1])
        assert hit_prop[inner].all()
        np.testing.assert_allclose(s.ranges(k)[inner], truth.ranges[inner], atol=0.01)
        pts = s.points(k)[~back[s.occupied_mask(k)]]
        np.testing.assert_allclose(np.hypot(pts[:, 0] - cx, pts[:, 1] - cy), disc[2], atol=0.01)


def test_gap_point_beam_takes_its_own_model():
    # Deviation from Algorithm 3 (see scan_propagation.hpp): beam 110 is the left edge of an
    # obstacle moving (0.3, 0); the next gap point (beam 150) moves (-0.3, 0).
    r = [math.inf] * 360
    for i in list(range(100, 111)) + list(range(150, 161)):
        r[i] = 2.0
    scan = dg.PolarScan(make_scan(r, -math.pi, DEG))
    a, b = (0.3, 0.0), (-0.3, 0.0)
    d = dg.assign_scan_dynamics(scan, [at_beam(scan, 100, a), at_beam(scan, 110, a),
                                       at_beam(scan, 150, b), at_beam(scan, 160, b)])
    assert all(d[i].dynamic and d[i].velocity[0] == pytest.approx(0.3) for i in range(100, 111))
    assert not d[130].dynamic


def test_points_leaving_partial_fov_are_dropped():
    r = [math.inf] * 181
    for i in range(170, 176):
        r[i] = 2.0
    scan = dg.PolarScan(make_scan(r, -math.pi / 2, DEG))
    c = dg.ScanPropagationConfig()
    c.step, c.horizon = 1.0, 2.0
    s = dg.propagate_scan(scan, [at_beam(scan, 170, (-0.4, 0)), at_beam(scan, 175, (-0.4, 0))], c)
    assert s.dynamic_beams == 6
    # Only the vacated beams are occupied, by their old range as background.
    for k in (1, 2):
        np.testing.assert_array_equal(np.flatnonzero(s.occupied_mask(k)), np.arange(170, 176))
        assert s.background_mask(k)[170:176].all()
