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
  // The rows are generated from python/dynamic_gap/parameters.yaml (see ros/CMakeLists.txt).
  static const std::vector<ParameterInfo> table = {
#include "dynamic_gap_ros/core_parameter_rows.inc"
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
    case ParameterType::Enum: return "string";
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
    case ParameterType::Enum: os << row.enum_text(c); break;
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

}  // namespace dynamic_gap_ros
