"""Exact ray casting of 2D scenes of discs and segments, in the robot frame (test helper).

Mirrors test/cpp/synthetic_scene.hpp: ranges beyond range_max become +inf.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import dynamic_gap as dg
import numpy as np


@dataclass
class Scene:
    discs: list[tuple[float, float, float]] = field(default_factory=list)  # (cx, cy, r)
    segments: list[tuple[float, float, float, float]] = field(default_factory=list)  # ax ay bx by

    def cast(self, bearings: np.ndarray) -> np.ndarray:
        """Distance along each ray from the origin to the first surface, +inf if none."""
        u = np.stack([np.cos(bearings), np.sin(bearings)], axis=1)
        best = np.full(len(bearings), np.inf)
        for cx, cy, r in self.discs:
            # |t u - c|^2 = r^2  ->  t^2 - 2 t (u.c) + |c|^2 - r^2 = 0
            b = u @ np.array([cx, cy])
            disc = b * b - (cx * cx + cy * cy - r * r)
            s = np.sqrt(np.maximum(disc, 0.0))
            t = np.where(b - s > 0.0, b - s, b + s)
            best = np.where((disc >= 0.0) & (t > 0.0), np.minimum(best, t), best)
        for ax, ay, bx, by in self.segments:
            ex, ey = bx - ax, by - ay
            den = u[:, 0] * ey - u[:, 1] * ex
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (ax * ey - ay * ex) / den  # along the ray
                s = (ax * u[:, 1] - ay * u[:, 0]) / den  # along the segment
            hit = (np.abs(den) > 1e-12) & (t > 0.0) & (s >= 0.0) & (s <= 1.0)
            best = np.where(hit, np.minimum(best, t), best)
        return best

    def scan(self, n, angle_min, increment, range_max=5.0, range_min=0.05) -> dg.LaserScan:
        r = self.cast(angle_min + increment * np.arange(n))
        r[r > range_max] = np.inf
        return dg.LaserScan(angle_min, increment, range_min, range_max, r.tolist())

    def full_scan(self, n, range_max=5.0) -> dg.LaserScan:
        return self.scan(n, -np.pi, 2 * np.pi / n, range_max)

    def mirrored(self) -> Scene:
        """Reflection about the x axis."""
        return Scene(
            [(cx, -cy, r) for cx, cy, r in self.discs],
            [(ax, -ay, bx, -by) for ax, ay, bx, by in self.segments],
        )


def make_scan(ranges, angle_min, increment, range_max=5.0) -> dg.LaserScan:
    """A hand-written scan (range_min 0.05 m)."""
    return dg.LaserScan(angle_min, increment, 0.05, range_max, [float(r) for r in ranges])


def full(ranges) -> dg.LaserScan:
    """A hand-written 360 degree scan starting at -pi."""
    return make_scan(ranges, -np.pi, 2 * np.pi / len(ranges))


def keys(gaps) -> list[tuple[str, int, int]]:
    """(kind, right beam, left beam) of each gap, in order."""
    return [("R" if g.kind == dg.GapKind.RADIAL else "S", g.right.beam, g.left.beam) for g in gaps]


def at_beam(scan, beam, velocity):
    """The gap point of a scan beam, with a velocity."""
    p = dg.GapPoint()
    p.beam, p.range, p.bearing = beam, scan.range(beam), scan.bearing(beam)
    p.position = scan.point(beam)
    p.velocity = list(velocity)
    return p


def run_edges(scan, velocity):
    """First and last beam of every run of returns (full scans), all with one velocity."""
    n = len(scan)
    free = [scan.is_free(i) for i in range(n)]
    return [at_beam(scan, i, velocity) for i in range(n)
            if not free[i] and (free[i - 1] or free[(i + 1) % n])]
