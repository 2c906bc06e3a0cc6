"""Reverse escapes of the differential drive through the Python API (mirrors the gtests
RolloutReverse.* and ControlDifferentialDrive.TracksAStraightReverseReferenceTailFirst):
the parameter, the rollout's Drive, and the simulator's limits handed to the planner."""

import dynamic_gap as dg
import pytest
from dynamic_gap import config as cfg


def test_max_reverse_velocity_is_a_parameter_copied_into_the_rollout():
    c = dg.PlannerConfig()
    assert c.control.max_reverse_velocity == 0.2
    c = cfg.apply(c, {"control.max_reverse_velocity": 0.35})
    assert c.resolved().rollout.max_reverse_speed == 0.35
    with pytest.raises(dg.InvalidConfig, match=r"control\.max_reverse_velocity.*-0\.1"):
        cfg.apply(c, {"control.max_reverse_velocity": -0.1})


def test_a_reverse_rollout_backs_tail_first_within_its_speed_limit():
    # 1 m behind from rest at 0.3 m/s and 1 m/s^2: x(1 s) = -(0.045 + 0.7 * 0.3) = -0.255.
    r = dg.RolloutConfig()
    r.model = dg.RobotModel.DIFFERENTIAL_DRIVE
    r.max_speed, r.max_reverse_speed = 1.0, 0.3
    r.max_angular_velocity, r.max_linear_acceleration, r.max_angular_acceleration = 1.0, 1.0, 2.0
    t = dg.rollout_to_rest([-1.0, 0.0], r, dg.StartMotion([0.0, 0.0], 0.0), dg.Drive.REVERSE)
    at_1 = next(p for p in t.points if abs(p.time - 1.0) < 1e-9)
    assert at_1.position[0] == pytest.approx(-0.255, abs=1e-9)
    assert all(abs(p.heading) < 1e-9 and p.velocity[0] <= 0.0 for p in t.points)
    assert max(abs(p.velocity[0]) for p in t.points) <= 0.3 + 1e-12


def test_the_simulated_robot_may_reverse_as_fast_as_it_drives():
    from dynamic_gap.scenarios import load_scenario
    from dynamic_gap.trial import trial_config

    scenario = load_scenario("corridor_approaching")
    c = trial_config(scenario, "dgap+", "diffdrive")
    assert c.control.max_reverse_velocity == scenario.robot.max_linear_velocity


def test_the_simulated_differential_drive_backs_at_a_negative_command():
    # From rest, -0.5 m/s commanded at 1 m/s^2 for 0.1 s steps: -0.1, -0.2, ... m/s, backwards.
    from dynamic_gap.sim.robot import Robot

    bot = Robot("diffdrive", max_linear_velocity=1.0, max_linear_acceleration=1.0)
    for _ in range(10):
        bot.step((-0.5, 0.3, 0.0), 0.1)  # the lateral part is ignored
    assert bot.twist[0] == pytest.approx(-0.5)
    assert bot.twist[1] == 0.0
    # 0.1 (0.1 + 0.2 + 0.3 + 0.4) + 6 * 0.1 * 0.5 = 0.4 m back, heading unchanged.
    assert bot.pose[0] == pytest.approx(-0.4)
    assert bot.pose[2] == 0.0
