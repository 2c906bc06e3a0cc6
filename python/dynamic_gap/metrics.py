"""Per-trial metrics of the benchmarks [paper: Experiment Three, Simulation Benchmarking;
Experiment Five, Social Compliance].

Outcome, from two facts: did the robot reach the goal before the time limit, and did it
register any collision (static or agent) during the trial:

==================  =============  ==================
outcome             reached goal   collided
==================  =============  ==================
``success``         yes            no
``timeout``         no             no
``failed``          yes            yes
``failed_timeout``  no             yes
==================  =============  ==================

(the paper: "Trials in which the planner reaches the goal under the time limit but sustains
collisions are treated as failed"; collisions do not end a trial, as in Arena-Rosnav.)

Other metrics:

* collisions: rising edges of contact (touching -> count one, until contact ends), split
  into static geometry and agents, as the simulator counts them.
* time to goal (s): simulated time at which the planner reports GOAL_REACHED; None if not
  reached. Benchmarks average it over successful trials, as the paper's plots do.
* path length (m): sum of the robot's displacements between cycles.
* time in personal space (s): personal space is the paper's "circle region surrounding the
  human with a radius of 0.5 m" (about the agent's centre); the robot is in it while its
  body (disc of the robot radius) overlaps that circle, i.e. while
  ``|p_robot - p_agent| < 0.5 + robot_radius``. Time counted once per cycle however many
  agents, integrated over cycle durations. Benchmarks average it over successful trials
  (the paper's social-compliance plot uses successful trials only).
* minimum distance to agents (m): smallest surface-to-surface distance robot-agent
  (``|p_robot - p_agent| - r_robot - r_agent``; negative when overlapping).
* planner time per cycle (s): wall-clock duration of ``Planner.update``, mean and max.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from dynamic_gap.sim.contacts import summarize_contacts

OUTCOMES = ("success", "timeout", "failed", "failed_timeout")
#: Radius of the personal space about an agent's centre (m) [paper: Experiment Five].
PERSONAL_SPACE_RADIUS = 0.5


def classify(reached: bool, collisions: int) -> str:
    """The paper's outcome class of a trial (see the module docstring)."""
    if reached:
        return "failed" if collisions > 0 else "success"
    return "failed_timeout" if collisions > 0 else "timeout"


@dataclass
class TrialMetrics:
    outcome: str
    reached: bool
    time: float                          # simulated time when the trial ended (s)
    time_to_goal: float | None           # s, None if not reached
    static_collisions: int
    agent_collisions: int
    path_length: float                   # m
    time_in_personal_space: float        # s
    min_agent_distance: float | None     # m surface to surface, None with no agents
    mean_planner_time: float             # s per cycle
    max_planner_time: float              # s
    cycles: int
    # onsets of agent contacts, classified (dynamic_gap.sim.contacts.AgentContact.to_dict)
    agent_contact_events: list = field(default_factory=list)

    @property
    def collisions(self) -> int:
        return self.static_collisions + self.agent_collisions

    def to_dict(self) -> dict:
        d = asdict(self)
        d["collisions"] = self.collisions
        return d


@dataclass
class TrialRecorder:
    """Accumulates one trial, one call of :meth:`record` per planning cycle."""

    robot_radius: float
    agent_radii: np.ndarray
    personal_space: float = PERSONAL_SPACE_RADIUS
    _last_time: float | None = None
    _last_xy: np.ndarray | None = None
    _in_space: bool = False
    path_length: float = 0.0
    time_in_personal_space: float = 0.0
    min_agent_distance: float = math.inf
    static_collisions: int = 0
    agent_collisions: int = 0
    planner_times: list = field(default_factory=list)

    def record(self, time: float, xy, agent_positions=None, static_contacts: int | None = None,
               agent_contacts: int | None = None, planner_time: float | None = None) -> None:
        """One cycle at `time` (s): robot position, agents' positions (N x 2), the
        simulator's cumulative contact counts, and the planner's duration this cycle (s).

        The interval since the previous cycle counts as in personal space if the robot was
        in it at the previous cycle (left-endpoint rule)."""
        xy = np.asarray(xy, float)[:2]
        if self._last_time is not None:
            if self._in_space:
                self.time_in_personal_space += time - self._last_time
            self.path_length += float(np.linalg.norm(xy - self._last_xy))
        self._last_time, self._last_xy = time, xy
        agents = np.asarray(agent_positions if agent_positions is not None else [], float).reshape(-1, 2)
        if len(agents):
            centre = np.linalg.norm(agents - xy, axis=1)
            radii = np.broadcast_to(np.asarray(self.agent_radii, float), centre.shape)
            self.min_agent_distance = min(self.min_agent_distance,
                                          float(np.min(centre - self.robot_radius - radii)))
            self._in_space = bool(np.any(centre < self.personal_space + self.robot_radius))
        else:
            self._in_space = False
        if static_contacts is not None:
            self.static_collisions = int(static_contacts)
        if agent_contacts is not None:
            self.agent_collisions = int(agent_contacts)
        if planner_time is not None:
            self.planner_times.append(float(planner_time))

    def finish(self, reached: bool, time: float, contact_events: list | None = None) -> TrialMetrics:
        """The trial's metrics; `time` is when it ended (goal reached, or the time limit);
        `contact_events` the simulator's classified agent-contact onsets (dicts)."""
        collisions = self.static_collisions + self.agent_collisions
        pt = np.asarray(self.planner_times, float)
        return TrialMetrics(
            outcome=classify(reached, collisions),
            reached=reached,
            time=float(time),
            time_to_goal=float(time) if reached else None,
            static_collisions=self.static_collisions,
            agent_collisions=self.agent_collisions,
            path_length=self.path_length,
            time_in_personal_space=self.time_in_personal_space,
            min_agent_distance=None if math.isinf(self.min_agent_distance) else self.min_agent_distance,
            mean_planner_time=float(pt.mean()) if len(pt) else 0.0,
            max_planner_time=float(pt.max()) if len(pt) else 0.0,
            cycles=len(pt),
            agent_contact_events=list(contact_events or []),
        )


def wilson_interval(successes: int, trials: int, z: float = 1.959964) -> tuple[float, float]:
    """95 % Wilson score interval of a binomial proportion (``z`` = 1.96): unlike the normal
    approximation it stays inside [0, 1] and is honest at 0 or all successes."""
    if trials <= 0:
        return (0.0, 1.0)
    p = successes / trials
    z2 = z * z
    centre = (p + z2 / (2 * trials)) / (1 + z2 / trials)
    half = z * math.sqrt(p * (1 - p) / trials + z2 / (4 * trials * trials)) / (1 + z2 / trials)
    # exact ends at 0 and n successes (rounding would leave 1 - 1e-16)
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == trials else min(1.0, centre + half)
    return (lo, hi)


def summarize(trials: list[TrialMetrics]) -> dict:
    """The benchmark row of a group of trials: outcome and collision counts (trials; the
    ``*_events`` keys count contact events over all trials), means over successful trials of
    time to goal and time in personal space."""
    counts = {k: sum(t.outcome == k for t in trials) for k in OUTCOMES}
    ok = [t for t in trials if t.outcome == "success"]

    def mean(values):
        values = [v for v in values if v is not None]
        return float(np.mean(values)) if values else None

    return {
        "trials": len(trials),
        **counts,
        "success_ci95": list(wilson_interval(counts["success"], len(trials))),
        # trials with at least one contact (the "counts are trials"), then events
        "collisions": sum(t.collisions > 0 for t in trials),
        "static_collisions": sum(t.static_collisions > 0 for t in trials),
        "agent_collisions": sum(t.agent_collisions > 0 for t in trials),
        "collision_events": sum(t.collisions for t in trials),
        "static_collision_events": sum(t.static_collisions for t in trials),
        "agent_collision_events": sum(t.agent_collisions for t in trials),
        "mean_time_to_goal": mean(t.time_to_goal for t in ok),
        "time_in_personal_space": mean(t.time_in_personal_space for t in ok),
        "mean_path_length": mean(t.path_length for t in ok),
        "min_agent_distance": min((t.min_agent_distance for t in trials if t.min_agent_distance is not None),
                                  default=None),
        "mean_planner_time": mean(t.mean_planner_time for t in trials),
        "collisions_per_failed_trial": [t.collisions for t in trials if t.collisions > 0],
        **summarize_contacts([e for t in trials for e in t.agent_contact_events]),
    }
