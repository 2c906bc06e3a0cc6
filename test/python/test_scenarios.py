"""Scenario files and the global path: every file loads and validates; A* on hand-made walls."""

import math

import numpy as np
import pytest
from dynamic_gap.scenarios import CANONICAL, ENVIRONMENTS, MAX_SPEED, ScenarioError, list_scenarios, load_scenario
from dynamic_gap.scenarios.global_path import Geometry, PathFollower, ReplanningFollower, astar, make_grid, plan_path


def test_every_paper_scenario_is_shipped():
    assert set(CANONICAL) | set(ENVIRONMENTS) <= set(list_scenarios())


@pytest.mark.parametrize("name", list_scenarios())
def test_scenario_loads_and_validates(name):
    s = load_scenario(name)
    s.validate()  # starts/goals clear of obstacles by the robot radius, agent paths in free space
    geo = s.geometry
    assert np.all(geo.clearance(s.starts[:, :2]) > s.robot.radius)
    assert np.all(geo.clearance(s.goals) > s.robot.radius)
    for a in s.agents:
        assert 0.0 < a.speed <= MAX_SPEED
        dense = np.concatenate([np.linspace(p, q, 50) for p, q in zip(a.path[:-1], a.path[1:])])
        assert np.all(geo.clearance(dense) >= 0.0), "agent path leaves the map"
    assert s.robot.max_linear_velocity <= MAX_SPEED
    assert s.robot.radius == pytest.approx(0.2)


@pytest.mark.parametrize("name", ENVIRONMENTS)
def test_environment_protocol(name):
    s = load_scenario(name)
    assert len(s.starts) == 5 and len(s.goals) == 5 and len(s.trials()) == 25
    assert len(s.agents) == 15
    assert s.time_limit == pytest.approx(180.0)
    assert len(load_scenario(name, agents=0).agents) == 0
    assert len(load_scenario(name).agents) == 15  # the cached original is untouched


def test_environment_sizes():
    for name, (w, h) in {"empty": (31, 24), "factory": (38, 19), "hospital": (34, 24)}.items():
        (x0, y0), (x1, y1) = load_scenario(name).bounds
        assert (x1 - x0, y1 - y0) == pytest.approx((w, h))


@pytest.mark.parametrize("name", ENVIRONMENTS + CANONICAL)
def test_global_paths_are_clear(name):
    s = load_scenario(name)
    for si, gi in {s.trials()[0], s.trials()[-1]}:
        path = s.global_path(si, gi)
        assert np.allclose(path[0], s.starts[si, :2]) and np.allclose(path[-1], s.goals[gi])
        assert np.all(np.linalg.norm(np.diff(path, axis=0), axis=1) <= 0.1 + 1e-9)
        # A* cells are blocked within the radius; string pulling keeps to unblocked cells
        assert s.geometry.clearance(path).min() > s.robot.radius - 0.06


def test_unknown_scenario_names_the_shipped_ones():
    with pytest.raises(ScenarioError, match="empty"):
        load_scenario("no_such_scenario")


def test_start_inside_an_obstacle_is_rejected(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("world:\n  boundary: [[0,0],[4,0],[4,4],[0,4]]\n  obstacles: [[[1,1],[3,1],[3,3],[1,3]]]\n"
                 "starts: [[2, 2, 0]]\ngoals: [[3.5, 3.5]]\n")
    with pytest.raises(ScenarioError, match="start 0"):
        load_scenario(f).validate()


def _room_with_wall():
    """10 x 6 m room; a wall at x = 5 from the floor up to y = 4.5 leaves a 1.5 m opening on top."""
    boundary = np.array([[0, 0], [10, 0], [10, 6], [0, 6]], float)
    segments = np.vstack([np.hstack([boundary, np.roll(boundary, -1, axis=0)]), [[5, 0, 5, 4.5]]])
    return Geometry(segments, [], boundary)


def test_astar_goes_around_a_wall():
    geo = _room_with_wall()
    start, goal, radius = (2.0, 2.0), (8.0, 2.0), 0.2
    assert not geo.segment_clear(start, goal, radius)
    path = plan_path(geo, start, goal, radius, (0, 0), (10, 6))
    assert path is not None
    assert np.allclose(path[0], start) and np.allclose(path[-1], goal)
    assert geo.clearance(path).min() > radius - 0.06
    crossing = path[np.argmin(np.abs(path[:, 0] - 5.0))]
    assert crossing[1] > 4.5 + radius - 0.06  # over the top of the wall
    length = np.linalg.norm(np.diff(path, axis=0), axis=1).sum()
    # shortest: up to the corner (5, 4.7) and down again
    assert length >= 2 * math.hypot(3.0, 2.7) - 0.05
    assert length < 2 * math.hypot(3.0, 2.7) + 1.5


def test_straight_line_when_visible():
    geo = _room_with_wall()
    path = plan_path(geo, (1.0, 5.2), (9.0, 5.2), 0.2, (0, 0), (10, 6), simplify=True)
    assert path.shape == (2, 2)


def test_astar_reports_no_path():
    boundary = np.array([[0, 0], [10, 0], [10, 6], [0, 6]], float)
    segments = np.vstack([np.hstack([boundary, np.roll(boundary, -1, axis=0)]), [[5, 0, 5, 6]]])
    geo = Geometry(segments, [], boundary)
    assert astar(make_grid(geo, (0, 0), (10, 6), 0.2), (2, 2), (8, 2)) is None
    assert plan_path(geo, (2, 2), (8, 2), 0.2, (0, 0), (10, 6)) is None


def test_follower_gives_the_remaining_path_in_the_robot_frame():
    path = np.stack([np.linspace(0, 5, 51), np.zeros(51)], axis=1)
    f = PathFollower(path)
    body = np.array(f.remaining(2.0, 0.3, math.pi / 2))  # robot at x = 2, facing +y
    assert np.allclose(body[0], [-0.3, 0.0], atol=1e-9)  # nearest point (2, 0): 0.3 m behind
    assert np.allclose(body[-1], [-0.3, -3.0], atol=1e-9)  # goal (5, 0): 3 m to the robot's right
    assert len(body) == 31
    # never moves backwards along the path
    body2 = f.remaining(1.0, 0.0, 0.0)
    assert len(body2) == 31


def _room_with_a_door():
    """A 10 x 6 m map cut at x = 5 by a wall with a 1 m door (y from 4.5 to 5.5)."""
    boundary = np.array([[0, 0], [10, 0], [10, 6], [0, 6]], float)
    segments = np.vstack([np.hstack([boundary, np.roll(boundary, -1, axis=0)]),
                          [[5, 0, 5, 4.5]], [[5, 5.5, 5, 6]]])
    return Geometry(segments, [], boundary)


def test_replanning_follower_plans_again_once_the_robot_left_the_path():
    # The path runs along y = 1 on the left of the wall; the robot stands 3 m off it, beyond the
    # wall's door. The rest of the old path lies behind the wall: a new one must lead through
    # the door, within the robot radius' clearance of nothing.
    geo = _room_with_a_door()
    goal = np.array([4.0, 1.0])
    path = plan_path(geo, (1.0, 1.0), goal, 0.2, (0, 0), (10, 6))
    calls = []

    def plan(x, y):
        calls.append((x, y))
        return plan_path(geo, (x, y), goal, 0.2, (0, 0), (10, 6))

    f = ReplanningFollower(path, plan, period=1.0, deviation=1.0)
    f.remaining(1.0, 1.0, 0.0, 0.0)
    f.remaining(3.0, 1.0, 0.0, 1.0)
    f.remaining(1.0, 1.0, 0.0, 2.0)  # backing along the path 2 m: still on it
    assert calls == [] and f.replans == 0  # on the path: the old one stays
    body = f.remaining(7.0, 2.0, 0.0, 3.0)  # in the right room
    assert calls == [(7.0, 2.0)] and f.replans == 1
    world = body + [7.0, 2.0]  # yaw 0: the robot frame is the world's, shifted
    assert np.linalg.norm(world[0] - [7.0, 2.0]) < 0.15
    assert np.linalg.norm(world[-1] - goal) < 1e-9
    through = world[np.abs(world[:, 0] - 5.0) < 0.05]
    assert len(through) and np.all((through[:, 1] > 4.5) & (through[:, 1] < 5.5))  # by the door
    assert np.all(geo.clearance(world) > 0.2 - 1e-9)


def test_replanning_follower_replans_at_most_once_a_period_and_keeps_a_path_when_none_is_found():
    geo = _room_with_a_door()
    path = plan_path(geo, (1.0, 1.0), (4.0, 1.0), 0.2, (0, 0), (10, 6))
    calls = []
    f = ReplanningFollower(path, lambda x, y: calls.append((x, y)), period=1.0, deviation=1.0)
    for t in (0.0, 0.3, 0.6, 0.9):
        body = f.remaining(7.0, 2.0, 0.0, t)
    assert len(calls) == 1 and f.replans == 0  # the plan gave None: the old path stays
    assert np.allclose(body[-1] + [7.0, 2.0], [4.0, 1.0])
    f.remaining(7.0, 2.0, 0.0, 1.0)
    assert len(calls) == 2
    with pytest.raises(ValueError, match="period"):
        ReplanningFollower(path, lambda x, y: None, period=0.0)
