"""The ROS layer's parameter table (ros/src/parameter_table.cpp, printed by the
dynamic_gap_parameters executable) must list exactly the Python config's settable names with
the same defaults: one name per parameter in C++, YAML, ROS and Python."""

import os
import subprocess
from pathlib import Path

import dynamic_gap as dg
import pytest
from dynamic_gap import config as cfg

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.ros  # the table's printer is an executable of the colcon build


def find_printer():
    candidates = [REPO / "build/dynamic_gap/devel/lib/dynamic_gap", REPO / "install/dynamic_gap/lib/dynamic_gap"]
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        if prefix:
            candidates.append(Path(prefix) / "lib/dynamic_gap")
    for d in candidates:
        exe = d / "dynamic_gap_parameters"
        if exe.is_file() and os.access(exe, os.X_OK):
            return exe
    pytest.fail("dynamic_gap_parameters not built (looked in: " + ", ".join(str(c) for c in candidates) + ")")


def settable(config, dotted):
    *groups, leaf = dotted.split(".")
    obj = config
    for g in groups:
        obj = getattr(obj, g)
    try:
        setattr(obj, leaf, getattr(obj, leaf))
    except AttributeError:  # a derived, read-only property (manipulation.inflated_radius)
        return False
    return True


@pytest.fixture(scope="module")
def table():
    out = subprocess.run([str(find_printer())], check=True, capture_output=True, text=True).stdout
    rows = [line.split("\t") for line in out.splitlines()]
    return {r[0]: r for r in rows}


def test_every_python_parameter_is_in_the_ros_table_with_its_default(table):
    config = dg.PlannerConfig()
    python = {n: v for n, v in cfg.flatten(config) if settable(config, n)}
    ros_layer = {"base_frame", "odom_frame", "scan_timeout", "odom_timeout", "plan_rate", "yaw_goal_tolerance",
                 "transform_tolerance", "min_in_place_angular_velocity", "latch_xy_goal_tolerance",
                 "refusal_patience", "use_costmap", "diagnostics_period"}
    ros_only = ros_layer | {n for n in table if n.startswith("markers.")}
    assert set(table) - ros_only == set(python)
    for name, value in python.items():
        _, kind, default, _, meaning = table[name]
        assert meaning, name
        if kind == "double":
            assert float(default) == pytest.approx(value, rel=1e-5), name
        elif kind == "bool":
            assert default == ("true" if value else "false"), name
        elif kind == "int":
            assert int(default) == value, name


def test_modes_and_models_read_back_through_the_python_config(table):
    assert table["mode"][2] == "dgap+"
    assert table["robot.model"][2] == "holonomic"
    c = cfg.apply(dg.PlannerConfig(), {"robot": {"model": "differential_drive"}})
    assert c.robot.model == dg.RobotModel.DIFFERENTIAL_DRIVE
