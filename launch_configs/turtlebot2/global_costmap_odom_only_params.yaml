# The global costmap without a map (navigation_odom_only.launch): a rolling window in the
# odometry frame, built from the laser alone, large enough for goals a few metres away
# (navfn plans through unknown space: navfn_params.yaml).
# Frames are set by move_base.launch from its arguments (global_frame:=odom).
global_costmap:
  update_frequency: 1.0
  publish_frequency: 0.5
  rolling_window: true
  width: 20.0
  height: 20.0
  resolution: 0.05
  plugins:
    - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
