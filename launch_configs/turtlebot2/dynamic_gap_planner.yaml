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
# Kobuki acceleration limits as turtlebot_navigation sets them for its local planners
# (param/dwa_local_planner_params.yaml and base_local_planner_params.yaml: acc_lim_x 0.5,
# acc_lim_theta 1.0); the velocity smoother downstream limits again, so the planner's
# trajectories are ones the base can follow.
control:
  max_linear_acceleration: 0.5    # m/s^2
  max_angular_acceleration: 1.0   # rad/s^2
# ROS layer (base_frame and odom_frame come from the launch file's arguments)
scan_timeout: 0.5
odom_timeout: 0.5
transform_tolerance: 0.2
yaw_goal_tolerance: 0.3    # rad: isGoalReached also wants the goal's heading
min_in_place_angular_velocity: 0.6   # rad/s: turtlebot_navigation's min_in_place_vel_theta
latch_xy_goal_tolerance: false
refusal_patience: 1.5      # s: stop and wait for a passer-by before move_base's recovery
markers:
  enabled: true
