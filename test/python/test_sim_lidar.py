"""LiDAR ray casting against distances derived by hand."""

import math

import numpy as np
import pytest
from dynamic_gap.sim import Lidar, World


def exact(beams=360, **kw):
    kw.setdefault("noise_std", 0.0)
    return Lidar(beams, -math.pi, 2.0 * math.pi / beams, 0.05, kw.pop("range_max", 10.0), **kw)


def test_wall_at_known_distance():
    # a wall x = 2 from y = -5 to 5: beam at bearing b hits at 2 / cos(b) when |b| < atan(5/2)
    lidar = exact(360)
    world = World([((2.0, -5.0), (2.0, 5.0))])
    r = lidar.ranges((0.0, 0.0, 0.0), world)
    b = lidar.bearings
    expected = np.where(np.abs(b) < math.atan2(5.0, 2.0) - 1e-9, 2.0 / np.cos(b), np.inf)
    np.testing.assert_allclose(r, expected, rtol=1e-12, atol=1e-12)
    assert r[180] == pytest.approx(2.0)  # bearing 0


def test_robot_yaw_rotates_the_scan():
    # facing +y, the same wall is at bearing -pi/2
    lidar = exact(360)
    r = lidar.ranges((0.0, 0.0, math.pi / 2), World([((2.0, -5.0), (2.0, 5.0))]))
    assert r[90] == pytest.approx(2.0)          # bearing -pi/2
    assert math.isinf(r[180])


def test_disc_at_known_range_and_bearing():
    # disc of radius 0.5 centred 3 m away at bearing 30 deg: front surface at 2.5 on that beam;
    # a beam off by angle a hits at d cos a - sqrt(r^2 - d^2 sin^2 a)
    lidar = exact(720)
    d, r0, bearing = 3.0, 0.5, math.radians(30.0)
    c = np.array([[d * math.cos(bearing), d * math.sin(bearing)]])
    r = lidar.ranges((0.0, 0.0, 0.0), None, c, np.array([r0]))
    a = lidar.bearings - bearing
    inside = np.abs(d * np.sin(a)) < r0
    inside &= np.cos(a) > 0
    expected = np.where(inside, d * np.cos(a) - np.sqrt(np.maximum(r0**2 - (d * np.sin(a)) ** 2, 0.0)), np.inf)
    np.testing.assert_allclose(r, expected, rtol=1e-9, atol=1e-9)
    k = int(np.argmin(r))
    assert lidar.bearings[k] == pytest.approx(bearing, abs=lidar.angle_increment)
    assert r.min() == pytest.approx(2.5, abs=1e-3)
    half = math.asin(r0 / d)
    assert np.count_nonzero(np.isfinite(r)) == pytest.approx(2 * half / lidar.angle_increment, abs=2)


def test_mounting_offset_shifts_ranges():
    # sensor 0.3 m ahead and 0.1 m left of the base, yawed +90 deg; base at (1, 0) facing +x.
    # sensor at (1.3, 0.1) looking +y: a wall y = 2 is 1.9 m away at sensor bearing 0,
    # and a wall x = 4 is 2.7 m away at sensor bearing -90 deg
    lidar = Lidar(4, -math.pi, math.pi / 2, 0.05, 10.0, 0.0, mount=(0.3, 0.1, math.pi / 2))
    world = World([((-10.0, 2.0), (10.0, 2.0)), ((4.0, -10.0), (4.0, 10.0))])
    r = lidar.ranges((1.0, 0.0, 0.0), world)
    assert lidar.sensor_pose((1.0, 0.0, 0.0)) == pytest.approx((1.3, 0.1, math.pi / 2))
    assert r[2] == pytest.approx(1.9)    # bearing 0
    assert r[1] == pytest.approx(2.7)    # bearing -pi/2
    assert math.isinf(r[0]) and math.isinf(r[3])  # -pi (down, open), +pi/2 (-x, open)


def test_beyond_range_max_is_inf_and_partial_fov():
    # 90 deg FOV of 91 beams centred ahead, wall 6 m ahead but range_max 5: all +inf
    lidar = Lidar(91, -math.pi / 4, math.pi / 180, 0.05, 5.0, 0.0)
    world = World([((6.0, -10.0), (6.0, 10.0)), ((-1.0, -10.0), (-1.0, 10.0))])
    r = lidar.ranges((0.0, 0.0, 0.0), world)
    assert np.all(np.isinf(r))  # the wall behind (1 m) is outside the field of view
    r = lidar.ranges((0.0, 0.0, math.pi), world)
    np.testing.assert_allclose(r, 1.0 / np.cos(lidar.bearings), rtol=1e-12)


def test_nearest_surface_wins_and_matches_dense_reference():
    # random segments and discs: the culled, span-limited caster equals a brute-force one
    rng = np.random.default_rng(3)
    seg = rng.uniform(-6, 6, (60, 2, 2))
    centers = rng.uniform(-5, 5, (10, 2))
    radii = rng.uniform(0.1, 0.5, 10)
    world = World([tuple(map(tuple, s)) for s in seg], cell=1.5)
    lidar = exact(512, range_max=5.0)
    for pose in [(0.0, 0.0, 0.3), (1.5, -2.0, -2.0), (4.0, 4.0, 3.1)]:
        r = lidar.ranges(pose, world, centers, radii)
        o = np.array(pose[:2])
        u = np.stack([np.cos(pose[2] + lidar.bearings), np.sin(pose[2] + lidar.bearings)], 1)
        ref = np.full(512, np.inf)
        for a, b in seg:
            e, w = b - a, a - o
            den = u[:, 0] * e[1] - u[:, 1] * e[0]
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (w[0] * e[1] - w[1] * e[0]) / den
                s = (w[0] * u[:, 1] - w[1] * u[:, 0]) / den
            ref = np.minimum(ref, np.where((t > 0) & (s >= 0) & (s <= 1), t, np.inf))
        for c, rad in zip(centers, radii):
            w = c - o
            bb = u @ w
            disc = bb**2 - (w @ w - rad**2)
            t = bb - np.sqrt(np.maximum(disc, 0))
            t = np.where(t > 0, t, bb + np.sqrt(np.maximum(disc, 0)))
            ref = np.minimum(ref, np.where((disc >= 0) & (t > 0), t, np.inf))
        ref[ref > 5.0] = np.inf
        np.testing.assert_allclose(r, ref, rtol=1e-9, atol=1e-9)


def test_noise_is_gaussian_with_the_given_std():
    lidar = Lidar(512, -math.pi, 2 * math.pi / 512, 0.05, 10.0, noise_std=0.05)
    world = World.from_polygons([[(-3, -3), (3, -3), (3, 3), (-3, 3)]])
    clean = Lidar(512, -math.pi, 2 * math.pi / 512, 0.05, 10.0, 0.0).ranges((0, 0, 0), world)
    rng = np.random.default_rng(0)
    err = np.concatenate([lidar.ranges((0, 0, 0), world, rng=rng) - clean for _ in range(20)])
    assert abs(err.mean()) < 0.005
    assert err.std() == pytest.approx(0.05, rel=0.05)


def test_laser_scan_fields():
    lidar = Lidar(8, -1.0, 0.25, 0.1, 4.0, 0.0)
    scan = lidar.scan((0, 0, 0), World([((1.0, -5.0), (1.0, 5.0))]))
    assert (scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max) == (-1.0, 0.25, 0.1, 4.0)
    assert len(scan.ranges) == 8
    assert scan.ranges[4] == pytest.approx(1.0)


def test_invalid_geometry_names_the_field():
    with pytest.raises(ValueError, match="angle_increment"):
        Lidar(10, 0.0, -0.1)
    with pytest.raises(ValueError, match="range_min"):
        Lidar(range_min=6.0, range_max=5.0)
