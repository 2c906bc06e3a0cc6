"""Agents: waypoint paths at their speed, social-force avoidance, speed caps."""

import math

import numpy as np
from dynamic_gap.sim import Lidar, Robot, Simulator, SocialForceAgent, WaypointAgent, World


def test_waypoint_agent_follows_its_loop_at_its_speed():
    # square loop of side 2 (perimeter 8) at 0.8 m/s: after 2.5 s it is 2 m along: corner (2, 0)
    a = WaypointAgent([(0, 0), (2, 0), (2, 2), (0, 2)], 0.8, speed_noise=0.0)
    for _ in range(25):
        a.step(0.1)
    np.testing.assert_allclose(a.position, [2.0, 0.0], atol=1e-9)
    for _ in range(5):  # 0.4 m up the second side
        a.step(0.1)
    np.testing.assert_allclose(a.position, [2.0, 0.4], atol=1e-9)
    np.testing.assert_allclose(a.velocity, [0.0, 0.8], atol=1e-12)
    for _ in range(70):  # 10 s in all = 8 m: once round, back at the start
        a.step(0.1)
    np.testing.assert_allclose(a.position, [0.0, 0.0], atol=1e-9)


def test_waypoint_agent_ping_pong_and_offset():
    a = WaypointAgent([(0, 0), (3, 0)], 1.0, speed_noise=0.0, loop=False, offset=1.0)
    np.testing.assert_allclose(a.position, [1.0, 0.0])
    for _ in range(30):  # 3 m: to the end (2 m) and 1 m back
        a.step(0.1)
    np.testing.assert_allclose(a.position, [2.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(a.velocity, [-1.0, 0.0], atol=1e-12)


def test_waypoint_speed_noise_is_seeded_and_capped():
    a = WaypointAgent([(0, 0), (100, 0)], 0.9, speed_noise=0.5, loop=False)
    rng = np.random.default_rng(4)
    speeds = []
    for _ in range(400):
        a.step(0.1, rng)
        speeds.append(np.hypot(*a.velocity))
    speeds = np.array(speeds)
    assert speeds.max() <= 1.0 + 1e-12 and speeds.min() >= 0.0
    assert speeds.std() > 0.1
    b = WaypointAgent([(0, 0), (100, 0)], 0.9, speed_noise=0.5, loop=False)
    rng = np.random.default_rng(4)
    for _ in range(400):
        b.step(0.1, rng)
    np.testing.assert_array_equal(a.position, b.position)


def head_on(robot_pose=(50.0, 50.0, 0.0)):
    a = SocialForceAgent([(0.0, 0.0), (8.0, 0.0)], 1.0)
    b = SocialForceAgent([(8.0, 0.0), (0.0, 0.0)], 1.0)
    return Simulator(World(), [a, b], Robot(pose=robot_pose), Lidar(noise_std=0.0), seed=0), a, b


def test_social_force_head_on_agents_deflect_and_do_not_overlap():
    sim, a, b = head_on()
    min_gap, max_dev = math.inf, 0.0
    for _ in range(150):
        sim.step((0.0, 0.0, 0.0), 0.1)
        d = np.hypot(*(a.position - b.position))
        min_gap = min(min_gap, d - a.radius - b.radius)
        max_dev = max(max_dev, abs(a.position[1]), abs(b.position[1]))
        assert np.hypot(*a.velocity) <= 1.0 + 1e-12
    assert min_gap > 0.0             # never overlap
    assert max_dev > 0.2             # they sidestep instead of stopping on the line


def test_social_force_agents_pass_and_reach_their_goals():
    sim, a, b = head_on()
    passed = False
    for _ in range(120):
        sim.step((0.0, 0.0, 0.0), 0.1)
        passed |= a.position[0] > b.position[0] + 1.0
    assert passed
    assert a.goal_index == 0 and b.goal_index == 0  # both reached the far end and turned back


def test_social_force_avoids_the_robot_and_walls():
    # a corridor 1.4 m wide; the robot stands in it; the agent squeezes past, never touching
    world = World([((-1.0, -0.7), (9.0, -0.7)), ((-1.0, 0.7), (9.0, 0.7))])
    agent = SocialForceAgent([(0.0, 0.0), (8.0, 0.0)], 1.0, loop=False)
    sim = Simulator(world, [agent], Robot(radius=0.2, pose=(4.0, -0.3, 0.0)), Lidar(noise_std=0.0))
    for _ in range(150):
        obs = sim.step((0.0, 0.0, 0.0), 0.1)
        assert abs(agent.position[1]) < 0.7 - agent.radius + 0.05  # walls hold it
    assert obs.agent_contacts == 0
    assert agent.position[0] > 7.0


def test_waypoint_agents_ignore_others():
    a = WaypointAgent([(0, 0), (4, 0)], 1.0, speed_noise=0.0, loop=False)
    b = WaypointAgent([(4, 0), (0, 0)], 1.0, speed_noise=0.0, loop=False)
    sim = Simulator(World(), [a, b], Robot(pose=(2.0, 0.0, 0.0)), Lidar(noise_std=0.0))
    for _ in range(20):
        obs = sim.step((0.0, 0.0, 0.0), 0.1)
    np.testing.assert_allclose(obs.agent_positions, [[2.0, 0.0], [2.0, 0.0]], atol=1e-9)
    assert obs.agent_contacts == 2
