"""What ``sim_node`` does, without ROS: the simulator of one scenario trial stepped at a
fixed physics step, the last velocity command held until it times out, and the schedule of
what is due for publication after each step (clock every step, scan and odometry at their
rates, contact counts on change and at 1 Hz, the goal flag when it turns true).

Every time here is simulated time (s): the command timeout too, so a run at any real-time
factor behaves as the same run at 1.0 would (given the same commands at the same sim times).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from dynamic_gap.sim.robot import MODELS

#: Contact counts are re-published this often (sim s) even when they did not change.
CONTACT_REPUBLISH_PERIOD = 1.0


class SimSettingsError(ValueError):
    """A sim_node parameter that cannot be used; the message names it and its value."""


@dataclass(frozen=True)
class SimSettings:
    """The node's private parameters (README: "ROS: simulator node and launch files")."""

    scenario: str = "intersection"
    trial: int = 0
    robot: str = "holonomic"
    agents: bool = True
    seed: int = 0
    step: float = 0.02              # physics step (s)
    scan_rate: float = 10.0         # Hz
    odom_rate: float = 50.0         # Hz
    real_time_factor: float = 1.0   # sim s per wall s; 0 = as fast as possible
    cmd_timeout: float = 0.5        # s without cmd_vel -> zero command
    goal_tolerance: float = 0.3     # m (looser than the planner's goal.xy_tolerance 0.2)
    wait_for_planner: bool = False  # keep time at 0 until cmd_vel has a publisher
    lockstep: bool = False          # after each scan, wait for the next cmd_vel before stepping on
    lockstep_timeout: float = 1.0   # wall s to wait for it; then step on (the command is held or zero)
    publish_plan: bool = True       # sim/plan: the scenario's global path for the trial
    odom_frame: str = "odom"
    base_frame: str = "base_link"
    laser_frame: str = "laser"
    map_frame: str = "map"

    @classmethod
    def from_params(cls, params: Mapping[str, Any]) -> SimSettings:
        """Settings from a mapping of parameter names (no '~'); unknown names and bad values
        raise SimSettingsError naming the parameter and the value."""
        known = {f.name: f for f in fields(cls)}
        values = {}
        for name, value in params.items():
            if name not in known:
                raise SimSettingsError(f"unknown sim_node parameter '~{name}' (known: {', '.join(sorted(known))})")
            values[name] = _coerce(name, getattr(cls, name), value)
        settings = cls(**values)
        settings.validate()
        return settings

    def validate(self) -> None:
        def bad(name, why):
            raise SimSettingsError(f"~{name} {why} (got {getattr(self, name)!r})")

        if self.robot not in MODELS:
            bad("robot", f"must be one of {', '.join(MODELS)}")
        if self.trial < 0:
            bad("trial", "must be >= 0")
        for name in ("step", "scan_rate", "odom_rate", "cmd_timeout", "goal_tolerance", "lockstep_timeout"):
            if not (math.isfinite(getattr(self, name)) and getattr(self, name) > 0.0):
                bad(name, "must be finite and > 0")
        if not (math.isfinite(self.real_time_factor) and self.real_time_factor >= 0.0):
            bad("real_time_factor", "must be finite and >= 0 (0: as fast as possible)")
        for name in ("scan_rate", "odom_rate"):
            if 1.0 / getattr(self, name) < self.step - 1e-12:
                bad(name, f"must be <= 1 / step = {1.0 / self.step:g} Hz")
        for name in ("odom_frame", "base_frame", "laser_frame", "map_frame", "scenario"):
            if not getattr(self, name):
                bad(name, "must not be empty")


def _coerce(name: str, default: Any, value: Any) -> Any:
    """The value in the type of the default (ROS params arrive as YAML types)."""
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise SimSettingsError(f"~{name} must be true or false (got {value!r})")
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not float(value).is_integer():
            raise SimSettingsError(f"~{name} must be an integer (got {value!r})")
        return int(value)
    if isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SimSettingsError(f"~{name} must be a number (got {value!r})")
        return float(value)
    if not isinstance(value, str):
        raise SimSettingsError(f"~{name} must be a string (got {value!r})")
    return value


def every_n_steps(rate: float, step: float) -> int:
    """Steps between two publications at `rate` Hz: the nearest whole number of steps (a
    rate that is not a divisor of 1/step is rounded; the published period is n * step)."""
    return max(1, int(round(1.0 / (rate * step))))


@dataclass(frozen=True)
class Tick:
    """What one physics step produced and what is due for publication."""

    steps: int                # steps taken since start
    observation: Any          # dynamic_gap.sim.Observation at the new time
    command: tuple            # (vx, vy, w) body frame applied over the step
    scan_due: bool
    odom_due: bool
    contacts_due: bool        # changed, or the 1 Hz re-publication
    goal_reached_now: bool    # true on the step the robot first came within tolerance


class SimLoop:
    """``SimLoop(settings)`` loads the scenario trial; ``command(vx, vy, w)`` sets the held
    command (body frame) at the current sim time; ``advance()`` takes one physics step."""

    def __init__(self, settings: SimSettings):
        from dynamic_gap._core import PlannerConfig
        from dynamic_gap.scenarios import ScenarioError, load_scenario
        from dynamic_gap.trial import make_simulator

        self.settings = settings
        try:
            scenario = load_scenario(settings.scenario, None if settings.agents else 0)
        except ScenarioError as e:
            raise SimSettingsError(f"~scenario: {e}") from None
        trials = scenario.trials()
        if settings.trial >= len(trials):
            raise SimSettingsError(f"~trial must be in 0..{len(trials) - 1} for scenario {scenario.name} "
                                   f"(got {settings.trial})")
        self.scenario = scenario
        self.start_index, self.goal_index = trials[settings.trial]
        self.start = tuple(float(v) for v in scenario.starts[self.start_index])
        self.goal = tuple(float(v) for v in scenario.goals[self.goal_index])
        # The same simulator as the benchmarks' trials: the acceleration limits are the
        # core's control defaults, exactly as trial.run_trial builds it.
        self.sim = make_simulator(scenario, self.start_index, settings.robot, PlannerConfig(), settings.seed)
        self.scan_every = every_n_steps(settings.scan_rate, settings.step)
        self.odom_every = every_n_steps(settings.odom_rate, settings.step)
        self.contacts_every = every_n_steps(1.0 / CONTACT_REPUBLISH_PERIOD, settings.step)
        self.steps = 0
        self.goal_reached = self.sim.goal_reached(self.goal, settings.goal_tolerance)
        self._command = (0.0, 0.0, 0.0)
        self._command_time = -math.inf
        self._contacts = self._counts(self.sim.observe())

    @property
    def time(self) -> float:
        """Sim time (s) after the steps taken: steps * step, free of summation drift."""
        return self.steps * self.settings.step

    def global_path(self) -> np.ndarray:
        """The trial's global path (N x 2, world = odom frame): straight if clear, else A*.
        A goal that no path reaches (a trial for move_base's recoveries) is a SimSettingsError
        naming ~publish_plan, which such a trial must turn off."""
        from dynamic_gap.scenarios import ScenarioError

        try:
            return self.scenario.global_path(self.start_index, self.goal_index)
        except ScenarioError as e:
            raise SimSettingsError(f"~publish_plan is true, but {e}: set ~publish_plan to false "
                                   "for a trial whose goal cannot be reached") from None

    def command(self, vx: float, vy: float, w: float) -> None:
        """Holds (vx, vy, w) from now on; a non-finite component makes the command zero (a
        NaN must never reach the integrator)."""
        c = (float(vx), float(vy), float(w))
        self._command = c if all(math.isfinite(v) for v in c) else (0.0, 0.0, 0.0)
        self._command_time = self.time

    def held_command(self) -> tuple[float, float, float]:
        """The command for the next step: the last one, or zero once it is older than the
        timeout (or when none came yet)."""
        if self.time - self._command_time > self.settings.cmd_timeout + 1e-9:
            return (0.0, 0.0, 0.0)
        return self._command

    @staticmethod
    def _counts(obs) -> tuple[int, int]:
        return (int(obs.static_contacts), int(obs.agent_contacts))

    def advance(self) -> Tick:
        cmd = self.held_command()
        obs = self.sim.step(cmd, self.settings.step)
        self.steps += 1
        counts = self._counts(obs)
        changed = counts != self._contacts
        self._contacts = counts
        reached_now = False
        if not self.goal_reached and self.sim.goal_reached(self.goal, self.settings.goal_tolerance):
            self.goal_reached = reached_now = True
        return Tick(
            steps=self.steps,
            observation=obs,
            command=cmd,
            scan_due=self.steps % self.scan_every == 0,
            odom_due=self.steps % self.odom_every == 0,
            contacts_due=changed or self.steps % self.contacts_every == 0,
            goal_reached_now=reached_now,
        )


class Pacer:
    """Wall-clock pacing for a real-time factor: after `sim_elapsed` sim seconds the wall
    clock should read ``start + sim_elapsed / rtf``. When the loop falls behind by more
    than `max_lag` wall seconds the schedule restarts from now instead of bursting to catch
    up (a burst would starve the planner of scans); ``lagging`` counts those restarts."""

    def __init__(self, real_time_factor: float, wall_start: float, max_lag: float = 0.2):
        self.rtf = float(real_time_factor)
        self.max_lag = float(max_lag)
        self._wall0 = float(wall_start)
        self._sim0 = 0.0
        self.lagging = 0

    def delay(self, sim_elapsed: float, wall_now: float) -> float:
        """Wall seconds to sleep before the step that ends at `sim_elapsed` is published."""
        if self.rtf == 0.0:
            return 0.0
        due = self._wall0 + (sim_elapsed - self._sim0) / self.rtf
        if wall_now - due > self.max_lag:
            self._wall0, self._sim0 = wall_now, sim_elapsed
            self.lagging += 1
            return 0.0
        return max(0.0, due - wall_now)


__all__ = ["SimSettings", "SimSettingsError", "SimLoop", "Tick", "Pacer", "every_n_steps",
           "CONTACT_REPUBLISH_PERIOD"]
