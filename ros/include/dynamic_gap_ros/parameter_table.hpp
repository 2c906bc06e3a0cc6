/// @file parameter_table.hpp
/// @brief Every field of the core's PlannerConfig under its dotted name (the same names as
///        python/dynamic_gap/config.py `flatten` and the YAML files), with its type, unit and
///        meaning, so that ROS parameters, docs/parameters.md and dynamic_reconfigure agree.
///
/// The core has no reflection; the rows are generated at build time from the one parameter
/// table, python/dynamic_gap/parameters.yaml (parameter_codegen.py), with an accessor per
/// field. test/python/test_ros_parameter_table.py compares them with the Python names, so a
/// field added to the core without a row in the table fails a test.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dynamic_gap/planner.hpp"

namespace dynamic_gap_ros {

/// Mode and Model are the two enums parse_mode/parse_model know; Enum is any other core enum,
/// read and shown through the row's own generated functions.
enum class ParameterType { Double, Int, Bool, Mode, Model, Enum };

/// @brief What a run-time change (dynamic_reconfigure) of a parameter does.
enum class RunTime {
  Startup,        ///< not reconfigurable: read once
  KeepsTracks,    ///< applied between two cycles (Planner::retune), tracks kept
  RestartsTracks  ///< applied by a new Planner: the gap tracks restart
};

/// @brief One leaf of PlannerConfig.
struct ParameterInfo {
  std::string name;  ///< dotted name, e.g. "robot.radius"
  ParameterType type;
  std::string unit;     ///< "m", "m/s", "" for dimensionless
  std::string meaning;  ///< one line
  RunTime run_time;
  /// The field inside a config (exactly one of these is set, matching type).
  std::function<double&(dynamic_gap::PlannerConfig&)> as_double;
  std::function<int&(dynamic_gap::PlannerConfig&)> as_int;
  std::function<bool&(dynamic_gap::PlannerConfig&)> as_bool;
  std::function<dynamic_gap::RobotModel&(dynamic_gap::PlannerConfig&)> as_model;
  /// Enum rows: set from a lower-case spelling (false if unknown), the canonical spelling,
  /// and the accepted spellings for messages.
  std::function<bool(dynamic_gap::PlannerConfig&, const std::string&)> parse_enum;
  std::function<std::string(const dynamic_gap::PlannerConfig&)> enum_text;
  std::string choices;
};

/// @brief All rows, in the order of parameters.yaml.
const std::vector<ParameterInfo>& parameter_table();
/// @brief Name of a type for tables ("double", "int", "bool", "string").
std::string type_name(ParameterType type);
/// @brief The value of a row in a config, as text (modes and models by their YAML name).
std::string value_text(const ParameterInfo& row, const dynamic_gap::PlannerConfig& config);

/// @brief Mode and robot model by their YAML names ("dgap+", "dgap", "static-gap";
///        "holonomic", "differential_drive" or "diffdrive"), any case; false if unknown.
bool parse_mode(const std::string& text, dynamic_gap::PlannerMode& mode);
bool parse_model(const std::string& text, dynamic_gap::RobotModel& model);
std::string model_name(dynamic_gap::RobotModel model);

}  // namespace dynamic_gap_ros
