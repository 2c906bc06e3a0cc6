"""A 2D LiDAR with the geometry a real one has: beam layout, range limits, Gaussian range
noise and a mounting offset on the robot base.

Ray casting is exact (closed-form ray/segment and ray/disc intersections). To stay fast it
never forms the dense beams x segments matrix: each segment or disc is tested only against
the beams inside the angular interval it subtends from the sensor (plus one beam each side
for rounding), and only segments within reach of the sensor are considered.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from dynamic_gap._core import LaserScan
from dynamic_gap.sim.world import LocalSegments, World

TWO_PI = 2.0 * math.pi


def _cross(ax, ay, bx, by):
    return ax * by - ay * bx


class Lidar:
    """Beam i has bearing ``angle_min + i * angle_increment`` (rad) in the sensor frame; the
    sensor frame is ``mount`` = (x, y, yaw) (m, m, rad) in the robot base frame. Ranges are
    measured from the sensor origin; surfaces beyond range_max give +inf (REP 117's "no
    return"); returns closer than range_min are kept as measured (the planner's scan
    classifies them). Noise is Gaussian with ``noise_std`` (m) on every return."""

    def __init__(
        self,
        beams: int = 512,
        angle_min: float = -math.pi,
        angle_increment: float = TWO_PI / 512,
        range_min: float = 0.05,
        range_max: float = 5.0,
        noise_std: float = 0.01,
        mount: Sequence[float] = (0.0, 0.0, 0.0),
    ):
        if beams < 1:
            raise ValueError(f"beams must be >= 1 (got {beams})")
        if angle_increment <= 0.0:
            raise ValueError(f"angle_increment must be > 0 (got {angle_increment})")
        if (beams - 1) * angle_increment > TWO_PI + 1e-9:
            raise ValueError(f"field of view (beams-1)*angle_increment must be <= 2 pi (got {(beams - 1) * angle_increment})")
        if not 0.0 <= range_min < range_max:
            raise ValueError(f"need 0 <= range_min < range_max (got {range_min}, {range_max})")
        if noise_std < 0.0:
            raise ValueError(f"noise_std must be >= 0 (got {noise_std})")
        self.beams = int(beams)
        self.angle_min = float(angle_min)
        self.angle_increment = float(angle_increment)
        self.range_min = float(range_min)
        self.range_max = float(range_max)
        self.noise_std = float(noise_std)
        self.mount = tuple(float(v) for v in mount)
        if len(self.mount) != 3:
            raise ValueError(f"mount must be (x, y, yaw) (got {mount})")
        self.bearings = self.angle_min + self.angle_increment * np.arange(self.beams)
        # True distances are needed a little beyond range_max: noise may bring them inside.
        self.reach = self.range_max + 6.0 * self.noise_std + 1e-6
        self._local: LocalSegments | None = None
        self._local_world: World | None = None

    def sensor_pose(self, robot_pose: Sequence[float]) -> tuple[float, float, float]:
        """World pose of the sensor for a robot base at ``robot_pose`` (x, y, yaw)."""
        x, y, yaw = robot_pose
        mx, my, myaw = self.mount
        c, s = math.cos(yaw), math.sin(yaw)
        return (x + c * mx - s * my, y + s * mx + c * my, yaw + myaw)

    # ---------------------------------------------------------------- ray casting
    def _spans(self, start: np.ndarray, width: np.ndarray):
        """Beams inside the angular intervals [start, start+width] (sensor frame, rad), padded
        by one beam on each side: (owner index per pair, beam index per pair)."""
        inc, n = self.angle_increment, self.beams
        rel = np.mod(start - self.angle_min, TWO_PI)
        k0 = np.floor(rel / inc).astype(np.int64) - 1
        k1 = np.ceil((rel + width) / inc).astype(np.int64) + 1
        full = int(round(TWO_PI / inc))
        # beams k0..k1 that exist, plus the wrap-around ones (k - full beyond 2 pi, k + full
        # below 0) when an interval crosses the seam of a full circle
        los, his, owners = [np.maximum(k0, 0)], [np.minimum(k1, n - 1)], [np.arange(start.size)]
        for shift, crosses in ((-full, k1 >= full), (full, k0 < 0)):
            if crosses.any():
                idx = np.nonzero(crosses)[0]
                los.append(np.maximum(k0[idx] + shift, 0))
                his.append(np.minimum(k1[idx] + shift, n - 1))
                owners.append(idx)
        lo, hi, owner = (np.concatenate(x) if len(x) > 1 else x[0] for x in (los, his, owners))
        counts = np.maximum(hi - lo + 1, 0)
        total = int(counts.sum())
        if total == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        owners = np.repeat(owner, counts)
        offsets = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
        beams = np.repeat(lo, counts) + offsets
        return owners, beams

    def distances(
        self,
        robot_pose: Sequence[float],
        world: World | None = None,
        centers: np.ndarray | None = None,
        radii: np.ndarray | None = None,
    ) -> np.ndarray:
        """Exact distance (m) along every beam to the first surface (segment or disc) for the
        robot base at ``robot_pose``; +inf when nothing lies within reach (range_max plus
        the noise margin). Noise-free."""
        sx, sy, syaw = self.sensor_pose(robot_pose)
        best = np.full(self.beams, np.inf)
        angles = syaw + self.bearings
        ux, uy = np.cos(angles), np.sin(angles)
        # angular interval [start, start + width] of every segment and disc, sensor frame
        starts, widths, _kinds = [], [], []
        p0 = p1 = None
        if world is not None and len(world):
            if self._local is None or self._local_world is not world:
                self._local_world = world
                self._local = LocalSegments(world, self.reach, margin=max(1.0, 0.2 * self.reach))
            local = self._local.update((sx, sy))
            if len(local.indices):
                # segments beyond reach only add hits that are discarded below
                p0 = local.starts - (sx, sy)
                p1 = local.ends - (sx, sy)
                a0 = np.arctan2(p0[:, 1], p0[:, 0])
                d = np.mod(np.arctan2(p1[:, 1], p1[:, 0]) - a0 + math.pi, TWO_PI) - math.pi
                starts.append(np.where(d >= 0.0, a0, a0 + d) - syaw)
                widths.append(np.abs(d))
        n_seg = len(p0) if p0 is not None else 0
        rel = r = None
        if centers is not None and len(centers):
            rel = np.asarray(centers, dtype=float).reshape(-1, 2) - (sx, sy)
            r = np.broadcast_to(np.asarray(radii, dtype=float), (len(rel),))
            dist = np.hypot(rel[:, 0], rel[:, 1])
            keep = dist - r <= self.reach
            rel, r, dist = rel[keep], r[keep], dist[keep]
            half = np.where(dist <= r, math.pi, np.arcsin(np.minimum(r / np.maximum(dist, 1e-12), 1.0)))
            starts.append(np.arctan2(rel[:, 1], rel[:, 0]) - syaw - half)
            widths.append(2.0 * half)
        tt, bb = [], []
        if starts:
            own, beam = self._spans(np.concatenate(starts), np.concatenate(widths))
            is_seg = own < n_seg
            if n_seg:
                o, bm = own[is_seg], beam[is_seg]
                ex, ey = (p1 - p0)[o].T
                ax, ay = p0[o].T
                bx, by = ux[bm], uy[bm]
                den = _cross(bx, by, ex, ey)
                with np.errstate(divide="ignore", invalid="ignore"):
                    t = _cross(ax, ay, ex, ey) / den
                    s = _cross(ax, ay, bx, by) / den
                hit = (np.abs(den) > 1e-12) & (t > 0.0) & (s >= 0.0) & (s <= 1.0)
                tt.append(t[hit])
                bb.append(bm[hit])
            if rel is not None and len(rel):
                o, bm = own[~is_seg] - n_seg, beam[~is_seg]
                cx, cy = rel[o].T
                b = ux[bm] * cx + uy[bm] * cy
                disc = b * b - (cx * cx + cy * cy - r[o] ** 2)
                root = np.sqrt(np.maximum(disc, 0.0))
                near_root = b - root
                t = np.where(near_root > 0.0, near_root, b + root)  # inside a disc: the far wall
                hit = (disc >= 0.0) & (t > 0.0)
                tt.append(t[hit])
                bb.append(bm[hit])
        if tt:
            t = np.concatenate(tt)
            beam = np.concatenate(bb)
            # per-beam minimum without ufunc.at (slow in numpy < 1.25): write, keep the
            # candidates still below what was written, repeat; each round settles >= 1 per beam
            while t.size:
                below = t < best[beam]
                t, beam = t[below], beam[below]
                best[beam] = t
        best[best > self.reach] = np.inf
        return best

    def ranges(
        self,
        robot_pose: Sequence[float],
        world: World | None = None,
        centers: np.ndarray | None = None,
        radii: np.ndarray | None = None,
        rng: np.random.Generator | None = None,
    ) -> np.ndarray:
        """Measured ranges (m): exact distances plus Gaussian noise (one draw per beam every
        scan, so the random stream does not depend on what is hit), +inf beyond range_max."""
        r = self.distances(robot_pose, world, centers, radii)
        if self.noise_std > 0.0:
            rng = rng if rng is not None else np.random.default_rng(0)
            r = np.maximum(r + rng.normal(0.0, self.noise_std, self.beams), 0.0)
        r[r > self.range_max] = np.inf
        return r

    def scan(self, robot_pose, world=None, centers=None, radii=None, rng=None) -> LaserScan:
        """The LaserScan a driver would publish for this robot pose."""
        r = self.ranges(robot_pose, world, centers, radii, rng)
        return self.to_laser_scan(r)

    def to_laser_scan(self, ranges: np.ndarray) -> LaserScan:
        return LaserScan(self.angle_min, self.angle_increment, self.range_min, self.range_max, ranges)


__all__ = ["Lidar"]
