"""Reading a parameter YAML file: a missing file, bad YAML or a top level that is not a
mapping is one InvalidConfig line naming the file (the command line prints it, exit code 2)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from dynamic_gap._core import InvalidConfig


def read_parameter_file(path: str | Path) -> Mapping:
    import yaml

    try:
        text = Path(path).read_text()
    except FileNotFoundError:
        raise InvalidConfig(f"{path}: no such file") from None
    except OSError as e:
        raise InvalidConfig(f"{path}: cannot be read ({e.strerror})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark is not None else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise InvalidConfig(f"{path}: not valid YAML: {where}{problem}") from None
    if data is None:
        return {}
    if not isinstance(data, Mapping):
        raise InvalidConfig(f"{path}: the top level must be a mapping of parameters (got {type(data).__name__})")
    return data
