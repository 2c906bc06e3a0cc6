"""Contact onsets classified: who drove into whom (dynamic_gap.sim.contacts)."""

import numpy as np
import pytest
from dynamic_gap.metrics import summarize
from dynamic_gap.sim import Lidar, Robot, Simulator, WaypointAgent, World
from dynamic_gap.sim.contacts import ContactLog, toward


def run(agent, robot_command, steps=30, dt=0.1):
    robot = Robot("holonomic", radius=0.2, max_linear_acceleration=100.0, pose=(0.0, 0.0, 0.0))
    sim = Simulator(World(), [agent], robot, Lidar(noise_std=0.0), seed=0)
    for _ in range(steps):
        sim.step(robot_command, dt)
    return sim.contact_log.events


def test_robot_driving_into_a_standing_person_drove_into():
    # agent at x = 2 standing (speed 0), robot at 0.5 m/s along +x: contact when the centres
    # are r + R = 0.45 apart, at x = 1.55, t = 3.1 s
    person = WaypointAgent([(2.0, 0.0), (2.0, 0.0)], 0.0, radius=0.25, speed_noise=0.0)
    events = run(person, (0.5, 0.0, 0.0), steps=40)
    assert len(events) == 1
    e = events[0]
    assert e.kind == "drove_into"
    assert e.time == pytest.approx(3.1, abs=0.021)
    assert e.robot_toward == pytest.approx(0.5, abs=1e-6)
    assert e.robot_speed == pytest.approx(0.5, abs=1e-6)
    assert e.agent_toward == pytest.approx(0.0, abs=1e-9)
    assert e.robot_toward_max_1s == pytest.approx(0.5, abs=1e-6)


def test_person_walking_into_a_backing_robot_struck():
    # person from x = 3 toward the robot at 1.0 m/s; the robot backs off at 0.2 m/s:
    # it is struck (moving away), the person closes at 1 m/s
    person = WaypointAgent([(3.0, 0.0), (-10.0, 0.0)], 1.0, radius=0.25, speed_noise=0.0, loop=False)
    events = run(person, (-0.2, 0.0, 0.0), steps=40)
    assert len(events) == 1
    e = events[0]
    assert e.kind == "struck"
    assert e.robot_toward == pytest.approx(-0.2, abs=1e-6)
    assert e.agent_toward == pytest.approx(1.0, abs=1e-6)
    assert e.robot_toward_max_1s == pytest.approx(-0.2, abs=1e-6)


def test_lookback_keeps_the_robots_approach_of_the_last_second():
    log = ContactLog()
    agents = np.array([[2.0, 0.0]])
    log.remember(0.0, np.zeros(2), np.array([0.9, 0.0]), agents)   # too old at t = 1.5
    log.remember(0.6, np.zeros(2), np.array([0.4, 0.0]), agents)   # within the last second
    log.remember(1.5, np.zeros(2), np.array([0.0, 0.0]), agents)
    log.onset(1.5, 0, np.zeros(2), np.zeros(2), agents[0], np.array([-1.0, 0.0]))
    e = log.events[0]
    assert e.kind == "struck" and e.robot_toward_max_1s == pytest.approx(0.4)
    assert toward(np.array([1.0, 1.0]), np.zeros(2), np.array([0.0, 3.0])) == pytest.approx(1.0)


def test_benchmark_rows_count_the_classes():
    from dynamic_gap.metrics import TrialRecorder

    rec = TrialRecorder(0.2, np.array([0.25]))
    rec.record(0.0, (0.0, 0.0), agent_contacts=2)
    events = [{"kind": "struck", "robot_speed": 0.3, "robot_toward": -0.3, "agent_toward": 0.6,
               "robot_toward_max_1s": 0.2},
              {"kind": "drove_into", "robot_speed": 0.5, "robot_toward": 0.5, "agent_toward": 0.0,
               "robot_toward_max_1s": 0.5}]
    row = summarize([rec.finish(False, 1.0, events)])
    assert (row["contacts_drove_into"], row["contacts_struck"]) == (1, 1)
    assert row["contact_median_agent_toward"] == pytest.approx(0.3)
    assert summarize([TrialRecorder(0.2, np.array([])).finish(True, 1.0)])["contact_median_robot_speed"] is None
