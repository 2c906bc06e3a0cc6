"""Messages the rostest nodes publish when they play the robot (imported by the
node_*_test.py scripts, installed beside them)."""

import math

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan


def full_circle_scan(ranges, frame, range_max, age=0.0):
    """A 360-degree scan of len(ranges) beams from -pi, stamped now - age."""
    s = LaserScan()
    s.header.stamp, s.header.frame_id = rospy.Time.now() - rospy.Duration(age), frame
    s.angle_min, s.angle_increment = -math.pi, 2 * math.pi / len(ranges)
    s.angle_max = s.angle_min + (len(ranges) - 1) * s.angle_increment
    s.range_min, s.range_max = 0.05, range_max
    s.ranges = ranges
    return s


def standing_odometry():
    """Odometry now: base_link at the odom origin, at rest."""
    o = Odometry()
    o.header.stamp, o.header.frame_id, o.child_frame_id = rospy.Time.now(), "odom", "base_link"
    o.pose.pose.orientation.w = 1.0
    return o


def goal_in_odom(x, y):
    """A goal pose (x, y) in the odom frame, stamped now."""
    g = PoseStamped()
    g.header.stamp, g.header.frame_id = rospy.Time.now(), "odom"
    g.pose.position.x, g.pose.position.y = x, y
    g.pose.orientation.w = 1.0
    return g


def square_room_ranges(beams, half_side, opening=0.0):
    """Ranges from the centre of a square room (walls `half_side` m away) at `beams` bearings
    from -pi, with a doorway (no return) of half-width `opening` rad straight ahead."""
    def one(theta):
        if abs(theta) < opening:
            return math.inf
        c, s = abs(math.cos(theta)), abs(math.sin(theta))
        return min(half_side / c if c > 1e-9 else math.inf, half_side / s if s > 1e-9 else math.inf)

    return [one(-math.pi + i * 2 * math.pi / beams) for i in range(beams)]
