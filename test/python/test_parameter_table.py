"""parameters.yaml is the one parameter source: its core rows are exactly the C++ config's
fields with the C++ defaults, its ranges are the ones the core's validate() enforces (checked
at both ends), and the committed docs/parameters.md is what the table generates."""

from __future__ import annotations

import math
from pathlib import Path

import dynamic_gap as dg
import pytest
from dynamic_gap import config as cfg
from dynamic_gap.parameter_codegen import markdown
from dynamic_gap.parameter_dump import value_of
from dynamic_gap.parameter_table import Interval, TableError, table

ROOT = Path(__file__).resolve().parents[2]
CORE = table().section("core")


def test_the_core_rows_are_the_configs_fields_with_its_defaults():
    config = dg.PlannerConfig()
    # manipulation.inflated_radius is a read-only property (derived), not a parameter
    fields = {name: value for name, value in cfg.flatten(config) if name != "manipulation.inflated_radius"}
    assert {p.name for p in CORE} == set(fields) | {"mode"}
    for p in CORE:
        shown = value_of(config, p)
        if p.type == "double":
            assert isinstance(p.default, float) and shown == p.default, p.name
        elif p.type == "int":
            assert isinstance(p.default, int) and not isinstance(p.default, bool) and shown == p.default, p.name
        else:
            assert shown == p.default, p.name


def _apply(name: str, value):
    return cfg.apply(dg.PlannerConfig(), {name: value})


def _outside(r: Interval, low: bool, integer: bool) -> float:
    step = 1 if integer else max(1e-6, 1e-6 * abs(r.low if low else r.high))
    if low:
        return r.low if r.low_open else r.low - step
    return r.high if r.high_open else r.high + step


CHECKED = [p for p in CORE if p.range is not None and not p.derived_from]


@pytest.mark.parametrize("p", CHECKED, ids=lambda p: p.name)
def test_validate_rejects_just_outside_the_range_and_names_the_parameter(p):
    leaf = ".".join(p.name.split(".")[-2:])  # the core names a stage's field from its stage
    for low in (True, False):
        bound = p.range.low if low else p.range.high
        if math.isinf(bound):
            continue
        with pytest.raises(dg.InvalidConfig, match=leaf.replace(".", r"\.")):
            _apply(p.name, _outside(p.range, low, p.type == "int"))


@pytest.mark.parametrize("p", [p for p in CHECKED if not p.constraint], ids=lambda p: p.name)
def test_validate_accepts_the_range_just_inside(p):
    for low in (True, False):
        bound = p.range.low if low else p.range.high
        if math.isinf(bound):
            continue
        open_end = p.range.low_open if low else p.range.high_open
        inside = bound + (1e-6 if low else -1e-6) * (1 if open_end else 0) * max(1.0, abs(bound))
        if p.type == "int":
            inside = int(bound) + (1 if open_end else 0)
        assert value_of(_apply(p.name, inside), p) == pytest.approx(inside), p.name


def test_every_core_enum_takes_its_aliases_and_prints_the_canonical_spelling():
    c = cfg.apply(dg.PlannerConfig(), {"mode": "DYNAMIC_GAP_PLUS", "robot.model": "diffdrive"})
    assert value_of(c, table().parameters["mode"]) == "dgap+"
    assert value_of(c, table().parameters["robot.model"]) == "differential_drive"


def test_a_malformed_row_is_named():
    with pytest.raises(TableError, match=r"x: range must look like"):
        Interval.parse("0..1", "x")


def test_the_committed_reference_is_what_the_table_generates():
    committed = (ROOT / "docs/parameters.md").read_text()
    assert committed == markdown(table()), (
        "docs/parameters.md is stale: python3 python/dynamic_gap/parameter_codegen.py --markdown docs/parameters.md")


def test_a_new_core_enum_row_generates_its_cpp_parser_and_printer():
    # no core enum besides mode and robot.model exists yet: this is what the next one gets
    from dynamic_gap.parameter_codegen import enum_functions
    from dynamic_gap.parameter_table import _parameter

    row = _parameter("perception.scan.nan_means", "core", {
        "type": "enum", "values": ["obstacle", "free"], "aliases": {"wall": "obstacle"}, "default": "obstacle",
        "cpp_enum": "dynamic_gap::NanMeaning", "cpp_values": ["Obstacle", "Free"], "description": "what NaN is"})
    code = enum_functions(row)
    assert 'if (t == "wall") { c.perception.scan.nan_means = dynamic_gap::NanMeaning::Obstacle; return true; }' in code
    assert 'if (c.perception.scan.nan_means == dynamic_gap::NanMeaning::Free) return std::string("free");' in code
    assert code.endswith('"obstacle, free (also wall)"')
    incomplete = _parameter("x.y", "core", {"type": "enum", "values": ["a"], "default": "a", "description": "d"})
    with pytest.raises(SystemExit, match="x.y: an enum needs cpp_enum"):
        enum_functions(incomplete)


def test_a_description_with_a_percent_sign_generates_its_ros_row():
    # "99 %" in perception.surfaces.significance's description stopped the ROS build: the row
    # was made with printf-style formatting, which read the description's "%" as a conversion.
    from dynamic_gap.parameter_codegen import core_rows
    from dynamic_gap.parameter_table import Table, _parameter

    row = _parameter("perception.surfaces.significance", "core", {
        "type": "double", "default": 9.21, "range": "[0, inf)", "run_time": "restarts_tracks",
        "description": "chi-square, 2 dof; 9.21 = 99 % (and 100 %s)"})
    rows = core_rows(Table({row.name: row}, {}))
    assert "9.21 = 99 % (and 100 %s)" in rows
    assert "ParameterType::Double" in rows
