"""The parameter table (parameters.yaml beside this file) as Python objects.

Only the standard library and PyYAML: the C++ build runs parameter_codegen.py, which imports
this module by its file name, before the package's extension module exists.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

TABLE_PATH = Path(__file__).with_name("parameters.yaml")
TYPES = ("double", "int", "bool", "string", "enum")
RUN_TIME = ("startup", "keeps_tracks", "restarts_tracks")
SCOPES = ("both", "node", "plugin")
_FIELDS = {"type", "default", "unit", "range", "constraint", "derived_from", "run_time", "scope", "values",
           "aliases", "cpp_enum", "cpp_values", "description"}


class TableError(ValueError):
    """parameters.yaml itself is malformed; the message names the row."""


def _bound(text: str, row: str) -> float:
    text = text.strip()
    known = {"inf": math.inf, "-inf": -math.inf, "pi": math.pi, "2*pi": 2 * math.pi, "pi/2": math.pi / 2}
    if text in known:
        return known[text]
    try:
        return float(text)
    except ValueError:
        raise TableError(f"{row}: range bound {text!r} is not a number, inf, pi, 2*pi or pi/2") from None


@dataclass(frozen=True)
class Interval:
    """A range such as "(0, inf)" or "[0, pi)": brackets say whether an end is included."""

    text: str
    low: float
    high: float
    low_open: bool
    high_open: bool

    @staticmethod
    def parse(text: str, row: str) -> Interval:
        t = text.strip()
        if len(t) < 5 or t[0] not in "([" or t[-1] not in ")]" or t.count(",") != 1:
            raise TableError(f"{row}: range must look like (0, inf) or [0, pi) (got {text!r})")
        low, high = t[1:-1].split(",")
        return Interval(t, _bound(low, row), _bound(high, row), t[0] == "(", t[-1] == ")")

    def describe(self) -> str:
        """The rule in words: "> 0", ">= 1", "in [0, pi)"."""
        if math.isinf(self.high) and not math.isinf(self.low):
            return f"{'>' if self.low_open else '>='} {self.text[1:].split(',')[0].strip()}"
        return f"in {self.text}"

    def contains(self, x: float) -> bool:
        above = x > self.low if self.low_open else x >= self.low
        below = x < self.high if self.high_open else x <= self.high
        return above and below


@dataclass(frozen=True)
class Parameter:
    name: str            # dotted name, as in YAML (nested) and in the C++ fields
    section: str         # "core" (PlannerConfig) or "ros" (the ROS layer)
    type: str
    default: Any
    description: str
    run_time: str = "startup"
    unit: str = ""
    range: Interval | None = None
    constraint: str = ""
    derived_from: str = ""
    scope: str = "both"
    values: tuple[str, ...] = ()               # enum: canonical spellings
    aliases: dict[str, str] = field(default_factory=dict)  # enum: other spelling -> canonical
    cpp_enum: str = ""                         # enum (core, not mode/model): the C++ enum type
    cpp_values: tuple[str, ...] = ()           # ... and its enumerators, in the order of values

    @property
    def flat_name(self) -> str:
        """The dynamic_reconfigure name: dots as underscores (its names are identifiers)."""
        return self.name.replace(".", "_")

    @property
    def reconfigurable(self) -> bool:
        return self.run_time != "startup"

    def canonical(self, value: Any) -> str:
        """An enum value's canonical spelling (aliases and any case accepted); ValueError
        naming the parameter, the value and the accepted spellings otherwise."""
        text = str(value).strip().lower()
        for v in self.values:
            if text == v.lower():
                return v
        for alias, v in self.aliases.items():
            if text == alias.lower():
                return v
        accepted = ", ".join(self.values)
        others = f"; also accepted: {', '.join(self.aliases)}" if self.aliases else ""
        raise ValueError(f"{self.name} must be one of {accepted} (got {value!r}){others}")


def _parameter(name: str, section: str, row: Any) -> Parameter:
    if not isinstance(row, dict):
        raise TableError(f"{name}: a row must be a mapping of fields (got {row!r})")
    unknown = set(row) - _FIELDS
    if unknown:
        raise TableError(f"{name}: unknown field(s) {', '.join(sorted(unknown))}")
    for required in ("type", "default", "description"):
        if required not in row:
            raise TableError(f"{name}: no {required}")
    if row["type"] not in TYPES:
        raise TableError(f"{name}: type must be one of {', '.join(TYPES)} (got {row['type']!r})")
    run_time = row.get("run_time", "startup")
    if run_time not in RUN_TIME:
        raise TableError(f"{name}: run_time must be one of {', '.join(RUN_TIME)} (got {run_time!r})")
    scope = row.get("scope", "both")
    if scope not in SCOPES:
        raise TableError(f"{name}: scope must be one of {', '.join(SCOPES)} (got {scope!r})")
    if row["type"] == "enum" and row["default"] not in row.get("values", ()):
        raise TableError(f"{name}: an enum's default must be one of its values")
    rng = Interval.parse(row["range"], name) if "range" in row else None
    return Parameter(name=name, section=section, type=row["type"], default=row["default"],
                     description=row["description"], run_time=run_time, unit=row.get("unit", ""), range=rng,
                     constraint=row.get("constraint", ""), derived_from=row.get("derived_from", ""), scope=scope,
                     values=tuple(row.get("values", ())), aliases=dict(row.get("aliases", {})),
                     cpp_enum=row.get("cpp_enum", ""), cpp_values=tuple(row.get("cpp_values", ())))


@dataclass(frozen=True)
class Table:
    parameters: dict[str, Parameter]   # in file order
    ros_groups: dict[str, str]         # ROS-layer group -> its C++ struct name

    def section(self, name: str) -> list[Parameter]:
        return [p for p in self.parameters.values() if p.section == name]

    def nearest(self, name: str, names=None) -> str | None:
        """The known name closest to a misspelt one (for "did you mean"), if any is close."""
        match = difflib.get_close_matches(name, list(names or self.parameters), n=1, cutoff=0.6)
        return match[0] if match else None


def load(path: str | Path = TABLE_PATH) -> Table:
    import yaml

    with open(path) as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or set(data) - {"core", "ros", "ros_groups"}:
        raise TableError(f"{path}: the top level must hold core, ros and ros_groups")
    parameters: dict[str, Parameter] = {}
    for section in ("core", "ros"):
        for name, row in (data.get(section) or {}).items():
            if name in parameters:
                raise TableError(f"{name}: in both sections")
            parameters[name] = _parameter(name, section, row)
    return Table(parameters, dict(data.get("ros_groups") or {}))


_TABLE: Table | None = None


def table() -> Table:
    """The package's table, read once."""
    global _TABLE
    if _TABLE is None:
        _TABLE = load()
    return _TABLE
