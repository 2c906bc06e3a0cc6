# dynamic_gap_node on the built-in simulator (launch_configs/sim/sim.launch). Core parameters use the
# core config's names nested (robot.radius -> robot: {radius}); the scenario robots are the paper's:
# radius 0.2 m, 1.0 m/s, 1.0 rad/s (as the benchmarks' trials set them). robot.model comes from the
# launch file's `robot` argument.
mode: dgap+
robot:
  radius: 0.2
  max_linear_velocity: 1.0
  max_angular_velocity: 1.0
# ROS layer
base_frame: base_link
odom_frame: odom
scan_timeout: 0.5
odom_timeout: 0.5
plan_rate: 10.0
markers:
  enabled: true
