"""The planner's ROS parameters (dynamic_gap_node and the move_base plugin) checked in
Python, so a launch file's YAML is validated by the same core config the C++ node uses.

A planner YAML holds the core config's parameters nested by their dotted names
(``robot: {radius: 0.2}`` is ``robot.radius``) and the ROS layer's own parameters (frames,
timeouts, markers): both sections of parameters.yaml, the one table the C++ loader is
generated from. Stricter than the C++ loader, which ignores names outside its groups: here
every name must be known, so a launch file cannot carry a parameter that silently does
nothing. ROS-free: tests and tools call :func:`validate_planner_params` on plain mappings.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from dynamic_gap._core import InvalidConfig, PlannerConfig
from dynamic_gap.config import apply
from dynamic_gap.modes import planner_config
from dynamic_gap.parameter_file import read_parameter_file
from dynamic_gap.parameter_table import Parameter, table

_ROS = table().section("ros")
#: `mode` values, canonical spellings (aliases are accepted on input too).
MODES = table().parameters["mode"].values
#: The ROS layer's parameters shared by the node and the plugin.
ROS_LAYER = {p.name: p for p in _ROS if p.scope == "both"}
#: Only dynamic_gap_node plans on its own timer; move_base sets the plugin's rate.
NODE_ONLY = {p.name: p for p in _ROS if p.scope == "node"}
#: Only the plugin answers move_base's isGoalReached, which checks the yaw too.
PLUGIN_ONLY = {p.name: p for p in _ROS if p.scope == "plugin"}
#: Per-kind marker switches, markers.<kind>.
MARKER_KINDS = tuple(n.split(".", 1)[1] for n in ROS_LAYER if n.startswith("markers.") and n != "markers.enabled")
KINDS = ("node", "plugin", "any")


def check_ros_value(p: Parameter, value: Any) -> Any:
    """A ROS-layer value checked against its row (type and range); InvalidConfig otherwise."""
    if p.type == "string":
        if not isinstance(value, str) or not value:
            raise InvalidConfig(f"{p.name} must be a non-empty frame name (got {value!r})")
    elif p.type == "bool":
        if not isinstance(value, bool):
            raise InvalidConfig(f"{p.name} must be true or false (got {value!r})")
    elif p.type in ("double", "int"):
        number = not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)
        if p.type == "int" and number:
            number = float(value).is_integer()
        if not number or (p.range is not None and not p.range.contains(value)):
            rule = p.range.describe() if p.range is not None else "finite"
            raise InvalidConfig(f"{p.name} must be a finite number {rule} (got {value!r})")
    return value


def flatten_mapping(data: Mapping, prefix: str = "") -> Iterator[tuple[str, Any]]:
    """(dotted name, value) for every leaf of a nested mapping."""
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            yield from flatten_mapping(value, name + ".")
        else:
            yield name, value


def planner_parameters(data: Mapping, kind: str = "node") -> tuple[PlannerConfig, dict[str, Any]]:
    """The PlannerConfig and the ROS-layer values (every row, defaults filled in) a planner
    parameter mapping gives. kind: "node", "plugin" or "any" (either's ROS parameters, for
    tools that read both kinds of file); an unknown name or a bad value raises InvalidConfig
    naming the parameter and the value."""
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {', '.join(KINDS)} (got {kind!r})")
    ros = {**ROS_LAYER, **({} if kind == "plugin" else NODE_ONLY), **({} if kind == "node" else PLUGIN_ONLY)}
    ros_values = {p.name: p.default for p in _ROS}
    core: dict[str, Any] = {}
    mode = table().parameters["mode"]
    canonical_mode = mode.default
    for name, value in flatten_mapping(data):
        if name == "mode":
            try:
                canonical_mode = mode.canonical(value)
            except ValueError as e:
                raise InvalidConfig(str(e)) from None
        elif name in ros:
            ros_values[name] = check_ros_value(ros[name], value)
        elif name in NODE_ONLY:
            raise InvalidConfig(f"{name} is a dynamic_gap_node parameter; the move_base plugin has none such "
                                f"(move_base's controller_frequency sets its rate)")
        elif name in PLUGIN_ONLY:
            raise InvalidConfig(f"{name} is a move_base plugin parameter (isGoalReached); dynamic_gap_node has "
                                f"none such")
        elif name.startswith("markers."):
            raise InvalidConfig(f"unknown parameter '{name}' (marker kinds: {', '.join(MARKER_KINDS)})")
        else:
            core[name] = value
    # the mode's config first (it sets a default robot.model), then the file's values over it
    return apply(planner_config(canonical_mode), core), ros_values


def validate_planner_params(data: Mapping, kind: str = "node") -> PlannerConfig:
    """The PlannerConfig a planner parameter mapping gives (see planner_parameters)."""
    return planner_parameters(data, kind)[0]


def read_planner_yaml(path: str | Path, kind: str = "node") -> tuple[PlannerConfig, dict[str, Any]]:
    """planner_parameters on a YAML file; every error is one InvalidConfig line naming the file."""
    data = read_parameter_file(path)
    try:
        return planner_parameters(data, kind)
    except InvalidConfig as e:
        raise InvalidConfig(f"{path}: {e}") from None


def validate_planner_yaml(path: str | Path, kind: str = "node") -> PlannerConfig:
    return read_planner_yaml(path, kind)[0]


__all__ = ["validate_planner_params", "validate_planner_yaml", "planner_parameters", "read_planner_yaml",
           "flatten_mapping", "check_ros_value", "ROS_LAYER", "NODE_ONLY", "PLUGIN_ONLY", "MODES", "MARKER_KINDS"]
