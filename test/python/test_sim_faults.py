"""The fault layer (dynamic_gap.sim.faults): each fault does what it says, seeded."""

from __future__ import annotations

import math
from types import SimpleNamespace

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap.sim import Lidar, Robot, Simulator, World
from dynamic_gap.sim.faults import (
    DelayScans,
    DropScans,
    FaultLayer,
    HeldOutput,
    OdometryJumps,
    PartialFieldOfView,
    PopUpAgent,
    ScanNoise,
)


def room_sim(seed=0):
    world = World.from_polygons([[(-3, -3), (3, -3), (3, 3), (-3, 3)]])
    return Simulator(world, [], Robot("holonomic", pose=(0.0, 0.0, 0.0)), Lidar(noise_std=0.0), seed=seed)


def attach(faults, seed=0, sim=None):
    layer = FaultLayer(faults, seed=seed)
    fsim, fplan = layer.attach(sim or room_sim(), dg.Planner())
    return layer, fsim, fplan


def test_scan_noise_has_the_given_std_and_keeps_no_returns():
    truth = room_sim().observe().ranges
    _, fsim, _ = attach([ScanNoise(0.05)], seed=1)
    noisy = np.asarray(fsim.observe().scan.ranges)
    finite = np.isfinite(truth)
    assert finite.sum() > 400
    assert 0.045 < np.std(noisy[finite] - truth[finite]) < 0.055
    assert np.all(np.isinf(noisy[~finite]))


def test_outliers_replace_the_given_fraction_with_every_kind():
    truth = room_sim().observe().ranges
    _, fsim, _ = attach([ScanNoise(0.0, outlier_probability=0.3)], seed=2)
    r = np.asarray(fsim.observe().scan.ranges)
    changed = ~((r == truth) | (np.isinf(r) & np.isinf(truth)))
    assert 0.22 < changed.mean() < 0.38
    assert np.isnan(r).any() and (r == 0.0).any() and np.isinf(r[np.isfinite(truth)]).any()


def test_faults_are_seeded():
    a = np.asarray(attach([ScanNoise(0.05, 0.1)], seed=5)[1].observe().scan.ranges)
    b = np.asarray(attach([ScanNoise(0.05, 0.1)], seed=5)[1].observe().scan.ranges)
    c = np.asarray(attach([ScanNoise(0.05, 0.1)], seed=6)[1].observe().scan.ranges)
    assert np.array_equal(a, b, equal_nan=True) and not np.array_equal(a, c, equal_nan=True)


def test_partial_field_of_view_keeps_the_front_beams():
    full = room_sim().observe()
    _, fsim, _ = attach([PartialFieldOfView(math.pi)])
    scan = fsim.observe().scan
    assert len(scan.ranges) == 257  # bearings -pi/2 .. pi/2 inclusive, 512 beams per turn
    assert scan.angle_min == pytest.approx(-math.pi / 2)
    first = round((-math.pi / 2 - full.scan.angle_min) / full.scan.angle_increment)
    assert np.array_equal(scan.ranges, full.ranges[first:first + 257])
    assert dg.PolarScan(scan, dg.ScanConfig()).full_circle is False


def test_odometry_jumps_every_period_and_persist():
    _, fsim, _ = attach([OdometryJumps(period=0.3, distance=0.5, yaw=0.2)], seed=3)
    poses = [fsim.observe()]
    for _ in range(7):
        poses.append(fsim.step((0.0, 0.0, 0.0), 0.1))
    offsets = [np.hypot(*p.odom_pose.position) for p in poses]
    yaws = [p.odom_pose.yaw for p in poses]
    assert offsets[:3] == [0.0, 0.0, 0.0] and yaws[:3] == [0.0, 0.0, 0.0]  # t = 0, 0.1, 0.2
    assert offsets[3] == pytest.approx(0.5) and abs(yaws[3]) == pytest.approx(0.2)  # t = 0.3
    assert offsets[3:6] == [offsets[3]] * 3  # kept until the next jump at t = 0.6
    assert offsets[6] != offsets[5]
    assert all(p.pose == (0.0, 0.0, 0.0) for p in poses)  # the ground truth is untouched


def test_jumped_odometry_stays_self_consistent():
    """After a jump the odometry integrates from the jumped pose, as a real one does: the
    reported motion runs along the reported heading (a diff-drive robot's odometry never
    moves sideways), at the true speed. Adding the offsets to position and yaw separately
    moved it at 0.2 rad to its own heading."""
    _, fsim, _ = attach([OdometryJumps(period=0.35, distance=0.5, yaw=0.2)], seed=3)
    poses = [fsim.observe()] + [fsim.step((0.5, 0.0, 0.0), 0.1) for _ in range(6)]
    assert abs(poses[4].odom_pose.yaw) == pytest.approx(0.2)  # jumped at t = 0.4 (the next at 0.7)
    for before, after in zip(poses[4:], poses[5:]):  # steps after the jump, straight ahead
        d = np.asarray(after.odom_pose.position) - np.asarray(before.odom_pose.position)
        true_step = math.hypot(after.pose[0] - before.pose[0], after.pose[1] - before.pose[1])
        assert true_step > 0.01
        assert np.hypot(*d) == pytest.approx(true_step, abs=1e-9)
        assert math.atan2(d[1], d[0]) == pytest.approx(after.odom_pose.yaw, abs=1e-9)


def test_popup_agent_appears_inside_the_inflated_radius_and_leaves():
    sim = room_sim()
    layer, fsim, _ = attach([PopUpAgent(at_time=0.2, bearing=0.0, depth=0.5, radius=0.25, duration=0.2)], sim=sim)
    r_robot, r_infl = 0.2, 0.2 * 1.5

    def front(obs):
        return float(np.asarray(obs.scan.ranges)[256])  # bearing 0

    obs = [fsim.observe()] + [fsim.step((0.0, 0.0, 0.0), 0.1) for _ in range(5)]
    assert front(obs[1]) == pytest.approx(3.0)  # t = 0.1: the wall
    surface = r_infl - 0.5 * (r_infl - r_robot)
    for o in obs[2:5]:  # t = 0.2 .. 0.4
        assert front(o) == pytest.approx(surface) and r_robot < front(o) < r_infl
    assert front(obs[5]) == pytest.approx(3.0)  # t = 0.5: gone
    assert all(o.agent_contacts == 0 for o in obs)


def test_popup_agent_contact_counts_as_an_agent_collision():
    sim = room_sim()
    _, fsim, _ = attach([PopUpAgent(at_time=0.1, bearing=0.0, depth=0.5, radius=0.25, duration=5.0)], sim=sim)
    fsim.step((0.0, 0.0, 0.0), 0.1)
    contacts = [fsim.step((1.0, 0.0, 0.0), 0.1).agent_contacts for _ in range(5)]  # drive into it
    assert contacts[-1] == 1 and contacts[0] in (0, 1)


class CountingPlanner:
    """Records the inputs it is given; returns a fixed non-zero command."""

    def __init__(self):
        self.inputs = []
        self.config = dg.Planner().config

    def update(self, inp):
        self.inputs.append(inp)
        command = dg.Command()
        command.linear_velocity = np.array([0.3, 0.0])
        return SimpleNamespace(command=command, status=dg.Status.OK, reason="")


def run_transport(faults, cycles=20, seed=0, max_hold=5):
    layer = FaultLayer(faults, seed=seed, max_hold=max_hold)
    planner = CountingPlanner()
    _, fplan = layer.attach(room_sim(), planner)
    outs = []
    for k in range(cycles):
        inp = dg.PlannerInput(room_sim().observe().scan, dg.EgoMotion(np.zeros(2), 0.0),
                              dg.Pose2(np.zeros(2), 0.0), [np.array([1.0, 0.0])], 0.1 * k)
        outs.append(fplan.update(inp))
    return layer, planner, outs


def test_dropped_scans_hold_the_command_then_stop():
    layer, planner, outs = run_transport([DropScans(probability=1.0)], cycles=8, max_hold=3)
    assert planner.inputs == [] and layer.dropped == 8
    assert all(np.allclose(o.command.linear_velocity, 0.0) for o in outs)  # nothing to hold yet
    layer, planner, outs = run_transport([DropScans(probability=0.3)], cycles=200, seed=4, max_hold=3)
    assert 0.2 < layer.dropped / 200 < 0.4 and len(planner.inputs) == 200 - layer.dropped
    speeds = [o.command.linear_velocity[0] for o in outs]
    assert all(s in (0.0, 0.3) for s in speeds)


def test_dropped_bursts_zero_the_command_after_max_hold():
    layer, planner, outs = run_transport([DropScans(probability=0.2, burst=6)], cycles=200, seed=1, max_hold=2)
    speeds = np.array([o.command.linear_velocity[0] for o in outs])
    delivered = np.array([not isinstance(o, HeldOutput) for o in outs])
    assert (~delivered).any() and (speeds == 0.0).any()
    # held for at most 2 undelivered cycles after a delivered one, then zero
    run = 0
    for d, s in zip(delivered, speeds):
        run = 0 if d else run + 1
        if run > 2:
            assert s == 0.0


def test_delayed_scans_arrive_cycles_late_in_order():
    layer, planner, outs = run_transport([DelayScans(cycles=3)], cycles=10)
    assert [i.time for i in planner.inputs] == pytest.approx([0.1 * k for k in range(7)])
    assert layer.dropped == 3  # the first three cycles had nothing yet


def test_a_trial_runs_through_every_fault():
    from dynamic_gap.bench_faults import VARIANTS, run_one

    for name in VARIANTS:
        record = run_one((name, "corridor_receding", "dgap+", "holonomic", 0, 3.0, 10.0))
        assert record["error"] is None, record["error"]
        assert record["cycles"] > 0
        if name in ("dropped_scans", "delayed_scans"):
            assert record["skipped_cycles"] > 0
