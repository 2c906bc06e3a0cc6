#!/usr/bin/env python3
"""rostest helper: publishes one constant cmd_vel (~vx, ~vy, ~w) at ~rate Hz of sim time
for ~duration sim seconds from its first message, then zero: a stand-in planner for the
tests of sim_node alone."""

import rospy
from geometry_msgs.msg import Twist

if __name__ == "__main__":
    rospy.init_node("scripted_driver")
    cmd = Twist()
    cmd.linear.x = float(rospy.get_param("~vx", 0.0))
    cmd.linear.y = float(rospy.get_param("~vy", 0.0))
    cmd.angular.z = float(rospy.get_param("~w", 0.0))
    pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
    duration = float(rospy.get_param("~duration", float("inf")))
    rate = rospy.Rate(float(rospy.get_param("~rate", 10.0)))
    start = None
    while not rospy.is_shutdown():
        now = rospy.get_time()
        start = now if start is None else start
        pub.publish(cmd if now - start < duration else Twist())
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break
