#!/usr/bin/env python3
"""rostest node of the end-to-end tests: watches the simulator's sim/goal_reached and
sim/contacts and asserts that the goal is reached within ~time_limit simulated seconds with
at most ~max_contacts contacts. Also checks that the scenario really ran with its agents
(sim/agents carries ~agents agent cylinders) and that the robot started away from the goal,
so a planner that never moves, or a scenario that lost its agents, cannot pass.

Parameters (private): time_limit (sim s), max_contacts (0), agents (expected count),
settle (sim s to keep counting contacts after the goal, 1.5: the 1 Hz re-publication).
"""

import threading
import time as wallclock
import unittest

import rospy
import rostest
from std_msgs.msg import Bool, UInt32
from visualization_msgs.msg import MarkerArray

#: Wall seconds the test may wait in total (rostest's time-limit is the outer bound).
WALL_LIMIT = 280.0


class SimGoalTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.reached_at = None       # sim time of the first sim/goal_reached = true
        self.first_reached = None    # the first value received (must be false: started away)
        self.contacts = 0            # highest count seen
        self.contact_msgs = 0
        self.agents_seen = None
        rospy.Subscriber("sim/goal_reached", Bool, self.on_goal)
        rospy.Subscriber("sim/contacts", UInt32, self.on_contacts)
        rospy.Subscriber("sim/agents", MarkerArray, self.on_agents)

    def on_goal(self, m):
        with self.lock:
            if self.first_reached is None:
                self.first_reached = m.data
            if m.data and self.reached_at is None:
                self.reached_at = rospy.get_time()

    def on_contacts(self, m):
        with self.lock:
            self.contacts = max(self.contacts, m.data)
            self.contact_msgs += 1

    def on_agents(self, m):
        with self.lock:
            self.agents_seen = sum(1 for k in m.markers if k.ns == "agents")

    def test_goal_reached_without_contact(self):
        limit = float(rospy.get_param("~time_limit"))
        max_contacts = int(rospy.get_param("~max_contacts", 0))
        agents = int(rospy.get_param("~agents"))
        settle = float(rospy.get_param("~settle", 1.5))
        wall0 = wallclock.monotonic()
        sim_now = 0.0

        def wait_until(cond):
            nonlocal sim_now
            while not rospy.is_shutdown() and wallclock.monotonic() - wall0 < WALL_LIMIT:
                sim_now = rospy.get_time()
                with self.lock:
                    if cond():
                        return True
                wallclock.sleep(0.02)
            return False

        wait_until(lambda: self.reached_at is not None or sim_now > limit)
        with self.lock:
            reached_at, first = self.reached_at, self.first_reached
        self.assertIsNotNone(reached_at, f"goal not reached within {limit} s of sim time "
                                         f"(sim time now {sim_now:.1f} s, contacts {self.contacts})")
        self.assertFalse(first, "sim/goal_reached was true from the start: the trial tested nothing")
        self.assertLessEqual(reached_at, limit)
        wait_until(lambda: sim_now > reached_at + settle)  # late contact counts still arrive
        with self.lock:
            self.assertGreater(self.contact_msgs, 0, "no sim/contacts message: the count is unknown")
            self.assertLessEqual(self.contacts, max_contacts,
                                 f"{self.contacts} contacts on the way (goal at {reached_at:.1f} s)")
            self.assertEqual(self.agents_seen, agents, "sim/agents does not show the scenario's agents")
        rospy.loginfo("sim_goal_checker: goal reached at %.2f s sim time, %d contacts, %.1f s wall",
                      reached_at, self.contacts, wallclock.monotonic() - wall0)


if __name__ == "__main__":
    rospy.init_node("sim_goal_checker")
    rostest.rosrun("dynamic_gap", "sim_goal_checker", SimGoalTest)
