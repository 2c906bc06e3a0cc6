"""Disc agents: open-loop pedestrians on waypoint paths (the paper's agents, with seeded
noise on their speed) and reactive social-force pedestrians (Helbing & Molnar 1995, with
the exponential repulsion and body force of Helbing, Farkas & Vicsek 2000).

Every agent has ``position``, ``velocity`` (world, m and m/s), ``radius`` and
``reset()``. Waypoint agents step one by one; social-force agents are stepped together by
:func:`step_social_force` (vectorised over agents and interaction partners) because each
reacts to all the others, to the walls and to the robot.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence

import numpy as np

from dynamic_gap.sim.world import LocalSegments, World

MAX_SPEED = 1.0  # m/s, the paper's agent speed limit


class WaypointAgent:
    """Follows the polyline ``path`` at ``speed`` (m/s) plus Gaussian noise of std
    ``speed_noise`` (m/s) drawn every step, the result clipped to [0, max_speed]. With
    ``loop`` the path is closed (last waypoint back to the first); otherwise the agent walks
    it back and forth (ping-pong). ``offset`` (m) is the arc length at which it starts.
    It does not react to anything (open loop)."""

    reactive = False

    def __init__(
        self,
        path: Sequence[Sequence[float]],
        speed: float,
        radius: float = 0.25,
        speed_noise: float = 0.1,
        loop: bool = True,
        offset: float = 0.0,
        max_speed: float = MAX_SPEED,
    ):
        pts = np.asarray(path, dtype=float).reshape(-1, 2)
        if len(pts) == 0:
            raise ValueError("path must hold at least one waypoint")
        if speed < 0.0 or speed_noise < 0.0 or radius <= 0.0:
            raise ValueError(f"need speed >= 0, speed_noise >= 0, radius > 0 (got {speed}, {speed_noise}, {radius})")
        self.path = pts
        self.speed = float(speed)
        self.radius = float(radius)
        self.speed_noise = float(speed_noise)
        self.loop = bool(loop)
        self.offset = float(offset)
        self.max_speed = float(max_speed)
        vertices = np.vstack([pts, pts[:1]]) if self.loop and len(pts) > 1 else pts
        self._vertices = vertices
        seg = np.diff(vertices, axis=0)
        self._lengths = np.hypot(seg[:, 0], seg[:, 1]) if len(seg) else np.zeros(0)
        self._cum = [0.0] + [float(c) for c in np.cumsum(self._lengths)]
        self._vx = [tuple(map(float, v)) for v in vertices]  # plain floats: a step is scalar work
        self._len = [float(v) for v in self._lengths]
        self.length = self._cum[-1]
        self.reset()

    def reset(self) -> None:
        self._s, self._dir = 0.0, 1.0
        self._advance(self.offset)
        self.position = self._point(self._s)
        self.velocity = np.zeros(2)

    def _advance(self, ds: float) -> None:
        """Moves the arc parameter by ds (m) along the current direction."""
        L = self.length
        if L <= 0.0:
            return
        if self.loop:
            self._s = (self._s + ds) % L
            return
        s = self._s + self._dir * ds
        while s > L or s < 0.0:  # reflect at the ends
            if s > L:
                s, self._dir = 2.0 * L - s, -1.0
            else:
                s, self._dir = -s, 1.0
        self._s = s

    def next_vertex(self) -> int:
        """Index (into the path's vertices, closing vertex excluded) of the vertex the agent is
        walking toward."""
        i = self._segment(self._s) + (1 if self._dir > 0.0 else 0)
        return i % len(self.path)

    def _segment(self, s: float) -> int:
        i = bisect.bisect_right(self._cum, s) - 1
        return min(max(i, 0), len(self._lengths) - 1)

    def _point(self, s: float) -> np.ndarray:
        return np.array(self._state(s)[:2])

    def _state(self, s: float) -> tuple[float, float, float, float]:
        """Position (x, y) at arc length s and the unit direction of travel there."""
        if self.length <= 0.0:
            x, y = self._vx[0]
            return (x, y, 0.0, 0.0)
        i = self._segment(s)
        (x0, y0), (x1, y1) = self._vx[i], self._vx[i + 1]
        n = self._len[i]
        f = (s - self._cum[i]) / n if n > 0.0 else 0.0
        x, y = x0 + f * (x1 - x0), y0 + f * (y1 - y0)
        if self._dir < 0.0 and s == self._cum[i] and i > 0:
            (x0, y0), (x1, y1), n = self._vx[i - 1], self._vx[i], self._len[i - 1]  # walking back from a vertex
        k = self._dir / n if n > 0.0 else 0.0
        return (x, y, k * (x1 - x0), k * (y1 - y0))

    def step(self, dt: float, rng: np.random.Generator | None = None) -> None:
        v = self.speed
        if self.speed_noise > 0.0:
            rng = rng if rng is not None else np.random.default_rng(0)
            v += rng.normal(0.0, self.speed_noise)
        v = min(max(v, 0.0), self.max_speed)
        self._advance(v * dt)
        x, y, tx, ty = self._state(self._s)
        self.position = np.array([x, y])
        self.velocity = np.array([v * tx, v * ty])


class SocialForceAgent:
    """Walks towards ``goals`` in turn at the preferred ``speed`` (m/s), pushed away from
    other agents, walls and the robot. It starts at ``start`` (default: the first goal,
    heading for the second) and switches to the next goal within ``goal_tolerance`` (m),
    cycling when ``loop``. Parameters (accelerations, i.e. forces per unit mass):

    - ``tau`` (s): relaxation time towards the preferred velocity;
    - ``agent_strength`` (m/s^2), ``agent_range`` (m): A and B of A exp((r_ij - d_ij)/B);
    - ``anisotropy``: lambda, the weight of interactions from behind;
    - ``side_bias``: fraction of the frontal repulsion also applied sideways, away from the
      side the other disc is on (to the right when exactly head-on), which breaks the
      deadlock of two agents meeting on one line (people pass on one side);
    - ``wall_strength`` (m/s^2), ``wall_range`` (m): the same for the nearest wall points;
    - ``robot_strength`` (m/s^2): repulsion from the robot (0: ignore it);
    - ``body`` (1/s^2): body-compression stiffness k (r - d) once discs overlap.
    """

    reactive = True

    def __init__(
        self,
        goals: Sequence[Sequence[float]],
        speed: float,
        radius: float = 0.25,
        start: Sequence[float] | None = None,
        goal_tolerance: float = 0.5,
        loop: bool = True,
        max_speed: float = MAX_SPEED,
        tau: float = 0.5,
        agent_strength: float = 4.0,
        agent_range: float = 0.35,
        anisotropy: float = 0.35,
        side_bias: float = 0.8,
        wall_strength: float = 5.0,
        wall_range: float = 0.15,
        robot_strength: float = 3.0,
        body: float = 200.0,
        wall_reach: float = 2.0,
    ):
        g = np.asarray(goals, dtype=float).reshape(-1, 2)
        if len(g) == 0:
            raise ValueError("goals must hold at least one position")
        if speed < 0.0 or radius <= 0.0 or tau <= 0.0:
            raise ValueError(f"need speed >= 0, radius > 0, tau > 0 (got {speed}, {radius}, {tau})")
        self.goals = g
        self.speed = float(speed)
        self.radius = float(radius)
        self.start = np.asarray(start if start is not None else g[0], dtype=float)
        self.first_goal = 0 if start is not None or len(g) == 1 else 1
        self.goal_tolerance = float(goal_tolerance)
        self.loop = bool(loop)
        self.max_speed = float(max_speed)
        self.tau = float(tau)
        self.agent_strength = float(agent_strength)
        self.agent_range = float(agent_range)
        self.anisotropy = float(anisotropy)
        self.side_bias = float(side_bias)
        self.wall_strength = float(wall_strength)
        self.wall_range = float(wall_range)
        self.robot_strength = float(robot_strength)
        self.body = float(body)
        self.wall_reach = float(wall_reach)
        self._walls: LocalSegments | None = None
        self.reset()

    def reset(self) -> None:
        self.position = self.start.copy()
        self.velocity = np.zeros(2)
        self.goal_index = self.first_goal
        self.done = False

    @property
    def goal(self) -> np.ndarray:
        return self.goals[self.goal_index]

    def update_goal(self) -> None:
        if np.hypot(*(self.goal - self.position)) < self.goal_tolerance:
            if self.goal_index + 1 < len(self.goals):
                self.goal_index += 1
            elif self.loop:
                self.goal_index = 0
            else:
                self.done = True

    def walls(self, world: World) -> LocalSegments:
        if self._walls is None or self._walls.world is not world:
            self._walls = LocalSegments(world, self.wall_reach, margin=1.0)
        return self._walls.update(self.position)


def _params(agents: Sequence[SocialForceAgent], name: str) -> np.ndarray:
    return np.array([getattr(a, name) for a in agents], dtype=float)


class SocialCrowd:
    """The social-force agents of one simulation, stepped together. Their parameters are
    gathered into arrays once; the (agent, nearby wall) pairs are rebuilt only when an
    agent's local wall set changes."""

    def __init__(self, agents: Sequence[SocialForceAgent], max_substep: float = 0.05):
        self.agents = list(agents)
        a = self.agents
        self.max_substep = float(max_substep)
        self.rad = _params(a, "radius")
        self.speed = _params(a, "speed")
        self.tau = _params(a, "tau")
        self.A, self.B = _params(a, "agent_strength"), _params(a, "agent_range")
        self.lam, self.side = _params(a, "anisotropy"), _params(a, "side_bias")
        self.Aw, self.Bw = _params(a, "wall_strength"), _params(a, "wall_range")
        self.Ar, self.body = _params(a, "robot_strength"), _params(a, "body")
        self.vmax = _params(a, "max_speed")
        self.tol = _params(a, "goal_tolerance")
        self._wall_key = None

    def _walls(self, world: World | None):
        k = len(self.agents)
        if world is None or not len(world):
            z = np.zeros(0)
            return np.zeros(0, np.int64), np.zeros((0, 2)), np.zeros((0, 2)), z, z, z, z, z
        local = [a.walls(world) for a in self.agents]
        key = tuple(l.version for l in local)
        if key != self._wall_key:
            counts = [len(l.indices) for l in local]
            owner = np.repeat(np.arange(k), counts)
            starts = np.concatenate([l.starts for l in local]) if owner.size else np.zeros((0, 2))
            ends = np.concatenate([l.ends for l in local]) if owner.size else np.zeros((0, 2))
            d = ends - starts
            self._wall_pairs = (owner, starts, d, np.maximum(np.einsum("ij,ij->i", d, d), 1e-12),
                                self.rad[owner], self.Aw[owner], self.Bw[owner], self.body[owner])
            self._wall_key = key
        return self._wall_pairs

    def step(self, dt, others_position, others_velocity, others_radius, others_is_robot, world=None) -> None:
        """Advances all agents by dt (s); see :func:`step_social_force`."""
        agents, k = self.agents, len(self.agents)
        if k == 0:
            return
        pos = np.array([a.position for a in agents], dtype=float)
        vel = np.array([a.velocity for a in agents], dtype=float)
        goal = np.array([a.goal for a in agents], dtype=float)
        arrived = np.hypot(goal[:, 0] - pos[:, 0], goal[:, 1] - pos[:, 1]) < self.tol
        if arrived.any():
            for i in np.nonzero(arrived)[0]:
                agents[i].update_goal()
            goal = np.array([a.goal for a in agents], dtype=float)
        v0 = np.where([a.done for a in agents], 0.0, self.speed)
        rad, B, lam, body = self.rad, self.B, self.lam, self.body

        opos = np.asarray(others_position, dtype=float).reshape(-1, 2)
        ovel = np.asarray(others_velocity, dtype=float).reshape(-1, 2)
        orad = np.asarray(others_radius, dtype=float).reshape(-1)
        orob = np.asarray(others_is_robot, dtype=bool).reshape(-1)
        strength = np.hstack([np.repeat(self.A[:, None], k, axis=1),
                              np.where(orob[None, :], self.Ar[:, None], self.A[:, None])])
        crad = np.concatenate([rad, orad])
        not_self = np.ones((k, k + len(opos)), dtype=bool)
        not_self[:, :k] = ~np.eye(k, dtype=bool)
        strength = strength * not_self
        sum_r = crad[None, :] + rad[:, None]
        owner, ws, wd, wdd, wr, wA, wB, wk = self._walls(world)

        n_sub = max(1, int(math.ceil(dt / self.max_substep - 1e-9)))
        h = dt / n_sub
        for sub in range(n_sub):
            to_goal = goal - pos
            dist_goal = np.maximum(np.hypot(to_goal[:, 0], to_goal[:, 1]), 1e-9)
            e = to_goal / dist_goal[:, None]
            force = (v0[:, None] * e - vel) / self.tau[:, None]

            cpos = np.vstack([pos, opos + (sub * h) * ovel])
            dx = pos[:, 0:1] - cpos[None, :, 0]                      # k x (k+O), from j to i
            dy = pos[:, 1:2] - cpos[None, :, 1]
            d = np.maximum(np.hypot(dx, dy), 1e-9)
            nx, ny = dx / d, dy / d
            overlap = sum_r - d
            cos_phi = -(nx * e[:, 0:1] + ny * e[:, 1:2])                # > 0: j is ahead of i
            mag = strength * np.exp(overlap / B[:, None]) * (lam[:, None] + (1.0 - lam[:, None]) * 0.5 * (1.0 + cos_phi))
            push = mag + body[:, None] * np.maximum(overlap, 0.0) * not_self
            # sidestep away from the side j is on; exactly head-on, pass on the right
            offset = nx * e[:, 1:2] - ny * e[:, 0:1]                    # > 0: j is on i's left
            away = np.where(offset < -1e-9, -1.0, 1.0)
            lateral = self.side * np.sum(away * mag * np.maximum(cos_phi, 0.0), axis=1)
            force[:, 0] += np.sum(push * nx, axis=1) + lateral * e[:, 1]   # to the right of e
            force[:, 1] += np.sum(push * ny, axis=1) - lateral * e[:, 0]

            if owner.size:
                p = pos[owner]
                s = np.minimum(np.maximum(np.einsum("ij,ij->i", p - ws, wd) / wdd, 0.0), 1.0)
                dw = p - ws - s[:, None] * wd
                dist = np.maximum(np.hypot(dw[:, 0], dw[:, 1]), 1e-9)
                ov = wr - dist
                m = (wA * np.exp(ov / wB) + wk * np.maximum(ov, 0.0)) / dist
                force[:, 0] += np.bincount(owner, m * dw[:, 0], minlength=k)
                force[:, 1] += np.bincount(owner, m * dw[:, 1], minlength=k)

            vel = vel + h * force
            speed = np.hypot(vel[:, 0], vel[:, 1])
            vel = vel * np.minimum(1.0, self.vmax / np.maximum(speed, 1e-12))[:, None]
            pos = pos + h * vel

        for i, a in enumerate(agents):
            a.position = pos[i]
            a.velocity = vel[i]


def step_social_force(
    agents: Sequence[SocialForceAgent],
    dt: float,
    others_position: np.ndarray,
    others_velocity: np.ndarray,
    others_radius: np.ndarray,
    others_is_robot: np.ndarray,
    world: World | None = None,
    max_substep: float = 0.05,
) -> None:
    """Advances the social-force ``agents`` together by dt (s). ``others_*`` are the
    non-reactive discs they avoid (waypoint agents, the robot), extrapolated at constant
    velocity over the step. Semi-implicit Euler in substeps of at most max_substep. (A
    simulation keeps one :class:`SocialCrowd` instead, which caches the parameter arrays.)"""
    SocialCrowd(agents, max_substep).step(dt, others_position, others_velocity, others_radius, others_is_robot, world)


__all__ = ["WaypointAgent", "SocialForceAgent", "SocialCrowd", "step_social_force", "MAX_SPEED"]
