<!--
  move_base on a TurtleBot2 (Kobuki base, 360 degree laser) with Dynamic Gap as its local planner:

    roslaunch dynamic_gap move_base.launch

  Bring up the base (kobuki_node), the laser driver (frame `laser`, topic `scan`), a map (map_server)
  and localisation (amcl) beside it; move_base then takes goals on move_base_simple/goal. The global
  planner is navfn; the local planner's parameters are in dynamic_gap_planner.yaml, loaded into the
  plugin's namespace move_base/DynamicGapPlanner. navigation.launch (map) and
  navigation_odom_only.launch (no map) start all of it.

  The command goes to the input of the Kobuki's velocity smoother, as turtlebot_navigation's
  move_base.launch.xml does: smoother -> safety controller / velocity multiplexer ->
  /mobile_base/commands/velocity. Publishing on the multiplexer's output instead would bypass
  the smoother and the bumper/cliff safety controller and fight the multiplexer's own output.
-->
<launch>
  <arg name="scan_topic" default="scan"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="cmd_vel_topic" default="navigation_velocity_smoother/raw_cmd_vel"/>
  <!-- Frames: set here once for the costmaps and the planner (navigation.launch passes them on). -->
  <arg name="global_frame" default="map" doc="the global costmap's and the global plan's frame (odom without a map)"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_footprint"/>
  <arg name="global_costmap_params" default="$(dirname)/global_costmap_params.yaml"
       doc="global_costmap_odom_only_params.yaml for a robot without a map"/>
  <arg name="sensor" default="laser" doc="laser, or depth_camera: the Kinect/Astra scan of depthimage_to_laserscan (docs/sensors.md)"/>

  <node pkg="move_base" type="move_base" name="move_base" respawn="false" output="screen">
    <rosparam file="$(dirname)/move_base_params.yaml" command="load"/>
    <rosparam file="$(dirname)/navfn_params.yaml" command="load"/>
    <rosparam file="$(dirname)/costmap_common_params.yaml" command="load" ns="global_costmap"/>
    <rosparam file="$(dirname)/costmap_common_params.yaml" command="load" ns="local_costmap"/>
    <rosparam file="$(arg global_costmap_params)" command="load"/>
    <rosparam file="$(dirname)/local_costmap_params.yaml" command="load"/>
    <rosparam file="$(dirname)/dynamic_gap_planner.yaml" command="load" ns="DynamicGapPlanner"/>
    <rosparam if="$(eval sensor == 'depth_camera')" file="$(dirname)/dynamic_gap_planner_depth_camera.yaml" command="load" ns="DynamicGapPlanner"/>
    <param name="global_costmap/global_frame" value="$(arg global_frame)"/>
    <param name="global_costmap/robot_base_frame" value="$(arg base_frame)"/>
    <param name="local_costmap/global_frame" value="$(arg odom_frame)"/>
    <param name="local_costmap/robot_base_frame" value="$(arg base_frame)"/>
    <param name="DynamicGapPlanner/base_frame" value="$(arg base_frame)"/>
    <param name="DynamicGapPlanner/odom_frame" value="$(arg odom_frame)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
  </node>
</launch>
