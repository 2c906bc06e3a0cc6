"""`run --params FILE` and `bench ... --params FILE`: a planner YAML (the format of
`python3 -m dynamic_gap params`, dynamic_gap_node's or the plugin's file) whose core values
are applied over every PlannerConfig a trial builds, after the planner mode, the robot model
and the scenario's robot: the file's values win. ROS-layer keys (frames, timeouts, markers)
are accepted and mean nothing in the simulator.

The file is named by an environment variable, so that the benchmarks' worker processes see
it whatever their start method.
"""

from __future__ import annotations

import functools
import os
from pathlib import Path
from typing import Any

from dynamic_gap.parameter_file import read_parameter_file
from dynamic_gap.parameter_table import table

ENV = "DYNAMIC_GAP_PARAMS"


def use_parameter_file(path: str | Path) -> None:
    """Checks the file (InvalidConfig, one line naming it) and makes it apply from now on."""
    from dynamic_gap.ros.planner_params import read_planner_yaml

    read_planner_yaml(path, "any")
    os.environ[ENV] = str(Path(path).resolve())


@functools.lru_cache(maxsize=4)
def core_values(path: str) -> dict[str, Any]:
    """The core parameters a planner YAML sets, by dotted name."""
    from dynamic_gap.ros.planner_params import flatten_mapping

    core = {p.name for p in table().section("core")}
    return {n: v for n, v in flatten_mapping(read_parameter_file(path)) if n in core}


def apply_overrides(config: Any) -> Any:
    """`config` with the values of the file in force (if any), validated."""
    from dynamic_gap.config import apply

    path = os.environ.get(ENV)
    return apply(config, core_values(path)) if path else config
