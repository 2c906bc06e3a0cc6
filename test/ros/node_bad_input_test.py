#!/usr/bin/env python3
"""rostest node for dynamic_gap_node on bad input: it plays the robot (scan, odometry, goal,
tf) and checks, phase by phase, that the node neither crashes nor moves the robot when it
must not, and says why in ~status and in its log (/rosout):

1. scans and a goal but no odometry: zero cmd_vel, reason "no odometry received yet";
2. NaN-only scans (odometry now present): zero cmd_vel, status no_safe_trajectory;
3. a goal behind a wall across the robot's path (0.6 m ahead, 6 m wide): every command
   finite and within the robot's limits, and the node still publishing;
4. scans from a frame tf does not know (a laser whose mounting is missing): each is dropped;
   once the last accepted scan is older than scan_timeout, zero cmd_vel, and ~status says
   that scans are dropped and names the missing transform.
The laser is mounted 0.1 m ahead of the base and turned by 90 degrees (static tf), so the
node's scan transform is exercised too.
"""

import math
import os
import subprocess
import sys
import threading
import time
import unittest

import roslib.packages
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String

# robot_messages.py lies beside this script (in the source tree, and installed beside it);
# catkin's devel-space relay runs the script from another folder, so its own folder is added.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from robot_messages import full_circle_scan, goal_in_odom, standing_odometry  # noqa: E402

BEAMS = 360
LASER_X, LASER_YAW = 0.1, math.pi / 2
MAX_V, MAX_W = 0.4, 0.8  # the node's defaults (robot.max_linear_velocity, max_angular_velocity)
WALL_X = 0.6  # phase 3: a wall x = 0.6 m ahead of the base, from y = -3 to 3
UNMOUNTED = "laser_without_tf"  # phase 4: a scan frame with no transform to base_link


def wall_range(theta_laser):
    """Laser range to the wall x = WALL_X (base frame) for a laser beam at theta (laser frame)."""
    heading = theta_laser + LASER_YAW  # beam direction in the base frame
    dx = math.cos(heading)
    if dx < 1e-6:
        return math.inf
    r = (WALL_X - LASER_X) / dx
    y = r * math.sin(heading)
    return r if abs(y) <= 3.0 else math.inf


class BadInputTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.cmds = []
        self.statuses = []
        self.logs = []
        rospy.Subscriber("cmd_vel", Twist, self.keep(self.cmds))
        rospy.Subscriber("dynamic_gap_node/status", String, self.keep(self.statuses))
        rospy.Subscriber("/rosout", Log, self.keep(self.logs))
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=1)
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=1)
        self.goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = "base_link", "laser"
        t.transform.translation.x = LASER_X
        t.transform.rotation.z, t.transform.rotation.w = math.sin(LASER_YAW / 2), math.cos(LASER_YAW / 2)
        self.static_tf.sendTransform(t)

    def keep(self, store):
        def callback(msg):
            with self.lock:
                store.append(msg)

        return callback

    def clear(self):
        with self.lock:
            self.cmds.clear()
            self.statuses.clear()

    def scan(self, ranges, frame="laser"):
        self.scan_pub.publish(full_circle_scan(ranges, frame, 5.0))

    def odom(self):
        self.odom_pub.publish(standing_odometry())

    def goal(self, x, y):
        self.goal_pub.publish(goal_in_odom(x, y))

    def run_phase(self, seconds, ranges, with_odom, frame="laser"):
        end = time.time() + seconds
        while time.time() < end and not rospy.is_shutdown():
            if with_odom:
                self.odom()
            self.scan(ranges, frame)
            time.sleep(0.05)

    def wait_for_node(self):
        deadline = time.time() + 30.0
        while time.time() < deadline and not self.statuses:
            time.sleep(0.1)
        self.assertTrue(self.statuses, "dynamic_gap_node published no ~status within 30 s")

    def node_warnings(self):
        with self.lock:
            return [m.msg for m in self.logs if m.name.endswith("dynamic_gap_node") and m.level >= Log.WARN]

    def test_bad_input(self):
        self.wait_for_node()
        free = [math.inf] * BEAMS

        # 1. No odometry at all.
        self.goal(3.0, 0.0)
        self.clear()
        self.run_phase(2.0, free, with_odom=False)
        with self.lock:
            cmds, statuses = list(self.cmds), [s.data for s in self.statuses]
        self.assertGreater(len(cmds), 5, "the node stopped publishing cmd_vel without odometry")
        self.assertTrue(all(c.linear.x == c.linear.y == c.angular.z == 0.0 for c in cmds), "moved without odometry")
        self.assertIn("refused: no odometry received yet", statuses)
        self.assertTrue(any("no odometry received yet" in w for w in self.node_warnings()),
                        "no warning naming the missing odometry in the node's log")

        # 2. NaN-only scans. The first half second is a transition: a cycle may still plan
        # on the last free scan of phase 1 with the now fresh odometry (and rightly move), so
        # only what follows it is checked (that race failed one CI run in four).
        self.run_phase(0.5, [math.nan] * BEAMS, with_odom=True)
        self.clear()
        self.run_phase(2.0, [math.nan] * BEAMS, with_odom=True)
        with self.lock:
            cmds, statuses = list(self.cmds), [s.data for s in self.statuses]
        self.assertGreater(len(cmds), 5)
        self.assertTrue(all(c.linear.x == c.linear.y == c.angular.z == 0.0 for c in cmds), "moved on a NaN-only scan")
        self.assertTrue(any(s.startswith("no_safe_trajectory") for s in statuses), statuses[-3:])
        self.assertTrue(any("no_safe_trajectory" in w for w in self.node_warnings()))

        # 3. Goal behind a wall across the path.
        self.goal(3.0, 0.0)
        self.clear()
        self.run_phase(3.0, [wall_range(-math.pi + i * 2 * math.pi / BEAMS) for i in range(BEAMS)], with_odom=True)
        with self.lock:
            cmds, statuses = list(self.cmds), list(self.statuses)
        self.assertGreater(len(cmds), 10, "the node stopped publishing (crashed?) with a goal behind a wall")
        self.assertGreater(len(statuses), 10)
        for c in cmds:
            v = math.hypot(c.linear.x, c.linear.y)
            self.assertTrue(math.isfinite(v) and math.isfinite(c.angular.z), c)
            self.assertLessEqual(v, MAX_V + 1e-6, c)
            self.assertLessEqual(abs(c.angular.z), MAX_W + 1e-6, c)
        rospy.loginfo("goal behind a wall: %d commands, last status: %s", len(cmds), statuses[-1].data)

        # 4. The laser's transform missing: scans in a frame tf has never heard of. The
        # first scan_timeout (0.5 s) still plans on the last accepted scan; after it, the
        # node stops and says why.
        self.run_phase(1.0, free, with_odom=True, frame=UNMOUNTED)
        self.clear()
        self.run_phase(2.0, free, with_odom=True, frame=UNMOUNTED)
        with self.lock:
            cmds, statuses = list(self.cmds), [s.data for s in self.statuses]
        self.assertGreater(len(cmds), 5, "the node stopped publishing cmd_vel while dropping scans")
        self.assertTrue(all(c.linear.x == c.linear.y == c.angular.z == 0.0 for c in cmds),
                        "moved while every scan was dropped")
        dropped = [s for s in statuses if s.startswith("refused: newest scan ")
                   and " scan(s) dropped since the last accepted one, the last because no transform "
                       f"base_link <- {UNMOUNTED}" in s]
        self.assertTrue(dropped, statuses[-3:])
        self.assertTrue(any(f"scan dropped: no transform base_link <- {UNMOUNTED}" in w for w in self.node_warnings()),
                        "no warning naming the missing laser transform in the node's log")


class BadParameterTest(unittest.TestCase):
    """A bad parameter stops dynamic_gap_node with exit code 2 and the reason on stderr: the
    message used to be logged while ROS shut down and never printed."""

    def run_node(self, name, *args):
        # The executable as roslaunch finds it, the first on the package path: `rosrun` asks
        # which one on its stdin when several builds are on the path (CI has the sanitizer
        # build's beside this one) and, with no answer, exits 127.
        found = roslib.packages.find_node("dynamic_gap", "dynamic_gap_node")
        self.assertTrue(found, "dynamic_gap_node not found on the package path")
        return subprocess.run([found[0], f"__name:={name}", *args], capture_output=True, text=True, timeout=30)

    def test_unknown_mode_is_printed(self):
        done = self.run_node("bad_mode_node", "_mode:=dgap+social")
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("mode must be one of dgap+, dgap, static-gap (got 'dgap+social')", done.stderr)

    def test_negative_radius_is_printed(self):
        done = self.run_node("bad_radius_node", "_robot/radius:=-0.1")
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("robot.radius", done.stderr)
        self.assertIn("-0.1", done.stderr)

    def test_negative_diagnostics_period_is_printed(self):
        done = self.run_node("bad_diagnostics_node", "_diagnostics_period:=-1.0")
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("diagnostics_period must be finite and >= 0 (got -1)", done.stderr)


if __name__ == "__main__":
    rospy.init_node("node_bad_input_test")
    # Every TestCase of this script (BadInputTest and BadParameterTest), loaded by the
    # script's module name: catkin's devel-space relay executes this file inside its own
    # "__main__", so loading "__main__" found no test at all (0 tests, which CI reports).
    rostest.rosrun("dynamic_gap", "node_bad_input", os.path.splitext(os.path.basename(__file__))[0])
