"""ROS 1 glue of the Python side: the built-in simulator as a node (``sim_node``) and the
checks of the launch files' planner YAML.

Only :mod:`dynamic_gap.ros.sim_node` imports rospy. The other modules are ROS-free
(:mod:`~dynamic_gap.ros.sim_loop`, :mod:`~dynamic_gap.ros.planner_params`) or need only
the message classes (:mod:`~dynamic_gap.ros.messages`), so they are tested without a ROS
master and ``import dynamic_gap`` never needs ROS.
"""
