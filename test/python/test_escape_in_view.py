"""Escapes stay in view: a holonomic robot escapes a person without turning its back on them,
and no robot escapes into space its sensor does not see.

corridor_approaching (a person walking down the corridor at the robot) seen through a 180
degree field of view: escapes that turned the robot to face where it went put the person
behind the sensor, and the robot, no longer seeing them, chose escapes into them (bench faults
--seeds 0-4: 4 of 5 holonomic trials struck); escapes planned outside the field of view, where
no return says anything, looked free, and the holonomic robot backed into a wall it no longer
saw (2 of 5). Seeds 0-4, as the benchmark runs them.
"""

from __future__ import annotations

import math

import dynamic_gap as dg
import numpy as np
import pytest

from dynamic_gap.scenarios import load_scenario
from dynamic_gap.sim.faults import FaultLayer, PartialFieldOfView
from dynamic_gap.trial import run_trial, trial_config

FOV = math.radians(180.0)


def nearest_agent(obs) -> tuple[float, float, float]:
    """(distance between surfaces, bearing off the nose, closing speed) of the nearest agent."""
    x, y, yaw = obs.pose
    rel = obs.agent_positions - np.array([x, y])
    gaps = np.linalg.norm(rel, axis=1) - obs.agent_radii
    k = int(np.argmin(gaps))
    bearing = math.atan2(rel[k, 1], rel[k, 0]) - yaw
    body = np.asarray(obs.odom_twist.linear_velocity, dtype=float).reshape(-1)
    robot_velocity = np.array([math.cos(yaw) * body[0] - math.sin(yaw) * body[1],
                               math.sin(yaw) * body[0] + math.cos(yaw) * body[1]])
    closing = -float(np.dot(obs.agent_velocities[k] - robot_velocity, rel[k])) / max(float(np.linalg.norm(rel[k])), 1e-9)
    return float(gaps[k]), math.atan2(math.sin(bearing), math.cos(bearing)), closing


def test_the_person_stays_in_view_and_never_touches_the_robot():
    scenario = load_scenario("corridor_approaching")
    for seed in range(5):
        out_of_view_near = []

        def observe(obs, out):
            gap, bearing, closing = nearest_agent(obs)
            # Escaping from a person closing in within 1.5 m, the robot must see them (once
            # past, or outrun on the way to the goal, they are behind it, as they should be).
            escaping = out.chosen.source == dg.TrajectorySource.EVASIVE
            if escaping and gap < 1.5 and closing > 0.1 and abs(bearing) > FOV / 2:
                out_of_view_near.append((round(obs.time, 1), round(gap, 2), round(math.degrees(bearing))))

        layer = FaultLayer([PartialFieldOfView(FOV)], seed=seed)
        metrics = run_trial(scenario, 0, 0, "dgap+", "holonomic", seed, observer=observe, faults=layer)
        assert metrics.agent_collisions == 0, f"seed {seed}: struck ({metrics.outcome})"
        assert not out_of_view_near, f"seed {seed}: the near person out of view at (t, gap, bearing) {out_of_view_near[:5]}"


@pytest.mark.parametrize("robot", ("holonomic", "diffdrive"))
def test_no_escape_leaves_the_field_of_view(robot):
    scenario = load_scenario("corridor_approaching")
    inflated = trial_config(scenario, "dgap+", robot).manipulation.inflated_radius
    for seed in range(5):
        outside, escapes = [], 0

        def observe(obs, out):
            nonlocal escapes
            for t in out.candidates:
                if t.source != dg.TrajectorySource.EVASIVE:
                    continue
                escapes += 1
                end = np.asarray(t.points[-1].position, dtype=float)
                d = float(np.linalg.norm(end))
                half = math.asin(min(1.0, inflated / d))
                if abs(math.atan2(end[1], end[0])) + half > FOV / 2 + 0.01:  # 0.01 rad: the rollout's end
                    outside.append((round(obs.time, 1), tuple(np.round(end, 2))))

        layer = FaultLayer([PartialFieldOfView(FOV)], seed=seed)
        metrics = run_trial(scenario, 0, 0, "dgap+", robot, seed, observer=observe, faults=layer)
        assert escapes > 0, f"seed {seed}: the person made the robot consider escapes"
        assert not outside, f"seed {seed}: escapes ending (partly) out of view (t, end) {outside[:5]}"
        assert metrics.static_collisions == 0, f"seed {seed}: touched a wall ({metrics.outcome})"
