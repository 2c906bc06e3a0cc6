"""sim_node's ROS-free loop: parameters, the held command and its timeout, the publication
schedule, the goal flag, contacts, determinism and the real-time pacing."""

import math

import numpy as np
import pytest
from dynamic_gap.ros.sim_loop import Pacer, SimLoop, SimSettings, SimSettingsError, every_n_steps

STEP = 0.02


def loop(**kw):
    return SimLoop(SimSettings.from_params({"scenario": "intersection", **kw}))


# ---------------------------------------------------------------- parameters
@pytest.mark.parametrize(
    "params, message",
    [
        ({"scenaro": "x"}, r"unknown sim_node parameter '~scenaro'"),
        ({"robot": "tank"}, r"~robot must be one of holonomic, diffdrive \(got 'tank'\)"),
        ({"step": 0.0}, r"~step must be finite and > 0 \(got 0.0\)"),
        ({"step": math.nan}, r"~step must be finite and > 0"),
        ({"trial": 1.5}, r"~trial must be an integer \(got 1.5\)"),
        ({"trial": -1}, r"~trial must be >= 0"),
        ({"agents": 1}, r"~agents must be true or false \(got 1\)"),
        ({"real_time_factor": -1.0}, r"~real_time_factor must be finite and >= 0"),
        ({"scan_rate": 100.0}, r"~scan_rate must be <= 1 / step = 50 Hz \(got 100.0\)"),
        ({"odom_frame": ""}, r"~odom_frame must not be empty"),
        ({"seed": "one"}, r"~seed must be an integer"),
    ],
)
def test_bad_parameters_name_the_parameter_and_value(params, message):
    with pytest.raises(SimSettingsError, match=message):
        SimSettings.from_params(params)


def test_unknown_scenario_and_trial_are_reported():
    with pytest.raises(SimSettingsError, match=r"~scenario: no scenario 'nowhere'"):
        loop(scenario="nowhere")
    with pytest.raises(SimSettingsError, match=r"~trial must be in 0..0 for scenario intersection \(got 1\)"):
        loop(trial=1)


def test_a_goal_without_a_path_is_a_settings_error_not_a_crash(tmp_path):
    # a room split by a wall from boundary to boundary: no path from the start to the goal
    sealed = tmp_path / "sealed.yaml"
    sealed.write_text("name: sealed\ntime_limit: 10.0\n"
                      "world: {boundary: [[-6, -4], [6, -4], [6, 4], [-6, 4]], walls: [[0, -4, 0, 4]]}\n"
                      "robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}\n"
                      "starts: [[-3.0, 0.0, 0.0]]\ngoals: [[3.0, 0.0]]\nagents: []\n")
    s = loop(scenario=str(sealed))
    with pytest.raises(SimSettingsError, match=r"~publish_plan is true, but sealed: no path from start 0 to goal 0"):
        s.global_path()
    s.advance()  # the trial itself runs: only the plan is missing


def test_trial_index_picks_start_and_goal():
    s = loop()
    assert s.start == (-6.3, 0.0, 0.0) and s.goal == (6.3, 0.0)
    # factory: 5 starts x 5 goals, trial 7 = start 1, goal 2
    f = SimLoop(SimSettings.from_params({"scenario": "factory", "trial": 7}))
    assert (f.start_index, f.goal_index) == (1, 2)
    assert f.goal == tuple(f.scenario.goals[2])


def test_every_n_steps_rounds_to_whole_steps():
    assert every_n_steps(10.0, STEP) == 5
    assert every_n_steps(50.0, STEP) == 1
    assert every_n_steps(3.0, STEP) == 17  # 16.67 steps: published every 0.34 s
    assert every_n_steps(1.0, STEP) == 50


# ---------------------------------------------------------------- command hold and timeout
def test_command_is_held_until_the_timeout_then_zero():
    s = loop(agents=False, robot="holonomic")
    assert s.held_command() == (0.0, 0.0, 0.0)  # nothing received yet
    s.command(0.5, 0.0, 0.0)
    applied = [s.advance().command for _ in range(30)]
    # set at t = 0, timeout 0.5 s: steps starting at 0.00 .. 0.50 use it (26), later ones zero
    assert applied[:26] == [(0.5, 0.0, 0.0)] * 26
    assert applied[26:] == [(0.0, 0.0, 0.0)] * 4
    # the robot then brakes at 1 m/s^2: 0.02 m/s per step from the 0.5 m/s it reached
    assert s.sim.robot.twist[0] == pytest.approx(0.5 - 4 * 0.02)


def test_non_finite_command_is_zero():
    s = loop(agents=False)
    s.command(math.nan, 0.0, 1.0)
    assert s.held_command() == (0.0, 0.0, 0.0)
    s.command(0.3, math.inf, 0.0)
    assert s.held_command() == (0.0, 0.0, 0.0)


def test_diffdrive_ignores_the_lateral_command():
    s = loop(agents=False, robot="diffdrive")
    for _ in range(10):
        s.command(0.0, 1.0, 0.0)
        s.advance()
    assert s.sim.robot.pose[:2] == pytest.approx((-6.3, 0.0))


# ---------------------------------------------------------------- schedule
def test_publication_schedule():
    s = loop(agents=False, scan_rate=10.0, odom_rate=25.0)
    ticks = [s.advance() for _ in range(100)]
    assert [t.steps for t in ticks if t.scan_due] == list(range(5, 101, 5))
    assert [t.steps for t in ticks if t.odom_due] == list(range(2, 101, 2))
    # standing still, no contact: counts only at the 1 Hz re-publication
    assert [t.steps for t in ticks if t.contacts_due] == [50, 100]
    assert s.time == pytest.approx(2.0)


def test_a_contact_is_due_on_the_step_it_happens():
    # holonomic robot drives sideways at 1 m/s into the wall y = 1.2 (radius 0.2: touch at y >= 1.0)
    s = loop(agents=False, robot="holonomic")
    for _ in range(200):
        s.command(0.0, 1.0, 0.0)
        tick = s.advance()
        if tick.observation.static_contacts:
            break
    assert tick.contacts_due and tick.steps % 50 != 0
    assert s.sim.robot.pose[1] >= 1.0 - 1e-9
    assert tick.observation.static_contacts == 1 and tick.observation.agent_contacts == 0


# ---------------------------------------------------------------- goal flag
def test_goal_flag_turns_true_once_at_the_hand_computed_step():
    # straight at 1 m/s with 1 m/s^2: v_k = 0.02 k for k = 1..50 (0.51 m), then 0.02 m per step;
    # 12.6 m - 0.3 m tolerance = 12.3 m -> 50 + ceil(11.79 / 0.02) = 640 steps = 12.8 s
    s = loop(agents=False)
    reached = []
    for _ in range(700):
        s.command(1.0, 0.0, 0.0)
        tick = s.advance()
        if tick.goal_reached_now:
            reached.append(tick.steps)
    assert reached == [640]
    assert s.goal_reached


# ---------------------------------------------------------------- determinism
def scans(seed, steps=20):
    s = loop(seed=seed)
    out = []
    for _ in range(steps):
        s.command(0.8, 0.0, 0.2)
        out.append(s.advance().observation.ranges)
    return np.array(out), s.sim.agent_positions()


def test_same_seed_same_run_other_seed_other_noise():
    a, pa = scans(3)
    b, pb = scans(3)
    c, _ = scans(4)
    assert np.array_equal(a, b) and np.array_equal(pa, pb)
    finite = np.isfinite(a) & np.isfinite(c)
    assert not np.array_equal(a[finite], c[finite])


def test_agents_off_removes_them():
    assert len(loop(agents=False).sim.agents) == 0
    assert len(loop().sim.agents) == 2


# ---------------------------------------------------------------- pacing
def test_pacer_follows_the_real_time_factor():
    p = Pacer(2.0, wall_start=100.0)
    assert p.delay(1.0, wall_now=100.2) == pytest.approx(0.3)  # 1 sim s = 0.5 wall s
    assert p.delay(1.0, wall_now=100.6) == 0.0                  # late by 0.1 s: no sleep
    assert p.lagging == 0


def test_pacer_restarts_instead_of_bursting_after_a_stall():
    p = Pacer(1.0, wall_start=0.0, max_lag=0.2)
    assert p.delay(1.0, wall_now=2.0) == 0.0   # 1 s late: restart the schedule from here
    assert p.lagging == 1
    assert p.delay(1.1, wall_now=2.0) == pytest.approx(0.1)  # paced again from (2.0, 1.0)


def test_pacer_zero_is_as_fast_as_possible():
    assert Pacer(0.0, wall_start=0.0).delay(100.0, wall_now=0.0) == 0.0
