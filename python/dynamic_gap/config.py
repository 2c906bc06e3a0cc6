"""Configs from plain dictionaries and YAML, with the dotted parameter names used everywhere
(C++ fields, Python attributes, ROS parameters): ``estimation.process_noise`` is
``config.estimation.process_noise``.

Unknown names are errors (a typo in a YAML file must not be silently ignored; the nearest
known name is suggested), values are checked by the C++ ``validate()`` of the config, whose
message names the field and value. Enumerations (mode, robot.model) take the spellings of
parameters.yaml, the canonical one or an alias, in any case.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from dynamic_gap._core import InvalidConfig
from dynamic_gap.parameter_table import table


def _fields(obj: Any) -> list[str]:
    return [n for n in dir(obj) if not n.startswith("_") and not callable(getattr(obj, n))]


def _is_config(value: Any) -> bool:
    return hasattr(value, "validate") and not isinstance(value, (int, float, bool, str))


def flatten(config: Any, prefix: str = "") -> Iterator[tuple[str, Any]]:
    """Yields (dotted name, value) for every leaf parameter of a config."""
    for name in _fields(config):
        value = getattr(config, name)
        if _is_config(value):
            yield from flatten(value, f"{prefix}{name}.")
        else:
            yield f"{prefix}{name}", value


def _coerce(name: str, current: Any, value: Any) -> Any:
    """The value in the type of the parameter's default; a bool must be a bool (YAML's
    yes/no included), an int must be integral."""
    members = getattr(type(current), "__members__", None)
    if members is not None:  # a bound enum: the table's spellings
        if isinstance(value, type(current)):
            return value
        rows = table().parameters  # a stage config applied alone has a shorter name
        row = rows.get(name) or next(r for n, r in rows.items() if r.type == "enum" and n.endswith("." + name))
        try:
            wanted = row.canonical(value)
        except ValueError as e:
            raise InvalidConfig(str(e)) from None
        return next(m for key, m in members.items() if row.canonical(key) == wanted)
    if isinstance(current, bool):
        if not isinstance(value, bool):
            raise InvalidConfig(f"{name} must be true or false (got {value!r})")
        return value
    if isinstance(current, int):
        try:
            integral = not isinstance(value, bool) and float(value).is_integer()
        except (TypeError, ValueError):  # text that is no number, None
            integral = False
        if not integral:
            raise InvalidConfig(f"{name} must be an integer (got {value!r})")
        return int(float(value))
    if isinstance(current, float):
        if isinstance(value, bool):
            raise InvalidConfig(f"{name} must be a number (got {value!r})")
        try:
            return float(value)
        except (TypeError, ValueError):
            raise InvalidConfig(f"{name} must be a number (got {value!r})") from None
    return value


def apply(config: Any, values: Mapping[str, Any], prefix: str = "") -> Any:
    """Sets parameters from a nested mapping ({"estimation": {"process_noise": 0.1}}) or
    dotted keys ({"estimation.process_noise": 0.1}); returns the config, validated."""
    for key, value in values.items():
        head, _, rest = str(key).partition(".")
        if head not in _fields(config):
            near = table().nearest(f"{prefix}{key}")
            hint = f"did you mean '{near}'? " if near else ""
            known = ", ".join(sorted(_fields(config)))
            raise InvalidConfig(f"unknown parameter '{prefix}{key}' ({hint}known here: {known})")
        target = getattr(config, head)
        if rest:
            apply(target, {rest: value}, f"{prefix}{head}.")
            setattr(config, head, target)  # pybind11 returns copies of nested structs
        elif _is_config(target):
            if not isinstance(value, Mapping):
                raise InvalidConfig(f"'{prefix}{head}' is a group of parameters, not a value (got {value!r})")
            apply(target, value, f"{prefix}{head}.")
            setattr(config, head, target)
        else:
            setattr(config, head, _coerce(f"{prefix}{head}", target, value))
    if not prefix:
        config.validate()
    return config


def load_yaml(path: str | Path, config: Any) -> Any:
    """Reads a YAML file of core parameters into `config` (see `apply`); errors name the file."""
    from dynamic_gap.parameter_file import read_parameter_file

    data = read_parameter_file(path)
    try:
        return apply(config, data)
    except InvalidConfig as e:
        raise InvalidConfig(f"{path}: {e}") from None
