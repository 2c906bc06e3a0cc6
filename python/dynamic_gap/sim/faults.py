"""A fault layer between the simulator and the planner: what real sensors and transports do
to a planner's inputs, injected into a trial (``run_trial(..., faults=FaultLayer(...))``).

Sensor faults change the observation the simulator returns (the ground truth the benchmark
scores is untouched): range noise and outliers, a partial field of view, odometry jumps,
and an agent appearing inside the robot's inflation radius (a real body: it is cast into the
scan and touching it counts as an agent collision). Transport faults sit in front of
``Planner.update``: a dropped scan means no planning cycle (the node plans on scan arrival)
and the previous command is held, at most ``max_hold`` cycles and then zero (a node's
command watchdog); a delayed scan reaches the planner ``cycles`` cycles late, with its
odometry, path and stamp of that time (the planner sees the past, the robot moves now).

Every fault draws from one generator seeded by the layer's seed, so a trial with faults
is as reproducible as one without.

    layer = FaultLayer([ScanNoise(0.05, outlier_probability=0.02)], seed=3)
    metrics = run_trial(scenario, 0, 0, "dgap+", "holonomic", faults=layer)
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from dynamic_gap._core import Command, LaserScan, Pose2


# ------------------------------------------------------------------------ sensor faults
@dataclass(frozen=True)
class ScanNoise:
    """Gaussian noise of ``std`` (m) on every finite return, and outliers: each beam with
    ``outlier_probability`` becomes NaN, 0 (below range_min), +inf or a spurious return at
    a uniform range in [range_min, range_max)."""

    std: float = 0.05
    outlier_probability: float = 0.0

    def observe(self, obs, rng, layer):
        scan = obs.scan
        r = np.asarray(scan.ranges, dtype=float).copy()
        finite = np.isfinite(r)
        r[finite] += rng.normal(0.0, self.std, int(finite.sum()))
        out = rng.random(r.size) < self.outlier_probability
        k = int(out.sum())
        if k:
            kind = rng.integers(0, 4, k)
            spurious = rng.uniform(scan.range_min, scan.range_max, k)
            r[out] = np.choose(kind, [np.full(k, np.nan), np.zeros(k), np.full(k, np.inf), spurious])
        return dataclasses.replace(obs, scan=_scan_like(scan, r.tolist()), ranges=r)


@dataclass(frozen=True)
class PartialFieldOfView:
    """Only the beams within ``fov``/2 of the sensor's forward axis (rad) are delivered: a
    partial scan whose angle_min is the first kept beam's bearing."""

    fov: float = math.radians(180.0)

    def observe(self, obs, rng, layer):
        scan = obs.scan
        r = np.asarray(scan.ranges, dtype=float)
        bearings = scan.angle_min + scan.angle_increment * np.arange(r.size)
        wrapped = (bearings + math.pi) % (2 * math.pi) - math.pi
        keep = np.flatnonzero(np.abs(wrapped) <= 0.5 * self.fov + 1e-12)
        # contiguous in beam order: start at the first kept beam after a dropped one
        order = np.argsort(wrapped[keep], kind="stable")
        idx = keep[order]
        kept = r[idx]
        out = LaserScan(float(wrapped[idx[0]]), scan.angle_increment, scan.range_min, scan.range_max,
                        kept.tolist())
        return dataclasses.replace(obs, scan=out, ranges=kept)


@dataclass(frozen=True)
class OdometryJumps:
    """Every ``period`` seconds the odometry pose jumps (a wheel slip, an odometry reset, a
    filter's correction): by ``distance`` (m) in a random direction and by +/- ``yaw`` (rad),
    kept from then on. The odometry stays self-consistent, as a real one integrating from
    its jumped pose does: the reported pose is J * true pose for a rigid transform J, so the
    robot's later motion turns with its reported heading. (Adding the offsets to position and
    yaw separately made an odometry whose position moved sideways to its own heading.) The
    twist is untouched."""

    period: float = 5.0
    distance: float = 0.5
    yaw: float = 0.3

    def observe(self, obs, rng, layer):
        state = layer.state.setdefault(id(self), {"jump": (0.0, 0.0, 0.0), "next": self.period})
        x, y, th = obs.odom_pose.position[0], obs.odom_pose.position[1], obs.odom_pose.yaw
        while obs.time >= state["next"] - 1e-9:
            rx, ry, rth = _compose(state["jump"], (x, y, th))  # reported before this jump
            heading = rng.uniform(-math.pi, math.pi)
            jumped = (rx + self.distance * math.cos(heading), ry + self.distance * math.sin(heading),
                      rth + self.yaw * rng.choice([-1.0, 1.0]))
            state["jump"] = _compose(jumped, _inverse((x, y, th)))
            state["next"] += self.period
        rx, ry, rth = _compose(state["jump"], (x, y, th))
        return dataclasses.replace(obs, odom_pose=Pose2(np.array([rx, ry]), rth))


@dataclass(frozen=True)
class PopUpAgent:
    """At ``at_time`` (s) a disc of ``radius`` (m) appears at ``bearing`` (rad, robot frame)
    with its surface ``depth`` of the way into the inflated radius (0: at r_infl, 1: on the
    robot's surface), and stands there for ``duration`` (s). It is a real body: cast into the
    scan, and touching it counts as an agent collision (its own rising edges)."""

    at_time: float = 2.0
    bearing: float = math.radians(30.0)
    depth: float = 0.5
    radius: float = 0.25
    duration: float = 3.0

    def observe(self, obs, rng, layer):
        state = layer.state.setdefault(id(self), {"centre": None, "touching": False, "contacts": 0})
        if obs.time < self.at_time - 1e-9 or obs.time > self.at_time + self.duration + 1e-9:
            if state["contacts"]:
                obs = dataclasses.replace(obs, agent_contacts=obs.agent_contacts + state["contacts"])
            return obs
        x, y, yaw = obs.pose
        if state["centre"] is None:
            r_robot = layer.robot_radius
            r_infl = r_robot * layer.inflation_ratio
            surface = r_infl - self.depth * (r_infl - r_robot)
            d = surface + self.radius
            state["centre"] = np.array([x + d * math.cos(yaw + self.bearing), y + d * math.sin(yaw + self.bearing)])
        centre = state["centre"]
        touching = bool(np.hypot(*(centre - (x, y))) <= self.radius + layer.robot_radius)
        state["contacts"] += int(touching and not state["touching"])
        state["touching"] = touching
        ranges = _cast_disc(obs, layer.sensor_pose(obs.pose), centre, self.radius)
        return dataclasses.replace(obs, scan=_scan_like(obs.scan, ranges.tolist()), ranges=ranges,
                                   agent_contacts=obs.agent_contacts + state["contacts"],
                                   in_contact=obs.in_contact or touching)


# --------------------------------------------------------------------- transport faults
@dataclass(frozen=True)
class DropScans:
    """Each cycle, with ``probability``, a burst of ``burst`` scans is lost: no planning
    cycle runs for them and the previous command is held (see the module docstring)."""

    probability: float = 0.2
    burst: int = 1

    def deliver(self, inp, rng, layer):
        state = layer.state.setdefault(id(self), {"left": 0})
        if state["left"] == 0 and rng.random() < self.probability:
            state["left"] = self.burst
        if state["left"] > 0:
            state["left"] -= 1
            return None
        return inp


@dataclass(frozen=True)
class DelayScans:
    """Every input reaches the planner ``cycles`` cycles late (a sensor or network latency
    of cycles / rate seconds); nothing is delivered before the first one arrives."""

    cycles: int = 2

    def deliver(self, inp, rng, layer):
        queue = layer.state.setdefault(id(self), [])
        queue.append(inp)
        return queue.pop(0) if len(queue) > self.cycles else None


# --------------------------------------------------------------------------- the layer
class FaultLayer:
    """Applies ``faults`` (sensor faults have ``observe``, transport faults ``deliver``) in
    the given order. ``attach(sim, planner)`` returns the wrapped pair a trial uses."""

    def __init__(self, faults=(), seed: int = 0, max_hold: int = 5):
        self.faults = list(faults)
        self.seed = int(seed)
        self.max_hold = int(max_hold)
        self.rng = np.random.default_rng(self.seed)
        self.state: dict = {}
        self.robot_radius = 0.2
        self.inflation_ratio = 1.5
        self.sensor_pose = lambda pose: tuple(pose)
        self.dropped = 0  # planning cycles that did not run (dropped or not yet delivered)

    def attach(self, sim, planner):
        self.robot_radius = float(sim.robot.radius)
        self.inflation_ratio = float(planner.config.robot.inflation_ratio)
        self.sensor_pose = sim.lidar.sensor_pose
        return FaultySimulator(sim, self), FaultyPlanner(planner, self)

    @property
    def popup_contacts(self) -> int:
        """Contacts with pop-up agents so far (they are also in the agent collisions)."""
        return sum(s["contacts"] for s in self.state.values() if isinstance(s, dict) and "contacts" in s)

    def observe(self, obs):
        for f in self.faults:
            if hasattr(f, "observe"):
                obs = f.observe(obs, self.rng, self)
        return obs

    def deliver(self, inp):
        for f in self.faults:
            if inp is not None and hasattr(f, "deliver"):
                inp = f.deliver(inp, self.rng, self)
        return inp


class FaultySimulator:
    """The simulator as the planner's sensors see it (``observe`` and ``step``)."""

    def __init__(self, sim, layer: FaultLayer):
        self.sim, self.layer = sim, layer
        self._last = layer.observe(sim.observe())

    def observe(self):
        return self._last

    def step(self, command, dt: float):
        self._last = self.layer.observe(self.sim.step(command, dt))
        return self._last

    def __getattr__(self, name):
        return getattr(self.sim, name)


@dataclass
class HeldOutput:
    """What a cycle without a delivered scan returns: the held command, or zero."""

    command: Command
    status: object = None
    reason: str = "no scan delivered this cycle: previous command held"


class FaultyPlanner:
    """``update`` through the transport faults; a cycle whose input is not delivered holds
    the previous command (at most max_hold cycles, then zero)."""

    def __init__(self, planner, layer: FaultLayer):
        self.planner, self.layer = planner, layer
        self._last_command = Command()
        self._held = 0

    def update(self, inp):
        delivered = self.layer.deliver(inp)
        if delivered is None:
            self.layer.dropped += 1
            self._held += 1
            if self._held > self.layer.max_hold:
                self._last_command = Command()
            return HeldOutput(self._last_command)
        out = self.planner.update(delivered)
        self._held = 0
        self._last_command = out.command
        return out

    def __getattr__(self, name):
        return getattr(self.planner, name)


# ---------------------------------------------------------------------------- helpers
def _compose(a, b):
    """a * b for planar poses (x, y, yaw)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def _inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-(c * a[0] + s * a[1]), s * a[0] - c * a[1], -a[2])


def _scan_like(scan, ranges) -> LaserScan:
    return LaserScan(scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max, ranges)


def _cast_disc(obs, sensor_pose, centre, radius) -> np.ndarray:
    """The observation's ranges with a disc added (exact ray/disc intersection)."""
    scan = obs.scan
    r = np.asarray(scan.ranges, dtype=float).copy()
    sx, sy, syaw = sensor_pose
    b = syaw + scan.angle_min + scan.angle_increment * np.arange(r.size)
    u = np.stack([np.cos(b), np.sin(b)], axis=1)
    c = np.asarray(centre, float) - (sx, sy)
    proj = u @ c
    disc = proj * proj - (c @ c - radius * radius)
    root = np.sqrt(np.maximum(disc, 0.0))
    t = np.where(proj - root > 0.0, proj - root, proj + root)
    hit = (disc >= 0.0) & (t > 0.0) & (t < scan.range_max)
    r[hit] = np.fmin(r[hit], t[hit])  # fmin: a NaN or +inf reading gives way to the disc
    return r


__all__ = ["FaultLayer", "ScanNoise", "PartialFieldOfView", "OdometryJumps", "PopUpAgent",
           "DropScans", "DelayScans", "FaultySimulator", "FaultyPlanner"]
