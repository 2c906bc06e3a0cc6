"""The reacting agent model (dynamic_gap.sim.reactive): same route and start as the open-loop
agent, but it gives way to a robot standing in its path."""

import numpy as np
import pytest
from dynamic_gap.sim import Lidar, Robot, Simulator, SocialForceAgent, WaypointAgent, World
from dynamic_gap.sim.reactive import reacting


def test_same_start_and_next_vertex_as_the_open_loop_agent():
    walker = WaypointAgent([(0, 0), (4, 0), (4, 3)], 0.8, speed_noise=0.0, loop=True, offset=5.0)
    # loop of perimeter 4 + 3 + 5 = 12: arc 5 is 1 m up the second segment, heading for (4, 3)
    r = reacting(walker)
    assert isinstance(r, SocialForceAgent)
    assert np.allclose(r.position, walker.position) and np.allclose(r.position, [4.0, 1.0])
    assert np.allclose(r.goal, [4.0, 3.0])
    assert r.speed == 0.8 and r.radius == walker.radius and r.loop


def test_back_and_forth_route_becomes_the_loop_there_and_back():
    # A B C walked back and forth: 2 + 2 there, offset 5 is 1 m back from C toward B
    walker = WaypointAgent([(0, 0), (2, 0), (2, 2)], 1.0, speed_noise=0.0, loop=False, offset=5.0)
    assert np.allclose(walker.position, [2.0, 1.0])
    r = reacting(walker)
    assert np.allclose(r.position, [2.0, 1.0])
    assert np.allclose(r.goal, [2.0, 0.0])  # heading back to B
    assert np.allclose(r.goals, [(2, 0), (0, 0), (2, 0), (2, 2)])


def closest_approach(agent, steps=60, dt=0.1):
    robot = Robot("holonomic", radius=0.2, pose=(0.0, 0.0, 0.0))
    sim = Simulator(World(), [agent], robot, Lidar(noise_std=0.0), seed=0)
    gaps = []
    for _ in range(steps):
        obs = sim.step((0.0, 0.0, 0.0), dt)
        gaps.append(np.linalg.norm(obs.agent_positions[0]) - 0.2 - agent.radius)
    return min(gaps), obs.agent_contacts


@pytest.mark.parametrize("lateral", [0.0, 0.1])
def test_a_reacting_person_walks_round_a_standing_robot(lateral):
    walker = WaypointAgent([(3.0, lateral), (-3.0, lateral)], 0.8, speed_noise=0.0, loop=False)
    assert closest_approach(walker)[1] == 1  # open loop: walks through the robot
    gap, contacts = closest_approach(reacting(walker))
    assert contacts == 0 and gap > 0.0
