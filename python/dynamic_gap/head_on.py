"""A person walking straight at the robot, and the physical bound on getting out of the way.

Issue 12's evasion cases: the robot starts at rest at the origin, facing +x, with its goal
5 m ahead; one person who does not give way walks a straight line through the robot's start
at a constant speed (no speed noise), from a given bearing and distance. Three settings:

- ``open_room``: nothing within 10 m but the person;
- ``corridor``: a 3 m wide corridor along x, the person walking down its centre line;
- ``doorway``: a wall across x = 1.5 m with a 1.2 m door on the robot's path; the person
  walks through the door at the robot (it fills the door: nobody passes it there).

Whether a contact can be avoided at all is decided by :func:`escape_exists`, from first
principles and independently of the planner: the robot stands still for a reaction time,
then holds one of a family of open-loop manoeuvres (straight runs in 16 directions for the
holonomic robot; arcs forward and backward then straight runs for the differential drive,
each stopped after a chosen time), driven through the simulator's own velocity and
acceleration limits; the case is *escapable* when one of them keeps a clearance margin from
the person and from every wall until the person has walked its whole line. The family is
not exhaustive, so the bound is sufficient, not tight: a case it calls unescapable may still
have an escape, and is reported, not judged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import product

import numpy as np

from dynamic_gap.scenarios import Scenario, scenario_from_data
from dynamic_gap.sim.robot import Robot

SETTINGS = ("open_room", "corridor", "doorway")
#: The person's radius and the robot's (m), as the benchmark environments.
PERSON_RADIUS = 0.25
ROBOT = {"radius": 0.2, "max_linear_velocity": 1.0, "max_angular_velocity": 1.0,
         "max_linear_acceleration": 1.0, "max_angular_acceleration": 2.0}
#: Time the bound lets the robot stand still before its manoeuvre starts (s): five planning
#: cycles at 10 Hz, for the person's track to converge and a plan to be made.
REACTION_TIME = 0.5
#: Clearance an escape must keep from the person and the walls (m): the planner's
#: inflation margin, r_infl - r = (1.5 - 1) 0.2 m.
CLEARANCE_MARGIN = 0.1
#: Where the robot's goal is (m, world frame).
GOAL = (5.0, 0.0)
#: The door: wall at x = DOOR_X, opening |y| < DOOR_HALF_WIDTH (m).
DOOR_X, DOOR_HALF_WIDTH = 1.5, 0.6
CORRIDOR_HALF_WIDTH = 1.5


@dataclass(frozen=True)
class HeadOnCase:
    """One person walking at the robot: the setting, the bearing it comes from in the robot's
    frame (deg, 0 = straight ahead), its speed (m/s) and its start distance (m)."""

    setting: str
    bearing: float
    speed: float
    distance: float

    @property
    def name(self) -> str:
        return f"{self.setting}_b{self.bearing:+.0f}_v{self.speed:.2f}_d{self.distance:.1f}"

    @property
    def start(self) -> np.ndarray:
        b = math.radians(self.bearing)
        return self.distance * np.array([math.cos(b), math.sin(b)])

    @property
    def velocity(self) -> np.ndarray:
        return -self.speed * self.start / self.distance

    @property
    def duration(self) -> float:
        """Time the person walks: through the robot's start and as far again (s)."""
        return 2.0 * self.distance / self.speed

    def person_at(self, t: np.ndarray) -> np.ndarray:
        """The person's centre at times t (len(t) x 2), standing at its end after duration."""
        t = np.clip(np.asarray(t, float), 0.0, self.duration)
        return self.start + t[:, None] * self.velocity

    def scenario(self) -> Scenario:
        end = -self.start
        data = {
            "name": self.name,
            "description": "a person walking straight at the robot (dynamic_gap.head_on)",
            "time_limit": round(self.duration, 6),
            "robot": ROBOT,
            "starts": [[0.0, 0.0, 0.0]],
            "goals": [list(GOAL)],
            "world": _world(self.setting),
            "agents": [{"type": "waypoint", "path": [self.start.tolist(), end.tolist()], "speed": self.speed,
                        "radius": PERSON_RADIUS, "speed_noise": 0.0, "loop": False}],
        }
        return scenario_from_data(data)


def _world(setting: str) -> dict:
    if setting == "open_room":
        return {"boundary": [[-10, -10], [10, -10], [10, 10], [-10, 10]]}
    if setting == "corridor":
        h = CORRIDOR_HALF_WIDTH
        return {"boundary": [[-10, -h], [10, -h], [10, h], [-10, h]]}
    if setting == "doorway":
        d = DOOR_HALF_WIDTH
        return {"boundary": [[-10, -10], [10, -10], [10, 10], [-10, 10]],
                "walls": [[DOOR_X, -10, DOOR_X, -d], [DOOR_X, d, DOOR_X, 10]]}
    raise ValueError(f"setting must be one of {', '.join(SETTINGS)} (got {setting!r})")


def default_cases() -> list[HeadOnCase]:
    """The evasion cases of issue 12: every setting, bearings the setting allows, speeds up
    to 1 m/s, the person first seen 1.5 m, 2.5 m and 4 m away (centre to centre; from 1.5 m
    at 1 m/s no manoeuvre of the bound's family escapes, so both sides of the bound occur)."""
    speeds, distances = (0.5, 0.75, 1.0), (1.5, 2.5, 4.0)
    bearings = {"open_room": (0.0, 45.0, 90.0, 135.0, 180.0), "corridor": (0.0, 180.0),
                "doorway": (0.0, 15.0, -15.0)}
    return [HeadOnCase(s, b, v, d) for s in SETTINGS for b in bearings[s] for v in speeds for d in distances]


# ---------------------------------------------------------------------- the physical bound
def _manoeuvres(robot: str):
    """Body-frame commands (vx, vy, w) of the first phase, its duration (s), and the command
    after it (None: hold the first), then the time at which the robot stops (s, inf: never)."""
    v, w = ROBOT["max_linear_velocity"], ROBOT["max_angular_velocity"]
    stops = (0.5, 1.0, 1.5, 2.0, 3.0, math.inf)
    if robot == "holonomic":
        for k, scale, stop in product(range(16), (0.5, 1.0), stops):
            a = 2.0 * math.pi * k / 16
            cmd = (scale * v * math.cos(a), scale * v * math.sin(a), 0.0)
            yield cmd, math.inf, None, stop
        return
    for vs, ws, turn in product((-1.0, -0.5, 0.5, 1.0), (-1.0, -0.5, 0.0, 0.5, 1.0), (0.5, 1.0, 1.5, 2.0)):
        if ws == 0.0 and turn != 0.5:
            continue  # a straight run does not depend on the turn's length
        for stop in stops:
            yield (vs * v, 0.0, ws * w), turn, (vs * v, 0.0, 0.0), turn + stop


def _robot_path(robot: str, manoeuvre, duration: float, dt: float) -> np.ndarray:
    """The robot's centre every dt over duration under a manoeuvre, after REACTION_TIME at rest."""
    first, turn, then, stop = manoeuvre
    bot = Robot(robot, **ROBOT)
    out = [bot.pose[:2]]
    t = 0.0
    while t < duration - 1e-9:
        since = t - REACTION_TIME
        if since < 0.0 or since >= stop:
            cmd = (0.0, 0.0, 0.0)
        elif since < turn or then is None:
            cmd = first
        else:
            cmd = then
        bot.step(cmd, dt)
        t += dt
        out.append(bot.pose[:2])
    return np.asarray(out)


def escape_exists(case: HeadOnCase, robot: str, dt: float = 0.05) -> bool:
    """True when some manoeuvre of the family keeps CLEARANCE_MARGIN from the person and the
    walls over the whole walk: a contact is avoidable by physics alone."""
    geometry = case.scenario().geometry
    times = np.arange(0, int(round(case.duration / dt)) + 1) * dt
    person = case.person_at(times)
    need = ROBOT["radius"] + CLEARANCE_MARGIN
    for m in _manoeuvres(robot):
        path = _robot_path(robot, m, times[-1], dt)[: len(times)]
        if np.min(np.hypot(*(path - person).T)) - PERSON_RADIUS < need:
            continue
        if np.min(geometry.clearance(path)) >= need:
            return True
    return False


# ---------------------------------------------------------------------- the planner's runs
@dataclass(frozen=True)
class HeadOnResult:
    case: HeadOnCase
    robot: str
    seed: int
    escapable: bool
    contacts: int              # robot-person contacts (onsets)
    static_contacts: int
    min_distance: float        # m, surface to surface
    reached: bool

    @property
    def touched(self) -> bool:
        return self.contacts > 0 or self.static_contacts > 0


def run_case(case: HeadOnCase, robot: str, seed: int, planner: str = "dgap+",
             escapable: bool | None = None) -> HeadOnResult:
    """One closed-loop trial of the case (the benchmark's trial loop and simulator)."""
    from dynamic_gap.trial import run_trial

    m = run_trial(case.scenario(), 0, 0, planner, robot, seed)
    ok = escape_exists(case, robot) if escapable is None else escapable
    return HeadOnResult(case, robot, seed, ok, m.agent_collisions, m.static_collisions,
                        float(m.min_agent_distance if m.min_agent_distance is not None else math.inf), m.reached)
