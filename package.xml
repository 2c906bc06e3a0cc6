<?xml version="1.0"?>
<package format="3">
  <name>dynamic_gap</name>
  <version>0.1.0</version>
  <description>
    Dynamic Gap: a gap-based local planner for mobile robots among moving people.
    C++17 + Eigen core (ROS-free), pybind11 bindings, and ROS 1 glue.
  </description>
  <maintainer email="dynamic-gap@users.noreply.invalid">dynamic_gap maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>eigen</build_depend>
  <build_depend>pybind11-dev</build_depend>
  <build_depend>python3-dev</build_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- python/dynamic_gap/animation.py writes GIFs through PIL -->
  <exec_depend>python3-pil</exec_depend>
  <!-- build too: the C++ parameter rows are generated from python/dynamic_gap/parameters.yaml -->
  <depend>python3-yaml</depend>
  <!-- sim_node and the launch files (the message packages are the ROS layer's depends below) -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>rviz</exec_depend>

  <!-- ROS 1 layer (ros/, plugins/): dynamic_gap_node and the move_base plugin -->
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>xmlrpcpp</depend>
  <depend>dynamic_reconfigure</depend>
  <!-- the planning cycle's timings on /diagnostics (cycle_diagnostics.hpp) -->
  <depend>diagnostic_msgs</depend>
  <depend>pluginlib</depend>
  <!-- optional: the plugin is built only when nav_core is found (Debian has none) -->
  <build_depend>nav_core</build_depend>
  <exec_depend>nav_core</exec_depend>
  <!-- the plugin reads the local costmap's cells (use_costmap) -->
  <build_depend>costmap_2d</build_depend>
  <exec_depend>costmap_2d</exec_depend>
  <!-- optional: launch_configs/turtlebot2/navigation.launch (map_server, amcl) -->
  <exec_depend>map_server</exec_depend>
  <exec_depend>amcl</exec_depend>
  <!-- optional: launch_configs/sim/move_base_sim.launch and its rostests (move_base_goal) -->
  <exec_depend>move_base</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>

  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-scipy</test_depend>

  <export>
    <nav_core plugin="${prefix}/plugins/dynamic_gap_plugin.xml"/>
  </export>
</package>
