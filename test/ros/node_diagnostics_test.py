#!/usr/bin/env python3
"""rostest node for dynamic_gap_node's timings on /diagnostics (issue 14, "End to end").

It plays a robot standing in a room with an opening ahead and a goal beyond it, and checks
that /diagnostics carries the "dynamic_gap: planning cycle" status of this node: every
diagnostics_period (0.5 s in node_diagnostics.test, +-50 %), with the median and max of the
whole cycle and of every stage of the core's timings, each a finite time > 0 with
median <= max, the cycles counted, the last status, and the level WARN exactly when the
slowest cycle took longer than the planning period (plan_rate 10 Hz: 100 ms).
"""

import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

# robot_messages.py lies beside this script (in the source tree, and installed beside it);
# catkin's devel-space relay runs the script from another folder, so its own folder is added.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from robot_messages import full_circle_scan, goal_in_odom, square_room_ranges, standing_odometry  # noqa: E402

NAME = "dynamic_gap: planning cycle"
NODE = "/dynamic_gap_node"
PERIOD = 0.5        # s, diagnostics_period in node_diagnostics.test
PLAN_PERIOD_MS = 100.0  # 1 / plan_rate (10 Hz)
# The ROS layer's cycle and every field of the core's StageTimings (planner.hpp).
STAGES = ["cycle", "perception", "manipulation", "propagation", "feasibility", "rollout",
          "scan_propagation", "scoring", "control", "total"]
BEAMS = 360
ROOM = 4.0  # m, half the room's side
OPENING = math.radians(20.0)  # half-width of the doorway straight ahead


RANGES = square_room_ranges(BEAMS, ROOM, OPENING)  # a doorway straight ahead


class DiagnosticsTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.received = []  # (wall time of arrival, DiagnosticStatus) of our status
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=100)
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=1)
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=1)
        self.goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)

    def on_diagnostics(self, msg):
        now = time.time()
        with self.lock:
            self.received.extend((now, s) for s in msg.status if s.name == NAME and s.hardware_id == NODE)

    def planned_statuses(self):
        with self.lock:
            return [(t, s) for t, s in self.received if int(dict_of(s).get("planned cycles", "0")) > 0]

    def test_status_at_the_period_with_every_stage(self):
        self.goal_pub.publish(goal_in_odom(6.0, 0.0))
        deadline = time.time() + 40.0
        while time.time() < deadline and len(self.planned_statuses()) < 6 and not rospy.is_shutdown():
            self.odom_pub.publish(standing_odometry())
            self.scan_pub.publish(full_circle_scan(RANGES, "base_link", 10.0))
            time.sleep(0.05)
        statuses = self.planned_statuses()
        self.assertGreaterEqual(len(statuses), 6, f"only {len(statuses)} planning-cycle statuses on /diagnostics")

        for _, status in statuses:
            values = dict_of(status)
            for stage in STAGES:
                median = float(values[f"{stage} median (ms)"])
                peak = float(values[f"{stage} max (ms)"])
                self.assertTrue(math.isfinite(median) and median > 0.0, f"{stage} median {median}")
                self.assertTrue(math.isfinite(peak) and peak >= median, f"{stage} max {peak} < median {median}")
            self.assertGreater(int(values["cycles"]), 0)
            self.assertLessEqual(int(values["planned cycles"]), int(values["cycles"]))
            self.assertTrue(values["last status"], "empty last status")
            self.assertEqual(float(values["planning period (ms)"]), PLAN_PERIOD_MS)
            slow = float(values["cycle max (ms)"]) > PLAN_PERIOD_MS
            self.assertEqual(status.level, DiagnosticStatus.WARN if slow else DiagnosticStatus.OK, status.message)
        # The node planned towards the goal through the doorway in the last windows.
        self.assertEqual(dict_of(statuses[-1][1])["last status"], "ok", statuses[-1][1])

        # One status per diagnostics_period, by arrival (wall time: no use_sim_time here).
        arrivals = [t for t, _ in statuses]
        intervals = [b - a for a, b in zip(arrivals, arrivals[1:])]
        rospy.loginfo("diagnostics intervals: %s", " ".join(f"{i:.3f}" for i in intervals))
        for i in intervals:
            self.assertGreater(i, 0.5 * PERIOD, intervals)
            self.assertLess(i, 1.5 * PERIOD, intervals)


def dict_of(status):
    return {kv.key: kv.value for kv in status.values}


if __name__ == "__main__":
    rospy.init_node("node_diagnostics_test")
    # Loaded by the script's module name: catkin's devel-space relay runs this file inside its
    # own "__main__", where loading "__main__" finds no test (see node_bad_input_test.py).
    rostest.rosrun("dynamic_gap", "node_diagnostics", os.path.splitext(os.path.basename(__file__))[0])
