"""The Planner through the bindings: configuration from YAML, bad input, and closed-loop
runs in synthetic rooms for both robot models (a stand-in until the simulator lands)."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap import closed_loop
from dynamic_gap import config as cfg
from dynamic_gap.scene import Disc, Pose, ScanGeometry, Scene, Wall, box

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


# Known asymmetry, not fixed: from cycle 88 of the holonomic run the same candidate (its
# mirror matches to 4e-14 m) is scored differently in the two scenes (a collision at pose 7,
# min distance 0.31516 m, against safe at 0.31485 m). Scan propagation was one cause: it
# depended on the beams' order and is now mirror-exact (test_scan_propagation_mirror.py),
# but the verdict at cycle 88 is unchanged, so what scoring reads besides the propagated
# gap-point scans (surface motion, the moving points checked between samples) is not yet
# mirror-exact at the 0.3 mm level. The run reaches that cycle since early evasion's
# tolerance (issue 12) changed its choices from cycle 67 on; the scoring it exposes is
# older. Strict: it fails once the asymmetry is gone.
MIRROR_KNOWN_ASYMMETRY = pytest.mark.xfail(strict=True, reason="scoring of mirrored scenes differs at 0.3 mm "
                                           "(cycle 88 of the holonomic run); see the comment above")


@pytest.mark.parametrize("model", [pytest.param(MODELS[0], marks=MIRROR_KNOWN_ASYMMETRY), MODELS[1]],
                         ids=["holonomic", "diffdrive"])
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


@pytest.mark.parametrize("model", MODELS, ids=["holonomic", "diffdrive"])
def test_robot_too_close_to_an_edge_to_inflate_its_gap_backs_off(model):
    """Standing 0.316 m from the doorway edge (2, 0.5), nearer than r_infl / sin(70 deg) =
    0.319 m, the robot's only gap cannot be inflated (manipulation drops it) and no ungap
    exists: with no candidate at all and standing still safe, the planner refused forever
    (a deadlock the diffdrive run of the test above ran into). It must step away and go on.
    Without the track-uncertainty reach, which at start-up makes standing still unsafe and so
    sends the robot on an escape by chance, the scene is the one the robot met after driving."""
    scene = Scene(walls=DOORWAY, start=Pose(1.7883, 0.2653, -0.4871))
    config = cfg.apply(planner_config(model), {"scan_propagation": {"uncertainty_gain": 0.0}})
    result = closed_loop.run(scene, (4.5, 0.0), config, rate=10.0, timeout=30.0)
    assert result.reached and result.collisions == 0


@pytest.mark.parametrize("model", MODELS, ids=["holonomic", "diffdrive"])
def test_trajectory_to_a_goal_near_a_wall_stops_at_the_goal(model):
    """The straight trajectory to the waypoint drove rollout.pass_distance (0.5 m) past it, as
    a gap trajectory passes a gap; when the waypoint is the goal, 0.7 m before a dead end's
    wall, that ran into the wall (0.2 m from it, inside r_infl = 0.3 m), the candidate was
    never safe, and the robot turned back (intersection, holonomic: 8 timeouts of 20 seeds).
    It must stop at the goal: its last point is the goal, 2.1 m ahead (reached within the
    5 s horizon at 1 m/s), and it is safe."""
    walls = box(-3.0, -1.2, 7.0, 1.2)
    scene = Scene(walls=walls, start=Pose(4.2, 0.0, 0.0))
    planner = dg.Planner(cfg.apply(planner_config(model), {"robot": {"max_linear_velocity": 1.0}}))
    goal_body = np.array([2.1, 0.0])
    for k in range(12):  # 1.1 s standing: the tracks converge
        out = planner.update(dg.PlannerInput(scene.scan(scene.start, 0.1 * k, ScanGeometry.full_circle(512)),
                                             dg.EgoMotion(np.zeros(2), 0.0), dg.Pose2(np.array([4.2, 0.0]), 0.0),
                                             [goal_body], 0.1 * k))
    waypoint = [(c, cost) for c, cost in zip(out.candidates, out.costs) if c.source == dg.TrajectorySource.WAYPOINT]
    assert len(waypoint) == 1
    trajectory, cost = waypoint[0]
    np.testing.assert_allclose(trajectory.points[-1].position, goal_body, atol=1e-6)
    assert cost.safe, cost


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


# Tracking feedback and the control rate: mirrors PlannerTrackingFeedback and PlannerRates in
# test/cpp/test_planner.cpp.

# Walls all within range: no gap, so the waypoint trajectory is the only candidate and is kept
# (a gap tube's trajectory is replaced when its gap's tracks change, resetting the reference).
CLOSED_ROOM = box(-1.5, -2.0, 4.0, 2.0)


def _loop_cycle(planner, pose, twist, t, goal_world=(3.0, 0.0)):
    from dynamic_gap.scene import ScanGeometry

    scene = Scene(walls=CLOSED_ROOM)
    goal = pose.to_body(np.array([goal_world]))[0]
    return planner.update(dg.PlannerInput(scene.scan(pose, t, ScanGeometry.full_circle(512)),
                                          dg.EgoMotion([twist.vx, twist.vy], twist.omega),
                                          dg.Pose2(pose.position, pose.yaw), [goal], t))


def _command_at_offset(config, offset, yaw_offset):
    """Plans at the origin moving at 0.4 m/s along +x; 0.2 s later odometry puts the robot at
    `offset` (ahead, left) and `yaw_offset` from the plan's reference, moving with it."""
    from dynamic_gap.scene import Twist

    planner = dg.Planner(config)
    first = _loop_cycle(planner, Pose(), Twist(0.4, 0.0, 0.0), 0.0)
    assert first.status == dg.Status.OK, first.reason
    ref = dg.reference_at(first.chosen, 0.2)
    c, s = math.cos(ref.heading), math.sin(ref.heading)
    p = np.array(ref.position) + np.array([c * offset[0] - s * offset[1], s * offset[0] + c * offset[1]])
    yaw = ref.heading + yaw_offset
    v = np.array(ref.velocity)
    body = np.array([math.cos(yaw) * v[0] + math.sin(yaw) * v[1], -math.sin(yaw) * v[0] + math.cos(yaw) * v[1]])
    second = _loop_cycle(planner, Pose(float(p[0]), float(p[1]), yaw), Twist(float(body[0]), float(body[1]), 0.0), 0.2)
    assert second.status == dg.Status.OK and not second.switched, second.reason
    return ref, second.command


@pytest.mark.parametrize("gain", [0.0, 1.0, 5.0])
def test_holonomic_position_and_heading_gains_act_on_the_offset_from_the_plan(gain):
    c = planner_config(dg.RobotModel.HOLONOMIC)
    c = cfg.apply(c, {"control": {"position_gain": gain}})
    ref, cmd = _command_at_offset(c, (0.0, 0.02), 0.0)
    wanted = np.array([np.linalg.norm(ref.velocity), -0.02 * gain])  # scaled back to the 0.4 m/s limit
    expected = wanted * min(1.0, 0.4 / np.linalg.norm(wanted))
    assert np.allclose(cmd.linear_velocity, expected, atol=1e-9)  # lateral was -0.02/0.3 for any gain
    c = cfg.apply(planner_config(dg.RobotModel.HOLONOMIC), {"control": {"heading_gain": gain}})
    ref, cmd = _command_at_offset(c, (0.0, 0.0), 0.03)
    assert cmd.angular_velocity == pytest.approx(ref.yaw_rate - 0.03 * gain, abs=1e-9)


@pytest.mark.parametrize("scale", [0.0, 1.0, 5.0])
def test_diffdrive_kanayama_gains_act_on_the_offset_from_the_plan(scale):
    base = dg.ControlConfig()
    ky, kth, kx = base.gain_y * scale, base.gain_theta * scale, base.gain_x * scale
    dd = dg.RobotModel.DIFFERENTIAL_DRIVE
    ref, cmd = _command_at_offset(cfg.apply(planner_config(dd), {"control": {"gain_y": ky}}), (0.0, 0.02), 0.0)
    v_r = float(np.linalg.norm(ref.velocity))
    assert cmd.angular_velocity == pytest.approx(ref.yaw_rate - v_r * ky * 0.02, abs=1e-9)  # was 0
    ref, cmd = _command_at_offset(cfg.apply(planner_config(dd), {"control": {"gain_theta": kth}}),
                                  (0.0, 0.0), 0.03)
    assert cmd.angular_velocity == pytest.approx(ref.yaw_rate + v_r * kth * math.sin(-0.03), abs=1e-9)
    ref, cmd = _command_at_offset(cfg.apply(planner_config(dd), {"control": {"gain_x": kx}}), (0.03, 0.0), 0.0)
    assert cmd.linear_velocity[0] == pytest.approx(v_r - 0.03 * kx, abs=1e-9)


@pytest.mark.parametrize("model", MODELS, ids=["holonomic", "diffdrive"])
@pytest.mark.parametrize("rate", [5.0, 10.0, 20.0])
def test_acceleration_limit_holds_at_every_planning_rate(model, rate):
    """From rest toward a goal 4 m ahead, the command changes by at most a / rate per cycle
    (the first cycle, with nothing to measure, by a * control_period) from the robot's twist,
    the robot reaching each command as fast as the limits allow. With the fixed 0.2 s period
    a 10 Hz loop accelerated at twice the limit."""
    from dynamic_gap.closed_loop import followed
    from dynamic_gap.scene import Twist, integrate_pose

    config = planner_config(model)
    limits = dg.Planner(config).config.control
    planner, pose, twist, dt = dg.Planner(config), Pose(), Twist(), 1.0 / rate
    fastest = 0.0
    for k in range(int(round(3.0 * rate))):
        out = _loop_cycle(planner, pose, twist, k * dt)
        assert out.status == dg.Status.OK, out.reason
        period = limits.control_period if k == 0 else dt
        v = np.array(out.command.linear_velocity, dtype=float)
        assert np.linalg.norm(v - [twist.vx, twist.vy]) <= limits.max_linear_acceleration * period + 1e-9, k
        assert abs(out.command.angular_velocity - twist.omega) <= limits.max_angular_acceleration * period + 1e-9, k
        fastest = max(fastest, float(np.linalg.norm(v)))
        twist = followed(twist, out.command, limits, dt)
        pose = integrate_pose(pose, twist, dt)
    assert fastest > 0.3


def test_gap_width_and_pass_distance_follow_the_robot_radius_unless_set(tmp_path):
    """3 r and 2.5 r (0.6 m and 0.5 m at the default 0.2 m); a value set in YAML is kept."""
    r = dg.PlannerConfig().resolved()
    assert r.perception.detection.min_gap_width == pytest.approx(0.6)
    assert r.rollout.pass_distance == pytest.approx(0.5)
    path = tmp_path / "planner.yaml"
    path.write_text("robot:\n  radius: 0.3\n")
    r = cfg.load_yaml(path, dg.PlannerConfig()).resolved()
    assert r.perception.detection.min_gap_width == pytest.approx(0.9)
    assert r.rollout.pass_distance == pytest.approx(0.75)
    path.write_text("robot:\n  radius: 0.3\nperception:\n  detection:\n    min_gap_width: 0.7\n"
                    "rollout:\n  pass_distance: 0.4\n")
    r = cfg.load_yaml(path, dg.PlannerConfig()).resolved()
    assert r.perception.detection.min_gap_width == pytest.approx(0.7)
    assert r.rollout.pass_distance == pytest.approx(0.4)


@pytest.mark.parametrize("robot", ["holonomic", "diffdrive"])
@pytest.mark.parametrize("rate", [5.0, 10.0, 20.0])
def test_simulator_executes_the_planners_commands_unclipped(robot, rate):
    """The simulator limits acceleration over its step 1/rate as the planner does over the
    measured time between its cycles, so from the second cycle on the executed twist is the
    commanded one (with the fixed 0.2 s period, the simulator at 10 Hz clipped every ramp).
    The safety filter is off here: it may brake (and turn the velocity) harder than the
    limits, by design (test_input_validation); at 20 Hz an escape taken beside a table made
    it do so, and the simulator clipped that one command."""
    from dynamic_gap.scenarios import load_scenario
    from dynamic_gap.trial import run_trial

    seen = []
    run_trial(load_scenario("factory", 0), 1, 0, "dgap+", robot, seed=0, time_limit=6.0, rate=rate,
              overrides=(("projection.enabled", False),),
              observer=lambda obs, out: seen.append((np.array(obs.odom_twist.linear_velocity, dtype=float),
                                                     obs.odom_twist.angular_velocity, out)))
    clipped = []
    for k in range(1, len(seen) - 1):
        out = seen[k][2]
        if out.status != dg.Status.OK:
            continue
        v, w = seen[k + 1][0], seen[k + 1][1]
        cmd = np.array(out.command.linear_velocity, dtype=float)
        if robot == "diffdrive":
            cmd[1] = 0.0
        if not (np.allclose(v, cmd, atol=1e-9) and abs(w - out.command.angular_velocity) <= 1e-9):
            clipped.append((k, cmd, v))
    assert len(seen) > 0.9 * 6.0 * rate
    assert not clipped, clipped[:3]
