"""Every parameter with its value as a planner YAML file (the `params` command): nested by
the dotted names, canonical enum spellings, unit and range in a comment. The output loads
back with `params --yaml` and as a ROS parameter file; parameters the planner sets itself
(derived_from) are shown as comments, since setting them would do nothing."""

from __future__ import annotations

from typing import Any

import yaml

from dynamic_gap.parameter_table import Parameter, table


def _scalar(value: Any) -> str:
    return yaml.safe_dump(value, default_flow_style=True).splitlines()[0]


def value_of(config: Any, p: Parameter) -> Any:
    """A core parameter's value in a PlannerConfig, enums by their canonical spelling."""
    obj = config
    for part in p.name.split("."):
        obj = getattr(obj, part)
    if p.type == "enum":
        return p.canonical(obj.name)
    return obj


def _comment(p: Parameter) -> str:
    parts = [x for x in (p.unit, p.range.text if p.range else "", p.constraint) if x]
    if p.derived_from:
        parts.append(f"set by the planner from {p.derived_from}")
    if p.scope != "both":
        parts.append(f"{p.scope} only")
    return "  # " + ", ".join(parts) if parts else ""


def dump_parameters(config: Any, ros_values: dict[str, Any]) -> str:
    tree: dict = {}
    for p in table().parameters.values():
        value = value_of(config, p) if p.section == "core" else ros_values[p.name]
        *groups, leaf = p.name.split(".")
        node = tree
        for g in groups:
            node = node.setdefault(g, {})
        node[leaf] = (p, value)
    lines: list[str] = []

    def emit(node: dict, indent: str) -> None:
        for key, item in node.items():
            if isinstance(item, dict):
                lines.append(f"{indent}{key}:")
                emit(item, indent + "  ")
            else:
                p, value = item
                line = f"{indent}{key}: {_scalar(value)}{_comment(p)}"
                lines.append(f"{indent}# {line.strip()}" if p.derived_from else line)

    emit(tree, "")
    return "\n".join(lines) + "\n"
