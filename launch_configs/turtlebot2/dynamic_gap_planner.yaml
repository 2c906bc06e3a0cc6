# Dynamic Gap as move_base's local planner on a TurtleBot2 (Kobuki, differential drive, 360 degree
# laser): loaded into move_base/DynamicGapPlanner. Core parameters use the core config's names
# nested (robot.max_linear_velocity -> robot: {max_linear_velocity}); the deployment values of the
# paper: inflation 1.25, 0.4 m/s, 0.8 rad/s, horizon 5 s.
mode: dgap+
robot:
  model: differential_drive
  radius: 0.18
  inflation_ratio: 1.25
  max_linear_velocity: 0.4
  max_angular_velocity: 0.8
horizon:
  horizon: 5.0
goal:
  xy_tolerance: 0.2
# ROS layer
base_frame: base_footprint
odom_frame: odom
scan_timeout: 0.5
odom_timeout: 0.5
transform_tolerance: 0.2
yaw_goal_tolerance: 0.3    # rad: isGoalReached also wants the goal's heading
markers:
  enabled: true
