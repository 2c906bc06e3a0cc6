"""The simulator's depth-camera profile (issue 13 item 1, done-when): a 58 degree scan with
NaN for every beam without a return, a wall 2 m ahead, and a goal beside the wall, reached
through ``run --sensor depth_camera``."""

import math
import subprocess
import sys

import numpy as np
import pytest
from dynamic_gap.scenarios import load_scenario
from dynamic_gap.sim.sensors import DEPTH_BEAMS, DEPTH_FOV, depth_camera, sensor_profile
from dynamic_gap.sim.world import World
from dynamic_gap.trial import run_trial

# A 4 m wide wall 2 m ahead of the robot, in a 10 x 8 m room; the goal is beside the wall's
# left end, 1 m past it: the robot has to leave the camera's view of the wall to get there.
SCENARIO = """
name: depth_wall
description: a wall 2 m ahead of a depth camera, the goal beside it
time_limit: 40.0
world:
  boundary: [[-2, -4], [8, -4], [8, 4], [-2, 4]]
  walls: [[[2.0, -2.0], [2.0, 2.0]]]
robot: {radius: 0.2, max_linear_velocity: 0.5, max_angular_velocity: 1.0}
starts: [[0.0, 0.0, 0.0]]
goals: [[2.0, 3.0]]
agents: []
"""


@pytest.fixture
def scenario_file(tmp_path):
    path = tmp_path / "depth_wall.yaml"
    path.write_text(SCENARIO)
    return path


def test_profile_geometry_and_nan_for_no_return():
    cam = depth_camera()
    assert cam.beams == DEPTH_BEAMS == 640
    assert (cam.beams - 1) * cam.angle_increment == pytest.approx(math.radians(58.0))
    assert cam.angle_min == pytest.approx(-0.5 * DEPTH_FOV)
    # wall 2 m ahead across the middle of the view, nothing else within 4 m
    world = World([((2.0, -0.3), (2.0, 0.3))])
    r = cam.ranges((0.0, 0.0, 0.0), world, rng=np.random.default_rng(1))
    bearings = cam.bearings
    on_wall = np.abs(2.0 * np.tan(bearings)) < 0.29
    assert np.all(np.abs(r[on_wall] - 2.0 / np.cos(bearings[on_wall])) < 0.06)
    assert np.all(np.isnan(r[np.abs(2.0 * np.tan(bearings)) > 0.31]))
    # nearer than range_min: NaN too (the camera sees no depth there)
    near = cam.ranges((0.0, 0.0, 0.0), World([((0.3, -1.0), (0.3, 1.0))]), rng=np.random.default_rng(1))
    assert np.all(np.isnan(near))


def test_unknown_sensor_is_a_clear_error():
    with pytest.raises(ValueError, match=r"sensor must be one of lidar, depth_camera \(got 'sonar'\)"):
        sensor_profile("sonar")


@pytest.mark.parametrize("robot", ["holonomic", "diffdrive"])
def test_depth_camera_reaches_a_goal_beside_a_wall(scenario_file, robot):
    scenario = load_scenario(str(scenario_file))
    m = run_trial(scenario, 0, 0, "dgap+", robot, seed=0, sensor="depth_camera")
    assert m.outcome == "success", m.to_dict()
    assert m.collisions == 0


def test_run_command_with_the_depth_camera_profile(scenario_file):
    out = subprocess.run([sys.executable, "-m", "dynamic_gap", "run", str(scenario_file), "--sensor",
                          "depth_camera"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "sensor depth_camera" in out.stdout
    assert "outcome                 success" in out.stdout


def test_without_the_profile_nan_as_obstacle_keeps_the_robot_in_place(scenario_file, monkeypatch):
    # the same camera with the default scan parameters (nan_means: obstacle), as before the
    # profile existed: every NaN run is an obstacle at 0.45 m and the robot does not get going
    from dynamic_gap.sim import sensors

    monkeypatch.setitem(sensors.SENSORS, "nan_obstacle", sensors.SensorProfile("test", depth_camera, {}))
    scenario = load_scenario(str(scenario_file))
    m = run_trial(scenario, 0, 0, "dgap+", "holonomic", seed=0, sensor="nan_obstacle")
    assert m.outcome != "success"
    assert m.path_length < 1.0
