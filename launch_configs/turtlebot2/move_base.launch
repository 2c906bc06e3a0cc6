<!--
  move_base on a TurtleBot2 (Kobuki base, 360 degree laser) with Dynamic Gap as its local planner:

    roslaunch dynamic_gap move_base.launch

  Bring up the base (kobuki_node), the laser driver (frame `laser`, topic `scan`), a map (map_server)
  and localisation (amcl) beside it; move_base then takes goals on move_base_simple/goal. The global
  planner is navfn; the local planner's parameters are in dynamic_gap_planner.yaml, loaded into the
  plugin's namespace move_base/DynamicGapPlanner. The velocity goes straight to the Kobuki.
-->
<launch>
  <arg name="scan_topic" default="scan"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="cmd_vel_topic" default="/mobile_base/commands/velocity"/>
  <arg name="sensor" default="laser" doc="laser, or depth_camera: the Kinect/Astra scan of depthimage_to_laserscan (docs/sensors.md)"/>

  <node pkg="move_base" type="move_base" name="move_base" respawn="false" output="screen">
    <rosparam file="$(dirname)/move_base_params.yaml" command="load"/>
    <rosparam file="$(dirname)/navfn_params.yaml" command="load"/>
    <rosparam file="$(dirname)/costmap_common_params.yaml" command="load" ns="global_costmap"/>
    <rosparam file="$(dirname)/costmap_common_params.yaml" command="load" ns="local_costmap"/>
    <rosparam file="$(dirname)/global_costmap_params.yaml" command="load"/>
    <rosparam file="$(dirname)/local_costmap_params.yaml" command="load"/>
    <rosparam file="$(dirname)/dynamic_gap_planner.yaml" command="load" ns="DynamicGapPlanner"/>
    <rosparam if="$(eval sensor == 'depth_camera')" file="$(dirname)/dynamic_gap_planner_depth_camera.yaml" command="load" ns="DynamicGapPlanner"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
  </node>
</launch>
