"""Holonomic and differential-drive robots: the planner's body-frame command goes through
velocity and acceleration limits, then the pose follows the exact SE(2) exponential of the
twist held over the step (no Euler drift)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

MODELS = ("holonomic", "diffdrive")


def integrate_se2(pose: Sequence[float], vx: float, vy: float, w: float, dt: float) -> tuple[float, float, float]:
    """Pose after holding the body twist (vx, vy, w) for dt: exact on SE(2)."""
    x, y, yaw = pose
    th = w * dt
    if abs(th) < 1e-9:
        a, b = 1.0 - th * th / 6.0, th / 2.0
    else:
        a, b = math.sin(th) / th, (1.0 - math.cos(th)) / th
    dx = (a * vx - b * vy) * dt
    dy = (b * vx + a * vy) * dt
    c, s = math.cos(yaw), math.sin(yaw)
    yaw_new = math.atan2(math.sin(yaw + th), math.cos(yaw + th))
    return (x + c * dx - s * dy, y + s * dx + c * dy, yaw_new)


def _clip_norm(vx: float, vy: float, limit: float) -> tuple[float, float]:
    n = math.hypot(vx, vy)
    if n > limit > 0.0 or (limit == 0.0 and n > 0.0):
        k = limit / n
        return vx * k, vy * k
    return vx, vy


class Robot:
    """A disc robot of ``radius`` (m). ``model`` is "holonomic" (vx, vy, w) or "diffdrive"
    (vx, w: the lateral command is ignored). Limits: |v| <= max_linear_velocity (m/s),
    |w| <= max_angular_velocity (rad/s), |dv/dt| <= max_linear_acceleration (m/s^2, on the
    velocity vector), |dw/dt| <= max_angular_acceleration (rad/s^2)."""

    def __init__(
        self,
        model: str = "holonomic",
        radius: float = 0.2,
        max_linear_velocity: float = 1.0,
        max_angular_velocity: float = 1.0,
        max_linear_acceleration: float = 1.0,
        max_angular_acceleration: float = 2.0,
        pose: Sequence[float] = (0.0, 0.0, 0.0),
    ):
        if model not in MODELS:
            raise ValueError(f"model must be one of {MODELS} (got {model!r})")
        for name, value in (("radius", radius), ("max_linear_velocity", max_linear_velocity),
                            ("max_angular_velocity", max_angular_velocity),
                            ("max_linear_acceleration", max_linear_acceleration),
                            ("max_angular_acceleration", max_angular_acceleration)):
            if not value > 0.0:
                raise ValueError(f"{name} must be > 0 (got {value})")
        self.model = model
        self.radius = float(radius)
        self.max_linear_velocity = float(max_linear_velocity)
        self.max_angular_velocity = float(max_angular_velocity)
        self.max_linear_acceleration = float(max_linear_acceleration)
        self.max_angular_acceleration = float(max_angular_acceleration)
        self.initial_pose = tuple(float(v) for v in pose)
        self.reset()

    @property
    def holonomic(self) -> bool:
        return self.model == "holonomic"

    def reset(self, pose: Sequence[float] | None = None) -> None:
        """Back to rest at ``pose`` (default: the constructor's pose)."""
        if pose is not None:
            self.initial_pose = tuple(float(v) for v in pose)
        self.pose = self.initial_pose
        self.twist = (0.0, 0.0, 0.0)         # body frame (vx, vy, w) held over the last step
        self.acceleration = (0.0, 0.0, 0.0)  # body frame, (twist - previous twist) / dt

    def limit(self, command: Sequence[float], dt: float) -> tuple[float, float, float]:
        """The twist actually executed for ``command`` over dt, starting from the current one."""
        vx, vy, w = (float(c) for c in command)
        if not self.holonomic:
            vy = 0.0
        vx, vy = _clip_norm(vx, vy, self.max_linear_velocity)
        w = max(-self.max_angular_velocity, min(self.max_angular_velocity, w))
        px, py, pw = self.twist
        dvx, dvy = _clip_norm(vx - px, vy - py, self.max_linear_acceleration * dt)
        dw_max = self.max_angular_acceleration * dt
        dw = max(-dw_max, min(dw_max, w - pw))
        return (px + dvx, py + dvy, pw + dw)

    def step(self, command: Sequence[float], dt: float) -> tuple[float, float, float]:
        """Applies the limited command for dt; returns the executed body twist."""
        if dt <= 0.0:
            raise ValueError(f"dt must be > 0 (got {dt})")
        prev = self.twist
        self.twist = self.limit(command, dt)
        self.acceleration = tuple((a - b) / dt for a, b in zip(self.twist, prev))
        self.pose = integrate_se2(self.pose, *self.twist, dt)
        return self.twist

    def world_velocity(self) -> np.ndarray:
        """Linear velocity in the world frame (m/s)."""
        vx, vy, _ = self.twist
        c, s = math.cos(self.pose[2]), math.sin(self.pose[2])
        return np.array([c * vx - s * vy, s * vx + c * vy])


__all__ = ["Robot", "integrate_se2", "MODELS"]
