# The one table of dynamic_gap's parameters. Everything else is made from it or checked
# against it (docs/parameters.md says how): the ROS loader's rows and the ROS layer's struct
# and validation (generated at build time), cfg/DynamicGap.cfg (reads this file), the Python
# YAML loader, the `params` command and docs/parameters.md (generated, a test compares).
# It lives in the Python package because the package reads it at run time (pip wheel, catkin
# and colcon installs all ship package data); the C++ build reads it from the source tree.
#
# One line per parameter, `name: {fields}`:
#   type         double | int | bool | string | enum (enum: `values`, the canonical spellings
#                printed everywhere, and `aliases` accepted on input)
#   default      must equal the C++ struct's default (core) -- test_parameter_table.py checks
#   unit         SI unit, omitted for dimensionless
#   range        interval of valid values, "(0, inf)", "[0, pi)"; pi and 2*pi allowed; the
#                core's validate() enforces it (checked by a test at both ends)
#   constraint   a rule involving another parameter (validate() enforces it)
#   derived_from the planner overwrites this copy from the named parameter(s): not settable
#                in effect, shown for completeness
#   run_time     startup         read once at start-up
#                keeps_tracks    dynamic_reconfigure applies it between cycles, tracks kept
#                restarts_tracks dynamic_reconfigure applies it; the gap tracks restart
#                                (perception parameters: the filters were built with them)
#   scope        (ros section) both | node (dynamic_gap_node only) | plugin (move_base only)
#   cpp_enum, cpp_values  a core enum other than mode and robot.model: the C++ enum type
#                and its enumerators in the order of `values` (the ROS loader is generated
#                from them; the Python loader takes the pybind11 enum's members, whose
#                lower-case names must be values or aliases)
#   description  one line
#
# Adding a parameter:
#   core (a field of PlannerConfig): the field with its default in its stage's config struct
#     (cpp/include/dynamic_gap/*.hpp), its check in that struct's validate(), its pybind11
#     def_readwrite (python/bindings/bind_<stage>.cpp), and ONE line below. Nothing else:
#     the ROS loader's row, dynamic_reconfigure (if run_time is not startup) and the docs
#     come from the line (regenerate docs/parameters.md: python3
#     python/dynamic_gap/parameter_codegen.py --markdown docs/parameters.md).
#   ros (the node's or plugin's own): ONE line below; the C++ field (RosLayerConfig), its
#     loader and its range check are generated; then use c.<name> where it is needed.
#   test_parameter_table.py fails when a core field has no line or a different default, when
#     the range is not the one validate() enforces, or when docs/parameters.md is stale.
#
# core: fields of the C++ PlannerConfig (cpp/include/dynamic_gap/planner.hpp), by dotted name.
# ros:  the ROS layer's own parameters (dynamic_gap_node and the move_base plugin); a group
#       of them (markers.*) becomes a C++ struct named in ros_groups.
core:
  mode: {type: enum, values: [dgap+, dgap, static-gap], aliases: {dynamic_gap_plus: dgap+, dynamic_gap: dgap, static_gap: static-gap}, default: dgap+, run_time: startup, description: "planner variant: dgap+ (the paper's), dgap (earlier version: tubes end at the first change, no ungaps), static-gap (all velocities zero)"}
  robot.model: {type: enum, values: [holonomic, differential_drive], aliases: {diffdrive: differential_drive}, default: holonomic, run_time: startup, description: "holonomic or differential_drive (alias diffdrive); copied into rollout.model and control.model"}
  robot.radius: {type: double, default: 0.2, unit: m, range: "(0, inf)", run_time: keeps_tracks, description: "inscribed robot radius r_inscr"}
  robot.inflation_ratio: {type: double, default: 1.5, range: "[1, inf)", run_time: keeps_tracks, description: "tau_infl >= 1: r_infl = tau_infl * r_inscr"}
  robot.max_linear_velocity: {type: double, default: 0.4, unit: m/s, range: "(0, inf)", run_time: keeps_tracks, description: "speed limit, also the planning speed v_e"}
  robot.max_angular_velocity: {type: double, default: 0.8, unit: rad/s, range: "(0, inf)", run_time: keeps_tracks, description: "yaw-rate limit"}
  horizon.horizon: {type: double, default: 5.0, unit: s, range: "(0, inf)", constraint: ">= horizon.step", run_time: keeps_tracks, description: "planning horizon T"}
  horizon.step: {type: double, default: 0.5, unit: s, range: "(0, inf)", constraint: <= horizon.horizon, run_time: keeps_tracks, description: "trajectory sample and propagated-scan spacing"}
  goal.waypoint_distance: {type: double, default: 2.0, unit: m, range: "(0, inf)", run_time: keeps_tracks, description: "local waypoint p*: first path point at least this far, else the goal"}
  goal.xy_tolerance: {type: double, default: 0.2, unit: m, range: "(0, inf)", run_time: keeps_tracks, description: "goal reached within this distance"}
  perception.scan.max_fill_beams: {type: int, default: 3, unit: beams, range: "[0, inf)", run_time: restarts_tracks, description: "invalid runs up to this long take the nearer neighbour; longer ones mean what nan_means says"}
  perception.scan.nan_means: {type: enum, values: [obstacle, free, unknown], cpp_enum: dynamic_gap::NanMeaning, cpp_values: [Obstacle, Free, Unknown], default: obstacle, run_time: startup, description: "a property of the sensor driver, set at start-up: what a longer invalid run means: obstacle (at range_min), free (no return), unknown (free for gap detection up to unknown_range, an obstacle there for safety and scoring)"}
  perception.scan.unknown_range: {type: double, default: 3.0, unit: m, range: "(0, inf)", run_time: restarts_tracks, description: "nan_means = unknown: free up to, and an obstacle at, this range (capped at range_max)"}
  perception.scan.no_return_margin: {type: double, default: 0.0, unit: m, range: "[0, inf)", run_time: restarts_tracks, description: "readings at or above range_max minus this are no return (free)"}
  perception.scan.zero_means_no_return: {type: bool, default: false, run_time: restarts_tracks, description: "an exact 0 is no return (free) instead of an invalid reading"}
  perception.scan.isolated_jump: {type: double, default: 0.3, unit: m, range: "[0, inf)", run_time: restarts_tracks, description: "a return whose two neighbours are both farther (or no return) or both nearer by more than this is spurious and replaced (0 = off)"}
  perception.scan.smoothing_beams: {type: int, default: 1, unit: beams, range: "[0, inf)", run_time: restarts_tracks, description: "range noise: each return becomes the mean of a symmetric window of up to this many beams either side on its surface (within smoothing_jump of the window median), on noisy scans (smoothing_min_noise) where its roughness is the noise's; 0 = off"}
  perception.scan.smoothing_jump: {type: double, default: 0.15, unit: m, range: "(0, inf)", run_time: restarts_tracks, description: "neighbouring returns farther than this from a return are another surface, never averaged into it"}
  perception.scan.smoothing_min_noise: {type: double, default: 0.02, unit: m, range: "[0, inf)", run_time: restarts_tracks, description: "smoothing acts only on a scan whose own range noise (measured from its median second difference) is above this; 0 = every scan"}
  perception.detection.min_gap_width: {type: double, default: 0.0, unit: m, range: "[0, inf)", run_time: restarts_tracks, description: "entrance width a gap needs to be kept; 0: 3 robot.radius"}
  perception.detection.keep_swept_span: {type: double, default: 3.141592653589793, unit: rad, range: "(0, 2*pi]", run_time: restarts_tracks, description: "swept gaps at least this wide are kept whatever their chord"}
  perception.ungap.min_speed: {type: double, default: 0.1, unit: m/s, range: "[0, inf)", run_time: restarts_tracks, description: "v_min: a gap point faster than this is dynamic"}
  perception.association.max_distance: {type: double, default: 1.0, unit: m, range: "(0, inf)", run_time: restarts_tracks, description: "tau_assoc: farther matches start a new filter"}
  perception.association.max_point_speed: {type: double, default: 3.0, unit: m/s, range: "[0, inf)", run_time: restarts_tracks, description: "fastest a gap point moves (speed gate; 0 = off)"}
  perception.association.gate_margin: {type: double, default: 0.15, unit: m, range: "[0, inf)", run_time: restarts_tracks, description: "measurement slack of the speed gate"}
  perception.estimation.process_noise: {type: double, default: 0.1, unit: m^2/s^3, range: "[0, inf)", run_time: restarts_tracks, description: "EKF white-acceleration spectral density (how fast a point may change velocity)"}
  perception.estimation.range_noise: {type: double, default: 0.03, unit: m, range: "(0, inf)", run_time: restarts_tracks, description: "EKF range measurement std, at least: the noise the scans show (the surface tracker's measurement) is used when larger"}
  perception.estimation.bearing_noise: {type: double, default: 0.012, unit: rad, range: "(0, inf)", run_time: restarts_tracks, description: "EKF bearing measurement std"}
  perception.estimation.initial_position_std: {type: double, default: 0.1, unit: m, range: "(0, inf)", run_time: restarts_tracks, description: "std of a new filter's position"}
  perception.estimation.initial_velocity_std: {type: double, default: 1.0, unit: m/s, range: "(0, inf)", run_time: restarts_tracks, description: "std of a new filter's velocity about the static prior"}
  perception.ego_acceleration.filter_time_constant: {type: double, default: 0.1, unit: s, range: "[0, inf)", run_time: restarts_tracks, description: "low-pass on the acceleration derived from odometry (0 = none)"}
  perception.surfaces.enabled: {type: bool, default: true, run_time: restarts_tracks, description: "estimate the motion of every scan surface (beyond the paper: a person filling a doorway has no gap point); false = gap points only"}
  perception.surfaces.surface_jump: {type: double, default: 0.3, unit: m, range: "[0, inf)", run_time: restarts_tracks, description: "neighbouring returns closer in range than this are one tracked surface"}
  perception.surfaces.min_beams: {type: int, default: 3, unit: beams, range: "[2, inf)", run_time: restarts_tracks, description: "surfaces of fewer returns are not tracked"}
  perception.surfaces.gate: {type: double, default: 0.25, unit: m, range: "(0, inf)", run_time: restarts_tracks, description: "a return matches the predicted surface in its beam within this range difference"}
  perception.surfaces.process_noise: {type: double, default: 0.1, unit: m^2/s^3, range: "[0, inf)", run_time: restarts_tracks, description: "white-acceleration spectral density of a surface's velocity filter"}
  perception.surfaces.range_noise: {type: double, default: 0.03, unit: m, range: "(0, inf)", run_time: restarts_tracks, description: "std of one return's range in the surface filter, at least: the noise the scans show is used when larger"}
  perception.surfaces.max_independent_beams: {type: int, default: 30, unit: beams, range: "[1, inf)", run_time: restarts_tracks, description: "at most this many returns of one surface count as independent measurements per scan"}
  perception.surfaces.initial_velocity_std: {type: double, default: 1.0, unit: m/s, range: "(0, inf)", run_time: restarts_tracks, description: "std of a new surface's velocity about the static prior (and the bound on an unobservable direction)"}
  perception.surfaces.min_speed: {type: double, default: 0.1, unit: m/s, range: "[0, inf)", run_time: restarts_tracks, description: "a surface moves only at this speed or more ..."}
  perception.surfaces.significance: {type: double, default: 9.21, range: "[0, inf)", run_time: restarts_tracks, description: "... and when v' P^-1 v reaches this (chi-square, 2 dof; 9.21 is its 0.99 quantile)"}
  perception.surfaces.pose_jump_distance: {type: double, default: 0.1, unit: m, range: "(0, inf]", derived_from: control.odometry_jump_distance, run_time: startup, description: "copy of control.odometry_jump_distance: a larger pose step than the twist gives is a jump, the twist is taken"}
  perception.surfaces.pose_jump_angle: {type: double, default: 0.1, unit: rad, range: "(0, inf]", derived_from: control.odometry_jump_angle, run_time: startup, description: "copy of control.odometry_jump_angle"}
  perception.max_scan_interval: {type: double, default: 0.5, unit: s, range: "(0, inf)", run_time: restarts_tracks, description: "tracks are restarted after a longer silence between scans"}
  manipulation.robot_radius: {type: double, default: 0.2, unit: m, range: "(0, inf)", derived_from: robot.radius, run_time: startup, description: "copy of robot.radius"}
  manipulation.inflation_ratio: {type: double, default: 1.5, range: "[1, inf)", derived_from: robot.inflation_ratio, run_time: startup, description: "copy of robot.inflation_ratio"}
  manipulation.radial_conversion_angle: {type: double, default: 1.0, unit: rad, range: "[0, pi)", run_time: keeps_tracks, description: "pivot of a radial gap's far point about the near point"}
  manipulation.max_convex_span: {type: double, default: 3.0, unit: rad, range: "(0, pi)", run_time: keeps_tracks, description: "largest span (< pi) a manipulated gap keeps"}
  manipulation.max_inflation_angle: {type: double, default: 1.2217304763960306, unit: rad, range: "(0, pi/2)", run_time: keeps_tracks, description: "gaps with a point whose inflation angle asin(r_infl/range) exceeds it are dropped (h = r_infl/cos, unbounded near r_infl)"}
  propagation.horizon: {type: double, default: 5.0, unit: s, range: "(0, inf)", derived_from: horizon.horizon, run_time: startup, description: "copy of horizon.horizon"}
  propagation.step: {type: double, default: 0.1, unit: s, range: "(0, inf)", constraint: <= horizon.step (the planner uses the smaller), run_time: keeps_tracks, description: "gap propagation step (events shorter than it can be missed); at most horizon.step"}
  propagation.event_tolerance: {type: double, default: 0.001, unit: s, range: "(0, inf)", run_time: keeps_tracks, description: "precision of event times (bisection)"}
  propagation.truncate_at_first_change: {type: bool, default: false, derived_from: mode (dgap), run_time: startup, description: "copy of mode (dgap)"}
  feasibility.lifespan_margin: {type: double, default: 0.2, unit: s, range: "[0, inf)", run_time: keeps_tracks, description: "the robot must reach the goal this long before the gap dies (control period + scan latency)"}
  feasibility.require_passing: {type: bool, default: true, run_time: keeps_tracks, description: "the robot must pass between the gap points, not round one"}
  feasibility.reject_beyond_horizon: {type: bool, default: false, run_time: keeps_tracks, description: "the goal must be reached within the horizon (t_f = T) unless the gap is static; false accepts a later intercept on the last segment"}
  feasibility.static_speed: {type: double, default: 0.1, unit: m/s, range: "[0, inf)", run_time: keeps_tracks, description: "a gap whose points are both slower is static: its goal may be reached after the horizon"}
  rollout.step: {type: double, default: 0.5, unit: s, range: "(0, inf)", derived_from: horizon.step, run_time: startup, description: "copy of horizon.step"}
  rollout.horizon: {type: double, default: 5.0, unit: s, range: "(0, inf)", derived_from: horizon.horizon, run_time: startup, description: "copy of horizon.horizon"}
  rollout.max_speed: {type: double, default: 0.4, unit: m/s, range: "(0, inf)", derived_from: robot.max_linear_velocity, run_time: startup, description: "copy of robot.max_linear_velocity"}
  rollout.model: {type: enum, values: [holonomic, differential_drive], aliases: {diffdrive: differential_drive}, default: holonomic, derived_from: robot.model, run_time: startup, description: "copy of robot.model"}
  rollout.max_angular_velocity: {type: double, default: 0.8, unit: rad/s, range: "(0, inf)", derived_from: robot.max_angular_velocity, run_time: startup, description: "copy of robot.max_angular_velocity"}
  rollout.heading_gain: {type: double, default: 4.0, unit: 1/s, range: "(0, inf)", run_time: keeps_tracks, description: "unicycle rollout heading gain"}
  rollout.integration_step: {type: double, default: 0.05, unit: s, range: "(0, inf)", run_time: keeps_tracks, description: "unicycle rollout integration step"}
  rollout.pass_distance: {type: double, default: 0.0, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "distance driven through the gap past the intercept; 0: 2.5 robot.radius"}
  rollout.trail_gain: {type: double, default: 1.0, unit: 1/s, range: "[0, inf)", run_time: keeps_tracks, description: "ungap trailing gain"}
  rollout.max_linear_acceleration: {type: double, default: 1.0, unit: m/s^2, range: "(0, inf)", derived_from: control.max_linear_acceleration, run_time: startup, description: "copy of control.max_linear_acceleration"}
  rollout.max_angular_acceleration: {type: double, default: 2.0, unit: rad/s^2, range: "(0, inf)", derived_from: control.max_angular_acceleration, run_time: startup, description: "copy of control.max_angular_acceleration"}
  rollout.max_reverse_speed: {type: double, default: 0.2, unit: m/s, range: "[0, inf)", derived_from: control.max_reverse_velocity, run_time: startup, description: "copy of control.max_reverse_velocity"}
  scan_propagation.step: {type: double, default: 0.5, unit: s, range: "(0, inf)", derived_from: horizon.step, run_time: startup, description: "copy of horizon.step"}
  scan_propagation.horizon: {type: double, default: 5.0, unit: s, range: "[0, inf)", derived_from: horizon.horizon, run_time: startup, description: "copy of horizon.horizon"}
  scan_propagation.min_speed: {type: double, default: 0.1, unit: m/s, range: "[0, inf)", run_time: keeps_tracks, description: "a gap point slower than this is static in propagated scans"}
  scan_propagation.surface_jump: {type: double, default: 0.3, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "neighbouring beams closer in range than this are one surface"}
  scan_propagation.moving_extent: {type: double, default: 1.0, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "how far along its surface one moving tracked point carries its velocity"}
  scan_propagation.unknown_depth: {type: double, default: 0.0, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "a vacated beam whose background was never seen is an obstacle this far behind the moving surface's old range"}
  scan_propagation.uncertainty_gain: {type: double, default: 1.0, range: "[0, inf)", run_time: keeps_tracks, description: "k: an unconverged point could reach k (sigma_v - converged_velocity_std) t beyond its model (0: off)"}
  scan_propagation.converged_velocity_std: {type: double, default: 0.2, unit: m/s, range: "[0, inf)", run_time: keeps_tracks, description: "sigma_v of a converged track: no reach at or below"}
  scan_propagation.max_uncertainty_reach: {type: double, default: 0.5, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "bound on the reach of an unconverged point"}
  scoring.terminal_weight: {type: double, default: 1.0, unit: 1/m, range: "[0, inf)", run_time: keeps_tracks, description: "w: weight of the distance from p[N] to p*"}
  scoring.obstacle_weight: {type: double, default: 1.0, range: "[0, inf)", run_time: keeps_tracks, description: "c_obs: obstacle cost just outside r_infl"}
  scoring.obstacle_decay: {type: double, default: 5.0, unit: 1/m, range: "[0, inf)", run_time: keeps_tracks, description: "w2: decay rate of the obstacle cost"}
  scoring.inflated_radius: {type: double, default: 0.3, unit: m, range: "(0, inf)", derived_from: "robot.radius * robot.inflation_ratio", run_time: startup, description: "copy of robot.radius * robot.inflation_ratio"}
  scoring.max_distance: {type: double, default: 0.5, unit: m, range: "(0, inf)", constraint: "> robot.radius * robot.inflation_ratio", run_time: keeps_tracks, description: "r_max: obstacle cost is 0 beyond (must exceed r_infl)"}
  scoring.social_weight: {type: double, default: 0.0, range: "[0, inf)", run_time: keeps_tracks, description: "relative-velocity cost weight (0 = off; > 0 is DGap+Social)"}
  scoring.social_radius: {type: double, default: 1.0, unit: m, range: "(0, inf)", run_time: keeps_tracks, description: "moving points farther than this do not count for a pose"}
  switching.finish_time_margin: {type: double, default: 0.0, unit: s, range: "[0, inf)", run_time: keeps_tracks, description: "trajectory finished this long before its end"}
  switching.finish_distance: {type: double, default: 0.1, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "... or within this distance of its last point"}
  switching.new_goal_distance: {type: double, default: 0.25, unit: m, range: "(0, inf]", run_time: keeps_tracks, description: "a goal (the path's last point) farther than this from the one the tracked trajectory was planned for is a new goal: the trajectory is replaced at once"}
  switching.evasion_clearance: {type: double, default: 0.6, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "early evasion: while the tracked trajectory passes a moving obstacle point nearer than this (robot centre to point), it is replaced by a candidate or escape that keeps clearer, and a new choice prefers clearance up to this over cost; 0 turns it off"}
  switching.evasion_lookahead: {type: double, default: 2.0, unit: s, range: "(0, inf)", run_time: keeps_tracks, description: "how far ahead the early-evasion clearance is measured: later threats are left to the next cycles"}
  switching.evasion_speed: {type: double, default: 0.3, unit: m/s, range: "[0, inf)", run_time: keeps_tracks, description: "a moving obstacle point counts for early evasion only while it walks toward the trajectory faster than this"}
  switching.evasion_tolerance: {type: double, default: 0.05, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "early evasion: clearances nearer than this are alike; the tracked trajectory is replaced only by an alternative at least this much clearer, and of the candidates within this of the clearest the cheapest is chosen"}
  switching.rescore_lookahead: {type: double, default: 1.0, unit: s, range: "[0, inf)", run_time: keeps_tracks, description: "the kept trajectory is re-scored over at least this long"}
  control.model: {type: enum, values: [holonomic, differential_drive], aliases: {diffdrive: differential_drive}, default: holonomic, derived_from: robot.model, run_time: startup, description: "copy of robot.model"}
  control.max_linear_velocity: {type: double, default: 0.4, unit: m/s, range: "(0, inf)", derived_from: robot.max_linear_velocity, run_time: startup, description: "copy of robot.max_linear_velocity"}
  control.max_angular_velocity: {type: double, default: 0.8, unit: rad/s, range: "(0, inf)", derived_from: robot.max_angular_velocity, run_time: startup, description: "copy of robot.max_angular_velocity"}
  control.max_linear_acceleration: {type: double, default: 1.0, unit: m/s^2, range: "(0, inf)", run_time: keeps_tracks, description: "linear acceleration limit"}
  control.max_angular_acceleration: {type: double, default: 2.0, unit: rad/s^2, range: "(0, inf)", run_time: keeps_tracks, description: "angular acceleration limit"}
  control.max_reverse_velocity: {type: double, default: 0.2, unit: m/s, range: "[0, inf)", run_time: keeps_tracks, description: "differential drive: speed limit backwards; an escape more than 90 degrees off the nose may be driven tail-first at up to this, only into directions the scan holds readings in (never into a blind back); 0 = never reverses"}
  control.control_period: {type: double, default: 0.2, unit: s, range: "(0, inf)", run_time: keeps_tracks, description: "bound on the time a command is held: the acceleration step is a times the measured time since the previous cycle, at most this (this on a first cycle or after a pause)"}
  control.odometry_latency: {type: double, default: 0.2, unit: s, range: "[0, inf)", run_time: keeps_tracks, description: "largest age of the odometry twist when a cycle plans: the robot's velocity is taken from the commands it was given, kept within acceleration times this of the reported twist; 0 = the reported twist as is"}
  control.odometry_jump_distance: {type: double, default: 0.1, unit: m, range: "(0, inf]", run_time: keeps_tracks, description: "an odometry pose farther than this from where the twist carries the previous one is a jump (slip, reset, filter correction): the tracked plan is re-anchored instead of the difference being fed back; inf = never"}
  control.odometry_jump_angle: {type: double, default: 0.1, unit: rad, range: "(0, inf]", run_time: keeps_tracks, description: "as odometry_jump_distance, for the yaw"}
  control.position_gain: {type: double, default: 1.0, unit: 1/s, range: "[0, inf)", run_time: keeps_tracks, description: "holonomic tracking position gain"}
  control.heading_gain: {type: double, default: 1.0, unit: 1/s, range: "[0, inf)", run_time: keeps_tracks, description: "holonomic tracking heading gain"}
  control.gain_x: {type: double, default: 1.0, unit: 1/s, range: "[0, inf)", run_time: keeps_tracks, description: "Kanayama gain on the along-track error"}
  control.gain_y: {type: double, default: 6.0, unit: 1/m^2, range: "[0, inf)", run_time: keeps_tracks, description: "Kanayama gain on the cross-track error"}
  control.gain_theta: {type: double, default: 5.0, unit: 1/m, range: "[0, inf)", run_time: keeps_tracks, description: "Kanayama gain on the heading error"}
  control.look_ahead: {type: double, default: 0.5, unit: s, range: "[0, inf)", run_time: keeps_tracks, description: "diff drive: trajectory point this far ahead decides rotating in place"}
  control.rotate_in_place_angle: {type: double, default: 1.2, unit: rad, range: "(0, pi]", run_time: keeps_tracks, description: "rotate in place when that point's bearing exceeds this"}
  control.position_tolerance: {type: double, default: 0.1, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "no rotation in place for a point nearer than this"}
  projection.enabled: {type: bool, default: true, run_time: keeps_tracks, description: "safety filter (projection operator) on"}
  projection.unsafe_radius: {type: double, default: 0.35, unit: m, range: "(0, inf)", run_time: keeps_tracks, description: "r_u: inside it the approach to the nearest obstacle is removed (holonomic) or scaled by 1 - n_x^2 (diffdrive)"}
  projection.zero_radius: {type: double, default: 1.0, unit: m, range: "(0, inf)", constraint: "> projection.unsafe_radius", run_time: keeps_tracks, description: "r_z: the filter does nothing beyond it"}
  projection.join_distance: {type: double, default: 0.1, unit: m, range: "[0, inf)", run_time: keeps_tracks, description: "scan points closer than this are one surface"}
  projection.check_time: {type: double, default: 0.2, unit: s, range: "[0, inf)", run_time: keeps_tracks, description: "look-ahead of the filter's check"}
  projection.min_clearance: {type: double, default: 0.3, unit: m, range: "(0, inf)", derived_from: "robot.radius * robot.inflation_ratio", run_time: startup, description: "r_c: the filter never lets the robot closer"}
ros:
  base_frame: {type: string, default: base_link, scope: both, run_time: startup, description: "robot frame: scans are transformed into it (tf), commands are in it"}
  odom_frame: {type: string, default: odom, scope: both, run_time: startup, description: "odometry frame: goals and paths are kept in it (tf)"}
  scan_timeout: {type: double, default: 0.5, unit: s, range: "(0, inf)", scope: both, run_time: startup, description: "a scan older than this stops the robot (zero command, reason logged)"}
  odom_timeout: {type: double, default: 0.5, unit: s, range: "(0, inf)", scope: both, run_time: startup, description: "odometry older than this stops the robot"}
  plan_rate: {type: double, default: 10.0, unit: Hz, range: "(0, inf)", scope: node, run_time: startup, description: "at most this many planning cycles per second, each right after a scan (every scan is perceived); the plugin runs at move_base's controller_frequency"}
  diagnostics_period: {type: double, default: 1.0, unit: s, range: "[0, inf)", scope: both, run_time: startup, description: "publish the planning cycle's stage timings (median and max over this window) on /diagnostics every this many seconds of ROS time; 0 = off"}
  yaw_goal_tolerance: {type: double, default: 0.2, unit: rad, range: "(0, inf)", scope: plugin, run_time: startup, description: "isGoalReached also needs the yaw within this (move_base's convention)"}
  transform_tolerance: {type: double, default: 0.2, unit: s, range: "(0, inf)", scope: both, run_time: startup, description: "a tf lookup (laser, goal/path frame) may be this much older than the data; odometry is paired with a scan only this close to its stamp"}
  min_in_place_angular_velocity: {type: double, default: 0.2, unit: rad/s, range: "[0, inf)", scope: plugin, run_time: startup, description: "slowest in-place turn onto the goal's heading (TurtleBot planners use about 0.6)"}
  latch_xy_goal_tolerance: {type: bool, default: false, scope: plugin, run_time: startup, description: "once within goal.xy_tolerance, only turn onto the heading, even if the turn drifts the base out"}
  refusal_patience: {type: double, default: 1.0, unit: s, range: "[0, inf)", scope: plugin, run_time: startup, description: "on a refusal, send its own stop command this long (status says why) before returning false to move_base"}
  use_costmap: {type: bool, default: true, scope: plugin, run_time: startup, description: "the local costmap's lethal cells are merged into every scan (nearest range per beam), so scoring and the safety filter see them"}
  markers.enabled: {type: bool, default: true, scope: both, run_time: startup, description: "MarkerArray on ~markers (built only while subscribed)"}
  markers.raw_gaps: {type: bool, default: true, scope: both, run_time: startup, description: "detected gaps before simplification (grey)"}
  markers.simplified_gaps: {type: bool, default: true, scope: both, run_time: startup, description: "simplified, tracked gaps with their velocities (blue)"}
  markers.manipulated_gaps: {type: bool, default: true, scope: both, run_time: startup, description: "manipulated (converted, inflated) gaps (green)"}
  markers.ungaps: {type: bool, default: true, scope: both, run_time: startup, description: "ungaps (orange; receding ones red)"}
  markers.tubes: {type: bool, default: true, scope: both, run_time: startup, description: "gap tubes: each predicted gap at its start time, height = time"}
  markers.goals: {type: bool, default: true, scope: both, run_time: startup, description: "gap goals of the feasible tubes and the local waypoint p*"}
  markers.candidates: {type: bool, default: true, scope: both, run_time: startup, description: "candidate trajectories (unsafe ones red)"}
  markers.chosen: {type: bool, default: true, scope: both, run_time: startup, description: "the tracked trajectory (thick green)"}
ros_groups:
  markers: MarkerSwitches
