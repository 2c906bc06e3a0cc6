"""The simulator: world, agents, robot and LiDAR stepped together, seeded and deterministic.

A step moves the agents (from the state at t, robot included, so the order of agents does
not matter), then the robot under its limits, then checks contacts at sub-instants of the
step (every ``contact_interval``, 0.02 s, positions interpolated linearly) and casts the
scan at t + dt. There is no collision response: contacts are counted (rising edges), and the robot
and agents keep their commanded motion, as in a benchmark that scores collisions.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from dynamic_gap._core import EgoMotion, LaserScan, Pose2
from dynamic_gap.sim.agents import SocialCrowd, SocialForceAgent, WaypointAgent
from dynamic_gap.sim.contacts import ContactLog
from dynamic_gap.sim.lidar import Lidar
from dynamic_gap.sim.robot import Robot
from dynamic_gap.sim.world import LocalSegments, World, point_segment_distance


@dataclass(frozen=True)
class Observation:
    """What the robot sees at ``time`` (s), plus the ground truth a benchmark scores.

    ``odom_pose`` and ``odom_twist`` are the planner's inputs (odometry = ground truth: no
    drift is simulated); ``pose`` is the world pose (x, y, yaw). Contact counts are
    cumulative rising edges since reset(): static = robot vs segments (one per onset of
    touching any wall), agent = robot vs each agent (one per onset per agent)."""

    time: float
    scan: LaserScan
    pose: tuple
    odom_pose: Pose2
    odom_twist: EgoMotion
    static_contacts: int
    agent_contacts: int
    in_contact: bool
    agent_positions: np.ndarray   # N x 2, world (m)
    agent_velocities: np.ndarray  # N x 2, world (m/s)
    agent_radii: np.ndarray       # N (m)
    ranges: np.ndarray            # the scan's ranges as an array (m)
    clearance: float              # robot surface to nearest wall or agent surface (m)

    @property
    def contacts(self) -> int:
        """All contacts, static plus agent."""
        return self.static_contacts + self.agent_contacts


def _command_tuple(command) -> tuple[float, float, float]:
    if hasattr(command, "linear_velocity"):
        v = np.asarray(command.linear_velocity, dtype=float).reshape(-1)
        return (float(v[0]), float(v[1]) if v.size > 1 else 0.0, float(command.angular_velocity))
    c = tuple(float(x) for x in command)
    if len(c) == 2:  # (v, w) for a differential drive
        return (c[0], 0.0, c[1])
    if len(c) != 3:
        raise ValueError(f"command must be dg.Command, (vx, vy, w) or (v, w) (got {command!r})")
    return c


class Simulator:
    """``Simulator(world, agents, robot, lidar, seed)``; ``step(command, dt)`` returns the
    :class:`Observation` at the new time. Random streams (LiDAR noise, each agent's speed
    noise) are independent children of ``seed``, so adding an agent does not change the
    noise of the others, and the same seed gives the same run."""

    def __init__(self, world: World | None, agents: Sequence = (), robot: Robot | None = None,
                 lidar: Lidar | None = None, seed: int = 0, contact_interval: float = 0.02):
        if not contact_interval > 0.0:
            raise ValueError(f"contact_interval must be > 0 (got {contact_interval})")
        #: contacts are checked at least this often within a step (s)
        self.contact_interval = float(contact_interval)
        self.world = world if world is not None else World()
        self.agents = list(agents)
        self.robot = robot if robot is not None else Robot()
        self.lidar = lidar if lidar is not None else Lidar()
        self._waypoint = [a for a in self.agents if not getattr(a, "reactive", False)]
        self._social = [a for a in self.agents if getattr(a, "reactive", False)]
        self._crowd = SocialCrowd(self._social)
        self._index = {id(a): i for i, a in enumerate(self.agents)}
        self._radii = np.array([a.radius for a in self.agents], dtype=float)
        self._robot_walls = LocalSegments(self.world, self.robot.radius, margin=1.0)
        self.reset(seed)

    # ------------------------------------------------------------------ state
    def reset(self, seed: int | None = None, robot_pose: Sequence[float] | None = None) -> Observation:
        """Back to time 0: robot at rest at its initial pose (or ``robot_pose``), agents at
        their starts, counters zero, random streams re-seeded (with ``seed`` if given)."""
        if seed is not None:
            self.seed = int(seed)
        children = np.random.SeedSequence(self.seed).spawn(1 + len(self.agents))
        self._lidar_rng = np.random.default_rng(children[0])
        self._agent_rng = [np.random.default_rng(c) for c in children[1:]]
        self.robot.reset(robot_pose)
        for a in self.agents:
            a.reset()
        self.time = 0.0
        self.static_contacts = 0
        self.agent_contacts = 0
        #: onsets of robot-agent contacts, classified (see dynamic_gap.sim.contacts)
        self.contact_log = ContactLog()
        self._touch_static = False
        self._touch_agents = np.zeros(len(self.agents), dtype=bool)
        self._update_contacts()
        self._last = self._observe()
        return self._last

    def agent_positions(self) -> np.ndarray:
        return np.array([a.position for a in self.agents], dtype=float).reshape(-1, 2)

    def agent_velocities(self) -> np.ndarray:
        return np.array([a.velocity for a in self.agents], dtype=float).reshape(-1, 2)

    # ------------------------------------------------------------------ stepping
    def step(self, command, dt: float) -> Observation:
        """Holds ``command`` (dg.Command, (vx, vy, w) body frame, or (v, w)) for dt (s)."""
        if not dt > 0.0:
            raise ValueError(f"dt must be > 0 (got {dt})")
        cmd = _command_tuple(command)
        if self._social:
            # the social agents react to the waypoint agents and the robot as of time t
            others = self._waypoint
            rp = np.array(self.robot.pose[:2])
            opos = np.array([a.position for a in others] + [rp], dtype=float)
            ovel = np.array([a.velocity for a in others] + [self.robot.world_velocity()], dtype=float)
            orad = np.array([a.radius for a in others] + [self.robot.radius], dtype=float)
            orob = np.array([False] * len(others) + [True])
            self._crowd.step(dt, opos, ovel, orad, orob, self.world)
        robot_before = np.array(self.robot.pose[:2])
        agents_before = self.agent_positions()
        for a in self._waypoint:
            a.step(dt, self._agent_rng[self._index[id(a)]])
        self.robot.step(cmd, dt)
        self.time += dt
        # Contacts at sub-instants of the step (positions interpolated linearly), so a brush
        # shorter than a planning cycle is still counted.
        robot_after, agents_after = np.array(self.robot.pose[:2]), self.agent_positions()
        motion = ((robot_after - robot_before) / dt, (agents_after - agents_before) / dt)
        n = max(1, math.ceil(dt / self.contact_interval - 1e-9))
        for j in range(1, n + 1):
            f = j / n
            self._update_contacts(robot_before + f * (robot_after - robot_before),
                                  agents_before + f * (agents_after - agents_before),
                                  motion, self.time - dt + f * dt)
        self.contact_log.remember(self.time, robot_after, motion[0], agents_after)
        self._last = self._observe()
        return self._last

    def observe(self) -> Observation:
        """The observation at the current time, without stepping (the same scan as the
        last step or reset returned)."""
        return self._last

    def _update_contacts(self, p: np.ndarray | None = None, agents: np.ndarray | None = None,
                         motion: tuple | None = None, time: float | None = None) -> None:
        """Exact disc-vs-segment and disc-vs-disc checks at robot centre ``p`` with the agents
        at ``agents`` (default: now); touching counts as contact. ``motion`` (robot and agent
        velocities over the step) and ``time`` classify agent contacts that begin here."""
        p = np.array(self.robot.pose[:2]) if p is None else p
        agents = self.agent_positions() if agents is None else agents
        r = self.robot.radius
        local = self._robot_walls.update(p)
        wall = math.inf
        if len(local.indices):
            wall = float(point_segment_distance(p, local.starts, local.ends).min()) - r
        gaps = np.full(len(self.agents), math.inf)
        if self.agents:
            d = agents - p
            gaps = np.hypot(d[:, 0], d[:, 1]) - self._radii - r
        touch_static = wall <= 0.0
        touch_agents = gaps <= 0.0
        self.static_contacts += int(touch_static and not self._touch_static)
        onsets = touch_agents & ~self._touch_agents
        self.agent_contacts += int(np.count_nonzero(onsets))
        for i in np.flatnonzero(onsets):
            v_robot, v_agents = motion if motion is not None else (np.zeros(2), np.zeros((len(agents), 2)))
            self.contact_log.onset(self.time if time is None else time, int(i), p, v_robot, agents[i], v_agents[i])
        self._touch_static, self._touch_agents = touch_static, touch_agents
        # clearance beyond the local wall set is only known to exceed its radius + margin
        far = self._robot_walls.radius + self._robot_walls.margin - r
        self._clearance = min(wall if math.isfinite(wall) else far, float(gaps.min()) if gaps.size else math.inf)

    def _observe(self) -> Observation:
        pos = self.agent_positions()
        ranges = self.lidar.ranges(self.robot.pose, self.world, pos, self._radii, self._lidar_rng)
        x, y, yaw = self.robot.pose
        vx, vy, w = self.robot.twist
        return Observation(
            time=self.time,
            scan=self.lidar.to_laser_scan(ranges),
            pose=(x, y, yaw),
            odom_pose=Pose2(np.array([x, y]), yaw),
            odom_twist=EgoMotion(np.array([vx, vy]), w),
            static_contacts=self.static_contacts,
            agent_contacts=self.agent_contacts,
            in_contact=bool(self._touch_static or self._touch_agents.any()),
            agent_positions=pos,
            agent_velocities=self.agent_velocities(),
            agent_radii=self._radii.copy(),
            ranges=ranges,
            clearance=self._clearance,
        )

    # ------------------------------------------------------------------ helpers
    def distance_to(self, goal: Sequence[float]) -> float:
        """Distance (m) from the robot centre to a world point."""
        x, y, _ = self.robot.pose
        return math.hypot(goal[0] - x, goal[1] - y)

    def goal_reached(self, goal: Sequence[float], tolerance: float = 0.3) -> bool:
        """True when the robot centre is within ``tolerance`` (m) of the world point."""
        return self.distance_to(goal) <= tolerance

    def to_body(self, points_world: np.ndarray) -> np.ndarray:
        """World points (N x 2) in the robot base frame, e.g. a goal for the planner."""
        x, y, yaw = self.robot.pose
        c, s = math.cos(yaw), math.sin(yaw)
        d = np.atleast_2d(np.asarray(points_world, dtype=float)) - (x, y)
        return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)


__all__ = ["Simulator", "Observation", "WaypointAgent", "SocialForceAgent"]
