/// @file parameter_table.hpp
/// @brief Every field of the core's PlannerConfig under its dotted name (the same names as
///        python/dynamic_gap/config.py `flatten` and the YAML files), with its type, unit and
///        meaning, so that ROS parameters, the README table and dynamic_reconfigure agree.
///
/// The core has no reflection; this table is the one place that lists the fields for C++.
/// test/python/test_ros_parameter_table.py compares it with the Python names, so a field
/// added to the core without a row here fails a test.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dynamic_gap/planner.hpp"

namespace dynamic_gap_ros {

enum class ParameterType { Double, Int, Bool, Mode, Model, NanMeaning };

/// @brief One leaf of PlannerConfig.
struct ParameterInfo {
  std::string name;  ///< dotted name, e.g. "robot.radius"
  ParameterType type;
  std::string unit;     ///< "m", "m/s", "" for dimensionless
  std::string meaning;  ///< one line
  /// The field inside a config (exactly one of these is set, matching type).
  std::function<double&(dynamic_gap::PlannerConfig&)> as_double;
  std::function<int&(dynamic_gap::PlannerConfig&)> as_int;
  std::function<bool&(dynamic_gap::PlannerConfig&)> as_bool;
  std::function<dynamic_gap::RobotModel&(dynamic_gap::PlannerConfig&)> as_model;
  std::function<dynamic_gap::NanMeaning&(dynamic_gap::PlannerConfig&)> as_nan_meaning;
};

/// @brief All rows, in the order of the README table.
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
/// @brief scan.nan_means by its YAML name ("obstacle", "free", "unknown"), any case.
bool parse_nan_meaning(const std::string& text, dynamic_gap::NanMeaning& meaning);
std::string nan_meaning_name(dynamic_gap::NanMeaning meaning);

}  // namespace dynamic_gap_ros
