#!/usr/bin/env python3
"""rostest node of the move_base tests (test/ros/move_base_*.test, run only when move_base
is installed): waits for move_base's goal (sent by move_base_goal from sim/goal) to end and
asserts its final state (~expect: succeeded | aborted) within ~time_limit simulated seconds,
with no contact (sim/contacts); a success must also be the simulator's (sim/goal_reached), an
abort must come from the recovery behaviours having been tried (~recoveries: the least number
of "Clearing" / "Rotate recovery" warnings move_base must have logged on /rosout). With
~patience true it also checks the plugin's refusal patience inside move_base: the plugin said
it was holding its own stop ("... of refusal_patience") before it handed a refusal over
("handed to move_base"), and move_base's first recovery came after that hand-over, at least
refusal_patience (read from the plugin's parameters) after the hold began.
"""

import threading
import time as wallclock
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from rosgraph_msgs.msg import Log
from std_msgs.msg import Bool, String, UInt32

WALL_LIMIT = 280.0
FINAL = {GoalStatus.SUCCEEDED: "succeeded", GoalStatus.ABORTED: "aborted", GoalStatus.REJECTED: "rejected",
         GoalStatus.PREEMPTED: "preempted", GoalStatus.RECALLED: "recalled", GoalStatus.LOST: "lost"}


class MoveBaseTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.final, self.final_at, self.accepted = None, None, False
        self.reached_at, self.contacts, self.contact_msgs, self.recoveries = None, 0, 0, 0
        rospy.Subscriber("move_base/status", GoalStatusArray, self.on_status)
        rospy.Subscriber("sim/goal_reached", Bool, self.on_goal)
        rospy.Subscriber("sim/contacts", UInt32, self.on_contacts)
        # /rosout, where every node publishes its log (rostest starts no rosout node, so no /rosout_agg)
        rospy.Subscriber("/rosout", Log, self.on_log)
        self.first_hold, self.first_handover, self.first_recovery = None, None, None
        rospy.Subscriber("move_base/DynamicGapPlanner/status", String, self.on_planner_status)

    def on_planner_status(self, m):
        with self.lock:
            now = rospy.get_time()
            if "of refusal_patience" in m.data and self.first_hold is None:
                self.first_hold = now
            if "handed to move_base" in m.data and self.first_handover is None:
                self.first_handover = now

    def on_status(self, m):
        with self.lock:
            for s in m.status_list:
                self.accepted = True
                if s.status in FINAL and self.final is None:
                    self.final, self.final_at = FINAL[s.status], rospy.get_time()

    def on_goal(self, m):
        with self.lock:
            if m.data and self.reached_at is None:
                self.reached_at = rospy.get_time()

    def on_contacts(self, m):
        with self.lock:
            self.contacts = max(self.contacts, m.data)
            self.contact_msgs += 1

    def on_log(self, m):
        if m.name.endswith("move_base") and m.msg.startswith(("Clearing", "Rotate recovery")):
            with self.lock:
                self.recoveries += 1
                if self.first_recovery is None:
                    self.first_recovery = rospy.get_time()

    def test_move_base_ends_as_expected_without_contact(self):
        expect = rospy.get_param("~expect")
        limit = float(rospy.get_param("~time_limit"))
        least_recoveries = int(rospy.get_param("~recoveries", 0))
        wall0 = wallclock.monotonic()
        while not rospy.is_shutdown() and wallclock.monotonic() - wall0 < WALL_LIMIT:
            with self.lock:
                if self.final is not None or rospy.get_time() > limit:
                    break
            wallclock.sleep(0.05)
        settle = rospy.get_time() + 1.5  # the 1 Hz contact re-publication
        while not rospy.is_shutdown() and rospy.get_time() < settle and wallclock.monotonic() - wall0 < WALL_LIMIT:
            wallclock.sleep(0.05)
        with self.lock:
            self.assertTrue(self.accepted, "move_base never had a goal")
            self.assertEqual(self.final, expect, f"move_base's goal: {self.final} at {self.final_at} s "
                                                 f"(limit {limit} s sim time, now {rospy.get_time():.1f} s)")
            self.assertGreater(self.contact_msgs, 0, "no sim/contacts message: the count is unknown")
            self.assertEqual(self.contacts, 0, f"{self.contacts} contacts before the goal ended")
            if expect == "succeeded":
                self.assertIsNotNone(self.reached_at, "move_base succeeded, but the simulated robot is not at the goal")
            self.assertGreaterEqual(self.recoveries, least_recoveries, "fewer recovery behaviours than expected")
            if rospy.get_param("~patience", False):
                patience = float(rospy.get_param("move_base/DynamicGapPlanner/refusal_patience"))
                self.assertIsNotNone(self.first_hold, "the plugin never held a refusal with its own stop")
                self.assertIsNotNone(self.first_handover, "the plugin never handed a refusal to move_base")
                self.assertGreaterEqual(self.first_handover - self.first_hold, patience - 0.15,
                                        "handed over before refusal_patience")
                self.assertIsNotNone(self.first_recovery)
                self.assertGreaterEqual(self.first_recovery, self.first_handover,
                                        "move_base recovered while the plugin still held its stop")
        rospy.loginfo("move_base_checker: %s at %.2f s sim time (simulator's goal at %s), %d recovery warnings, "
                      "%.1f s wall", self.final, self.final_at, self.reached_at, self.recoveries,
                      wallclock.monotonic() - wall0)


if __name__ == "__main__":
    rospy.init_node("move_base_checker")
    rostest.rosrun("dynamic_gap", "move_base_checker", MoveBaseTest)
