# Shared by the global and the local costmap (loaded into both namespaces by move_base.launch).
# Kobuki: a disc of 0.177 m radius; the laser sees 360 degrees.
robot_radius: 0.18
footprint_padding: 0.01
transform_tolerance: 0.5
static_layer:
  map_topic: map
  subscribe_to_updates: true
obstacle_layer:
  obstacle_range: 4.0        # m: mark obstacles up to here
  raytrace_range: 5.0        # m: clear free space up to here
  track_unknown_space: true
  combination_method: 1
  observation_sources: scan
  scan:
    data_type: LaserScan
    topic: scan
    marking: true
    clearing: true
    inf_is_valid: true       # REP 117: +inf is "no return", so it clears
inflation_layer:
  inflation_radius: 0.5
  cost_scaling_factor: 5.0
