# move_base with navfn as the global planner and Dynamic Gap as the local planner (plugin class
# dynamic_gap/DynamicGapPlanner; its parameters: dynamic_gap_planner.yaml).
base_global_planner: navfn/NavfnROS
base_local_planner: dynamic_gap/DynamicGapPlanner
controller_frequency: 10.0     # Hz: computeVelocityCommands, the planner's cycle
planner_frequency: 1.0         # Hz: global re-planning
controller_patience: 5.0       # s without a valid command before the recovery behaviours
planner_patience: 5.0
oscillation_timeout: 10.0
oscillation_distance: 0.2
shutdown_costmaps: false
conservative_reset_dist: 3.0
recovery_behavior_enabled: true
clearing_rotation_allowed: true
# The default recovery behaviours clear the costmap layers named in layer_names, by default
# "obstacles"; ours is "obstacle_layer" (costmap_common_params.yaml), so without these two
# lines the clearing recoveries cleared nothing (seen in move_base, launch_configs/sim/move_base_sim.launch).
conservative_reset: {layer_names: [obstacle_layer]}
aggressive_reset: {layer_names: [obstacle_layer]}
