"""Simulator: contacts on rising edges (static vs agent), determinism, observation fields."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap.sim import Lidar, Observation, Robot, Simulator, SocialForceAgent, WaypointAgent, World


def corridor():
    return World.from_polygons([[(-1.0, -2.0), (10.0, -2.0), (10.0, 2.0), (-1.0, 2.0)]])


def test_touching_a_wall_for_ten_steps_counts_once():
    # robot (r = 0.2) drives to y = 1.85: 0.05 m into the wall y = 2, stays 10 steps, leaves
    robot = Robot("holonomic", radius=0.2, max_linear_acceleration=100.0, pose=(2.0, 1.85, 0.0))
    sim = Simulator(corridor(), [], robot, Lidar(noise_std=0.0), seed=0)
    assert sim.observe().in_contact and sim.observe().static_contacts == 1
    for _ in range(10):
        obs = sim.step((0.0, 0.0, 0.0), 0.1)
        assert obs.in_contact
    assert obs.static_contacts == 1 and obs.agent_contacts == 0
    obs = sim.step((0.0, -1.0, 0.0), 0.1)  # back to y = 1.75: clear
    assert not obs.in_contact
    obs = sim.step((0.0, 1.0, 0.0), 0.1)   # and in again: a second contact
    assert obs.static_contacts == 2 and obs.contacts == 2


def test_exact_contact_threshold_against_a_wall():
    world = World([((-5.0, 1.0), (5.0, 1.0))])
    touching = Simulator(world, [], Robot(radius=0.2, pose=(0.0, 0.8, 0.0)), Lidar(noise_std=0.0))
    clear = Simulator(world, [], Robot(radius=0.2, pose=(0.0, 0.8 - 1e-9, 0.0)), Lidar(noise_std=0.0))
    assert touching.observe().in_contact
    assert not clear.observe().in_contact
    assert clear.observe().clearance == pytest.approx(1e-9, abs=1e-12)


def test_agent_contacts_are_split_from_static_and_counted_per_agent():
    # two standing agents (speed 0) at distance 0.4 from the robot centre: r + R = 0.45 -> contact
    agents = [WaypointAgent([(2.4, 0.0)], 0.0, radius=0.25, speed_noise=0.0),
              WaypointAgent([(5.0, 0.0)], 0.0, radius=0.25, speed_noise=0.0)]
    sim = Simulator(corridor(), agents, Robot(radius=0.2, pose=(2.0, 0.0, 0.0), max_linear_acceleration=100.0),
                    Lidar(noise_std=0.0))
    obs = sim.observe()
    assert (obs.static_contacts, obs.agent_contacts, obs.in_contact) == (0, 1, True)
    for _ in range(10):
        obs = sim.step((0.0, 0.0, 0.0), 0.1)
    assert obs.agent_contacts == 1
    obs = sim.step((26.0, 0.0, 0.0), 0.1)   # jump next to the second agent (limits 1 m/s!)
    assert obs.pose[0] == pytest.approx(2.1)  # velocity limit: 0.1 m per step
    for _ in range(30):
        obs = sim.step((1.0, 0.0, 0.0), 0.1)
        if obs.pose[0] > 4.6:
            break
    assert obs.agent_contacts == 2 and obs.static_contacts == 0


def test_moving_agent_rising_edges():
    # an agent sweeping back and forth through the robot touches it once per pass
    agent = WaypointAgent([(0.0, -1.5), (0.0, 1.5)], 1.0, speed_noise=0.0, loop=False)
    sim = Simulator(World(), [agent], Robot(pose=(0.0, 0.0, 0.0)), Lidar(noise_std=0.0))
    passes = 0
    was = sim.observe().in_contact
    for _ in range(60):  # 6 s at 1 m/s over a 3 m path: 2 full traversals
        obs = sim.step((0.0, 0.0, 0.0), 0.1)
        passes += obs.in_contact and not was
        was = obs.in_contact
    assert obs.agent_contacts == passes == 2


def scene(seed, noise=0.01, speed_noise=0.2):
    agents = [WaypointAgent([(3, -1), (3, 1)], 0.6, speed_noise=speed_noise, loop=False),
              WaypointAgent([(6, 1.5), (6, -1.5), (8, 0)], 0.8, speed_noise=speed_noise),
              SocialForceAgent([(9, 0), (0, 0.5)], 0.9)]
    return Simulator(corridor(), agents, Robot("diffdrive", pose=(0.0, 0.0, 0.0)), Lidar(noise_std=noise), seed=seed)


def run(sim, steps=40):
    out = []
    for k in range(steps):
        o = sim.step((0.5, 0.0, 0.3 * math.sin(0.1 * k)), 0.1)
        out.append((np.array(o.scan.ranges), o.agent_positions.copy(), o.pose))
    return out


def same(a, b):
    return all(np.array_equal(x[0], y[0]) and np.array_equal(x[1], y[1]) and x[2] == y[2] for x, y in zip(a, b))


def test_a_brush_inside_one_step_is_counted():
    # An agent (R = 0.25) at 1 m/s passes the standing robot (r = 0.2) at 0.44 m: the discs
    # overlap only around x = 0. A 0.5 s step starts and ends with them apart (centre
    # distance sqrt(0.25^2 + 0.44^2) = 0.506 > 0.45); the contact is in its middle.
    def run(interval):
        agent = WaypointAgent([(-0.25, 0.44), (5.0, 0.44)], 1.0, radius=0.25, speed_noise=0.0, loop=False)
        sim = Simulator(World(), [agent], Robot(radius=0.2), Lidar(noise_std=0.0), seed=0, contact_interval=interval)
        assert not sim.observe().in_contact
        obs = sim.step((0.0, 0.0, 0.0), 0.5)
        assert not obs.in_contact
        return obs.agent_contacts

    assert run(0.02) == 1
    assert run(0.5) == 0  # checked only at the step's end, the brush is missed
    with pytest.raises(ValueError, match="contact_interval"):
        Simulator(World(), [], Robot(), Lidar(), contact_interval=0.0)


def test_same_seed_same_run_and_reset_replays():
    a, b = run(scene(5)), run(scene(5))
    assert same(a, b)
    sim = scene(5)
    first = run(sim)
    sim.reset()
    assert same(first, run(sim))


def test_different_seeds_differ_when_noise_is_on():
    a, b = run(scene(1)), run(scene(2))
    assert not same(a, b)
    assert not np.array_equal(a[-1][1], b[-1][1])   # agents' speed noise
    quiet_a, quiet_b = run(scene(1, 0.0, 0.0)), run(scene(2, 0.0, 0.0))
    assert same(quiet_a, quiet_b)                      # no noise: seed irrelevant


def test_observation_fields_and_command_types():
    sim = scene(0)
    obs = sim.step(dg.Command(np.array([0.3, 0.2]), 0.1), 0.1)
    assert isinstance(obs, Observation)
    assert isinstance(obs.scan, dg.LaserScan) and len(obs.scan.ranges) == 512
    assert isinstance(obs.odom_pose, dg.Pose2) and isinstance(obs.odom_twist, dg.EgoMotion)
    assert obs.time == pytest.approx(0.1)
    # diff-drive: the commanded vy is dropped; the odometry twist is in the body frame
    np.testing.assert_allclose(obs.odom_twist.linear_velocity, [0.1, 0.0])  # 1 m/s^2 * 0.1 s
    assert obs.odom_twist.angular_velocity == pytest.approx(0.1)
    np.testing.assert_allclose(obs.odom_pose.position, obs.pose[:2])
    assert obs.agent_positions.shape == (3, 2) and obs.agent_velocities.shape == (3, 2)
    assert sim.observe() is obs
    assert sim.step((0.3, 0.1), 0.1).time == pytest.approx(0.2)  # (v, w) tuple


def test_goal_helper_and_body_frame():
    sim = Simulator(World(), [], Robot(pose=(1.0, 2.0, math.pi / 2)), Lidar(noise_std=0.0))
    assert sim.goal_reached((1.2, 2.0), tolerance=0.3)
    assert not sim.goal_reached((1.5, 2.0), tolerance=0.3)
    np.testing.assert_allclose(sim.to_body([(1.0, 3.0)]), [[1.0, 0.0]], atol=1e-12)


def test_scan_sees_agents_and_walls_from_the_robot():
    agent = WaypointAgent([(3.0, 0.0)], 0.0, radius=0.3, speed_noise=0.0)
    sim = Simulator(corridor(), [agent], Robot(pose=(0.0, 0.0, 0.0)), Lidar(360, -math.pi, math.pi / 180, 0.05, 5.0, 0.0))
    r = np.array(sim.observe().scan.ranges)
    assert r[180] == pytest.approx(2.7)   # ahead: the agent's surface
    assert r[90] == pytest.approx(2.0)    # right: wall y = -2
    assert r[0] == pytest.approx(1.0)     # behind: wall x = -1
