"""benchmarks/failure_classes.py's oracle on hand-derived cases: a person walking straight at
a robot at rest, with the robot's limits of the paper's scenarios (1 m/s, 1 m/s^2)."""
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "benchmarks"))
from failure_classes import surviving_escapes  # noqa: E402

ROBOT, PERSON = 0.2, 0.25  # radii (m): touching at 0.45 m between centres
NO_WALLS = (np.zeros((0, 2)), np.zeros((0, 2)))


def walking_at(distance: float, speed: float = 1.0):
    """The person's centre at time t: from (distance, 0) toward the robot at the origin."""
    return lambda t: np.array([[distance - speed * t, 0.0]])


def count(distance: float, walls=NO_WALLS) -> tuple[int, int]:
    return surviving_escapes((0.0, 0.0), (0.0, 0.0), walking_at(distance), 0.0, 3.0, ROBOT,
                             np.array([PERSON]), walls[0], walls[1], 1.0, 1.0)


def test_a_person_0_3_s_away_cannot_be_escaped():
    # 0.3 m between the bodies at 1 m/s: sideways, the robot is 0.5 t^2 = 0.28 m out of the
    # person's line when the person reaches it (t = 0.75 s), short of 0.45; backing away, the
    # gap closes by t - t^2 / 2 and is gone at t = 0.37 s. No escape of the family survives.
    assert count(0.45 + 0.3) == (0, 0)


def test_a_person_1_5_s_away_can_be_escaped_sideways():
    # Reaching the robot's place at t = 1.95 s: sideways at full speed the robot is
    # 0.5 + 0.95 = 1.45 m out of the line by then. Standing still is hit.
    # Standing, and driving at the person or slowly away along its line, is hit: of the 109
    # one-phase escapes (36 directions x 3 speeds and the stop) not all survive.
    one, two = count(0.45 + 1.5)
    assert 2 <= one < 109 and two > 0


def test_a_wall_beside_the_robot_removes_the_escapes_into_it():
    # A wall 0.5 m to the left along the person's line: every escape that turns left within the
    # 3 s hits it (0.5 - 0.2 = 0.3 m of room), so fewer survive, and still some (to the right).
    free = count(0.45 + 1.5)
    walled = count(0.45 + 1.5, (np.array([[-5.0, 0.5]]), np.array([[5.0, 0.5]])))
    assert 0 < walled[0] < free[0]
    assert walled[1] < free[1]
