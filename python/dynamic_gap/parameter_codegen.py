"""What parameters.yaml generates: the ROS layer's C++ (the core's rows with their field
accessors, the ROS layer's structs, loader and validation) at build time, and the parameter
reference docs/parameters.md (committed; test_parameter_table.py checks it is current).

    python3 parameter_codegen.py --cpp DIR        # writes DIR/dynamic_gap_ros/*.inc|hpp
    python3 parameter_codegen.py --markdown FILE  # writes the reference

Run by the build before the package's extension module exists, so it imports the table
module by file name and needs only the standard library and PyYAML.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

try:
    from dynamic_gap.parameter_table import Parameter, Table, load
except ImportError:  # run as a script by CMake: this directory is on sys.path
    from parameter_table import Parameter, Table, load  # type: ignore[no-redef]

GENERATED = "generated from python/dynamic_gap/parameters.yaml by parameter_codegen.py: edit the table, not this"
CPP_TYPE = {"double": "double", "int": "int", "bool": "bool", "string": "std::string"}
ROW_TYPE = {"double": "Double", "int": "Int", "bool": "Bool"}
RUN_TIME = {"startup": "Startup", "keeps_tracks": "KeepsTracks", "restarts_tracks": "RestartsTracks"}
READER = {"double": "as_double", "int": "as_int", "bool": "as_bool", "string": "as_string"}


def c_string(text: str) -> str:
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"') + '"'


def c_value(p: Parameter) -> str:
    if p.type == "bool":
        return "true" if p.default else "false"
    if p.type == "string":
        return c_string(p.default)
    return repr(p.default)


def c_number(x: float) -> str:
    if math.isinf(x):
        return ("-" if x < 0 else "") + "std::numeric_limits<double>::infinity()"
    return repr(float(x))


def meaning(p: Parameter) -> str:
    return p.description + (f" (ignored by the planner: set from {p.derived_from})" if p.derived_from else "")


def enum_functions(p: Parameter) -> str:
    """parse_enum, enum_text and choices of a core enum row: its spellings (canonical and
    aliases, lower case) against the C++ enumerators listed in the row (cpp_enum, cpp_values)."""
    if not p.cpp_enum or len(p.cpp_values) != len(p.values):
        raise SystemExit(f"parameters.yaml: {p.name}: an enum needs cpp_enum and one cpp_values entry per value")
    enumerator = {v: f"{p.cpp_enum}::{e}" for v, e in zip(p.values, p.cpp_values)}
    spellings = [(v.lower(), v) for v in p.values] + [(a.lower(), v) for a, v in p.aliases.items()]
    parse = " ".join(f"if (t == {c_string(s)}) {{ c.{p.name} = {enumerator[v]}; return true; }}" for s, v in spellings)
    text = " ".join(f"if (c.{p.name} == {enumerator[v]}) return std::string({c_string(v)});" for v in p.values)
    choices = ", ".join(p.values) + (" (also " + ", ".join(p.aliases) + ")" if p.aliases else "")
    return (f"[](PlannerConfig& c, const std::string& t) {{ {parse} return false; }}, "
            f"[](const PlannerConfig& c) {{ {text} return std::string(\"?\"); }}, {c_string(choices)}")


def core_rows(table: Table) -> str:
    """Initialisers of ParameterInfo, one per core row (ros/src/parameter_table.cpp)."""
    lines = [f"// {GENERATED}"]
    for p in table.section("core"):
        # A function, not printf-style formatting: a description may hold a "%".
        def head(kind: str, p: Parameter = p) -> str:
            return (f"{{{c_string(p.name)}, ParameterType::{kind}, {c_string(p.unit)}, {c_string(meaning(p))}, "
                    f"RunTime::{RUN_TIME[p.run_time]}, ")
        if p.name == "mode":
            lines.append(head("Mode") + "{}, {}, {}, {}},")
            continue
        if p.type == "enum" and not p.name.endswith(".model"):
            lines.append(head("Enum") + "{}, {}, {}, {}, " + enum_functions(p) + "},")
            continue
        accessor = f"[](PlannerConfig& c) -> auto& {{ return c.{p.name}; }}"
        slots = ["{}"] * 4
        kind = "Model" if p.type == "enum" else ROW_TYPE[p.type]
        slots[{"Double": 0, "Int": 1, "Bool": 2, "Model": 3}[kind]] = accessor
        lines.append(head(kind) + ", ".join(slots) + "},")
    return "\n".join(lines) + "\n"


def ros_structs(table: Table) -> str:
    """The ROS layer's config structs (included by ros/include/dynamic_gap_ros/parameters.hpp)."""
    groups: dict[str, list[Parameter]] = {}
    top: list[Parameter] = []
    for p in table.section("ros"):
        group, _, _ = p.name.partition(".")
        (groups.setdefault(group, []) if "." in p.name else top).append(p)
    out = [f"// {GENERATED}", "#pragma once", "#include <string>", "", "namespace dynamic_gap_ros {", ""]
    for group, rows in groups.items():
        out.append(f"struct {table.ros_groups[group]} {{")
        out += [f"  {CPP_TYPE[p.type]} {p.name.split('.', 1)[1]} = {c_value(p)};  ///< {p.description}" for p in rows]
        out += ["};", ""]
    out.append("/// @brief The ROS layer's own parameters (dynamic_gap_node and the move_base plugin).")
    out.append("struct RosLayerConfig {")
    for p in top:
        unit = f" ({p.unit})" if p.unit else ""
        scope = f" [{p.scope} only]" if p.scope != "both" else ""
        out.append(f"  {CPP_TYPE[p.type]} {p.name} = {c_value(p)};  ///< {p.description}{unit}{scope}")
    out += [f"  {table.ros_groups[g]} {g};" for g in groups]
    out += ["  /// @brief Throws ParameterError naming the field and value.", "  void validate() const;", "};", "",
            "}  // namespace dynamic_gap_ros", ""]
    return "\n".join(out)


def ros_loader(table: Table) -> str:
    """Setters, validation and the printed rows of the ROS layer (ros/src/parameters.cpp)."""
    rows = table.section("ros")
    out = [f"// {GENERATED}", "const std::map<std::string, RosSetter>& ros_setters() {",
           "  static const std::map<std::string, RosSetter> setters = {"]
    for p in rows:
        out.append(f"      {{{c_string(p.name)}, [](RosLayerConfig& c, const std::string& p, const std::string& n, "
                   f"const XmlRpcValue& v) {{ c.{p.name} = {READER[p.type]}(p, n, v); }}}},")
    out += ["  };", "  return setters;", "}", "", "void validate_ros_layer(const RosLayerConfig& c) {"]
    for p in rows:
        if p.type == "string":
            out.append(f"  require_name(c.{p.name}, {c_string(p.name)});")
        elif p.range is not None:
            r = p.range
            out.append(f"  require_range(c.{p.name}, {c_number(r.low)}, {str(r.low_open).lower()}, {c_number(r.high)}, "
                       f"{str(r.high_open).lower()}, {c_string(p.name)}, {c_string('finite and ' + r.describe())});")
    out += ["}", "", "const std::vector<RosParameterInfo>& ros_parameter_rows() {",
            "  static const std::vector<RosParameterInfo> table = {"]
    for p in rows:
        default = ("true" if p.default else "false") if p.type == "bool" else str(p.default)
        scope = f"{p.scope} only: " if p.scope != "both" else ""
        out.append(f"      {{{c_string(p.name)}, {c_string(p.type)}, {c_string(default)}, {c_string(p.unit)}, "
                   f"{c_string(scope + p.description)}}},")
    out += ["  };", "  return table;", "}", ""]
    return "\n".join(out)


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|")


def markdown(table: Table) -> str:
    out = ["# Parameter reference", "",
           f"<!-- {GENERATED}. Regenerate: python3 python/dynamic_gap/parameter_codegen.py --markdown "
           "docs/parameters.md -->", "",
           "Every parameter of dynamic_gap_node and of the move_base plugin `dynamic_gap/DynamicGapPlanner`, "
           "from the one table `python/dynamic_gap/parameters.yaml`. In a YAML file the dotted names are "
           "nested (`robot.radius` is `robot: {radius: 0.2}`); `python3 -m dynamic_gap params --yaml FILE` "
           "checks a file and prints every value it gives.", "",
           "**Run time**: *startup* is read once at start-up; *keeps tracks* can be changed with "
           "dynamic_reconfigure (`rosrun rqt_reconfigure rqt_reconfigure`, names with dots as underscores: "
           "`robot_max_linear_velocity`) and is applied between two cycles without forgetting the tracked gaps; "
           "*restarts tracks* can be changed too, but the gap tracks restart (the filters were built with it). "
           "A change the core's validation rejects is logged and the previous values stay in force.", "",
           "**Set by the planner**: copies of a shared parameter inside a stage's config "
           "(`rollout.max_speed` is `robot.max_linear_velocity`); setting them does nothing.", ""]
    sections = [("core", "Planner (the C++ core's PlannerConfig)"), ("ros", "ROS layer (node and plugin)")]
    for section, title in sections:
        out += [f"## {title}", ""]
        group = None
        for p in table.section(section):
            g = p.name.rsplit(".", 1)[0] if "." in p.name else "(top level)"
            if g != group:
                if group is not None:
                    out.append("")
                group = g
                out += [f"### `{g}`" if g != "(top level)" else "### Top level", "",
                        "| Name | Type | Default | Unit | Range | Run time | Description |",
                        "|---|---|---|---|---|---|---|"]
            kind = p.type if p.type != "enum" else " \\| ".join(p.values)
            rng = " ".join(x for x in ((p.range.text if p.range else ""), p.constraint) if x)
            run = "set by the planner" if p.derived_from else p.run_time.replace("_", " ")
            note = f" Set from `{p.derived_from}`." if p.derived_from else ""
            if p.aliases:
                note += " Also accepted: " + ", ".join(f"`{a}`" for a in p.aliases) + "."
            if p.scope != "both":
                note += f" {'dynamic_gap_node' if p.scope == 'node' else 'move_base plugin'} only."
            default = ("true" if p.default else "false") if p.type == "bool" else p.default
            out.append(f"| `{p.name}` | {kind} | `{default}` | {_cell(p.unit)} | {_cell(rng)} | {run} | "
                       f"{_cell(p.description)}.{note} |")
        out.append("")
    return "\n".join(out)


def write_if_changed(path: Path, text: str) -> None:
    """Leaves an unchanged file alone, so that the build does not recompile its includers."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.is_file() or path.read_text() != text:
        path.write_text(text)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--table", type=Path, default=Path(__file__).with_name("parameters.yaml"))
    ap.add_argument("--cpp", type=Path, help="directory for dynamic_gap_ros/parameter_rows.inc etc.")
    ap.add_argument("--markdown", type=Path, help="the reference page to write")
    args = ap.parse_args(argv)
    table = load(args.table)
    if args.cpp:
        d = args.cpp / "dynamic_gap_ros"
        write_if_changed(d / "core_parameter_rows.inc", core_rows(table))
        write_if_changed(d / "ros_layer_config.hpp", ros_structs(table))
        write_if_changed(d / "ros_layer_loader.inc", ros_loader(table))
    if args.markdown:
        write_if_changed(args.markdown, markdown(table))
    return 0


if __name__ == "__main__":
    sys.exit(main())
