"""Configs from dictionaries and YAML with dotted parameter names."""

import math

import dynamic_gap as dg
import pytest
from dynamic_gap import config as cfg


def test_nested_and_dotted_keys_set_the_same_fields():
    a = cfg.apply(dg.PerceptionConfig(), {"estimation": {"process_noise": 0.3}, "scan": {"max_fill_beams": 5}})
    b = cfg.apply(dg.PerceptionConfig(), {"estimation.process_noise": 0.3, "scan.max_fill_beams": 5})
    for c in (a, b):
        assert c.estimation.process_noise == 0.3
        assert c.scan.max_fill_beams == 5
        assert c.association.max_distance == dg.AssociationConfig().max_distance  # untouched


def test_flatten_lists_every_leaf_with_its_dotted_name():
    names = dict(cfg.flatten(dg.PerceptionConfig()))
    assert names["estimation.process_noise"] == dg.EstimationConfig().process_noise
    assert names["max_scan_interval"] == dg.PerceptionConfig().max_scan_interval
    assert "detection.min_gap_width" in names and "ungap.min_speed" in names


@pytest.mark.parametrize(
    "values, message",
    [
        ({"estimation.proces_noise": 1.0}, r"unknown parameter 'estimation.proces_noise'"),
        ({"estimation": 3}, r"'estimation' is a group of parameters"),
        ({"estimation.range_noise": -1.0}, r"estimation.range_noise must be finite and > 0 \(got -1\)"),
        ({"scan.max_fill_beams": 2.5}, r"scan.max_fill_beams must be an integer \(got 2.5\)"),
        # text and null (a sweep's `PARAM=abc`, YAML's `~`): the same error, not a ValueError or TypeError
        ({"scan.max_fill_beams": "abc"}, r"scan.max_fill_beams must be an integer \(got 'abc'\)"),
        ({"scan.max_fill_beams": None}, r"scan.max_fill_beams must be an integer \(got None\)"),
        ({"ungap.min_speed": None}, r"ungap.min_speed must be a number \(got None\)"),
        ({"ungap.min_speed": "fast"}, r"ungap.min_speed must be a number \(got 'fast'\)"),
        ({"ungap.min_speed": True}, r"ungap.min_speed must be a number"),
    ],
)
def test_bad_values_name_the_parameter(values, message):
    with pytest.raises(dg.InvalidConfig, match=message):
        cfg.apply(dg.PerceptionConfig(), values)


def test_yaml_round_trip(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text("estimation:\n  process_noise: 0.25\nassociation:\n  max_distance: 0.7\n")
    c = cfg.load_yaml(path, dg.PerceptionConfig())
    assert c.estimation.process_noise == 0.25 and c.association.max_distance == 0.7
    path.write_text("- a list\n")
    with pytest.raises(dg.InvalidConfig, match="top level must be a mapping"):
        cfg.load_yaml(path, dg.PerceptionConfig())
    path.write_text("detection:\n  min_gap_width: .nan\n")
    with pytest.raises(dg.InvalidConfig, match="detection.min_gap_width must be finite"):
        cfg.load_yaml(path, dg.PerceptionConfig())
    assert math.isfinite(dg.PerceptionConfig().detection.min_gap_width)


def test_enum_parameters_take_their_names():
    c = cfg.apply(dg.PlannerConfig(), {"robot.model": "differential_drive", "mode": "static_gap"})
    assert c.robot.model == dg.RobotModel.DIFFERENTIAL_DRIVE and c.mode == dg.PlannerMode.STATIC_GAP
    message = r"robot.model must be one of holonomic, differential_drive \(got 'tank'\)"
    with pytest.raises(dg.InvalidConfig, match=message):
        cfg.apply(dg.PlannerConfig(), {"robot.model": "tank"})
