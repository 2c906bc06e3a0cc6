"""Which YAML files the launch files load into the planner, read from the launch XML
(ROS-free: a small reader of the roslaunch tags this project uses, not roslaunch itself).

A planner namespace is a ``<node>`` of type ``dynamic_gap_node`` (kind "node"), or the
``DynamicGapPlanner`` namespace of a ``move_base`` node (kind "plugin": move_base gives a
local planner plugin the private namespace named after its class). Substitutions resolved:
``$(dirname)``, ``$(find dynamic_gap)`` and ``$(arg name)`` with the argument's default.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

PLUGIN_NAMESPACE = "DynamicGapPlanner"
NODE_TYPE = "dynamic_gap_node"


class LaunchFileError(ValueError):
    """A launch file this reader cannot resolve; the message names the file and the tag."""


@dataclass(frozen=True)
class PlannerParams:
    """Parameters a launch file gives a planner: a YAML file (loaded at `ns` inside the
    planner's namespace, '' for its root) or one <param> (name relative to the namespace)."""

    launch: Path
    kind: str                  # "node" | "plugin"
    yaml: Path | None = None
    ns: str = ""
    param: str | None = None   # <param name>, '/'-separated
    value: str | None = None   # its value as written (may hold $(eval ...))


def _resolve(text: str, launch: Path, package_root: Path, args: dict) -> str:
    def sub(m):
        word, _, rest = m.group(1).partition(" ")
        if word == "dirname":
            return str(launch.parent)
        if word == "find" and rest == "dynamic_gap":
            return str(package_root)
        if word == "arg" and rest in args:
            return args[rest]
        raise LaunchFileError(f"{launch}: cannot resolve $({m.group(1)})")

    return re.sub(r"\$\(([^()]*)\)", sub, text)


def _args(root: ET.Element, launch: Path, package_root: Path) -> dict:
    args: dict = {}
    for a in root.iter("arg"):
        value = a.get("value", a.get("default"))
        if value is not None:
            args[a.get("name")] = _resolve(value, launch, package_root, args)
    return args


def planner_params(launch: Path, package_root: Path) -> list[PlannerParams]:
    """Every YAML load and <param> that a launch file gives a planner namespace."""
    root = ET.parse(launch).getroot()
    args = _args(root, launch, package_root)
    found = []
    for node in root.iter("node"):
        kind = "node" if node.get("type") == NODE_TYPE else "plugin" if node.get("type") == "move_base" else None
        if kind is None:
            continue
        for tag in node:
            if tag.tag not in ("rosparam", "param"):
                continue
            ns = (tag.get("ns") or "").strip("/")
            name = tag.get("name", "").strip("/") if tag.tag == "param" else ""
            full = "/".join(p for p in (ns, name) if p)
            if kind == "plugin":  # only the plugin's namespace inside move_base
                if full != PLUGIN_NAMESPACE and not full.startswith(PLUGIN_NAMESPACE + "/"):
                    continue
                full = full[len(PLUGIN_NAMESPACE):].strip("/")
            if tag.tag == "rosparam" and tag.get("file"):
                path = Path(_resolve(tag.get("file"), launch, package_root, args))
                found.append(PlannerParams(launch, kind, yaml=path, ns=full))
            elif tag.tag == "param":
                found.append(PlannerParams(launch, kind, param=full, value=tag.get("value")))
    return found


def loaded_yaml(launch: Path, package_root: Path) -> list[Path]:
    """Every YAML file a launch file loads with <rosparam file=...>, anywhere, or hands to an
    included launch file as an argument (navigation_odom_only.launch's global costmap)."""
    root = ET.parse(launch).getroot()
    args = _args(root, launch, package_root)
    files = [Path(_resolve(t.get("file"), launch, package_root, args)) for t in root.iter("rosparam") if t.get("file")]
    for include in root.iter("include"):
        for a in include.iter("arg"):
            value = a.get("value") or ""
            if value.endswith(".yaml"):
                files.append(Path(_resolve(value, launch, package_root, args)))
    return files


__all__ = ["PlannerParams", "LaunchFileError", "planner_params", "loaded_yaml", "PLUGIN_NAMESPACE", "NODE_TYPE"]
