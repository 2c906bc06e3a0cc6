"""Simulator state -> ROS 1 messages for ``sim_node``.

Needs the message packages (sensor_msgs, nav_msgs, ...) and genpy, not rospy and not a
master: each function returns a message built from plain values, so pytest checks them
directly. Times are sim seconds, converted with genpy.Time (rospy.Time is a subclass).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from dynamic_gap.ros import ros_imports

with ros_imports("dynamic_gap.ros.messages"):
    import genpy
    from geometry_msgs.msg import Point, PoseStamped, Quaternion, TransformStamped, Vector3
    from nav_msgs.msg import OccupancyGrid, Odometry, Path
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan
    from std_msgs.msg import ColorRGBA
    from tf2_msgs.msg import TFMessage
    from visualization_msgs.msg import Marker, MarkerArray

#: Height (m) of the agent and robot cylinders in RViz (display only).
AGENT_HEIGHT = 1.7
ROBOT_HEIGHT = 0.4


def stamp(t: float) -> genpy.Time:
    """Sim seconds as a ROS time (nanoseconds rounded, so 0.1 * k has no float residue)."""
    return genpy.Time(nsecs=int(round(t * 1e9)))


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw))


def quaternion_yaw(q: Quaternion) -> float:
    """Yaw (rad) of a quaternion (the inverse of yaw_quaternion for rotations about z)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def clock(t: float) -> Clock:
    return Clock(clock=stamp(t))


def laser_scan(lidar, ranges: np.ndarray, t: float, frame: str, scan_period: float) -> LaserScan:
    """The scan as a driver publishes it: the Lidar's beam layout, +inf where nothing was
    hit (REP 117), all beams taken at once (time_increment 0)."""
    m = LaserScan()
    m.header.stamp = stamp(t)
    m.header.frame_id = frame
    m.angle_min = lidar.angle_min
    m.angle_increment = lidar.angle_increment
    m.angle_max = lidar.angle_min + lidar.angle_increment * (lidar.beams - 1)
    m.time_increment = 0.0
    m.scan_time = scan_period
    m.range_min = lidar.range_min
    m.range_max = lidar.range_max
    m.ranges = [float(r) for r in ranges]
    return m


def odometry(pose: Sequence[float], twist: Sequence[float], t: float, odom_frame: str, base_frame: str) -> Odometry:
    """Pose (x, y, yaw) in the odom frame, twist (vx, vy, w) in the base frame (ROS: the
    twist is in child_frame_id)."""
    m = Odometry()
    m.header.stamp = stamp(t)
    m.header.frame_id = odom_frame
    m.child_frame_id = base_frame
    x, y, yaw = pose
    m.pose.pose.position = Point(x, y, 0.0)
    m.pose.pose.orientation = yaw_quaternion(yaw)
    vx, vy, w = twist
    m.twist.twist.linear = Vector3(vx, vy, 0.0)
    m.twist.twist.angular = Vector3(0.0, 0.0, w)
    return m


def transform(parent: str, child: str, pose: Sequence[float], t: float) -> TransformStamped:
    """The transform child -> parent of a planar pose (x, y, yaw) of child in parent."""
    m = TransformStamped()
    m.header.stamp = stamp(t)
    m.header.frame_id = parent
    m.child_frame_id = child
    m.transform.translation = Vector3(pose[0], pose[1], 0.0)
    m.transform.rotation = yaw_quaternion(pose[2])
    return m


def tf_message(*transforms: TransformStamped) -> TFMessage:
    return TFMessage(transforms=list(transforms))


def goal_pose(goal: Sequence[float], yaw: float, frame: str) -> PoseStamped:
    """The trial's goal, stamped 0 ("the latest transform" to tf: the goal does not move)."""
    m = PoseStamped()
    m.header.frame_id = frame
    m.pose.position = Point(goal[0], goal[1], 0.0)
    m.pose.orientation = yaw_quaternion(yaw)
    return m


def path(points: np.ndarray, frame: str) -> Path:
    """A world path (N x 2) as a nav_msgs/Path, each pose facing the next point."""
    m = Path()
    m.header.frame_id = frame
    pts = np.asarray(points, float).reshape(-1, 2)
    for i, (x, y) in enumerate(pts):
        j = min(i + 1, len(pts) - 1)
        k = max(j - 1, 0)
        heading = math.atan2(pts[j, 1] - pts[k, 1], pts[j, 0] - pts[k, 0]) if len(pts) > 1 else 0.0
        p = PoseStamped()
        p.header.frame_id = frame
        p.pose.position = Point(float(x), float(y), 0.0)
        p.pose.orientation = yaw_quaternion(heading)
        m.poses.append(p)
    return m


def _marker(ns: str, mid: int, kind: int, frame: str, t: float, color: Sequence[float]) -> Marker:
    m = Marker()
    m.header.frame_id = frame
    m.header.stamp = stamp(t)
    m.ns, m.id, m.type, m.action = ns, mid, kind, Marker.ADD
    m.pose.orientation.w = 1.0
    m.color = ColorRGBA(*color)
    return m


def agent_markers(positions: np.ndarray, velocities: np.ndarray, radii: np.ndarray, robot_radius: float,
                  t: float, map_frame: str, base_frame: str) -> MarkerArray:
    """Each agent as a cylinder of its radius and an arrow of its velocity (1 s ahead), in
    the map frame, and the robot's footprint in the base frame. Ids are the agent indices,
    so every publication replaces the previous one."""
    out = MarkerArray()
    for i, ((x, y), (vx, vy), r) in enumerate(zip(positions, velocities, radii)):
        body = _marker("agents", i, Marker.CYLINDER, map_frame, t, (0.9, 0.45, 0.1, 0.9))
        body.pose.position = Point(float(x), float(y), 0.5 * AGENT_HEIGHT)
        body.scale = Vector3(2.0 * r, 2.0 * r, AGENT_HEIGHT)
        out.markers.append(body)
        arrow = _marker("agent_velocities", i, Marker.ARROW, map_frame, t, (0.9, 0.2, 0.1, 1.0))
        arrow.points = [Point(float(x), float(y), 0.05), Point(float(x + vx), float(y + vy), 0.05)]
        arrow.scale = Vector3(0.05, 0.1, 0.1)  # shaft diameter, head diameter, head length
        out.markers.append(arrow)
    robot = _marker("robot", 0, Marker.CYLINDER, base_frame, t, (0.2, 0.4, 0.9, 0.8))
    robot.pose.position.z = 0.5 * ROBOT_HEIGHT
    robot.scale = Vector3(2.0 * robot_radius, 2.0 * robot_radius, ROBOT_HEIGHT)
    out.markers.append(robot)
    return out


def map_markers(segments: np.ndarray, goal: Sequence[float], goal_tolerance: float, map_frame: str) -> MarkerArray:
    """The walls as one line list and the goal as a disc of the goal tolerance (latched,
    stamped 0)."""
    out = MarkerArray()
    walls = _marker("walls", 0, Marker.LINE_LIST, map_frame, 0.0, (0.1, 0.1, 0.1, 1.0))
    walls.scale.x = 0.05  # line width (m)
    for x0, y0, x1, y1 in np.asarray(segments, float).reshape(-1, 4):
        walls.points += [Point(float(x0), float(y0), 0.0), Point(float(x1), float(y1), 0.0)]
    out.markers.append(walls)
    g = _marker("goal", 0, Marker.CYLINDER, map_frame, 0.0, (0.1, 0.8, 0.2, 0.5))
    g.pose.position = Point(float(goal[0]), float(goal[1]), 0.01)
    g.scale = Vector3(2.0 * goal_tolerance, 2.0 * goal_tolerance, 0.02)
    out.markers.append(g)
    return out


def occupancy_grid(segments: np.ndarray, resolution: float, map_frame: str, margin: float = 0.5) -> OccupancyGrid:
    """The walls as a map for move_base's static costmap layer (latched, stamped 0): every
    cell a wall passes through is occupied (100), every other cell free (0): the simulator
    knows its whole world, nothing is unknown. The grid covers the walls' bounding box plus
    `margin` on each side, with its origin at that box's lower-left corner."""
    segs = np.asarray(segments, float).reshape(-1, 4)
    pts = np.vstack([segs[:, :2], segs[:, 2:]])
    origin = pts.min(axis=0) - margin
    # cells, rounded up (the 1e-9 keeps an exact multiple from growing a cell of float residue)
    width, height = (int(math.ceil(v / resolution - 1e-9)) for v in pts.max(axis=0) + margin - origin)
    cells = np.zeros((height, width), np.int8)
    for x0, y0, x1, y1 in segs:
        # samples a quarter cell apart: every cell the segment crosses gets one
        n = max(2, int(math.ceil(math.hypot(x1 - x0, y1 - y0) / (0.25 * resolution))) + 1)
        xs, ys = np.linspace(x0, x1, n), np.linspace(y0, y1, n)
        cols = np.clip(((xs - origin[0]) / resolution).astype(int), 0, width - 1)
        rows = np.clip(((ys - origin[1]) / resolution).astype(int), 0, height - 1)
        cells[rows, cols] = 100
        # where a step changes row and column at once, fill the corner too: the line is
        # 4-connected, with no diagonal hole for a 4-neighbour wavefront (navfn) to leak through
        cells[rows[:-1], cols[1:]] = 100
    m = OccupancyGrid()
    m.header.frame_id = map_frame
    m.info.resolution = float(resolution)
    m.info.width, m.info.height = width, height
    m.info.origin.position = Point(float(origin[0]), float(origin[1]), 0.0)
    m.info.origin.orientation.w = 1.0
    m.data = cells.ravel().tolist()  # row-major, row 0 at the origin's y
    return m


__all__ = ["stamp", "yaw_quaternion", "quaternion_yaw", "clock", "laser_scan", "odometry", "transform",
           "tf_message", "goal_pose", "path", "agent_markers", "map_markers",
           "occupancy_grid"]
