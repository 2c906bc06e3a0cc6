"""What the ``run`` demo draws, recorded once per planning cycle in the world frame.

The planner reports everything in the robot frame at planning time; a frame converts it with
the robot's world pose of that cycle, so the animation needs no planner types and a frame
is plain numpy (cheap to keep for a whole trial).

Predicted gaps of a tube: a segment's gap is given at the segment's start with gap-only
velocities in the same fixed planning frame, so the gap at ``start + tau`` has its points at
``p + v * tau`` (the model propagation integrates, piecewise linear between events).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from dynamic_gap._core import status_name

#: Times (s after planning) at which each tube's predicted gaps are drawn.
PREDICTION_STEP = 0.5


@dataclass
class PredictedGap:
    time: float          # s after planning
    right: np.ndarray    # world (m)
    left: np.ndarray
    available: bool      # False while the tube's gap is closed (it may reopen)


@dataclass
class RunFrame:
    time: float
    pose: tuple                      # robot (x, y, yaw), world
    agents: np.ndarray               # N x 2
    agent_radii: np.ndarray
    scan_points: np.ndarray          # returns (M x 2), world
    gaps: list                       # (right, left) of the simplified gaps
    manipulated: list                # (right, left) of the manipulated gaps
    ungaps: list                     # (right, left, receding)
    predicted: list                  # per tube: list of PredictedGap
    goals: list                      # gap goals of the feasible tubes (world)
    candidates: list                 # world polylines (K x 2)
    chosen: np.ndarray               # world polyline
    waypoint: np.ndarray
    status: str
    static_contacts: int
    agent_contacts: int
    in_contact: bool
    # moving tracked surfaces (perception.surfaces): (centroid, velocity), world
    moving_surfaces: list = field(default_factory=list)


class RobotToWorld:
    """The rigid transform of one cycle: robot frame at planning time -> world."""

    def __init__(self, pose):
        x, y, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        self.rotation = np.array([[c, -s], [s, c]])
        self.origin = np.array([x, y], dtype=float)

    def __call__(self, points) -> np.ndarray:
        p = np.asarray(points, dtype=float).reshape(-1, 2)
        return p @ self.rotation.T + self.origin


def _ends(gap, to_world) -> tuple[np.ndarray, np.ndarray]:
    r, l = to_world([gap.right.position, gap.left.position])
    return r, l


def predicted_gaps(tube, to_world, step: float = PREDICTION_STEP) -> list[PredictedGap]:
    """The tube's gap every ``step`` s over its horizon (and at each segment start)."""
    out = []
    for seg in tube.segments:
        times = [seg.start] + [t for t in np.arange(math.ceil(seg.start / step) * step, seg.start + seg.lifespan, step)
                               if t > seg.start + 1e-9]
        for t in times:
            tau = t - seg.start
            r = np.asarray(seg.gap.right.position) + tau * np.asarray(seg.gap.right.velocity)
            l = np.asarray(seg.gap.left.position) + tau * np.asarray(seg.gap.left.velocity)
            wr, wl = to_world([r, l])
            out.append(PredictedGap(float(t), wr, wl, bool(seg.available)))
    return out


def moving_surfaces(surfaces, to_world) -> list:
    """(centroid, velocity) in the world of every tracked surface that moves."""
    return [(to_world([s.centroid])[0], to_world.rotation @ np.asarray(s.velocity, dtype=float))
            for s in surfaces if s.moving]


def scan_points(obs, lidar) -> np.ndarray:
    """World positions of the beams that returned (range below range_max)."""
    r = np.asarray(obs.ranges, dtype=float)
    hit = np.isfinite(r) & (r < lidar.range_max)
    sx, sy, syaw = lidar.sensor_pose(obs.pose)
    b = syaw + lidar.bearings[hit]
    return np.stack([sx + r[hit] * np.cos(b), sy + r[hit] * np.sin(b)], axis=1)


@dataclass
class FrameRecorder:
    """The observer ``run_trial`` calls each cycle; keeps every ``every``-th cycle."""

    lidar: object
    every: int = 1
    frames: list = field(default_factory=list)
    _cycle: int = 0

    def __call__(self, obs, out) -> None:
        keep = self._cycle % self.every == 0
        self._cycle += 1
        if not keep:
            return
        w = RobotToWorld(obs.pose)
        gaps = out.gaps
        ungaps = []
        for u in out.ungaps:
            ends = [gaps[ref.gap].point(ref.side).position for ref in (u.right, u.left)]
            ra, rb = w(ends)
            ungaps.append((ra, rb, bool(u.receding)))
        goals = [w([f.goal.position])[0] for f in out.feasibility if f.feasible]
        self.frames.append(RunFrame(
            time=float(obs.time),
            pose=tuple(obs.pose),
            agents=np.asarray(obs.agent_positions, dtype=float).reshape(-1, 2),
            agent_radii=np.asarray(obs.agent_radii, dtype=float),
            scan_points=scan_points(obs, self.lidar),
            gaps=[_ends(g, w) for g in gaps],
            manipulated=[_ends(m.gap, w) for m in out.manipulated],
            ungaps=ungaps,
            predicted=[predicted_gaps(t, w) for t in out.tubes],
            goals=goals,
            candidates=[w([p.position for p in c.points]) for c in out.candidates if len(c.points)],
            chosen=w([p.position for p in out.chosen.points]) if len(out.chosen.points) else np.zeros((0, 2)),
            waypoint=w([out.waypoint])[0],
            status=status_name(out.status),
            static_contacts=int(obs.static_contacts),
            agent_contacts=int(obs.agent_contacts),
            in_contact=bool(obs.in_contact),
            moving_surfaces=moving_surfaces(out.surfaces, w),
        ))
