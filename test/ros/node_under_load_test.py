#!/usr/bin/env python3
"""rostest node for dynamic_gap_node under load (issue: reliability, "ROS layer under load").

It plays a robot standing in an open room with a goal 3 m ahead and checks, phase by phase:
1. flood: scans at ~200 Hz and odometry at ~400 Hz (20 and 40 times the planning rate):
   cmd_vel keeps to plan_rate (a backlog of queued scans would show as bursts or as a rate
   falling behind), the node plans (status "ok", a forward command) and every command is
   finite and within the limits;
2. out of order: every other scan stamped 0.3 s in the past: still planning, within limits;
3. silence: no scan and no odometry for 2 s: the node keeps publishing, zero commands once
   the data is older than scan_timeout, and a "refused: newest scan ... old" status;
4. resume: data again at 20 Hz: the node plans again ("ok" and a forward command), i.e. no
   deadlock after the outage.
"""

import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String

# robot_messages.py lies beside this script (in the source tree, and installed beside it);
# catkin's devel-space relay runs the script from another folder, so its own folder is added.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from robot_messages import full_circle_scan, goal_in_odom, square_room_ranges, standing_odometry  # noqa: E402

BEAMS = 360
MAX_V, MAX_W = 0.4, 0.8  # the node's defaults (robot.max_linear_velocity, max_angular_velocity)
PLAN_RATE = 10.0
ROOM = 4.0  # the robot in the middle of an 8 m x 8 m room


RANGES = square_room_ranges(BEAMS, ROOM)


class UnderLoadTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.cmds = []      # (wall time, Twist)
        self.statuses = []
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=100)
        rospy.Subscriber("dynamic_gap_node/status", String, self.on_status, queue_size=100)
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=1)
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=1)
        self.goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)

    def on_cmd(self, msg):
        with self.lock:
            self.cmds.append((time.time(), msg))

    def on_status(self, msg):
        with self.lock:
            self.statuses.append(msg.data)

    def take(self):
        with self.lock:
            cmds, statuses = list(self.cmds), list(self.statuses)
            self.cmds.clear()
            self.statuses.clear()
        return cmds, statuses

    def scan(self, age=0.0):
        self.scan_pub.publish(full_circle_scan(RANGES, "base_link", 10.0, age))

    def odom(self):
        self.odom_pub.publish(standing_odometry())

    def goal(self, x, y):
        self.goal_pub.publish(goal_in_odom(x, y))

    def publish_for(self, seconds, scan_period, odom_per_scan=1, out_of_order=False):
        """Publishes scans every scan_period s (odom_per_scan odometry messages each) and
        returns the number of scans sent."""
        end, n = time.time() + seconds, 0
        while time.time() < end and not rospy.is_shutdown():
            for _ in range(odom_per_scan):
                self.odom()
            self.scan(age=0.3 if out_of_order and n % 2 else 0.0)
            n += 1
            time.sleep(scan_period)
        return n

    def assert_within_limits(self, cmds):
        for _, c in cmds:
            v = math.hypot(c.linear.x, c.linear.y)
            self.assertTrue(math.isfinite(v) and math.isfinite(c.angular.z), c)
            self.assertLessEqual(v, MAX_V + 1e-6, c)
            self.assertLessEqual(abs(c.angular.z), MAX_W + 1e-6, c)

    def assert_at_plan_rate(self, cmds, seconds, phase):
        rate = len(cmds) / seconds
        self.assertGreater(rate, 0.6 * PLAN_RATE, f"{phase}: cmd_vel at {rate:.1f} Hz, plan_rate {PLAN_RATE}")
        self.assertLess(rate, 1.5 * PLAN_RATE, f"{phase}: cmd_vel at {rate:.1f} Hz, plan_rate {PLAN_RATE}")
        gaps = [b[0] - a[0] for a, b in zip(cmds, cmds[1:])]
        self.assertLess(max(gaps), 0.5, f"{phase}: {max(gaps):.2f} s without a command")

    def wait_for_node(self):
        deadline = time.time() + 30.0
        while time.time() < deadline and not self.statuses:
            self.publish_for(0.2, 0.05)
        self.assertTrue(self.statuses, "dynamic_gap_node published no ~status within 30 s")

    def test_under_load(self):
        self.goal(3.0, 0.0)
        self.wait_for_node()
        self.publish_for(1.0, 0.05)
        self.take()

        # 1. Flood.
        sent = self.publish_for(3.0, 0.005, odom_per_scan=2)
        cmds, statuses = self.take()
        rospy.loginfo("flood: %d scans (%.0f Hz), %d commands", sent, sent / 3.0, len(cmds))
        self.assertGreater(sent / 3.0, 4 * PLAN_RATE, "the test could not publish fast enough to load the node")
        self.assert_at_plan_rate(cmds, 3.0, "flood")
        self.assert_within_limits(cmds)
        self.assertIn("ok", statuses, statuses[-3:])
        self.assertTrue(any(c.linear.x > 0.05 for _, c in cmds), "no forward command toward the goal")

        # 2. Out of order.
        self.publish_for(2.0, 0.02, out_of_order=True)
        cmds, statuses = self.take()
        self.assert_at_plan_rate(cmds, 2.0, "out of order")
        self.assert_within_limits(cmds)
        self.assertIn("ok", statuses, statuses[-3:])

        # 3. Silence.
        time.sleep(2.0)
        cmds, statuses = self.take()
        self.assert_at_plan_rate(cmds, 2.0, "silence")
        late = [c for t, c in cmds if t > cmds[0][0] + 1.0]  # scan_timeout (0.5 s) passed
        self.assertTrue(late and all(c.linear.x == c.linear.y == c.angular.z == 0.0 for c in late),
                        "moved on stale data")
        self.assertTrue(any(s.startswith("refused: newest scan") for s in statuses), statuses[-3:])

        # 4. Resume.
        self.publish_for(2.0, 0.05)
        cmds, statuses = self.take()
        self.assert_at_plan_rate(cmds, 2.0, "resume")
        self.assert_within_limits(cmds)
        self.assertIn("ok", statuses[len(statuses) // 2:], statuses[-3:])
        self.assertTrue(any(c.linear.x > 0.05 for _, c in cmds), "no forward command after the outage")


if __name__ == "__main__":
    rospy.init_node("node_under_load_test")
    rostest.rosrun("dynamic_gap", "node_under_load", UnderLoadTest)
