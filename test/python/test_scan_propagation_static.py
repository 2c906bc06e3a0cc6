"""Scan propagation keeps static structure where people move (mirrors
test/cpp/test_scan_propagation_static.cpp; issue 11, item 1)."""

import math

import dynamic_gap as dg
import numpy as np
from scene_utils import Scene, at_beam

N = 512


def people_scene(walls, people, t):
    return Scene(discs=[(x + vx * t, y + vy * t, r) for (x, y, r, vx, vy) in people], segments=walls)


def on_person(people, p):
    return any(abs(math.hypot(p[0] - x, p[1] - y) - r) < 1e-3 for (x, y, r, _, _) in people)


def walls_kept(s, walls):
    """Every beam with a wall within range holds, at every t_k, an obstacle no farther than it."""
    wall = Scene(segments=walls).cast(np.array([s.bearing(b) for b in range(s.beams)]))
    beams = np.flatnonzero(wall < 5.0)
    for k in range(s.steps):
        assert s.occupied_mask(k)[beams].all(), f"wall free at t = {s.time(k)}"
        assert (s.ranges(k)[beams] <= wall[beams] + 0.01).all(), f"wall receded at t = {s.time(k)}"
    return len(beams)


def test_wall_between_two_people_tracked_at_their_edges():
    # Two people 1 m apart at 2 m walking sideways together in front of a wall 4 m ahead,
    # tracked at their edge beams only: areSimilar moved the wall between them (67 beams).
    walls = [(4, -4, 4, 4)]
    people = [(2.0, -0.5, 0.25, 0.0, 0.5), (2.0, 0.5, 0.25, 0.0, 0.5)]
    scan = dg.PolarScan(people_scene(walls, people, 0.0).full_scan(N))
    on = [not scan.is_free(b) and on_person(people, scan.point(b)) for b in range(N)]
    edges = [at_beam(scan, b, (0.0, 0.5)) for b in range(1, N - 1) if on[b] and not (on[b - 1] and on[b + 1])]
    assert len(edges) == 4
    s = dg.propagate_scan(scan, edges)
    d = s.dynamics
    assert not any(d[b].dynamic for b in range(N) if not scan.is_free(b) and not on[b])
    assert walls_kept(s, walls) > 100
    # A pose 0.2 m from the wall between them: the wall stays 0.2 m away at every t_k.
    for k in range(s.steps):
        assert dg.scan_distance(s, k, [3.8, 0.0], 0.5) <= 0.2 + 1e-9


def test_person_crossing_in_front_of_a_doorway():
    # The wall the person covers is not freed; the doorway's free beams hold only the person.
    walls = [(4, -4, 4, 0), (4, 1.2, 4, 4)]
    x, y, r, vx, vy = person = (2.5, -0.6, 0.25, 0.0, 0.5)
    scan = dg.PolarScan(people_scene(walls, [person], 0.0).full_scan(N))
    edges = [at_beam(scan, b, (vx, vy)) for b in range(1, N - 1)
             if not scan.is_free(b) and on_person([person], scan.point(b))
             and not (on_person([person], scan.point(b - 1)) and on_person([person], scan.point(b + 1)))]
    s = dg.propagate_scan(scan, edges)
    assert walls_kept(s, walls) >= 80
    free0 = np.array([scan.is_free(b) for b in range(N)])
    for k in range(1, s.steps):
        t = s.time(k)
        idx = np.flatnonzero(free0 & s.occupied_mask(k))
        for b in idx:
            px, py = s.point(k, b)
            assert abs(math.hypot(px - x - vx * t, py - y - vy * t) - r) < 0.01
