"""The planner's ROS parameters (dynamic_gap_node and the move_base plugin) checked in
Python, so a launch file's YAML is validated by the same core config the C++ node uses.

A planner YAML holds the core config's parameters nested by their dotted names
(``robot: {radius: 0.2}`` is ``robot.radius``), ``mode`` by the planner names the C++ node
reads (dgap+, dgap, static-gap), and the ROS layer's own parameters (frames, timeouts,
markers: the rows of ros/src/parameters.cpp's table, checked against the built
``dynamic_gap_parameters`` by test_launch_configs.py). Stricter than the C++ loader, which
ignores names outside its groups: here every name must be known, so a launch file cannot
carry a parameter that silently does nothing.
ROS-free: tests and tools call :func:`validate_planner_params` on plain mappings.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from dynamic_gap._core import InvalidConfig, PlannerConfig
from dynamic_gap.config import apply
from dynamic_gap.modes import planner_config

#: `mode` values of the ROS parameters (the C++ node's parse_mode).
MODES = ("dgap+", "dgap", "static-gap")
#: robot.model aliases the C++ loader accepts besides the enum names.
MODEL_ALIASES = {"diffdrive": "differential_drive"}


def _frame(name: str, v: Any) -> None:
    if not isinstance(v, str) or not v:
        raise InvalidConfig(f"{name} must be a non-empty frame name (got {v!r})")


def _positive(name: str, v: Any) -> None:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
        raise InvalidConfig(f"{name} must be a finite number > 0 (got {v!r})")


def _non_negative(name: str, v: Any) -> None:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v >= 0):
        raise InvalidConfig(f"{name} must be a finite number >= 0 (got {v!r})")


def _flag(name: str, v: Any) -> None:
    if not isinstance(v, bool):
        raise InvalidConfig(f"{name} must be true or false (got {v!r})")


#: Per-kind marker switches, markers.<kind>.
MARKER_KINDS = ("raw_gaps", "simplified_gaps", "manipulated_gaps", "ungaps", "tubes", "goals", "candidates",
                "chosen")
#: The ROS layer's parameters shared by the node and the plugin.
ROS_LAYER = {
    "base_frame": _frame,
    "odom_frame": _frame,
    "scan_timeout": _positive,
    "odom_timeout": _positive,
    "transform_tolerance": _positive,
    "markers.enabled": _flag,
    **{f"markers.{k}": _flag for k in MARKER_KINDS},
}
#: Only dynamic_gap_node plans on its own timer; move_base sets the plugin's rate.
NODE_ONLY = {"plan_rate": _positive}
#: Only the plugin answers move_base's isGoalReached (which checks the yaw too) and chooses
#: between its own stop command and handing a refusal to move_base.
PLUGIN_ONLY = {"yaw_goal_tolerance": _positive, "min_in_place_angular_velocity": _non_negative,
               "latch_xy_goal_tolerance": _flag, "refusal_patience": _non_negative, "use_costmap": _flag}


def flatten_mapping(data: Mapping, prefix: str = "") -> Iterator[tuple[str, Any]]:
    """(dotted name, value) for every leaf of a nested mapping."""
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            yield from flatten_mapping(value, name + ".")
        else:
            yield name, value


def validate_planner_params(data: Mapping, kind: str = "node") -> PlannerConfig:
    """The PlannerConfig a planner parameter mapping gives (kind: "node" or "plugin"); an
    unknown name or a bad value raises InvalidConfig naming the parameter and the value."""
    if kind not in ("node", "plugin"):
        raise ValueError(f"kind must be node or plugin (got {kind!r})")
    ros = {**ROS_LAYER, **(NODE_ONLY if kind == "node" else PLUGIN_ONLY)}
    core: dict[str, Any] = {}
    mode = "dgap+"
    for name, value in flatten_mapping(data):
        if name == "mode":
            if value not in MODES:
                raise InvalidConfig(f"mode must be one of {', '.join(MODES)} (got {value!r})")
            mode = value
        elif name in ros:
            ros[name](name, value)
        elif name in NODE_ONLY:
            raise InvalidConfig(f"{name} is a dynamic_gap_node parameter; the move_base plugin has none such "
                                f"(move_base's controller_frequency sets its rate)")
        elif name in PLUGIN_ONLY:
            raise InvalidConfig(f"{name} is a move_base plugin parameter (isGoalReached); dynamic_gap_node has "
                                f"none such")
        elif name.startswith("markers."):
            raise InvalidConfig(f"unknown parameter '{name}' (marker kinds: {', '.join(MARKER_KINDS)})")
        else:
            core[name] = MODEL_ALIASES.get(value, value) if name == "robot.model" else value
    # the mode's config first (it sets a default robot.model), then the file's values over it
    return apply(planner_config(mode), core)


def validate_planner_yaml(path: str | Path, kind: str = "node") -> PlannerConfig:
    """validate_planner_params on a YAML file; the error names the file too."""
    import yaml

    with open(path) as f:
        data = yaml.safe_load(f) or {}
    try:
        if not isinstance(data, Mapping):
            raise InvalidConfig("the top level must be a mapping of parameters")
        return validate_planner_params(data, kind)
    except InvalidConfig as e:
        raise InvalidConfig(f"{path}: {e}") from None


__all__ = ["validate_planner_params", "validate_planner_yaml", "flatten_mapping", "ROS_LAYER", "NODE_ONLY",
           "PLUGIN_ONLY", "MODES", "MARKER_KINDS"]
