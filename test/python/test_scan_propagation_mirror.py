"""Scan propagation commutes with a reflection: the scene mirrored about the x axis, seen
from the mirrored pose, with the mirrored gap points and velocities, propagates to the
mirrored future scans (beam i <-> beam n - i of a full circle starting at -pi).

Failed before the fix in propagate_scan (156 of 200 seeded poses differed, by up to 2.9 m in a
beam): a surface's own point skipped its landing beam when any moving point had been
deposited there earlier in the same pass, so the beams' order decided.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import dynamic_gap as dg
from dynamic_gap.scene import Disc, Pose, ScanGeometry, Scene

from test_planner import OFFSET_DOOR

BEAMS = 512


def mirrored_beam(i: int) -> int:
    return (BEAMS - i) % BEAMS


def gap_points(scan):
    dc = dg.DetectionConfig()
    return [p for g in dg.simplify_gaps(scan, dg.detect_gaps(scan, dc), dc) for p in (g.right, g.left)]


@pytest.mark.parametrize("seed", range(40))
def test_propagated_scans_of_a_mirrored_scene_are_mirrored(seed):
    rng = np.random.default_rng(seed)
    scene = Scene(walls=OFFSET_DOOR, discs=(Disc((3.5, -2.2), 0.25, (0.1, 0.3)),), start=Pose(0.0, -1.0, 0.3))
    pose = Pose(rng.uniform(0.0, 3.0), rng.uniform(-1.5, 1.5), rng.uniform(-math.pi, math.pi))
    t = rng.uniform(0.0, 5.0)
    geometry = ScanGeometry.full_circle(BEAMS)
    a = dg.PolarScan(scene.scan(pose, t, geometry))
    b = dg.PolarScan(scene.mirrored().scan(Pose(pose.x, -pose.y, -pose.yaw), t, geometry))
    points_a, points_b = gap_points(a), {p.beam: p for p in gap_points(b)}
    assert sorted(mirrored_beam(p.beam) for p in points_a) == sorted(points_b)
    mirrored = []
    for p in points_a:  # any velocities: walls and the person alike
        p.velocity = rng.normal(0.0, 0.5, 2)
        q = points_b[mirrored_beam(p.beam)]
        q.velocity = np.array([p.velocity[0], -p.velocity[1]])
        mirrored.append(q)
    config = dg.ScanPropagationConfig()
    sa, sb = dg.propagate_scan(a, points_a, config), dg.propagate_scan(b, mirrored, config)
    order = [mirrored_beam(i) for i in range(BEAMS)]
    for k in range(sa.steps):
        np.testing.assert_allclose(np.asarray(sb.ranges(k))[order], sa.ranges(k), atol=1e-9, err_msg=f"k = {k}")
