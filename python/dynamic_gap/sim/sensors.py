"""Sensor profiles for the simulator (``run --sensor``, ``run_trial(sensor=...)``): the beam
geometry and no-return convention of a real sensor, and the planner's scan parameters that
go with it (docs/sensors.md).

``lidar``: the default 360 degree, 512-beam laser, 0.05-5 m, +inf for no return (REP 117).

``depth_camera``: what ``depthimage_to_laserscan`` makes of a TurtleBot2's Kinect or Astra:
640 beams (one per image column) over the camera's horizontal field of view, 58 degrees
(Kinect v1 57 degrees, Astra 60 degrees per their data sheets), range 0.45 m (the
depthimage_to_laserscan default range_min) to 4 m (the Kinect's specified depth range ends
there; depthimage_to_laserscan's own default, 10 m, is beyond what the camera measures).
Every beam without a valid depth is NaN: nothing within range_max, and anything nearer than
range_min (the camera sees no depth there either). Range noise is a constant 1 cm: the
camera's error grows with the square of the range, a refinement the planner's tests do not
need.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from dynamic_gap.sim.lidar import Lidar

DEPTH_FOV = math.radians(58.0)
DEPTH_BEAMS = 640


class DepthCameraScan(Lidar):
    """A Lidar that reports NaN for every beam without a valid return, as
    depthimage_to_laserscan does: beyond range_max and nearer than range_min."""

    def ranges(self, robot_pose, world=None, centers=None, radii=None, rng=None) -> np.ndarray:
        r = super().ranges(robot_pose, world, centers, radii, rng)
        r[~np.isfinite(r) | (r < self.range_min)] = np.nan
        return r


def depth_camera() -> DepthCameraScan:
    return DepthCameraScan(beams=DEPTH_BEAMS, angle_min=-0.5 * DEPTH_FOV,
                           angle_increment=DEPTH_FOV / (DEPTH_BEAMS - 1), range_min=0.45, range_max=4.0,
                           noise_std=0.01)


@dataclass(frozen=True)
class SensorProfile:
    description: str
    make: Callable[[], Lidar]
    #: planner parameters (dotted names under perception.scan) this sensor needs
    scan_parameters: dict = field(default_factory=dict)


#: The depth camera's NaN covers both "nothing in range" and "nearer than 0.45 m": unknown,
#: free for gap detection up to 3 m, an obstacle there for the safety filter and scoring
#: (the same values as launch_configs/turtlebot2/dynamic_gap_planner_depth_camera.yaml).
SENSORS = {
    "lidar": SensorProfile("360 degree laser, 512 beams, 0.05-5 m, +inf for no return", Lidar),
    "depth_camera": SensorProfile("Kinect/Astra through depthimage_to_laserscan: 58 degrees, 640 beams, "
                                  "0.45-4 m, NaN for no return", depth_camera,
                                  {"nan_means": "unknown", "unknown_range": 3.0}),
}


def fit_horizon(config) -> float | None:
    """With ``scan.nan_means: unknown`` a plan must end short of the unknown range (the
    planner's validate() says so); a robot too fast for it gets the longest horizon that fits,
    (unknown_range - r_infl) / v. Returns the new horizon (s), None when it already fits."""
    from dynamic_gap._core import NanMeaning

    scan = config.perception.scan
    r_infl = config.robot.radius * config.robot.inflation_ratio
    v = config.robot.max_linear_velocity
    if scan.nan_means != NanMeaning.UNKNOWN or v * config.horizon.horizon + r_infl <= scan.unknown_range:
        return None
    h = config.horizon
    h.horizon = (scan.unknown_range - r_infl) / v
    config.horizon = h
    return h.horizon


def sensor_profile(name: str) -> SensorProfile:
    if name not in SENSORS:
        raise ValueError(f"sensor must be one of {', '.join(SENSORS)} (got {name!r})")
    return SENSORS[name]


__all__ = ["SENSORS", "SensorProfile", "DepthCameraScan", "depth_camera", "fit_horizon", "sensor_profile"]
