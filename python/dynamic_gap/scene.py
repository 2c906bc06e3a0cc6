"""Synthetic 2D scenes with exact ground truth, for tests and demos of the pipeline.

A scene is static walls (segments) and moving discs (constant world velocity) seen by a
robot whose pose follows a body-frame twist. Ray casting is exact (closed-form ray/disc
and ray/segment intersections, vectorised over beams and objects), so every range error
in a test comes from the optional seeded noise and never from the simulator. The truth
a tracker should recover (disc velocities, the robot's twist) is returned with each scan.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np

from dynamic_gap._core import EgoMotion, LaserScan


@dataclass(frozen=True)
class Wall:
    """A static segment from ``start`` to ``end`` (world frame, m)."""

    start: tuple[float, float]
    end: tuple[float, float]


@dataclass(frozen=True)
class Disc:
    """A disc moving at a constant world velocity (m, m/s); ``center`` is at time 0."""

    center: tuple[float, float]
    radius: float
    velocity: tuple[float, float] = (0.0, 0.0)

    def center_at(self, t: float) -> np.ndarray:
        """World centre at time t: constant velocity makes this exact."""
        return np.asarray(self.center) + t * np.asarray(self.velocity)


@dataclass(frozen=True)
class Pose:
    """Robot pose in the world (m, m, rad)."""

    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0

    @property
    def position(self) -> np.ndarray:
        return np.array([self.x, self.y])

    def to_body(self, points_world: np.ndarray) -> np.ndarray:
        """Expresses world points (N x 2) in the robot frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        d = np.atleast_2d(points_world) - self.position
        return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)

    def vector_to_body(self, vectors_world: np.ndarray) -> np.ndarray:
        """Rotates world vectors (N x 2) into the robot frame (no translation)."""
        return Pose(0.0, 0.0, self.yaw).to_body(vectors_world)


@dataclass(frozen=True)
class Twist:
    """Body-frame twist: forward and left speed (m/s), turn rate (rad/s)."""

    vx: float = 0.0
    vy: float = 0.0
    omega: float = 0.0

    def ego_motion(self) -> EgoMotion:
        """The odometry message a perfect wheel encoder would give."""
        return EgoMotion(np.array([self.vx, self.vy]), self.omega)


def integrate_pose(pose: Pose, twist: Twist, dt: float) -> Pose:
    """Pose after holding a body twist for dt: the exact SE(2) exponential, so the
    robot's own motion is known to machine precision (no Euler drift to blame)."""
    th = twist.omega * dt
    if abs(th) < 1e-9:
        a, b = 1.0 - th * th / 6.0, th / 2.0
    else:
        a, b = math.sin(th) / th, (1.0 - math.cos(th)) / th
    dx = (a * twist.vx - b * twist.vy) * dt
    dy = (b * twist.vx + a * twist.vy) * dt
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    return Pose(pose.x + c * dx - s * dy, pose.y + s * dx + c * dy, pose.yaw + th)


@dataclass(frozen=True)
class ScanGeometry:
    """Beam layout of a laser (the LaserScan fields other than the ranges)."""

    beams: int = 512
    angle_min: float = -math.pi
    angle_increment: float = 2.0 * math.pi / 512
    range_min: float = 0.05
    range_max: float = 5.0

    @classmethod
    def full_circle(cls, beams: int = 512, range_max: float = 5.0) -> ScanGeometry:
        """360 degrees starting at -pi, like the paper's TurtleBot laser."""
        return cls(beams, -math.pi, 2.0 * math.pi / beams, 0.05, range_max)

    @classmethod
    def symmetric(cls, beams: int, fov: float, range_max: float = 5.0) -> ScanGeometry:
        """A partial field of view whose beams are symmetric about bearing 0 (beam i
        mirrors beam beams-1-i), as a mirror test needs."""
        inc = fov / (beams - 1)
        return cls(beams, -0.5 * fov, inc, 0.05, range_max)

    def bearings(self) -> np.ndarray:
        return self.angle_min + self.angle_increment * np.arange(self.beams)


def _ray_disc(origin: np.ndarray, dirs: np.ndarray, centers: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Distance along each ray (B) to each disc (D): B x D, +inf on a miss."""
    rel = centers - origin                                   # D x 2
    b = dirs @ rel.T                                         # B x D, u . c
    disc = b * b - (np.sum(rel * rel, axis=1) - radii * radii)[None, :]
    root = np.sqrt(np.where(disc >= 0.0, disc, np.nan))
    near, far = b - root, b + root
    t = np.where(near > 0.0, near, far)  # from inside a disc the far root is the hit
    return np.where(np.isfinite(t) & (t > 0.0), t, np.inf)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _ray_segment(origin: np.ndarray, dirs: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Distance along each ray (B) to each segment (S): B x S, +inf on a miss."""
    a = (starts - origin)[None, :, :]                        # 1 x S x 2
    e = (ends - starts)[None, :, :]
    u = dirs[:, None, :]                                     # B x 1 x 2
    den = _cross(u, e)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = _cross(a, e) / den
        s = _cross(a, u) / den
    hit = (np.abs(den) > 1e-12) & (t > 0.0) & (s >= 0.0) & (s <= 1.0)
    return np.where(hit, t, np.inf)


@dataclass(frozen=True)
class Frame:
    """One scan with its ground truth."""

    time: float
    scan: LaserScan
    ego: EgoMotion            # robot twist at the scan's time, body frame
    pose: Pose                # robot pose in the world
    disc_centers: np.ndarray  # D x 2, robot frame (m)
    disc_velocities: np.ndarray  # D x 2, world velocity expressed in the robot frame (m/s)
    disc_radii: np.ndarray    # D


@dataclass(frozen=True)
class Scene:
    """Walls, discs and the robot's motion. ``twist`` is constant or a function of time
    (held over each simulation step, i.e. piecewise-constant odometry)."""

    walls: Sequence[Wall] = ()
    discs: Sequence[Disc] = ()
    start: Pose = field(default_factory=Pose)
    twist: Twist | Callable[[float], Twist] = field(default_factory=Twist)

    def twist_at(self, t: float) -> Twist:
        return self.twist(t) if callable(self.twist) else self.twist

    def distances(self, pose: Pose, t: float, geometry: ScanGeometry) -> np.ndarray:
        """Exact range of every beam to the first surface (m, +inf on no hit)."""
        dirs_angle = pose.yaw + geometry.bearings()
        dirs = np.stack([np.cos(dirs_angle), np.sin(dirs_angle)], axis=1)
        best = np.full(geometry.beams, np.inf)
        if self.discs:
            centers = np.array([d.center_at(t) for d in self.discs])
            radii = np.array([d.radius for d in self.discs])
            best = np.minimum(best, _ray_disc(pose.position, dirs, centers, radii).min(axis=1))
        if self.walls:
            starts = np.array([w.start for w in self.walls], dtype=float)
            ends = np.array([w.end for w in self.walls], dtype=float)
            best = np.minimum(best, _ray_segment(pose.position, dirs, starts, ends).min(axis=1))
        return best

    def scan(
        self,
        pose: Pose,
        t: float,
        geometry: ScanGeometry,
        noise_std: float = 0.0,
        rng: np.random.Generator | None = None,
    ) -> LaserScan:
        """A LaserScan as a driver would publish it: Gaussian range noise on hits when
        asked (seeded through rng), and +inf for beams whose surface lies beyond
        range_max (REP 117's "no return")."""
        ranges = self.distances(pose, t, geometry)
        if noise_std > 0.0:
            rng = rng if rng is not None else np.random.default_rng(0)
            hit = np.isfinite(ranges)
            ranges[hit] += rng.normal(0.0, noise_std, int(hit.sum()))
        ranges[ranges > geometry.range_max] = np.inf
        return LaserScan(
            geometry.angle_min, geometry.angle_increment, geometry.range_min, geometry.range_max, ranges.tolist()
        )

    def frame(self, pose: Pose, t: float, geometry: ScanGeometry, **noise) -> Frame:
        """Scan plus the truth at time t, in the robot frame."""
        centers = np.array([d.center_at(t) for d in self.discs]).reshape(-1, 2)
        velocities = np.array([d.velocity for d in self.discs], dtype=float).reshape(-1, 2)
        return Frame(
            time=t,
            scan=self.scan(pose, t, geometry, **noise),
            ego=self.twist_at(t).ego_motion(),
            pose=pose,
            disc_centers=pose.to_body(centers) if len(centers) else centers,
            disc_velocities=pose.vector_to_body(velocities) if len(velocities) else velocities,
            disc_radii=np.array([d.radius for d in self.discs]),
        )

    def simulate(
        self,
        geometry: ScanGeometry,
        duration: float = 3.0,
        rate: float = 25.0,
        noise_std: float = 0.0,
        seed: int = 0,
        t0: float = 0.0,
    ) -> list[Frame]:
        """Frames every 1/rate s for duration s. Each step holds the twist of its midpoint
        (exact for a constant twist, second order for a varying one); the odometry a frame
        reports is the twist sampled at its own time, as a real robot's would be."""
        rng = np.random.default_rng(seed)
        dt = 1.0 / rate
        pose, frames = self.start, []
        for k in range(int(round(duration * rate)) + 1):
            t = t0 + k * dt
            frames.append(self.frame(pose, t, geometry, noise_std=noise_std, rng=rng))
            pose = integrate_pose(pose, self.twist_at(t + 0.5 * dt), dt)
        return frames

    def mirrored(self) -> Scene:
        """Reflection about the world x axis (the robot's x axis when it starts at the
        origin facing +x): walls, discs, velocities, pose and twist all mirrored."""

        def flip(p: tuple[float, float]) -> tuple[float, float]:
            return (p[0], -p[1])

        def flip_twist(tw: Twist) -> Twist:
            return Twist(tw.vx, -tw.vy, -tw.omega)

        twist = (lambda t: flip_twist(self.twist(t))) if callable(self.twist) else flip_twist(self.twist)
        return replace(
            self,
            walls=tuple(Wall(flip(w.start), flip(w.end)) for w in self.walls),
            discs=tuple(Disc(flip(d.center), d.radius, flip(d.velocity)) for d in self.discs),
            start=Pose(self.start.x, -self.start.y, -self.start.yaw),
            twist=twist,
        )


def box(x0: float, y0: float, x1: float, y1: float) -> tuple[Wall, ...]:
    """The four walls of an axis-aligned rectangle."""
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return tuple(Wall(corners[i], corners[(i + 1) % 4]) for i in range(4))


def demo_scene() -> Scene:
    """The perception demo: a room with a doorway and an open side, one person crossing,
    one walking away, one standing, and a robot driving forward while turning gently."""
    walls = (
        Wall((-2.0, -3.0), (6.0, -3.0)),   # right wall, long
        Wall((-2.0, 3.0), (1.5, 3.0)),     # left wall up to a doorway
        Wall((2.7, 3.0), (6.0, 3.0)),      # left wall after the doorway
        Wall((-2.0, -3.0), (-2.0, 3.0)),   # back wall
    )
    discs = (
        Disc((3.6, -2.0), 0.3, (-0.15, 0.55)),  # crossing right to left
        Disc((1.2, 1.3), 0.3, (0.6, 0.15)),     # walking away, ahead-left
        Disc((1.6, -2.2), 0.25),                # standing
    )

    def twist(t: float) -> Twist:
        return Twist(0.3, 0.0, 0.15 * math.sin(1.5 * t))

    return Scene(walls=walls, discs=discs, start=Pose(0.0, 0.0, 0.0), twist=twist)
