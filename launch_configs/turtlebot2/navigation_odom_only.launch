<!--
  TurtleBot2 navigation without a map: move_base (move_base.launch) with the global frame
  odom and a rolling-window global costmap built from the laser (no map_server, no amcl, no
  gmapping). Goals are given in odom; odometry drift goes uncorrected, so keep goals near.

    roslaunch dynamic_gap navigation_odom_only.launch
    rostopic pub -1 /move_base_simple/goal geometry_msgs/PoseStamped \
      '{header: {frame_id: odom}, pose: {position: {x: 2.0}, orientation: {w: 1.0}}}'

  Start the robot first (Kobuki base with its velocity smoother, and the laser driver).
  See docs/deploying_turtlebot2.md.
-->
<launch>
  <arg name="scan_topic" default="scan"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="cmd_vel_topic" default="navigation_velocity_smoother/raw_cmd_vel"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_footprint"/>
  <arg name="sensor" default="laser" doc="laser, or depth_camera: the Kinect/Astra scan of depthimage_to_laserscan (docs/deploying_turtlebot2.md)"/>
  <arg name="rviz" default="false" doc="true: RViz with navigation_odom_only.rviz"/>

  <include file="$(dirname)/move_base.launch">
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
    <arg name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
    <arg name="global_frame" value="$(arg odom_frame)"/>
    <arg name="odom_frame" value="$(arg odom_frame)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="sensor" value="$(arg sensor)"/>
    <arg name="global_costmap_params" value="$(dirname)/global_costmap_odom_only_params.yaml"/>
  </include>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/navigation_odom_only.rviz"/>
</launch>
