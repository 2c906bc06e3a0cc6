"""Closed-loop runs of the Planner in a synthetic scene: the scene's laser feeds the planner,
the planner's command moves the robot. A small stand-in for the simulator to come, used by
the planner's scenario tests; first-order robot (the command is the velocity, within the
planner's own acceleration limits), exact contact checks against walls and discs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from dynamic_gap._core import EgoMotion, Planner, PlannerConfig, PlannerInput, Pose2, RobotModel, Status
from dynamic_gap.scene import Pose, ScanGeometry, Scene, Twist, integrate_pose


@dataclass
class LoopResult:
    reached: bool = False
    time: float = 0.0
    collisions: int = 0           # rising edges of contact
    min_clearance: float = math.inf  # smallest robot-surface distance minus the radius (m)
    path: list = field(default_factory=list)  # world (x, y, yaw) per cycle
    statuses: list = field(default_factory=list)
    chosen: list = field(default_factory=list)      # per cycle: chosen trajectory, world (N x 2)
    candidates: list = field(default_factory=list)  # per cycle: list of candidates, world (N x 2)


def clearance(scene: Scene, position: np.ndarray, t: float) -> float:
    """Distance from a point to the nearest wall or disc surface (m)."""
    best = math.inf
    for w in scene.walls:
        a, b = np.asarray(w.start, float), np.asarray(w.end, float)
        d = b - a
        s = np.clip(np.dot(position - a, d) / max(np.dot(d, d), 1e-12), 0.0, 1.0)
        best = min(best, float(np.linalg.norm(position - (a + s * d))))
    for disc in scene.discs:
        best = min(best, float(np.linalg.norm(position - disc.center_at(t))) - disc.radius)
    return best


def to_world(pose: Pose, trajectory) -> np.ndarray:
    """Positions of a trajectory given in the robot frame at `pose`, in the world (N x 2)."""
    pts = np.array([p.position for p in trajectory.points], dtype=float).reshape(-1, 2)
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    return pts @ np.array([[c, s], [-s, c]]) + pose.position


def followed(twist: Twist, command, limits, dt: float) -> Twist:
    """The twist a robot reaches in dt from `twist` when told `command`, as fast as the
    acceleration limits allow (the planner's; v_y = 0 for differential drive), as the
    simulator's robot does."""
    v = np.array(command.linear_velocity, dtype=float)
    if limits.model == RobotModel.DIFFERENTIAL_DRIVE:
        v[1] = 0.0
    dv = v - (twist.vx, twist.vy)
    norm = float(np.hypot(*dv))
    dv_max = limits.max_linear_acceleration * dt
    if norm > dv_max:
        dv *= dv_max / norm
    dw_max = limits.max_angular_acceleration * dt
    dw = min(dw_max, max(-dw_max, float(command.angular_velocity) - twist.omega))
    return Twist(twist.vx + float(dv[0]), twist.vy + float(dv[1]), twist.omega + dw)


def run(scene: Scene, goal, config: PlannerConfig | None = None, rate: float = 10.0,
        timeout: float = 40.0, geometry: ScanGeometry | None = None) -> LoopResult:
    """Drives from scene.start to `goal` (world x, y); the path is the straight line to it."""
    config = config if config is not None else PlannerConfig()
    geometry = geometry if geometry is not None else ScanGeometry.full_circle(512)
    planner = Planner(config)
    radius = config.robot.radius
    dt = 1.0 / rate
    pose, twist = scene.start, Twist(0.0, 0.0, 0.0)
    result = LoopResult()
    touching = False
    goal = np.asarray(goal, float)
    for k in range(int(timeout * rate) + 1):
        t = k * dt
        goal_body = pose.to_body(goal[None, :])[0]
        ego = EgoMotion(np.array([twist.vx, twist.vy]), twist.omega)
        out = planner.update(PlannerInput(scene.scan(pose, t, geometry), ego,
                                          Pose2(pose.position, pose.yaw), [goal_body], t))
        result.statuses.append(out.status)
        result.chosen.append(to_world(pose, out.chosen))
        result.candidates.append([to_world(pose, c) for c in out.candidates])
        result.path.append((pose.x, pose.y, pose.yaw))
        gap = clearance(scene, pose.position, t) - radius
        result.min_clearance = min(result.min_clearance, gap)
        if gap <= 0.0 and not touching:
            result.collisions += 1
        touching = gap <= 0.0
        if out.status == Status.GOAL_REACHED:
            result.reached, result.time = True, t
            return result
        twist = followed(twist, out.command, planner.config.control, dt)
        pose = integrate_pose(pose, twist, dt)
    result.time = timeout
    return result


__all__ = ["LoopResult", "Pose", "run", "clearance", "to_world"]
