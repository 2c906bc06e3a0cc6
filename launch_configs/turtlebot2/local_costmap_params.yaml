# Dynamic Gap plans on the raw scan, not on this costmap; move_base still needs one for its
# controller (and the recovery behaviours clear it). Frames are set by move_base.launch.
local_costmap:
  update_frequency: 5.0
  publish_frequency: 2.0
  rolling_window: true
  width: 6.0
  height: 6.0
  resolution: 0.05
  plugins:
    - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
