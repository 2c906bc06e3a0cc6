"""sim_node's message conversions, with the ROS message classes and no master: fields,
frames, stamps, and that every message serializes and reads back (types are right)."""

import io
import math

import numpy as np
import pytest
from dynamic_gap.sim import Lidar

# The message classes come from Debian's ROS packages: imported by the fixture, so that
# without them this file still collects and `-m "not ros"` (the wheel's run) deselects it.
pytestmark = pytest.mark.ros


@pytest.fixture(scope="module")
def msg():
    from dynamic_gap.ros import messages

    return messages


def round_trip(m):
    buf = io.BytesIO()
    m.serialize(buf)
    out = type(m)()
    out.deserialize(buf.getvalue())
    return out


def test_stamp_has_no_float_residue(msg):
    assert msg.stamp(0.1 * 3).to_nsec() == 300_000_000
    assert msg.stamp(12.8).secs == 12 and msg.stamp(12.8).nsecs == 800_000_000
    assert msg.clock(2.5).clock.to_sec() == 2.5


@pytest.mark.parametrize("yaw", [0.0, 0.7, -2.0, math.pi - 1e-6])
def test_yaw_quaternion_round_trip(msg, yaw):
    q = msg.yaw_quaternion(yaw)
    assert q.x == 0.0 and q.y == 0.0 and q.z ** 2 + q.w ** 2 == pytest.approx(1.0)
    assert msg.quaternion_yaw(q) == pytest.approx(yaw)


def test_laser_scan_keeps_layout_and_no_return(msg):
    lidar = Lidar(beams=8, angle_min=-math.pi, angle_increment=2 * math.pi / 8, range_max=5.0)
    ranges = np.array([1.0, np.inf, 2.5, 0.04, 5.0, np.inf, 3.0, 4.0])
    m = round_trip(msg.laser_scan(lidar, ranges, 1.5, "laser", 0.1))
    assert m.header.frame_id == "laser" and m.header.stamp.to_sec() == 1.5
    assert m.angle_min == pytest.approx(-math.pi)
    assert m.angle_max == pytest.approx(-math.pi + 7 * 2 * math.pi / 8)  # the last beam, not + 2 pi
    assert m.range_min == pytest.approx(0.05) and m.range_max == 5.0 and m.scan_time == pytest.approx(0.1)
    assert len(m.ranges) == 8 and math.isinf(m.ranges[1]) and m.ranges[3] == pytest.approx(0.04)


def test_odometry_pose_in_odom_twist_in_base(msg):
    m = round_trip(msg.odometry((1.0, -2.0, 0.5), (0.3, 0.1, -0.4), 3.0, "odom", "base_link"))
    assert (m.header.frame_id, m.child_frame_id) == ("odom", "base_link")
    assert (m.pose.pose.position.x, m.pose.pose.position.y) == (1.0, -2.0)
    assert msg.quaternion_yaw(m.pose.pose.orientation) == pytest.approx(0.5)
    assert (m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.angular.z) == pytest.approx((0.3, 0.1, -0.4))


def test_transforms(msg):
    t = msg.tf_message(msg.transform("map", "odom", (0.0, 0.0, 0.0), 0.0),
                       msg.transform("base_link", "laser", (0.1, 0.0, math.pi), 0.0))
    t = round_trip(t)
    assert [(x.header.frame_id, x.child_frame_id) for x in t.transforms] == [("map", "odom"), ("base_link", "laser")]
    assert t.transforms[1].transform.translation.x == pytest.approx(0.1)
    assert abs(msg.quaternion_yaw(t.transforms[1].transform.rotation)) == pytest.approx(math.pi)


def test_goal_is_stamped_zero_in_the_given_frame(msg):
    g = round_trip(msg.goal_pose((6.3, 0.0), 0.0, "odom"))
    assert g.header.frame_id == "odom" and g.header.stamp.to_nsec() == 0
    assert (g.pose.position.x, g.pose.position.y) == (6.3, 0.0)


def test_path_poses_face_the_next_point(msg):
    p = round_trip(msg.path(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]), "odom"))
    assert [(q.pose.position.x, q.pose.position.y) for q in p.poses] == [(0, 0), (1, 0), (1, 1)]
    yaws = [msg.quaternion_yaw(q.pose.orientation) for q in p.poses]
    assert yaws == pytest.approx([0.0, math.pi / 2, math.pi / 2])


def test_agent_markers_one_cylinder_and_arrow_per_agent_plus_robot(msg):
    pos = np.array([[1.0, 2.0], [-1.0, 0.5]])
    vel = np.array([[0.0, -0.7], [0.7, 0.0]])
    m = round_trip(msg.agent_markers(pos, vel, np.array([0.25, 0.3]), 0.2, 4.0, "map", "base_link"))
    by_ns = {}
    for k in m.markers:
        by_ns.setdefault(k.ns, []).append(k)
    assert [k.id for k in by_ns["agents"]] == [0, 1] and [k.id for k in by_ns["agent_velocities"]] == [0, 1]
    body = by_ns["agents"][1]
    assert (body.pose.position.x, body.pose.position.y) == (-1.0, 0.5) and body.scale.x == pytest.approx(0.6)
    tip = by_ns["agent_velocities"][0].points[1]
    assert (tip.x, tip.y) == pytest.approx((1.0, 1.3))  # 1 s ahead
    robot = by_ns["robot"][0]
    assert robot.header.frame_id == "base_link" and robot.scale.x == pytest.approx(0.4)
    assert all(k.header.stamp.to_sec() == 4.0 for k in m.markers)


def test_map_markers_walls_and_goal(msg):
    segs = np.array([[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 1.0, 2.0]])
    m = round_trip(msg.map_markers(segs, (3.0, 4.0), 0.3, "map"))
    walls, goal = m.markers
    assert walls.type == walls.LINE_LIST and len(walls.points) == 4
    assert (walls.points[3].x, walls.points[3].y) == (1.0, 2.0)
    assert (goal.pose.position.x, goal.pose.position.y) == (3.0, 4.0) and goal.scale.x == pytest.approx(0.6)


def test_occupancy_grid_marks_the_cells_the_walls_cross(msg):
    # 0.1 m cells, margin 0.25: origin (-0.2, -0.2), 8 x 5 cells over x in [-0.2, 0.6], y in [-0.2, 0.3]
    segs = np.array([[0.05, 0.05, 0.35, 0.05]])
    m = round_trip(msg.occupancy_grid(segs, 0.1, "map", margin=0.25))
    assert m.header.frame_id == "map" and m.info.resolution == pytest.approx(0.1)
    assert (m.info.origin.position.x, m.info.origin.position.y) == pytest.approx((-0.2, -0.2))
    assert (m.info.width, m.info.height) == (8, 5)
    cells = np.array(m.data, dtype=int).reshape(5, 8)
    expected = np.zeros((5, 8), int)
    expected[2, 2:6] = 100  # y = 0.05 is row 2; x = 0.05 .. 0.35 are columns 2 .. 5
    assert (cells == expected).all()


def test_occupancy_grid_diagonal_wall_is_closed(msg):
    # a diagonal wall must not leave a corner-to-corner hole that a 4-neighbour wavefront
    # could slip through: its cells are 4-connected from one end to the other
    m = msg.occupancy_grid(np.array([[0.0, 0.0, 1.0, 1.0]]), 0.1, "map", margin=0.0)
    cells = np.array(m.data, dtype=int).reshape(m.info.height, m.info.width)
    assert (m.info.width, m.info.height) == (10, 10)
    assert all(cells[i, i] == 100 for i in range(10))
    seen, todo = {(0, 0)}, [(0, 0)]
    while todo:
        r, c = todo.pop()
        for n in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            if n not in seen and 0 <= n[0] < 10 and 0 <= n[1] < 10 and cells[n] == 100:
                seen.add(n)
                todo.append(n)
    assert (9, 9) in seen
    assert (cells == 100).sum() <= 2 * 10, "the wall is more than two cells thick"
