#include "dynamic_gap_ros/parameter_table.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace dynamic_gap_ros {

using dynamic_gap::PlannerConfig;
using dynamic_gap::PlannerMode;
using dynamic_gap::RobotModel;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

const std::vector<ParameterInfo>& parameter_table() {
  // One row per leaf of PlannerConfig; "mode" is the config's own field (no accessor).
  static const std::vector<ParameterInfo> table = {
      {"mode", ParameterType::Mode, "", "planner variant: dgap+ (the paper's), dgap (earlier version: tubes end at the first change, no ungaps), static-gap (all velocities zero)", {}, {}, {}, {}},
      {"robot.model", ParameterType::Model, "", "holonomic or differential_drive (alias diffdrive); copied into rollout.model and control.model",
       {}, {}, {}, [](PlannerConfig& c) -> auto& { return c.robot.model; }},
      {"robot.radius", ParameterType::Double, "m", "inscribed robot radius r_inscr",
       [](PlannerConfig& c) -> auto& { return c.robot.radius; }, {}, {}, {}},
      {"robot.inflation_ratio", ParameterType::Double, "", "tau_infl >= 1: r_infl = tau_infl * r_inscr",
       [](PlannerConfig& c) -> auto& { return c.robot.inflation_ratio; }, {}, {}, {}},
      {"robot.max_linear_velocity", ParameterType::Double, "m/s", "speed limit, also the planning speed v_e",
       [](PlannerConfig& c) -> auto& { return c.robot.max_linear_velocity; }, {}, {}, {}},
      {"robot.max_angular_velocity", ParameterType::Double, "rad/s", "yaw-rate limit",
       [](PlannerConfig& c) -> auto& { return c.robot.max_angular_velocity; }, {}, {}, {}},
      {"horizon.horizon", ParameterType::Double, "s", "planning horizon T",
       [](PlannerConfig& c) -> auto& { return c.horizon.horizon; }, {}, {}, {}},
      {"horizon.step", ParameterType::Double, "s", "trajectory sample and propagated-scan spacing",
       [](PlannerConfig& c) -> auto& { return c.horizon.step; }, {}, {}, {}},
      {"goal.waypoint_distance", ParameterType::Double, "m", "local waypoint p*: first path point at least this far, else the goal",
       [](PlannerConfig& c) -> auto& { return c.goal.waypoint_distance; }, {}, {}, {}},
      {"goal.xy_tolerance", ParameterType::Double, "m", "goal reached within this distance",
       [](PlannerConfig& c) -> auto& { return c.goal.xy_tolerance; }, {}, {}, {}},
      {"perception.scan.max_fill_beams", ParameterType::Int, "beams", "invalid runs up to this long take the nearer neighbour; longer ones are unknown (obstacle)",
       {}, [](PlannerConfig& c) -> auto& { return c.perception.scan.max_fill_beams; }, {}, {}},
      {"perception.scan.nan_means", ParameterType::NanMeaning, "", "what a longer invalid run means: obstacle (at range_min), free (no return), unknown (free for gap detection up to unknown_range, an obstacle there for safety and scoring)",
       {}, {}, {}, {}, [](PlannerConfig& c) -> auto& { return c.perception.scan.nan_means; }},
      {"perception.scan.unknown_range", ParameterType::Double, "m", "nan_means = unknown: free up to, and an obstacle at, this range (capped at range_max)",
       [](PlannerConfig& c) -> auto& { return c.perception.scan.unknown_range; }, {}, {}, {}},
      {"perception.scan.no_return_margin", ParameterType::Double, "m", "readings at or above range_max minus this are no return (free)",
       [](PlannerConfig& c) -> auto& { return c.perception.scan.no_return_margin; }, {}, {}, {}},
      {"perception.scan.zero_means_no_return", ParameterType::Bool, "", "an exact 0 is no return (free) instead of an invalid reading",
       {}, {}, [](PlannerConfig& c) -> auto& { return c.perception.scan.zero_means_no_return; }, {}},
      {"perception.scan.isolated_jump", ParameterType::Double, "m", "a return whose two neighbours are both farther (or no return) or both nearer by more than this is spurious and replaced (0 = off)",
       [](PlannerConfig& c) -> auto& { return c.perception.scan.isolated_jump; }, {}, {}, {}},
      {"perception.detection.min_gap_width", ParameterType::Double, "m", "entrance width a gap needs to be kept",
       [](PlannerConfig& c) -> auto& { return c.perception.detection.min_gap_width; }, {}, {}, {}},
      {"perception.detection.keep_swept_span", ParameterType::Double, "rad", "swept gaps at least this wide are kept whatever their chord",
       [](PlannerConfig& c) -> auto& { return c.perception.detection.keep_swept_span; }, {}, {}, {}},
      {"perception.ungap.min_speed", ParameterType::Double, "m/s", "v_min: a gap point faster than this is dynamic",
       [](PlannerConfig& c) -> auto& { return c.perception.ungap.min_speed; }, {}, {}, {}},
      {"perception.association.max_distance", ParameterType::Double, "m", "tau_assoc: farther matches start a new filter",
       [](PlannerConfig& c) -> auto& { return c.perception.association.max_distance; }, {}, {}, {}},
      {"perception.association.max_point_speed", ParameterType::Double, "m/s", "fastest a gap point moves (speed gate; 0 = off)",
       [](PlannerConfig& c) -> auto& { return c.perception.association.max_point_speed; }, {}, {}, {}},
      {"perception.association.gate_margin", ParameterType::Double, "m", "measurement slack of the speed gate",
       [](PlannerConfig& c) -> auto& { return c.perception.association.gate_margin; }, {}, {}, {}},
      {"perception.estimation.process_noise", ParameterType::Double, "m^2/s^3", "EKF white-acceleration spectral density (how fast a point may change velocity)",
       [](PlannerConfig& c) -> auto& { return c.perception.estimation.process_noise; }, {}, {}, {}},
      {"perception.estimation.range_noise", ParameterType::Double, "m", "EKF range measurement std",
       [](PlannerConfig& c) -> auto& { return c.perception.estimation.range_noise; }, {}, {}, {}},
      {"perception.estimation.bearing_noise", ParameterType::Double, "rad", "EKF bearing measurement std",
       [](PlannerConfig& c) -> auto& { return c.perception.estimation.bearing_noise; }, {}, {}, {}},
      {"perception.estimation.initial_position_std", ParameterType::Double, "m", "std of a new filter's position",
       [](PlannerConfig& c) -> auto& { return c.perception.estimation.initial_position_std; }, {}, {}, {}},
      {"perception.estimation.initial_velocity_std", ParameterType::Double, "m/s", "std of a new filter's velocity about the static prior",
       [](PlannerConfig& c) -> auto& { return c.perception.estimation.initial_velocity_std; }, {}, {}, {}},
      {"perception.ego_acceleration.filter_time_constant", ParameterType::Double, "s", "low-pass on the acceleration derived from odometry (0 = none)",
       [](PlannerConfig& c) -> auto& { return c.perception.ego_acceleration.filter_time_constant; }, {}, {}, {}},
      {"perception.max_scan_interval", ParameterType::Double, "s", "tracks are restarted after a longer silence between scans",
       [](PlannerConfig& c) -> auto& { return c.perception.max_scan_interval; }, {}, {}, {}},
      {"manipulation.robot_radius", ParameterType::Double, "m", "ignored by the planner: set from robot.radius",
       [](PlannerConfig& c) -> auto& { return c.manipulation.robot_radius; }, {}, {}, {}},
      {"manipulation.inflation_ratio", ParameterType::Double, "", "ignored by the planner: set from robot.inflation_ratio",
       [](PlannerConfig& c) -> auto& { return c.manipulation.inflation_ratio; }, {}, {}, {}},
      {"manipulation.radial_conversion_angle", ParameterType::Double, "rad", "pivot of a radial gap's far point about the near point",
       [](PlannerConfig& c) -> auto& { return c.manipulation.radial_conversion_angle; }, {}, {}, {}},
      {"manipulation.max_convex_span", ParameterType::Double, "rad", "largest span (< pi) a manipulated gap keeps",
       [](PlannerConfig& c) -> auto& { return c.manipulation.max_convex_span; }, {}, {}, {}},
      {"manipulation.max_inflation_angle", ParameterType::Double, "rad", "gaps with a point whose inflation angle asin(r_infl/range) exceeds it are dropped (h = r_infl/cos, unbounded near r_infl)",
       [](PlannerConfig& c) -> auto& { return c.manipulation.max_inflation_angle; }, {}, {}, {}},
      {"propagation.horizon", ParameterType::Double, "s", "ignored by the planner: set from horizon.horizon",
       [](PlannerConfig& c) -> auto& { return c.propagation.horizon; }, {}, {}, {}},
      {"propagation.step", ParameterType::Double, "s", "gap propagation step (events shorter than it can be missed); at most horizon.step",
       [](PlannerConfig& c) -> auto& { return c.propagation.step; }, {}, {}, {}},
      {"propagation.event_tolerance", ParameterType::Double, "s", "precision of event times (bisection)",
       [](PlannerConfig& c) -> auto& { return c.propagation.event_tolerance; }, {}, {}, {}},
      {"propagation.truncate_at_first_change", ParameterType::Bool, "", "ignored by the planner: set from mode (dgap)",
       {}, {}, [](PlannerConfig& c) -> auto& { return c.propagation.truncate_at_first_change; }, {}},
      {"feasibility.lifespan_margin", ParameterType::Double, "s", "intercept must happen this long before the gap dies",
       [](PlannerConfig& c) -> auto& { return c.feasibility.lifespan_margin; }, {}, {}, {}},
      {"feasibility.require_passing", ParameterType::Bool, "", "the robot must pass between the gap points, not round one",
       {}, {}, [](PlannerConfig& c) -> auto& { return c.feasibility.require_passing; }, {}},
      {"feasibility.reject_beyond_horizon", ParameterType::Bool, "", "treat the horizon as the end of the last gap (t_f = T)",
       {}, {}, [](PlannerConfig& c) -> auto& { return c.feasibility.reject_beyond_horizon; }, {}},
      {"rollout.step", ParameterType::Double, "s", "ignored by the planner: set from horizon.step",
       [](PlannerConfig& c) -> auto& { return c.rollout.step; }, {}, {}, {}},
      {"rollout.horizon", ParameterType::Double, "s", "ignored by the planner: set from horizon.horizon",
       [](PlannerConfig& c) -> auto& { return c.rollout.horizon; }, {}, {}, {}},
      {"rollout.max_speed", ParameterType::Double, "m/s", "ignored by the planner: set from robot.max_linear_velocity",
       [](PlannerConfig& c) -> auto& { return c.rollout.max_speed; }, {}, {}, {}},
      {"rollout.model", ParameterType::Model, "", "ignored by the planner: set from robot.model",
       {}, {}, {}, [](PlannerConfig& c) -> auto& { return c.rollout.model; }},
      {"rollout.max_angular_velocity", ParameterType::Double, "rad/s", "ignored by the planner: set from robot.max_angular_velocity",
       [](PlannerConfig& c) -> auto& { return c.rollout.max_angular_velocity; }, {}, {}, {}},
      {"rollout.heading_gain", ParameterType::Double, "1/s", "unicycle rollout heading gain",
       [](PlannerConfig& c) -> auto& { return c.rollout.heading_gain; }, {}, {}, {}},
      {"rollout.integration_step", ParameterType::Double, "s", "unicycle rollout integration step",
       [](PlannerConfig& c) -> auto& { return c.rollout.integration_step; }, {}, {}, {}},
      {"rollout.pass_distance", ParameterType::Double, "m", "distance driven through the gap past the intercept",
       [](PlannerConfig& c) -> auto& { return c.rollout.pass_distance; }, {}, {}, {}},
      {"rollout.trail_gain", ParameterType::Double, "1/s", "ungap trailing gain",
       [](PlannerConfig& c) -> auto& { return c.rollout.trail_gain; }, {}, {}, {}},
      {"scan_propagation.step", ParameterType::Double, "s", "ignored by the planner: set from horizon.step",
       [](PlannerConfig& c) -> auto& { return c.scan_propagation.step; }, {}, {}, {}},
      {"scan_propagation.horizon", ParameterType::Double, "s", "ignored by the planner: set from horizon.horizon",
       [](PlannerConfig& c) -> auto& { return c.scan_propagation.horizon; }, {}, {}, {}},
      {"scan_propagation.min_speed", ParameterType::Double, "m/s", "a gap point slower than this is static in propagated scans",
       [](PlannerConfig& c) -> auto& { return c.scan_propagation.min_speed; }, {}, {}, {}},
      {"scan_propagation.surface_jump", ParameterType::Double, "m", "neighbouring beams closer in range than this are one surface",
       [](PlannerConfig& c) -> auto& { return c.scan_propagation.surface_jump; }, {}, {}, {}},
      {"scoring.terminal_weight", ParameterType::Double, "1/m", "w: weight of the distance from p[N] to p*",
       [](PlannerConfig& c) -> auto& { return c.scoring.terminal_weight; }, {}, {}, {}},
      {"scoring.obstacle_weight", ParameterType::Double, "", "c_obs: obstacle cost just outside r_infl",
       [](PlannerConfig& c) -> auto& { return c.scoring.obstacle_weight; }, {}, {}, {}},
      {"scoring.obstacle_decay", ParameterType::Double, "1/m", "w2: decay rate of the obstacle cost",
       [](PlannerConfig& c) -> auto& { return c.scoring.obstacle_decay; }, {}, {}, {}},
      {"scoring.inflated_radius", ParameterType::Double, "m", "ignored by the planner: set from robot.radius * robot.inflation_ratio",
       [](PlannerConfig& c) -> auto& { return c.scoring.inflated_radius; }, {}, {}, {}},
      {"scoring.max_distance", ParameterType::Double, "m", "r_max: obstacle cost is 0 beyond (must exceed r_infl)",
       [](PlannerConfig& c) -> auto& { return c.scoring.max_distance; }, {}, {}, {}},
      {"scoring.social_weight", ParameterType::Double, "", "relative-velocity cost weight (0 = off; > 0 is DGap+Social)",
       [](PlannerConfig& c) -> auto& { return c.scoring.social_weight; }, {}, {}, {}},
      {"scoring.social_radius", ParameterType::Double, "m", "moving points farther than this do not count for a pose",
       [](PlannerConfig& c) -> auto& { return c.scoring.social_radius; }, {}, {}, {}},
      {"switching.finish_time_margin", ParameterType::Double, "s", "trajectory finished this long before its end",
       [](PlannerConfig& c) -> auto& { return c.switching.finish_time_margin; }, {}, {}, {}},
      {"switching.finish_distance", ParameterType::Double, "m", "... or within this distance of its last point",
       [](PlannerConfig& c) -> auto& { return c.switching.finish_distance; }, {}, {}, {}},
      {"switching.rescore_lookahead", ParameterType::Double, "s", "the kept trajectory is re-scored over at least this long",
       [](PlannerConfig& c) -> auto& { return c.switching.rescore_lookahead; }, {}, {}, {}},
      {"control.model", ParameterType::Model, "", "ignored by the planner: set from robot.model",
       {}, {}, {}, [](PlannerConfig& c) -> auto& { return c.control.model; }},
      {"control.max_linear_velocity", ParameterType::Double, "m/s", "ignored by the planner: set from robot.max_linear_velocity",
       [](PlannerConfig& c) -> auto& { return c.control.max_linear_velocity; }, {}, {}, {}},
      {"control.max_angular_velocity", ParameterType::Double, "rad/s", "ignored by the planner: set from robot.max_angular_velocity",
       [](PlannerConfig& c) -> auto& { return c.control.max_angular_velocity; }, {}, {}, {}},
      {"control.max_linear_acceleration", ParameterType::Double, "m/s^2", "linear acceleration limit",
       [](PlannerConfig& c) -> auto& { return c.control.max_linear_acceleration; }, {}, {}, {}},
      {"control.max_angular_acceleration", ParameterType::Double, "rad/s^2", "angular acceleration limit",
       [](PlannerConfig& c) -> auto& { return c.control.max_angular_acceleration; }, {}, {}, {}},
      {"control.control_period", ParameterType::Double, "s", "time a command is held (acceleration limits allow a * period)",
       [](PlannerConfig& c) -> auto& { return c.control.control_period; }, {}, {}, {}},
      {"control.position_gain", ParameterType::Double, "1/s", "holonomic tracking position gain",
       [](PlannerConfig& c) -> auto& { return c.control.position_gain; }, {}, {}, {}},
      {"control.heading_gain", ParameterType::Double, "1/s", "holonomic tracking heading gain",
       [](PlannerConfig& c) -> auto& { return c.control.heading_gain; }, {}, {}, {}},
      {"control.gain_x", ParameterType::Double, "1/s", "Kanayama gain on the along-track error",
       [](PlannerConfig& c) -> auto& { return c.control.gain_x; }, {}, {}, {}},
      {"control.gain_y", ParameterType::Double, "1/m^2", "Kanayama gain on the cross-track error",
       [](PlannerConfig& c) -> auto& { return c.control.gain_y; }, {}, {}, {}},
      {"control.gain_theta", ParameterType::Double, "1/m", "Kanayama gain on the heading error",
       [](PlannerConfig& c) -> auto& { return c.control.gain_theta; }, {}, {}, {}},
      {"control.look_ahead", ParameterType::Double, "s", "diff drive: trajectory point this far ahead decides rotating in place",
       [](PlannerConfig& c) -> auto& { return c.control.look_ahead; }, {}, {}, {}},
      {"control.rotate_in_place_angle", ParameterType::Double, "rad", "rotate in place when that point's bearing exceeds this",
       [](PlannerConfig& c) -> auto& { return c.control.rotate_in_place_angle; }, {}, {}, {}},
      {"control.position_tolerance", ParameterType::Double, "m", "no rotation in place for a point nearer than this",
       [](PlannerConfig& c) -> auto& { return c.control.position_tolerance; }, {}, {}, {}},
      {"projection.enabled", ParameterType::Bool, "", "safety filter (projection operator) on",
       {}, {}, [](PlannerConfig& c) -> auto& { return c.projection.enabled; }, {}},
      {"projection.unsafe_radius", ParameterType::Double, "m", "r_u: inside it the approach to the nearest obstacle is removed (holonomic) or scaled by 1 - n_x^2 (diffdrive)",
       [](PlannerConfig& c) -> auto& { return c.projection.unsafe_radius; }, {}, {}, {}},
      {"projection.zero_radius", ParameterType::Double, "m", "r_z: the filter does nothing beyond it",
       [](PlannerConfig& c) -> auto& { return c.projection.zero_radius; }, {}, {}, {}},
      {"projection.join_distance", ParameterType::Double, "m", "scan points closer than this are one surface",
       [](PlannerConfig& c) -> auto& { return c.projection.join_distance; }, {}, {}, {}},
      {"projection.check_time", ParameterType::Double, "s", "look-ahead of the filter's check",
       [](PlannerConfig& c) -> auto& { return c.projection.check_time; }, {}, {}, {}},
      {"projection.min_clearance", ParameterType::Double, "m", "r_c: the filter never lets the robot closer; ignored by the planner: set from robot.radius * robot.inflation_ratio",
       [](PlannerConfig& c) -> auto& { return c.projection.min_clearance; }, {}, {}, {}},
  };
  return table;
}

std::string type_name(ParameterType type) {
  switch (type) {
    case ParameterType::Double: return "double";
    case ParameterType::Int: return "int";
    case ParameterType::Bool: return "bool";
    case ParameterType::Mode:
    case ParameterType::Model:
    case ParameterType::NanMeaning: return "string";
  }
  return "unknown";
}

std::string model_name(RobotModel model) {
  return model == RobotModel::DifferentialDrive ? "differential_drive" : "holonomic";
}

std::string value_text(const ParameterInfo& row, const PlannerConfig& config) {
  PlannerConfig c = config;
  std::ostringstream os;
  switch (row.type) {
    case ParameterType::Double: os << row.as_double(c); break;
    case ParameterType::Int: os << row.as_int(c); break;
    case ParameterType::Bool: os << (row.as_bool(c) ? "true" : "false"); break;
    case ParameterType::Mode: os << dynamic_gap::mode_name(c.mode); break;
    case ParameterType::Model: os << model_name(row.as_model(c)); break;
    case ParameterType::NanMeaning: os << nan_meaning_name(row.as_nan_meaning(c)); break;
  }
  return os.str();
}

bool parse_mode(const std::string& text, PlannerMode& mode) {
  // The benchmark names and the Python enum's member names are both accepted.
  const std::string t = lower(text);
  if (t == "dgap+" || t == "dynamic_gap_plus") {
    mode = PlannerMode::DynamicGapPlus;
  } else if (t == "dgap" || t == "dynamic_gap") {
    mode = PlannerMode::DynamicGap;
  } else if (t == "static-gap" || t == "static_gap") {
    mode = PlannerMode::StaticGap;
  } else {
    return false;
  }
  return true;
}

bool parse_model(const std::string& text, RobotModel& model) {
  const std::string t = lower(text);
  if (t == "holonomic") {
    model = RobotModel::Holonomic;
  } else if (t == "differential_drive" || t == "diffdrive") {
    model = RobotModel::DifferentialDrive;
  } else {
    return false;
  }
  return true;
}

bool parse_nan_meaning(const std::string& text, dynamic_gap::NanMeaning& meaning) {
  using dynamic_gap::NanMeaning;
  const std::string t = lower(text);
  if (t == "obstacle") {
    meaning = NanMeaning::Obstacle;
  } else if (t == "free") {
    meaning = NanMeaning::Free;
  } else if (t == "unknown") {
    meaning = NanMeaning::Unknown;
  } else {
    return false;
  }
  return true;
}

std::string nan_meaning_name(dynamic_gap::NanMeaning meaning) {
  switch (meaning) {
    case dynamic_gap::NanMeaning::Obstacle: return "obstacle";
    case dynamic_gap::NanMeaning::Free: return "free";
    case dynamic_gap::NanMeaning::Unknown: return "unknown";
  }
  return "obstacle";
}

}  // namespace dynamic_gap_ros
