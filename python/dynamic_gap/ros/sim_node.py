"""``sim_node``: the built-in simulator as a ROS 1 node (topics and parameters: README,
"ROS: simulator node and launch files"; contract shared with dynamic_gap_node).

The node owns the clock: it publishes /clock after every physics step, so every node
launched with use_sim_time runs on simulated time, at `~real_time_factor` times wall time.
The loop is single-threaded; only the cmd_vel callback runs in rospy's threads, and it
just stores the command under a lock, so a step always uses one consistent command.

With ``~lockstep`` the simulator stops after each scan until the next cmd_vel arrives (or
``~lockstep_timeout`` wall seconds pass): the command then acts from the scan's time on, as in
the benchmarks' synchronous loop, whatever the machine's load. Without it (the default, like a
real robot) commands arrive when they arrive, 1-4 physics steps after their scan here
(benchmarks/command_latency.py measures what that does to the planner).
"""

from __future__ import annotations

import math
import threading
import time as wallclock

from dynamic_gap.ros import ros_imports

with ros_imports("dynamic_gap.ros.sim_node"):
    import rospy
    from geometry_msgs.msg import PoseStamped, Twist
    from nav_msgs.msg import OccupancyGrid, Odometry, Path
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan
    from std_msgs.msg import Bool, UInt32
    from tf2_msgs.msg import TFMessage
    from visualization_msgs.msg import MarkerArray

from dynamic_gap.ros import messages as msg
from dynamic_gap.ros.sim_loop import Pacer, SimLoop, SimSettings, SimSettingsError

#: Seconds between "waiting for a cmd_vel publisher" messages.
WAIT_LOG_PERIOD = 5.0
#: Cell size (m) of the occupancy grid on `map` (move_base's static layer; a Kobuki map's 0.05).
MAP_RESOLUTION = 0.05


def read_settings() -> SimSettings:
    """Every private parameter that is set (the rest keep their defaults), validated: a
    name that is not ours (a typo) is an error, not ignored."""
    return SimSettings.from_params(rospy.get_param("~", {}))


class SimNode:
    def __init__(self, settings: SimSettings):
        self.s = settings
        self.loop = SimLoop(settings)
        self._lock = threading.Lock()
        self._new_command = threading.Event()
        latched = {"queue_size": 1, "latch": True}
        self.pub_clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.pub_scan = rospy.Publisher("scan", LaserScan, queue_size=5)
        self.pub_odom = rospy.Publisher("odom", Odometry, queue_size=10)
        self.pub_tf = rospy.Publisher("/tf", TFMessage, queue_size=50)
        self.pub_tf_static = rospy.Publisher("/tf_static", TFMessage, **latched)
        self.pub_goal = rospy.Publisher("sim/goal", PoseStamped, **latched)
        self.pub_plan = rospy.Publisher("sim/plan", Path, **latched) if settings.publish_plan else None
        self.plan = self.loop.global_path() if settings.publish_plan else None  # SimSettingsError if none
        self.pub_contacts = rospy.Publisher("sim/contacts", UInt32, **latched)
        self.pub_static_contacts = rospy.Publisher("sim/static_contacts", UInt32, **latched)
        self.pub_agent_contacts = rospy.Publisher("sim/agent_contacts", UInt32, **latched)
        self.pub_goal_reached = rospy.Publisher("sim/goal_reached", Bool, **latched)
        self.pub_agents = rospy.Publisher("sim/agents", MarkerArray, queue_size=2)
        self.pub_map = rospy.Publisher("sim/map", MarkerArray, **latched)
        self.pub_occupancy = rospy.Publisher("map", OccupancyGrid, **latched)
        self.sub_cmd = rospy.Subscriber("cmd_vel", Twist, self._on_cmd_vel, queue_size=1)

    # ------------------------------------------------------------------ input
    def _on_cmd_vel(self, m: Twist) -> None:
        with self._lock:
            self.loop.command(m.linear.x, m.linear.y, m.angular.z)
        self._new_command.set()

    # ------------------------------------------------------------------ output
    def publish_static(self) -> None:
        """What never changes: frames map->odom (identity) and base->laser (the LiDAR's
        mount), the goal, the global path, the map (markers and occupancy grid); and the
        initial counters."""
        s, loop = self.s, self.loop
        self.pub_tf_static.publish(msg.tf_message(
            msg.transform(s.map_frame, s.odom_frame, (0.0, 0.0, 0.0), 0.0),
            msg.transform(s.base_frame, s.laser_frame, loop.sim.lidar.mount, 0.0)))
        sx, sy = loop.start[:2]
        gx, gy = loop.goal
        self.pub_goal.publish(msg.goal_pose(loop.goal, math.atan2(gy - sy, gx - sx), s.odom_frame))
        if self.pub_plan is not None:
            self.pub_plan.publish(msg.path(self.plan, s.odom_frame))
        self.pub_map.publish(msg.map_markers(loop.scenario.segments, loop.goal, s.goal_tolerance, s.map_frame))
        self.pub_occupancy.publish(msg.occupancy_grid(loop.scenario.segments, MAP_RESOLUTION, s.map_frame))
        self.publish_contacts(loop.sim.observe())
        self.pub_goal_reached.publish(Bool(loop.goal_reached))

    def publish_contacts(self, obs) -> None:
        self.pub_contacts.publish(UInt32(obs.static_contacts + obs.agent_contacts))
        self.pub_static_contacts.publish(UInt32(obs.static_contacts))
        self.pub_agent_contacts.publish(UInt32(obs.agent_contacts))

    def publish_tick(self, tick) -> None:
        """The step's messages, the clock last: data stamped t is on its way before any
        node's time reaches t, so a node that plans when its clock ticks finds the scan of
        that time (ROS does not order topics, but the sending order is what it follows)."""
        s, t, obs = self.s, self.loop.time, tick.observation
        if tick.odom_due:
            self.pub_odom.publish(msg.odometry(obs.pose, self.loop.sim.robot.twist, t, s.odom_frame, s.base_frame))
            self.pub_tf.publish(msg.tf_message(msg.transform(s.odom_frame, s.base_frame, obs.pose, t)))
        if tick.scan_due:
            self.pub_scan.publish(msg.laser_scan(self.loop.sim.lidar, obs.ranges, t, s.laser_frame,
                                                 self.loop.scan_every * s.step))
            self.pub_agents.publish(msg.agent_markers(obs.agent_positions, obs.agent_velocities, obs.agent_radii,
                                                      self.loop.sim.robot.radius, t, s.map_frame, s.base_frame))
        if tick.contacts_due:
            self.publish_contacts(obs)
        if tick.goal_reached_now:
            self.pub_goal_reached.publish(Bool(True))
            rospy.loginfo("sim_node: goal reached at t = %.2f s (contacts: %d static, %d agent)",
                          t, obs.static_contacts, obs.agent_contacts)
        self.pub_clock.publish(msg.clock(t))

    # ------------------------------------------------------------------ loop
    def wait_for_planner(self) -> bool:
        """With ~wait_for_planner, time stays at 0 until someone publishes cmd_vel (the
        planner's start-up, in wall time, then costs no sim time). False on shutdown."""
        last_log = wallclock.monotonic()
        while not rospy.is_shutdown() and self.sub_cmd.get_num_connections() == 0:
            if wallclock.monotonic() - last_log > WAIT_LOG_PERIOD:
                rospy.loginfo("sim_node: waiting for a cmd_vel publisher (~wait_for_planner is true)")
                last_log = wallclock.monotonic()
            wallclock.sleep(0.05)
        return not rospy.is_shutdown()

    def spin(self) -> None:
        s = self.s
        self.publish_static()
        if s.wait_for_planner and not self.wait_for_planner():
            return
        rospy.loginfo("sim_node: %s trial %d (%s robot, %d agents), step %.3f s, real-time factor %g",
                      self.loop.scenario.name, s.trial, s.robot, len(self.loop.sim.agents), s.step,
                      s.real_time_factor)
        pacer = Pacer(s.real_time_factor, wallclock.monotonic())
        reported_lag = 0
        while not rospy.is_shutdown():
            with self._lock:
                tick = self.loop.advance()
            delay = pacer.delay(self.loop.time, wallclock.monotonic())
            if delay > 0.0:
                wallclock.sleep(delay)
            if s.lockstep and tick.scan_due:
                self._new_command.clear()
            self.publish_tick(tick)
            if s.lockstep and tick.scan_due and not self._new_command.wait(s.lockstep_timeout):
                rospy.logwarn_throttle(10.0, "sim_node: no cmd_vel within %g s of the scan at t = %.2f s (lockstep)",
                                       s.lockstep_timeout, self.loop.time)
            if pacer.lagging > reported_lag and not s.lockstep:  # lockstep waits: the pace restarts
                reported_lag = pacer.lagging
                rospy.logwarn_throttle(10.0, "sim_node: cannot keep real_time_factor %g (%d stalls so far)",
                                       s.real_time_factor, pacer.lagging)


def main() -> None:
    rospy.init_node("sim_node")
    try:
        settings = read_settings()
        node = SimNode(settings)
    except SimSettingsError as e:
        rospy.logfatal("sim_node: %s", e)
        raise SystemExit(2) from None
    node.spin()


if __name__ == "__main__":
    main()
