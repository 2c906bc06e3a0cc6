"""``move_base_goal``: hands sim_node's trial goal to move_base through its action, for
launch_configs/sim/move_base_sim.launch (needs actionlib and move_base_msgs, so only that
launch file runs it).

Why not remap move_base_simple/goal to the latched sim/goal: move_base subscribes to it
before it starts its action server, and with a static map layer its constructor spins the
callback queue while it waits for the map, so the latched goal arrives, is forwarded to the
not yet started server and is dropped (seen: move_base never moved). Here the goal is sent
once the server answers; a later sim/goal message (RViz's 2D Nav Goal) replaces it. The result
of each goal is logged with the sim time, for a person watching the run.
"""

from __future__ import annotations

from dynamic_gap.ros import ros_imports

with ros_imports("dynamic_gap.ros.move_base_goal"):
    import actionlib
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from geometry_msgs.msg import PoseStamped
    from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

#: GoalStatus codes by name, for the log.
STATE_NAMES = {v: k for k, v in vars(GoalStatus).items() if k.isupper() and isinstance(v, int)}


class GoalRelay:
    def __init__(self, action: str):
        self.client = actionlib.SimpleActionClient(action, MoveBaseAction)
        self.action = action
        self.sent_at = 0.0

    def wait_for_server(self) -> bool:
        while not rospy.is_shutdown():
            if self.client.wait_for_server(rospy.Duration(5.0)):
                return True
            rospy.loginfo("move_base_goal: waiting for the %s action server", self.action)
        return False

    def on_goal(self, pose: PoseStamped) -> None:
        self.sent_at = rospy.get_time()
        rospy.loginfo("move_base_goal: goal (%.2f, %.2f) in %s sent at t = %.2f s", pose.pose.position.x,
                      pose.pose.position.y, pose.header.frame_id, self.sent_at)
        self.client.send_goal(MoveBaseGoal(target_pose=pose), done_cb=self.on_done)

    def on_done(self, state: int, _result) -> None:
        now = rospy.get_time()
        rospy.loginfo("move_base_goal: %s at t = %.2f s (%.2f s after the goal): %s", STATE_NAMES.get(state, state),
                      now, now - self.sent_at, self.client.get_goal_status_text())


def main() -> None:
    rospy.init_node("move_base_goal")
    relay = GoalRelay(rospy.get_param("~action", "move_base"))
    if not relay.wait_for_server():
        return
    rospy.Subscriber("sim/goal", PoseStamped, relay.on_goal, queue_size=1)
    rospy.spin()


if __name__ == "__main__":
    main()
