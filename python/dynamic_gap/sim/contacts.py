"""Who hit whom: each robot-agent contact classified at its onset.

A contact is *drove_into* when the robot's velocity toward the agent at the onset exceeds
``DROVE_INTO_SPEED`` (0.1 m/s), else *struck* (the robot stood, turned away or backed off and
was walked into). Besides the class, the onset records the robot's speed, the agent's speed
toward the robot and the robot's largest speed toward the agent over the preceding second
(``LOOKBACK``): a struck robot that was still closing half a second earlier evaded too late.
Velocities are the mean over the simulator step in which the contact began.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import asdict, dataclass

import numpy as np

#: robot speed toward the agent (m/s) above which a contact is the robot's doing
DROVE_INTO_SPEED = 0.1
#: how far back (s) the robot's largest approach speed is looked for
LOOKBACK = 1.0
CONTACT_CLASSES = ("drove_into", "struck")


@dataclass(frozen=True)
class AgentContact:
    time: float                # s, sub-instant of the onset
    agent: int                 # index of the agent in the simulator
    robot_speed: float         # |v_robot| (m/s)
    robot_toward: float        # v_robot . u, u the unit vector robot -> agent (m/s)
    agent_toward: float        # v_agent . (-u) (m/s)
    robot_toward_max_1s: float  # max of robot_toward over the preceding LOOKBACK (m/s)

    @property
    def kind(self) -> str:
        return "drove_into" if self.robot_toward > DROVE_INTO_SPEED else "struck"

    def to_dict(self) -> dict:
        return {**asdict(self), "kind": self.kind}


def toward(velocity: np.ndarray, origin: np.ndarray, target: np.ndarray) -> float:
    """Component of ``velocity`` along the unit vector origin -> target (0 if they coincide)."""
    d = np.asarray(target, float) - np.asarray(origin, float)
    n = math.hypot(d[0], d[1])
    return float(np.dot(velocity, d) / n) if n > 0.0 else 0.0


class ContactLog:
    """The simulator's record of contact onsets, with the last second of motion it needs."""

    def __init__(self) -> None:
        self.events: list[AgentContact] = []
        self._history: deque = deque()  # (time, robot position, robot velocity, agent positions)

    def remember(self, time: float, robot: np.ndarray, robot_velocity: np.ndarray, agents: np.ndarray) -> None:
        """The state at the end of a step; entries older than LOOKBACK are dropped."""
        self._history.append((time, robot.copy(), robot_velocity.copy(), agents.copy()))
        while self._history and self._history[0][0] < time - LOOKBACK - 1e-9:
            self._history.popleft()

    def onset(self, time: float, agent: int, robot: np.ndarray, robot_velocity: np.ndarray,
              agent_position: np.ndarray, agent_velocity: np.ndarray) -> None:
        now = toward(robot_velocity, robot, agent_position)
        earlier = [toward(v, p, a[agent]) for t, p, v, a in self._history if t >= time - LOOKBACK - 1e-9]
        self.events.append(AgentContact(
            time=float(time), agent=int(agent), robot_speed=float(np.hypot(*robot_velocity)),
            robot_toward=now, agent_toward=toward(agent_velocity, agent_position, robot),
            robot_toward_max_1s=max([now, *earlier])))


def summarize_contacts(events: list[dict]) -> dict:
    """Benchmark-row keys: counts per class and medians at the onset (None without contacts)."""
    def median(key):
        values = [e[key] for e in events]
        return float(np.median(values)) if values else None

    return {
        **{f"contacts_{k}": sum(e["kind"] == k for e in events) for k in CONTACT_CLASSES},
        "contact_median_robot_speed": median("robot_speed"),
        "contact_median_robot_toward": median("robot_toward"),
        "contact_median_agent_toward": median("agent_toward"),
        "contact_median_robot_toward_max_1s": median("robot_toward_max_1s"),
    }


__all__ = ["AgentContact", "ContactLog", "CONTACT_CLASSES", "DROVE_INTO_SPEED", "LOOKBACK", "summarize_contacts",
           "toward"]
