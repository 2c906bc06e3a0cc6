<!--
  TurtleBot2 navigation on a map with Dynamic Gap as move_base's local planner: map_server,
  amcl and move_base (move_base.launch). Start the robot first (Kobuki base with its velocity
  smoother and safety controller, e.g. turtlebot_bringup minimal.launch, and the laser driver):

    roslaunch dynamic_gap navigation.launch map_file:=/path/to/map.yaml
    roslaunch dynamic_gap navigation.launch map_file:=$HOME/map.yaml initial_pose_x:=1.0 initial_pose_a:=1.57
    roslaunch dynamic_gap navigation.launch map_file:=$HOME/map.yaml sensor:=depth_camera

  Frames: map (map_server, amcl, the global costmap) -> odom (the base's odometry) ->
  base_footprint (the robot). Every frame and topic is an argument, passed to all the nodes
  that need it. See docs/deploying_turtlebot2.md.
-->
<launch>
  <arg name="map_file" doc="map_server YAML of the map to navigate in"/>
  <arg name="initial_pose_x" default="0.0" doc="m, in the map frame"/>
  <arg name="initial_pose_y" default="0.0" doc="m, in the map frame"/>
  <arg name="initial_pose_a" default="0.0" doc="rad, yaw in the map frame"/>
  <arg name="scan_topic" default="scan"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="cmd_vel_topic" default="navigation_velocity_smoother/raw_cmd_vel"/>
  <arg name="global_frame" default="map"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_footprint"/>
  <arg name="sensor" default="laser" doc="laser, or depth_camera: the Kinect/Astra scan of depthimage_to_laserscan (docs/deploying_turtlebot2.md)"/>
  <arg name="rviz" default="false" doc="true: RViz with navigation.rviz"/>

  <node name="map_server" pkg="map_server" type="map_server" args="$(arg map_file)">
    <param name="frame_id" value="$(arg global_frame)"/>
  </node>

  <node name="amcl" pkg="amcl" type="amcl">
    <rosparam file="$(dirname)/amcl_params.yaml" command="load"/>
    <param name="global_frame_id" value="$(arg global_frame)"/>
    <param name="odom_frame_id" value="$(arg odom_frame)"/>
    <param name="base_frame_id" value="$(arg base_frame)"/>
    <param name="initial_pose_x" value="$(arg initial_pose_x)"/>
    <param name="initial_pose_y" value="$(arg initial_pose_y)"/>
    <param name="initial_pose_a" value="$(arg initial_pose_a)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
  </node>

  <include file="$(dirname)/move_base.launch">
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
    <arg name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
    <arg name="global_frame" value="$(arg global_frame)"/>
    <arg name="odom_frame" value="$(arg odom_frame)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="sensor" value="$(arg sensor)"/>
  </include>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/navigation.rviz"/>
</launch>
