<!--
  move_base with Dynamic Gap as its local planner (the TurtleBot2 configuration of
  launch_configs/turtlebot2) driving the built-in simulator, on simulated time. Needs the ROS
  navigation stack (move_base, navfn, costmap_2d), which Debian does not ship:

    roslaunch dynamic_gap move_base_sim.launch                                  # intersection
    roslaunch dynamic_gap move_base_sim.launch scenario:=empty trial:=12 rviz:=false

  move_base_goal sends sim_node's trial goal (sim/goal) to move_base's action once the action
  server is up, and logs the result with the sim time; RViz's 2D Nav Goal publishes on sim/goal,
  so a click sends a new goal the same way. sim_node
  publishes the scenario's walls as an occupancy grid on `map` (Debian has no map_server), the
  static layer of the TurtleBot2 global costmap; map -> odom is the identity (no amcl).
  The simulated robot is the scenario's (radius 0.2 m); the planner and the costmaps get that
  radius, everything else is the TurtleBot2 configuration (0.4 m/s, 0.8 rad/s).
-->
<launch>
  <arg name="scenario" default="intersection" doc="a scenario name (python/dynamic_gap/scenarios) or a YAML path"/>
  <arg name="trial" default="0" doc="index of the scenario's start/goal pair"/>
  <arg name="agents" default="true" doc="false: the scenario without its agents"/>
  <arg name="seed" default="0"/>
  <arg name="real_time_factor" default="1.0" doc="sim seconds per wall second"/>
  <arg name="rviz" default="true"/>

  <param name="use_sim_time" value="true"/>

  <!-- a differential-drive robot, in the TurtleBot2 configuration's frame names -->
  <node name="sim" pkg="dynamic_gap" type="sim_node" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="trial" value="$(arg trial)"/>
    <param name="robot" value="diffdrive"/>
    <param name="agents" value="$(arg agents)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="wait_for_planner" value="true"/>
    <param name="base_frame" value="base_footprint"/>
    <param name="publish_plan" value="false"/>  <!-- navfn plans; the scenario's path is not used -->
  </node>

  <node pkg="move_base" type="move_base" name="move_base" respawn="false" output="screen">
    <rosparam file="$(dirname)/../turtlebot2/move_base_params.yaml" command="load"/>
    <rosparam file="$(dirname)/../turtlebot2/navfn_params.yaml" command="load"/>
    <rosparam file="$(dirname)/../turtlebot2/costmap_common_params.yaml" command="load" ns="global_costmap"/>
    <rosparam file="$(dirname)/../turtlebot2/costmap_common_params.yaml" command="load" ns="local_costmap"/>
    <rosparam file="$(dirname)/../turtlebot2/global_costmap_params.yaml" command="load"/>
    <rosparam file="$(dirname)/../turtlebot2/local_costmap_params.yaml" command="load"/>
    <rosparam file="$(dirname)/../turtlebot2/dynamic_gap_planner.yaml" command="load" ns="DynamicGapPlanner"/>
    <!-- the simulated robot's radius (the scenarios' 0.2 m, the Kobuki's is 0.18 m) -->
    <param name="DynamicGapPlanner/robot/radius" value="0.2"/>
    <param name="global_costmap/robot_radius" value="0.2"/>
    <param name="local_costmap/robot_radius" value="0.2"/>
  </node>

  <node name="move_base_goal" pkg="dynamic_gap" type="move_base_goal" output="screen"/>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/move_base_sim.rviz"/>
</launch>
