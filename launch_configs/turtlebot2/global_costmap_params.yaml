# Frames (global_frame, robot_base_frame) are set by move_base.launch from its arguments.
global_costmap:
  update_frequency: 1.0
  publish_frequency: 0.5
  plugins:
    - {name: static_layer, type: "costmap_2d::StaticLayer"}
    - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
