"""The head-on evasion cases (dynamic_gap.head_on): the physical bound, and the planner against it.

The bound's two hand-derived cases hold for every manoeuvre, not only the family the bound
tries: from rest, after the 0.5 s reaction time, a robot with a 1 m/s^2 limit is within
s(t) = (t - 0.5)^2 / 2 of its start (t - 0.5 <= 1 s). A person walking at 1 m/s from 1.5 m
is at |1.5 - t| from the start, so at t = 1.5 s every reachable position is within
0 + 0.5 = 0.5 m of its centre, less than the 0.55 m the radii (0.25 + 0.2) and the margin
(0.1) need: no escape. From 4 m, a straight sideways run (in the family) is 3 m off the
person's line when it passes: an escape.
"""

import json
import math

import numpy as np
import pytest
from dynamic_gap.bench_headon import summarize
from dynamic_gap.head_on import CLEARANCE_MARGIN, PERSON_RADIUS, REACTION_TIME, ROBOT, HeadOnCase, default_cases, \
    escape_exists, run_case

ROBOTS = ("holonomic", "diffdrive")


def test_the_hand_derived_bound_constants_are_the_module_s():
    assert (REACTION_TIME, CLEARANCE_MARGIN, PERSON_RADIUS) == (0.5, 0.1, 0.25)
    assert (ROBOT["radius"], ROBOT["max_linear_acceleration"], ROBOT["max_linear_velocity"]) == (0.2, 1.0, 1.0)
    # the inequality of the module docstring: at t = 1.5 s the reachable disc is inside the contact distance
    t = 1.5
    assert abs(1.5 - 1.0 * t) + 0.5 * (t - REACTION_TIME) ** 2 < PERSON_RADIUS + ROBOT["radius"] + CLEARANCE_MARGIN


@pytest.mark.parametrize("robot", ROBOTS)
def test_a_person_at_1_m_s_from_1_5_m_cannot_be_escaped(robot):
    assert not escape_exists(HeadOnCase("open_room", 0.0, 1.0, 1.5), robot)


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("setting", ("open_room", "corridor"))
def test_a_person_at_1_m_s_from_4_m_can_be_escaped(setting, robot):
    assert escape_exists(HeadOnCase(setting, 0.0, 1.0, 4.0), robot)


def test_the_bound_is_monotonic_in_distance_and_speed():
    """Seen farther away or walking slower, a person is never harder to escape."""
    cases = default_cases()
    for robot in ROBOTS:
        ok = {c: escape_exists(c, robot) for c in cases}
        for c in cases:
            if not ok[c]:
                continue
            for d in cases:
                same_line = (d.setting, d.bearing) == (c.setting, c.bearing)
                if same_line and d.distance >= c.distance and d.speed <= c.speed:
                    assert ok[d], (robot, c.name, d.name)


def test_the_doorway_walls_count_in_the_bound():
    """In the doorway the person walks through a door it fills; an escape through the wall
    would be no escape: with the walls the bound keeps fewer manoeuvres, so a case the open
    room allows may be refused, never the reverse."""
    for robot in ROBOTS:
        for c in default_cases():
            if c.setting == "doorway" and escape_exists(c, robot):
                assert escape_exists(HeadOnCase("open_room", c.bearing, c.speed, c.distance), robot)


def test_a_case_s_person_walks_its_line_through_the_robot_s_start():
    c = HeadOnCase("open_room", 90.0, 0.5, 4.0)
    start, mid, end = c.person_at([0.0, c.duration / 2, c.duration + 1.0])
    assert start == pytest.approx([0.0, 4.0], abs=1e-12)
    assert mid == pytest.approx([0.0, 0.0], abs=1e-12)
    assert end == pytest.approx([0.0, -4.0], abs=1e-12)
    scenario = c.scenario()
    assert scenario.agents[0].speed_noise == 0.0 and scenario.time_limit == pytest.approx(16.0)


def test_a_run_reports_its_contacts_and_the_summary_counts_them():
    """A person walking at 1 m/s from 0.9 m reaches the robot whatever it does, even at once
    (at t = 0.9 s the person is at the start and the robot within 0.9^2 / 2 = 0.405 m of it,
    less than the 0.45 m of the radii): the run must report the contact, and the summary
    must count it as the physics', not the planner's."""
    case = HeadOnCase("open_room", 0.0, 1.0, 0.9)
    result = run_case(case, "holonomic", 0)
    assert not result.escapable
    assert result.touched and result.min_distance <= 0.0
    row, = summarize([result])
    assert (row["trials"], row["escapable"], row["touched_escapable"], row["touched_unescapable"]) == (1, 0, 0, 1)
    assert math.isnan(row["untouched_ci95"][0]) or row["untouched_ci95"] == (0.0, 1.0)


def test_bench_headon_writes_its_table_and_json(tmp_path, capsys):
    from dynamic_gap.__main__ import main

    out = tmp_path / "headon.json"
    assert main(["bench", "headon", "--settings", "corridor", "--robots", "holonomic", "--seeds", "0",
                 "--workers", "2", "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    row, = data["results"]
    assert (row["setting"], row["robot"], row["trials"]) == ("corridor", "holonomic", 18)
    assert len(data["trials"]) == 18 and "corridor" in capsys.readouterr().out


@pytest.mark.parametrize("seed", range(3))
def test_a_robot_about_to_be_walked_into_does_not_stand_still(seed):
    """A person walks at the differential drive from 1.5 m at 0.5 m/s. Standing still is
    predicted to collide, and no escape is free of collision while the robot turns: the
    planner must then take the escape that collides latest, not stop (before the fix it
    stopped in 13-18 of the cycles before the contact, and was walked into standing).
    Allowed: the first cycles, while the person's track has no velocity yet (0.3 s).
    Counted are the stops where standing still would be hit: the rest of the person's line
    passes within the two radii of where the robot stands. (A differential drive that has
    backed off the line, tail-first, may stop there: the person walks past.)"""
    from dynamic_gap._core import Status
    from dynamic_gap.trial import run_trial

    case = HeadOnCase("open_room", 0.0, 0.5, 1.5)
    stops, cycles = [], [0]

    def in_the_way(obs) -> bool:
        robot = np.array(obs.pose[:2])
        t = np.linspace(obs.time, case.duration, 200)
        gap = np.linalg.norm(case.person_at(t) - robot, axis=-1).min()
        return gap < PERSON_RADIUS + ROBOT["radius"]

    def observe(obs, out):
        if obs.agent_contacts == 0:
            cycles[0] += 1
            if out.status == Status.NO_SAFE_TRAJECTORY and in_the_way(obs):
                stops.append(round(obs.time, 1))

    run_trial(case.scenario(), 0, 0, "dgap+", "diffdrive", seed, observer=observe)
    assert len(stops) <= 3, f"stopped in {len(stops)} of {cycles[0]} cycles before any contact, at {stops}"
