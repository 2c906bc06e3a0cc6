"""Global paths over static geometry: a straight line when it is clear, else grid A*.

The planner is local; like move_base it wants a global path each cycle, in the robot frame.
This is the simplest planner that gives one: an 8-connected A* on a 0.1 m occupancy grid
whose obstacles are inflated by the robot radius (cells whose centre is closer than the
radius to a wall, or inside a solid obstacle, or outside the map boundary are blocked).
A small cost near walls (within ``clearance`` of the inflated obstacles) keeps the path off
them when there is room, so the planner's waypoints do not hug corners.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from typing import Tuple

import numpy as np

# A wall segment ((x0, y0), (x1, y1)). typing.Tuple, not tuple[...]: an alias is evaluated at
# import, and Ubuntu 20.04 (ROS Noetic) has Python 3.8.
Segment = Tuple[Tuple[float, float], Tuple[float, float]]  # noqa: UP006


def point_segment_distance(points: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Distances (m) from each point (N x 2) to each segment (M x 4: x0, y0, x1, y1), N x M."""
    points = np.asarray(points, float).reshape(-1, 2)
    segments = np.asarray(segments, float).reshape(-1, 4)
    a, b = segments[None, :, :2], segments[None, :, 2:]
    d = b - a
    p = points[:, None, :]
    s = np.clip(np.sum((p - a) * d, axis=2) / np.maximum(np.sum(d * d, axis=2), 1e-12), 0.0, 1.0)
    return np.linalg.norm(p - (a + s[..., None] * d), axis=2)


def inside_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Even-odd test: which points (N x 2) lie inside the closed polygon (K x 2)."""
    points = np.asarray(points, float).reshape(-1, 2)
    poly = np.asarray(polygon, float).reshape(-1, 2)
    x, y = points[:, 0:1], points[:, 1:2]
    x0, y0 = poly[None, :, 0], poly[None, :, 1]
    x1, y1 = np.roll(poly, -1, axis=0)[None, :, 0], np.roll(poly, -1, axis=0)[None, :, 1]
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_at = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return np.sum(crosses & (x < x_at), axis=1) % 2 == 1


def segments_intersect(p: np.ndarray, q: np.ndarray, segments: np.ndarray) -> bool:
    """Whether segment p-q crosses any of the segments (M x 4)."""
    if len(segments) == 0:
        return False
    a, b = segments[:, :2], segments[:, 2:]

    def orient(u, v, w):
        return (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0])

    d1, d2 = orient(a, b, p[None]), orient(a, b, q[None])
    d3, d4 = orient(p[None], q[None], a), orient(p[None], q[None], b)
    return bool(np.any((d1 * d2 <= 0) & (d3 * d4 <= 0)))


@dataclass
class Geometry:
    """Static geometry: wall segments (M x 4), solid polygons, the map's boundary polygon."""

    segments: np.ndarray
    solids: list
    boundary: np.ndarray | None = None

    def clearance(self, points: np.ndarray) -> np.ndarray:
        """Distance (m) from each point to the nearest wall; negative inside a solid or outside the map."""
        points = np.asarray(points, float).reshape(-1, 2)
        d = np.full(len(points), np.inf)
        if len(self.segments):
            d = point_segment_distance(points, self.segments).min(axis=1)
        for poly in self.solids:
            d[inside_polygon(points, poly)] = -1.0
        if self.boundary is not None:
            d[~inside_polygon(points, self.boundary)] = -1.0
        return d

    def segment_clear(self, p, q, radius: float, step: float = 0.05) -> bool:
        """Whether a disc of `radius` can slide from p to q without touching the geometry."""
        p, q = np.asarray(p, float), np.asarray(q, float)
        if segments_intersect(p, q, self.segments):
            return False
        n = max(2, int(math.ceil(np.linalg.norm(q - p) / step)) + 1)
        pts = p + np.linspace(0.0, 1.0, n)[:, None] * (q - p)
        return bool(np.all(self.clearance(pts) > radius))


@dataclass
class Grid:
    origin: np.ndarray    # world position of cell (0, 0)'s centre
    resolution: float
    blocked: np.ndarray   # (rows = y, cols = x) bool
    cost: np.ndarray      # extra cost per cell (>= 0)

    def cell(self, p) -> tuple[int, int]:
        ij = np.round((np.asarray(p, float) - self.origin) / self.resolution).astype(int)
        return int(ij[1]), int(ij[0])

    def center(self, r: int, c: int) -> np.ndarray:
        return self.origin + self.resolution * np.array([c, r], float)


def make_grid(geometry: Geometry, lo, hi, radius: float, resolution: float = 0.1,
              clearance: float = 0.5) -> Grid:
    """Occupancy grid over the box lo..hi (m), blocked within `radius` of the geometry."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    nx = int(math.ceil((hi[0] - lo[0]) / resolution)) + 1
    ny = int(math.ceil((hi[1] - lo[1]) / resolution)) + 1
    xs, ys = lo[0] + resolution * np.arange(nx), lo[1] + resolution * np.arange(ny)
    pts = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
    d = np.concatenate([geometry.clearance(chunk) for chunk in np.array_split(pts, max(1, len(pts) // 20000))])
    d = d.reshape(ny, nx)
    blocked = d <= radius
    cost = np.clip((radius + clearance - d) / max(clearance, 1e-9), 0.0, 1.0) * 2.0
    return Grid(lo, resolution, blocked, cost)


def astar(grid: Grid, start, goal) -> list[np.ndarray] | None:
    """8-connected A* from start to goal (world m); None if the goal cannot be reached."""
    rows, cols = grid.blocked.shape
    s, g = grid.cell(start), grid.cell(goal)
    for r, c in (s, g):
        if not (0 <= r < rows and 0 <= c < cols) or grid.blocked[r, c]:
            return None
    blocked, cost = grid.blocked, grid.cost
    moves = [(-1, 0, 1.0), (1, 0, 1.0), (0, -1, 1.0), (0, 1, 1.0),
             (-1, -1, math.sqrt(2)), (-1, 1, math.sqrt(2)), (1, -1, math.sqrt(2)), (1, 1, math.sqrt(2))]
    best = {s: 0.0}
    parent = {s: None}
    heap = [(math.hypot(s[0] - g[0], s[1] - g[1]), 0.0, s)]
    while heap:
        _, gcost, u = heapq.heappop(heap)
        if u == g:
            break
        if gcost > best[u]:
            continue
        for dr, dc, step in moves:
            v = (u[0] + dr, u[1] + dc)
            if not (0 <= v[0] < rows and 0 <= v[1] < cols) or blocked[v]:
                continue
            if dr and dc and (blocked[u[0] + dr, u[1]] or blocked[u[0], u[1] + dc]):
                continue  # no corner cutting
            ng = gcost + step * (1.0 + cost[v])
            if ng < best.get(v, math.inf):
                best[v] = ng
                parent[v] = u
                heapq.heappush(heap, (ng + math.hypot(v[0] - g[0], v[1] - g[1]), ng, v))
    if g not in parent:
        return None
    cells, u = [], g
    while u is not None:
        cells.append(u)
        u = parent[u]
    pts = [grid.center(r, c) for r, c in reversed(cells)]
    pts[0], pts[-1] = np.asarray(start, float), np.asarray(goal, float)
    return pts


def _line_cells(grid: Grid, p, q) -> tuple[np.ndarray, np.ndarray]:
    n = max(2, int(math.ceil(np.linalg.norm(np.asarray(q) - p) / (0.5 * grid.resolution))) + 1)
    pts = np.asarray(p, float) + np.linspace(0.0, 1.0, n)[:, None] * (np.asarray(q, float) - p)
    ij = np.round((pts - grid.origin) / grid.resolution).astype(int)
    rows, cols = grid.blocked.shape
    ij[:, 0] = np.clip(ij[:, 0], 0, cols - 1)
    ij[:, 1] = np.clip(ij[:, 1], 0, rows - 1)
    return ij[:, 1], ij[:, 0]


def shortcut(points: list[np.ndarray], grid: Grid) -> list[np.ndarray]:
    """Greedy string pulling on the grid: from each kept point, the farthest later point the
    straight segment reaches without crossing a blocked cell or a cell nearer the walls
    (higher cost) than the A* path itself went between them."""
    cost = grid.cost
    along = np.array([cost[grid.cell(p)] for p in points])
    out, i = [points[0]], 0
    while i < len(points) - 1:
        j = i + 1
        while j + 1 < len(points):
            r, c = _line_cells(grid, points[i], points[j + 1])
            if grid.blocked[r, c].any() or cost[r, c].max() > along[i:j + 2].max() + 1e-9:
                break
            j += 1
        out.append(points[j])
        i = j
    return out


def resample(points, spacing: float = 0.1) -> np.ndarray:
    """A polyline resampled every `spacing` metres (N x 2), endpoints kept."""
    pts = np.asarray(points, float).reshape(-1, 2)
    out = [pts[0]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(math.ceil(np.linalg.norm(b - a) / spacing)))
        out.extend(a + (b - a) * k / n for k in range(1, n + 1))
    return np.array(out)


def plan_path(geometry: Geometry, start, goal, radius: float, lo, hi, resolution: float = 0.1,
              spacing: float = 0.1, simplify: bool = False, grid: Grid | None = None) -> np.ndarray | None:
    """World path start -> goal: the straight line if a disc of `radius` passes along it,
    else A* on a `resolution` grid inflated by `radius` (pass `grid` to reuse one), string
    pulled. Returns its corners if `simplify` (agents' waypoint paths), else the path
    resampled every `spacing` m (N x 2)."""
    start, goal = np.asarray(start, float)[:2], np.asarray(goal, float)[:2]
    if geometry.segment_clear(start, goal, radius):
        corners = [start, goal]
    else:
        grid = grid if grid is not None else make_grid(geometry, lo, hi, radius, resolution)
        cells = astar(grid, start, goal)
        if cells is None:
            return None
        corners = shortcut(cells, grid)
    return np.array(corners) if simplify else resample(corners, spacing)


class PathFollower:
    """Hands the planner the remaining part of a world path, in the robot frame.

    Keeps the index of the path point nearest the robot, searched forward in a window so a
    path that folds back on itself is not skipped."""

    def __init__(self, path: np.ndarray, window: float = 3.0):
        self.path = np.asarray(path, float).reshape(-1, 2)
        self.index = 0
        steps = np.linalg.norm(np.diff(self.path, axis=0), axis=1)
        self._window = max(2, int(window / max(float(np.mean(steps)) if len(steps) else 1.0, 1e-3)))

    def remaining(self, x: float, y: float, yaw: float) -> np.ndarray:
        """Path from the nearest point on, in the frame of the robot at world (x, y, yaw): an
        (N, 2) array, which PlannerInput takes in one copy."""
        hi = min(len(self.path), self.index + self._window)
        seg = self.path[self.index:hi]
        self.index += int(np.argmin(np.linalg.norm(seg - [x, y], axis=1)))
        rest = self.path[self.index:] - [x, y]
        c, s = math.cos(yaw), math.sin(yaw)
        return rest @ np.array([[c, -s], [s, c]])

    def deviation(self, x: float, y: float) -> float:
        """Distance (m) from world (x, y) to the nearest point of the whole path: a robot that
        backs along its path has not left it (remaining() never moves back along it)."""
        return float(np.min(np.linalg.norm(self.path - [x, y], axis=1)))


class ReplanningFollower:
    """A PathFollower whose path is planned again from the robot's position once the robot has
    left it, as move_base re-plans its global path (``planner_frequency``, 1 Hz in
    launch_configs/turtlebot2): every `period` s, when the robot is farther than `deviation` m
    from the path, `plan(x, y)` gives a new path (None: keep the old one).

    Re-planning only off the path stands in for re-planning every second: from a point on the
    path the new path is the rest of the old one, and an A* a second tripled a benchmark's run
    time. Without it a robot that an escape took through a door into a side room had no way
    back: the rest of the old path lay behind a wall, and the local planner, which sees no
    farther than its scan, drove round the room until the time limit (bench envs, Hospital,
    15 agents: all 8 timeouts of seeds 0-4, 5-8 m off the path)."""

    def __init__(self, path: np.ndarray, plan, period: float = 1.0, deviation: float = 1.0):
        if not (period > 0.0) or not (deviation > 0.0):
            raise ValueError(f"need period > 0 and deviation > 0 (got {period}, {deviation})")
        self.follower = PathFollower(path)
        self.plan = plan
        self.period = float(period)
        self.max_deviation = float(deviation)
        self.replans = 0
        self._next = -math.inf

    def remaining(self, x: float, y: float, yaw: float, time: float) -> np.ndarray:
        """As PathFollower.remaining, after a re-plan when one is due (`time` in s)."""
        if time >= self._next:
            self._next = time + self.period
            if self.follower.deviation(x, y) > self.max_deviation:
                path = self.plan(x, y)
                if path is not None and len(path):
                    self.follower = PathFollower(path)
                    self.replans += 1
        return self.follower.remaining(x, y, yaw)
