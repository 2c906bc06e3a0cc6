"""Scenarios as data files: the paper's canonical scenarios (Experiment Two) and its three
benchmark environments (Experiment Three), rebuilt from their descriptions.

Each scenario is one YAML file next to this module (listed by :func:`list_scenarios`):

``world``
    ``boundary`` (closed polygon of the free space, drawn as walls), ``walls`` (segments
    ``[x0, y0, x1, y1]``), ``obstacles`` (solid polygons: tables, pillars, beds), or ``map``
    (an occupancy-grid YAML in map_server format, relative to the scenario file).
``robot``
    radius 0.2 m, velocity limits 1.0 m/s and 1.0 rad/s (the paper's
    :math:`v_x^{max}=v_y^{max}=\\omega_z^{max}=1.0`), acceleration limits.
``starts`` / ``goals``
    robot starts ``[x, y, yaw]`` and goals ``[x, y]``; the trials are every start with every
    goal (5 x 5 = 25 in the environments; 1 x 1 in the canonical scenarios).
``agents``
    ``type`` ``waypoint`` (the paper's open-loop pedestrians: path tracking, noise on the
    speed) or ``social_force`` (reactive); ``path`` (waypoints), or ``start`` and ``goal``
    from which the loader plans the agent's path with A* like the paper ("a path is generated
    from each agent's start to its goal which the agent subsequently tracks"); ``speed``,
    ``radius``, ``speed_noise``, ``loop`` (as ``WaypointAgent``: true closes the path, false
    - the default - walks it back and forth), ``offset`` (m along the path at t = 0).
``time_limit``
    seconds per trial (180 s in the environments).

Agents: radius 0.25 m; nominal speeds 0.5-0.9 m/s with ``speed_noise`` 0.1 (passed to
``WaypointAgent``: the simulator's noise on the tracked speed), so that speeds stay at or
below the paper's 1.0 m/s cap (the loader rejects a nominal speed above 1.0 m/s).
Canonical scenarios have no speed noise (they are demonstrations, repeatable to the step).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import yaml

from dynamic_gap.scenarios.global_path import Geometry, make_grid, plan_path

#: The scenario files, next to this module (located relative to it, so an installed
#: package and a source checkout behave alike).
DATA_DIR = Path(__file__).resolve().parent

CANONICAL = ("closing_reopening", "corridor_receding", "corridor_approaching", "intersection")
ENVIRONMENTS = ("empty", "factory", "hospital")
#: Paper's cap on robot and agent speed (m/s).
MAX_SPEED = 1.0


class ScenarioError(ValueError):
    """A scenario file that cannot be used; the message names the field and the value."""


@dataclass
class AgentSpec:
    type: str                 # "waypoint" | "social_force"
    path: np.ndarray          # waypoints (N x 2), world m
    speed: float              # nominal m/s
    radius: float = 0.25
    speed_noise: float = 0.1
    loop: bool = False        # the simulator's meaning: True closes the path, False walks it back and forth
    offset: float = 0.0       # arc length (m) along the path at which the agent starts


@dataclass
class RobotSpec:
    radius: float = 0.2
    max_linear_velocity: float = 1.0
    max_angular_velocity: float = 1.0
    max_linear_acceleration: float = 1.0
    max_angular_acceleration: float = 2.0


@dataclass
class Scenario:
    name: str
    description: str
    segments: np.ndarray            # every wall, M x 4 (boundary and solids included)
    solids: list                    # solid polygons (K x 2 arrays)
    boundary: np.ndarray | None     # free-space boundary polygon
    bounds: tuple                   # ((xmin, ymin), (xmax, ymax)) of the map
    robot: RobotSpec
    starts: np.ndarray              # S x 3 (x, y, yaw)
    goals: np.ndarray               # G x 2
    agents: list = field(default_factory=list)
    time_limit: float = 180.0
    source: Path | None = None

    @property
    def geometry(self) -> Geometry:
        return Geometry(self.segments, self.solids, self.boundary)

    def trials(self) -> list[tuple[int, int]]:
        """(start index, goal index) of every trial: every start with every goal."""
        return [(s, g) for s in range(len(self.starts)) for g in range(len(self.goals))]

    def with_agents(self, count: int | None) -> Scenario:
        """The same scenario with only its first `count` agents (None: all of them)."""
        if count is None:
            return self
        if count < 0 or count > len(self.agents):
            raise ScenarioError(f"{self.name}: agents must be in 0..{len(self.agents)} (got {count})")
        return replace(self, agents=self.agents[:count])

    def global_path(self, start_index: int, goal_index: int) -> np.ndarray:
        """Dense world path (N x 2) for a trial: straight if clear, else A* (0.1 m grid
        inflated by the robot radius)."""
        return _robot_path(self, start_index, goal_index)

    def path_from(self, position, goal_index: int) -> np.ndarray | None:
        """As global_path, from a world position (a re-plan); None when there is no path (the
        position within the robot radius of a wall)."""
        lo, hi = self.bounds
        return plan_path(self.geometry, np.asarray(position, float), self.goals[goal_index], self.robot.radius, lo, hi,
                         grid=_grid(self, self.robot.radius))

    def validate(self) -> None:
        """Raises ScenarioError if a start or goal is in collision or an agent path leaves the map."""
        geo = self.geometry
        r = self.robot.radius
        for what, pts in (("start", self.starts[:, :2]), ("goal", self.goals)):
            for i, c in enumerate(geo.clearance(pts)):
                if c <= r:
                    raise ScenarioError(f"{self.name}: {what} {i} {pts[i].tolist()} is within the robot radius "
                                        f"{r} m of an obstacle (clearance {c:.2f} m)")
        for i, a in enumerate(self.agents):
            if a.speed <= 0 or a.speed > MAX_SPEED:
                raise ScenarioError(f"{self.name}: agent {i} speed must be in (0, {MAX_SPEED}] m/s (got {a.speed})")
            dense = np.concatenate([np.linspace(p, q, 20) for p, q in zip(a.path[:-1], a.path[1:])]) \
                if len(a.path) > 1 else a.path
            c = geo.clearance(dense)
            if np.any(c < 0.0):
                bad = dense[int(np.argmin(c))].tolist()
                raise ScenarioError(f"{self.name}: agent {i} path leaves the free space at {bad}")


def scenario_from_data(data: dict) -> Scenario:
    """A scenario from the mapping a scenario file holds (built in code, e.g. by
    dynamic_gap.head_on), validated as a loaded one."""
    scenario = _parse(data, None)
    scenario.validate()
    return scenario


def list_scenarios() -> list[str]:
    """Names of the scenario files shipped with the package."""
    return sorted(p.stem for p in DATA_DIR.glob("*.yaml"))


def _polygon_segments(poly: np.ndarray) -> np.ndarray:
    return np.hstack([poly, np.roll(poly, -1, axis=0)])


def _map_segments(map_yaml: Path) -> np.ndarray:
    """Occupied cells of a map_server map, as their boundary edges (M x 4)."""
    from dynamic_gap.sim import load_map  # the simulator owns map loading

    world = load_map(str(map_yaml))
    segs = getattr(world, "segments", None)
    if segs is None:
        raise ScenarioError(f"{map_yaml}: the simulator's World has no `segments` to plan over")
    return np.asarray(segs, float).reshape(-1, 4)


def _parse(data: dict, source: Path | None) -> Scenario:
    name = str(data.get("name", source.stem if source else "scenario"))
    w = data.get("world", {})
    segs = [np.asarray(s, float).reshape(-1, 4) for s in w.get("walls", [])]
    solids = [np.asarray(p, float).reshape(-1, 2) for p in w.get("obstacles", [])]
    boundary = np.asarray(w["boundary"], float).reshape(-1, 2) if "boundary" in w else None
    if boundary is not None:
        segs.append(_polygon_segments(boundary))
    segs += [_polygon_segments(p) for p in solids]
    if "map" in w:
        base = source.parent if source else Path.cwd()
        segs.append(_map_segments(base / w["map"]))
    segments = np.vstack(segs) if segs else np.zeros((0, 4))
    if len(segments) == 0:
        raise ScenarioError(f"{name}: world has no geometry")
    pts = segments.reshape(-1, 2)
    bounds = (tuple(pts.min(axis=0)), tuple(pts.max(axis=0)))
    robot = RobotSpec(**data.get("robot", {}))
    if robot.max_linear_velocity > MAX_SPEED:
        raise ScenarioError(f"{name}: robot.max_linear_velocity must be <= {MAX_SPEED} "
                            f"(got {robot.max_linear_velocity})")
    starts = np.asarray(data["starts"], float).reshape(-1, 3)
    goals = np.asarray(data["goals"], float).reshape(-1, 2)
    scenario = Scenario(name, str(data.get("description", "")).strip(), segments, solids, boundary, bounds,
                        robot, starts, goals, [], float(data.get("time_limit", 180.0)), source)
    defaults = dict(data.get("agent_defaults", {}))
    for i, raw in enumerate(data.get("agents", []) or []):
        a = {**defaults, **raw}
        kind = a.get("type", "waypoint")
        if kind not in ("waypoint", "social_force"):
            raise ScenarioError(f"{name}: agent {i} type must be waypoint or social_force (got {kind!r})")
        radius = float(a.get("radius", 0.25))
        if "path" in a:
            path = np.asarray(a["path"], float).reshape(-1, 2)
        elif "start" in a and "goal" in a:
            path = _agent_path(scenario, tuple(a["start"]), tuple(a["goal"]), radius)
            if path is None:
                raise ScenarioError(f"{name}: agent {i} has no path from {a['start']} to {a['goal']}")
        else:
            raise ScenarioError(f"{name}: agent {i} needs `path` or `start` and `goal`")
        scenario.agents.append(AgentSpec(kind, path, float(a.get("speed", 0.8)), radius,
                                          float(a.get("speed_noise", 0.1)), bool(a.get("loop", False)),
                                          float(a.get("offset", 0.0))))
    return scenario


#: Occupancy grids already built in this process, by scenario file and inflation radius.
_GRIDS: dict = {}


def _grid(scenario: Scenario, radius: float):
    key = (scenario.name, str(scenario.source), round(radius, 6))
    if key not in _GRIDS:
        lo, hi = scenario.bounds
        _GRIDS[key] = make_grid(scenario.geometry, lo, hi, radius)
    return _GRIDS[key]


def _agent_path(scenario: Scenario, start, goal, radius: float) -> np.ndarray | None:
    lo, hi = scenario.bounds
    return plan_path(scenario.geometry, start, goal, radius, lo, hi, simplify=True, grid=_grid(scenario, radius))


#: Robot paths already planned in this process, by scenario file, start, goal and radius.
_PATHS: dict = {}


def _robot_path(scenario: Scenario, s: int, g: int) -> np.ndarray:
    key = (scenario.name, str(scenario.source), s, g, scenario.robot.radius)
    if key not in _PATHS:
        lo, hi = scenario.bounds
        path = plan_path(scenario.geometry, scenario.starts[s, :2], scenario.goals[g], scenario.robot.radius, lo, hi,
                         grid=_grid(scenario, scenario.robot.radius))
        if path is None:
            raise ScenarioError(f"{scenario.name}: no path from start {s} to goal {g}")
        _PATHS[key] = path
    return _PATHS[key]


@functools.lru_cache(maxsize=64)
def _load_cached(path: str) -> Scenario:
    p = Path(path)
    with open(p) as f:
        return _parse(yaml.safe_load(f), p)


def load_scenario(name_or_path: str | Path, agents: int | None = None) -> Scenario:
    """A scenario by name (a file shipped with the package) or by path to a YAML file,
    with its first `agents` agents (None: all)."""
    p = Path(name_or_path)
    if not p.suffix:
        p = DATA_DIR / f"{name_or_path}.yaml"
    if not p.exists():
        raise ScenarioError(f"no scenario {str(name_or_path)!r} (shipped: {', '.join(list_scenarios())})")
    return _load_cached(str(p.resolve())).with_agents(agents)


__all__ = ["Scenario", "AgentSpec", "RobotSpec", "ScenarioError", "load_scenario", "list_scenarios",
           "CANONICAL", "ENVIRONMENTS", "MAX_SPEED", "DATA_DIR"]
