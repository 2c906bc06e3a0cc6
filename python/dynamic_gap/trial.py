"""One benchmark trial: a scenario's start and goal, a planner mode and a robot, closed loop
in the embedded simulator, scored by :mod:`dynamic_gap.metrics`.

Each cycle (``rate`` Hz, 10 by default) the simulator's scan and odometry and the remaining
part of the global path, in the robot frame, go to ``Planner.update``; its command is held
for one cycle. The trial ends when the planner reports GOAL_REACHED or at the time limit;
collisions do not end it.
"""

from __future__ import annotations

import math
import time as wallclock
from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

import numpy as np

from dynamic_gap._core import Planner, PlannerInput, PlannerOutput, Status
from dynamic_gap.config import apply
from dynamic_gap.metrics import TrialMetrics, TrialRecorder
from dynamic_gap.modes import planner_config
from dynamic_gap.parameter_overrides import apply_overrides
from dynamic_gap.scenarios import Scenario
from dynamic_gap.scenarios.global_path import ReplanningFollower

if TYPE_CHECKING:
    from dynamic_gap.sim import Observation


@dataclass(frozen=True)
class TrialSpec:
    """Everything that identifies one trial (picklable, for worker processes)."""

    scenario: str          # name or path of the scenario file
    agents: int | None     # first N agents of the scenario (None: all)
    start: int
    goal: int
    planner: str
    robot: str
    seed: int
    time_limit: float | None = None  # s; None: the scenario's
    rate: float = 10.0               # Hz
    agent_model: str = "open_loop"   # or "reacting" (dynamic_gap.sim.reactive)
    # planner parameters set on top of the mode's (((dotted name, value), ...), see trial_config):
    # inside the spec, so they travel with the task to whichever process or machine runs it
    overrides: tuple = ()


def make_simulator(scenario: Scenario, start: int, robot: str, config, seed: int, agent_model: str = "open_loop",
                   sensor: str = "lidar"):
    """The simulator for a trial: the scenario's walls and agents, the robot at `start`;
    with ``agent_model="reacting"`` the open-loop agents give way (dynamic_gap.sim.reactive);
    `sensor` is a profile of dynamic_gap.sim.sensors."""
    from dynamic_gap.sim import Robot, Simulator, SocialForceAgent, WaypointAgent, World
    from dynamic_gap.sim.reactive import AGENT_MODELS, reacting
    from dynamic_gap.sim.sensors import sensor_profile

    if agent_model not in AGENT_MODELS:
        raise ValueError(f"agent_model must be one of {', '.join(AGENT_MODELS)} (got {agent_model!r})")

    world = World([((s[0], s[1]), (s[2], s[3])) for s in scenario.segments])
    agents = []
    for a in scenario.agents:
        if a.type == "social_force":
            agents.append(SocialForceAgent([tuple(p) for p in a.path], a.speed, radius=a.radius))
        else:
            walker = WaypointAgent([tuple(p) for p in a.path], a.speed, radius=a.radius,
                                   speed_noise=a.speed_noise, loop=a.loop, offset=a.offset)
            agents.append(reacting(walker) if agent_model == "reacting" else walker)
    r = scenario.robot
    bot = Robot(robot, radius=r.radius, max_linear_velocity=r.max_linear_velocity,
                max_angular_velocity=r.max_angular_velocity,
                max_linear_acceleration=config.control.max_linear_acceleration,
                max_angular_acceleration=config.control.max_angular_acceleration,
                pose=tuple(float(v) for v in scenario.starts[start]))
    return Simulator(world, agents, bot, sensor_profile(sensor).make(), seed=seed)


def trial_config(scenario: Scenario, planner: str, robot: str, overrides=(), sensor: str = "lidar"):
    """The planner's configuration for a scenario: the mode, the robot model, the scenario's
    robot radius and velocity limits, the sensor profile's scan parameters, then the values of
    a `--params` file if one is in force, then `overrides` ((dotted name, value) pairs or a
    mapping, as :func:`dynamic_gap.config.apply`; InvalidConfig names a bad one; `bench sweep`
    passes them inside each trial's spec)."""
    from dynamic_gap.sim.sensors import fit_horizon, sensor_profile

    config = planner_config(planner, robot)
    scan = sensor_profile(sensor).scan_parameters
    if scan:
        config = apply(config, {"perception": {"scan": scan}})
    rc = config.robot
    rc.radius = scenario.robot.radius
    rc.max_linear_velocity = scenario.robot.max_linear_velocity
    rc.max_angular_velocity = scenario.robot.max_angular_velocity
    config.robot = rc
    # The simulated robot's speed limit holds backwards as forwards (sim.Robot clips |v|):
    # a differential drive's reverse escapes may back at it (control.max_reverse_velocity).
    cc = config.control
    cc.max_reverse_velocity = scenario.robot.max_linear_velocity
    config.control = cc
    if scan:  # a sensor that sees less than a plan's length shortens the plan
        fit_horizon(config)
    config.validate()
    config = apply_overrides(config)
    return apply(config, dict(overrides)) if overrides else config  # apply validates


def run_trial(scenario: Scenario, start: int, goal: int, planner: str, robot: str, seed: int = 0,
              time_limit: float | None = None, rate: float = 10.0,
              observer: Callable[[Observation, PlannerOutput], None] | None = None,
              faults=None, agent_model: str = "open_loop", overrides=(), sensor: str = "lidar") -> TrialMetrics:
    """Runs one trial; calls ``observer(observation, planner_output)`` every cycle if given
    (the ``run`` demo records its frames so); `faults` (a dynamic_gap.sim.faults.FaultLayer)
    sits between the simulator and the planner; `overrides` as :func:`trial_config` (the
    simulated robot takes its acceleration limits from the resulting config); `sensor` names a
    dynamic_gap.sim.sensors profile."""
    config = trial_config(scenario, planner, robot, overrides, sensor=sensor)
    sim = make_simulator(scenario, start, robot, config, seed, agent_model, sensor)
    follower = ReplanningFollower(scenario.global_path(start, goal), lambda x, y: scenario.path_from((x, y), goal))
    limit = scenario.time_limit if time_limit is None else time_limit
    dt = 1.0 / rate
    plan = Planner(config)
    if faults is not None:
        sim, plan = faults.attach(sim, plan)
    recorder = TrialRecorder(scenario.robot.radius, np.array([a.radius for a in scenario.agents]))
    obs = sim.observe()
    reached = False
    steps = int(math.floor(limit * rate + 1e-9))
    for _ in range(steps + 1):
        x, y, yaw = obs.pose
        path = follower.remaining(x, y, yaw, obs.time)
        t0 = wallclock.perf_counter()
        out = plan.update(PlannerInput(obs.scan, obs.odom_twist, obs.odom_pose, path, obs.time))
        elapsed = wallclock.perf_counter() - t0
        recorder.record(obs.time, (x, y), obs.agent_positions, obs.static_contacts, obs.agent_contacts, elapsed)
        if observer is not None:
            observer(obs, out)
        if out.status == Status.GOAL_REACHED:
            reached = True
            break
        if obs.time >= limit - 1e-9:
            break
        obs = sim.step(out.command, dt)
    events = [e.to_dict() for e in sim.contact_log.events]
    return recorder.finish(reached, obs.time, events)


def run_spec(spec: TrialSpec) -> tuple[TrialSpec, TrialMetrics]:
    """Runs a TrialSpec (the worker function of the benchmarks)."""
    from dynamic_gap.scenarios import load_scenario

    scenario = load_scenario(spec.scenario, spec.agents)
    return spec, run_trial(scenario, spec.start, spec.goal, spec.planner, spec.robot, spec.seed,
                           spec.time_limit, spec.rate, agent_model=spec.agent_model, overrides=spec.overrides)
