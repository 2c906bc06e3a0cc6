"""The Planner through the bindings: configuration from YAML, bad input, and closed-loop
runs in synthetic rooms for both robot models (a stand-in until the simulator lands)."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap import closed_loop
from dynamic_gap import config as cfg
from dynamic_gap.scene import Disc, Pose, Scene, Wall, box

MODELS = [dg.RobotModel.HOLONOMIC, dg.RobotModel.DIFFERENTIAL_DRIVE]


def planner_config(model):
    c = dg.PlannerConfig()
    return cfg.apply(c, {"robot": {"model": model}})


def test_config_from_yaml_names_bad_fields(tmp_path):
    path = tmp_path / "planner.yaml"
    path.write_text("robot:\n  radius: 0.15\n  inflation_ratio: 1.25\nhorizon:\n  horizon: 4.0\n")
    c = cfg.load_yaml(path, dg.PlannerConfig())
    assert c.robot.radius == 0.15 and c.resolved().scoring.inflated_radius == pytest.approx(0.1875)
    path.write_text("robot:\n  radius: -0.1\n")
    with pytest.raises(dg.InvalidConfig, match=r"robot.radius must be finite and > 0 \(got -0.1\)"):
        cfg.load_yaml(path, dg.PlannerConfig())


def test_bad_input_gives_a_status_and_a_zero_command():
    p = dg.Planner()
    scan = dg.LaserScan(-math.pi, 2 * math.pi / 360, 0.05, 5.0, [math.nan] * 360)
    out = p.update(dg.PlannerInput(scan, path=[np.array([2.0, 0.0])], time=0.0))
    assert out.status == dg.Status.NO_SAFE_TRAJECTORY  # all NaN: unknown space everywhere
    assert np.allclose(out.command.linear_velocity, 0.0) and out.command.angular_velocity == 0.0
    empty = dg.LaserScan(-math.pi, 0.1, 0.05, 5.0, [])
    out = p.update(dg.PlannerInput(empty, path=[np.array([2.0, 0.0])], time=1.0))
    assert out.status == dg.Status.INVALID_SCAN and "scan.ranges.size()" in out.reason


ROOM = box(-1.5, -2.5, 6.0, 2.5)
DOORWAY = ROOM + (Wall((2.0, -2.5), (2.0, -0.5)), Wall((2.0, 0.5), (2.0, 2.5)))
CROSSING = (Disc((2.5, -2.0), 0.25, (0.0, 0.5)),)


@pytest.mark.parametrize("model", MODELS, ids=["holonomic", "diffdrive"])
@pytest.mark.parametrize(
    "walls, discs, start",
    [
        (ROOM, (), Pose(0.0, 0.0, 0.0)),
        (ROOM, CROSSING, Pose(0.0, 0.0, 0.0)),
        (DOORWAY, (), Pose(0.0, 0.0, 0.0)),
        (DOORWAY, (Disc((3.5, -2.0), 0.25, (0.0, 0.4)),), Pose(0.0, -1.5, 0.5)),
    ],
    ids=["room", "room-crossing-agent", "doorway", "doorway-offset-agent"],
)
def test_reaches_the_goal_without_contact(model, walls, discs, start):
    scene = Scene(walls=walls, discs=discs, start=start)
    result = closed_loop.run(scene, (4.5, 0.0), planner_config(model), rate=10.0, timeout=40.0)
    assert result.collisions == 0
    assert result.min_clearance > 0.05
    assert result.reached, f"stopped at {result.path[-1]} after {result.time} s"
    # A 4.5 m trip at 0.4 m/s takes at least 11 s; more than 3x that would be a crawl.
    assert 4.5 / 0.4 - 1.0 < result.time < 35.0


def test_crossing_agent_makes_the_robot_wait_or_swerve():
    """With the agent crossing the straight line to the goal, the robot must not meet it:
    the smallest robot-agent distance stays above the inflated radius."""
    scene = Scene(walls=ROOM, discs=CROSSING, start=Pose(0.0, 0.0, 0.0))
    c = planner_config(dg.RobotModel.HOLONOMIC)
    result = closed_loop.run(scene, (4.5, 0.0), c, rate=10.0, timeout=40.0)
    gaps = []
    for k, (x, y, _) in enumerate(result.path):
        center = CROSSING[0].center_at(k / 10.0)
        gaps.append(math.hypot(x - center[0], y - center[1]) - CROSSING[0].radius - c.robot.radius)
    assert min(gaps) > 0.05, f"closest approach to the agent {min(gaps):.3f} m"


def test_benchmark_names_select_modes_and_social_cost():
    from dynamic_gap.modes import planner_config as named

    assert named("dgap+").mode == dg.PlannerMode.DYNAMIC_GAP_PLUS and named("dgap+").scoring.social_weight == 0
    assert named("dgap+social").scoring.social_weight > 0
    assert named("dgap").mode == dg.PlannerMode.DYNAMIC_GAP
    assert named("static-gap", "diffdrive").robot.model == dg.RobotModel.DIFFERENTIAL_DRIVE
    with pytest.raises(ValueError, match="planner must be one of"):
        named("teb")


def _moving_disc_outputs(mode):
    """Five scans of a disc crossing ahead at 0.5 m/s, through a planner in `mode`."""
    from dynamic_gap.modes import planner_config as named
    from dynamic_gap.scene import ScanGeometry

    scene = Scene(walls=ROOM, discs=(Disc((2.0, -1.0), 0.3, (0.0, 0.5)),), start=Pose())
    p = dg.Planner(named(mode))
    geometry = ScanGeometry.full_circle(512)
    out = None
    for k in range(6):
        t = 0.1 * k
        out = p.update(dg.PlannerInput(scene.scan(Pose(), t, geometry), path=[np.array([4.5, 0.0])], time=t))
    return out


def test_static_gap_mode_plans_with_zero_velocities():
    dynamic = _moving_disc_outputs("dgap+")
    static = _moving_disc_outputs("static-gap")
    moving = [np.linalg.norm(p.velocity) for g in dynamic.gaps for p in (g.right, g.left)]
    assert max(moving) > 0.3, "the disc's edges are tracked as moving"
    for tube in static.tubes:
        for seg in tube.segments:
            assert np.allclose(seg.gap.right.velocity, 0) and np.allclose(seg.gap.left.velocity, 0)
    assert any(np.linalg.norm(s.gap.left.velocity) > 0.3 or np.linalg.norm(s.gap.right.velocity) > 0.3
               for t in dynamic.tubes for s in t.segments)


OFFSET_DOOR = ROOM + (Wall((2.0, -2.5), (2.0, -0.7)), Wall((2.0, 0.3), (2.0, 2.5)))


@pytest.mark.parametrize("model", MODELS, ids=["holonomic", "diffdrive"])
def test_closed_loop_is_mirror_symmetric(model):
    """The scene reflected about the x axis gives the reflected run: (x, -y, -yaw) at every
    cycle. The door is off-centre and the agent moves obliquely, so nothing is symmetric
    by itself."""
    scene = Scene(walls=OFFSET_DOOR, discs=(Disc((3.5, -2.2), 0.25, (0.1, 0.3)),), start=Pose(0.0, -1.0, 0.3))
    a = closed_loop.run(scene, (4.5, 0.5), planner_config(model), rate=10.0, timeout=30.0)
    b = closed_loop.run(scene.mirrored(), (4.5, -0.5), planner_config(model), rate=10.0, timeout=30.0)
    assert a.reached and b.reached and a.collisions == 0
    pa, pb = np.array(a.path), np.array(b.path)
    assert pa.shape == pb.shape
    np.testing.assert_allclose(pb * [1, -1, -1], pa, atol=1e-6)


def test_diffdrive_passes_an_edge_beside_its_path():
    """The doorway edge 0.35 m away but beside the path must not stop a differential-drive
    robot: the safety filter slows only the approach component it can drive (regression:
    scaling the whole forward speed deadlocked it at the door)."""
    scene = Scene(walls=DOORWAY, start=Pose(0.0, 1.5, 0.0))
    result = closed_loop.run(scene, (4.5, 0.0), planner_config(dg.RobotModel.DIFFERENTIAL_DRIVE),
                             rate=10.0, timeout=40.0)
    assert result.reached and result.collisions == 0


def test_diffdrive_passes_a_table_corner_in_the_factory():
    """The deadlock of the static Factory benchmark (diffdrive; 1-9 of 25 trials of every
    mode timed out so): start 1 to goal 0 brings the robot 0.32 m from a table corner,
    outside r_infl = 0.3 m but inside the filter's r_u = 0.35 m. The filter, which then
    forbade any approach, zeroed the forward speed of every gap trajectory past the corner
    (the planner's scoring allows down to r_infl), and the robot turned in place until the
    time limit. Now it arrives in about 41 s."""
    from dynamic_gap.scenarios import load_scenario
    from dynamic_gap.trial import run_trial

    m = run_trial(load_scenario("factory", 0), 1, 0, "dgap+", "diffdrive", seed=0, time_limit=60.0)
    assert m.outcome == "success", m.outcome


def drive_past_person(scene, person, goal_world, cycles):
    """Closed loop at 10 Hz (holonomic, ideal odometry) toward a world goal; returns the
    sources of the tracked trajectories, the closest robot-person surface distance and the
    robot poses."""
    from dynamic_gap.scene import ScanGeometry, Twist, integrate_pose

    planner = dg.Planner(planner_config(dg.RobotModel.HOLONOMIC))
    geometry = ScanGeometry.full_circle(512)
    pose, twist, sources, closest, poses = scene.start, Twist(), set(), math.inf, []
    for k in range(cycles):
        t = 0.1 * k
        goal = pose.to_body(np.array([goal_world]))[0]
        out = planner.update(dg.PlannerInput(scene.scan(pose, t, geometry),
                                             dg.EgoMotion([twist.vx, twist.vy], twist.omega),
                                             dg.Pose2(pose.position, pose.yaw), [goal], t))
        if out.status == dg.Status.OK:
            sources.add(out.chosen.source)
        v = np.array(out.command.linear_velocity, dtype=float)
        twist = Twist(float(v[0]), float(v[1]), float(out.command.angular_velocity))
        pose = integrate_pose(pose, twist, 0.1)
        poses.append(pose)
        closest = min(closest, np.linalg.norm(pose.position - person.center_at(t + 0.1)) - person.radius - 0.2)
    return sources, closest, poses


def test_robot_backs_away_from_a_person_it_cannot_pass():
    """A person walks at 0.3 m/s down a 1.4 m corridor toward the robot; with the inflated
    robot (0.6 m) there is no way past. Standing still would be hit (the person does not
    react), so the planner must escape: an evasive trajectory, and no contact for 8 s."""
    walls = (Wall((-6.0, -0.7), (8.0, -0.7)), Wall((-6.0, 0.7), (8.0, 0.7)))
    person = Disc((3.0, 0.0), 0.25, (-0.3, 0.0))
    sources, closest, _ = drive_past_person(Scene(walls=walls, discs=(person,), start=Pose()), person, (7.0, 0.0), 80)
    assert dg.TrajectorySource.EVASIVE in sources
    assert closest > 0.0, f"the person reached the robot (closest {closest:.3f} m)"


def test_robot_steps_aside_in_a_room_too_small_for_a_straight_escape():
    """A person walks through the door of a 3 m x 3 m room straight at the robot, which wants
    to leave through that door. Every straight escape that drives on to the horizon (2 m at
    0.4 m/s) ends in a wall, so only escapes that stop short of the walls are safe: the
    robot must step aside, let the person pass and never be touched."""
    walls = (Wall((-1.5, -1.5), (1.5, -1.5)), Wall((-1.5, 1.5), (1.5, 1.5)), Wall((-1.5, -1.5), (-1.5, 1.5)),
             Wall((1.5, -1.5), (1.5, -0.8)), Wall((1.5, 0.8), (1.5, 1.5)))
    # The door (1.6 m) is wider than the person, so the person's edges are gap points and its
    # motion is known; in a door the person fills, there is no gap and nothing moves for the
    # planner (gap-based dynamics are known only at gap end points).
    person = Disc((3.0, 0.0), 0.25, (-0.3, 0.0))
    scene = Scene(walls=walls, discs=(person,), start=Pose(-0.5, 0.0, 0.0))
    sources, closest, poses = drive_past_person(scene, person, (4.0, 0.0), 140)
    assert dg.TrajectorySource.EVASIVE in sources
    assert closest > 0.0, f"the person reached the robot (closest {closest:.3f} m)"
    inside = [p for p in poses if p.position[0] < 1.3]  # before it leaves through the door
    assert all(float(np.max(np.abs(p.position))) < 1.5 - 0.2 for p in inside), "the escape drove into a wall"
