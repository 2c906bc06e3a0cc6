/// @file parameters.hpp
/// @brief ROS parameters (the node's or plugin's private namespace) -> PlannerConfig and
///        the ROS layer's own settings, with defaults and validation.
///
/// Names are the core's dotted names given as nested YAML (`robot: {radius: 0.2}` is
/// ~robot/radius), plus the ROS-layer names below. Every value is optional (the default is
/// the core's); a value of the wrong type, an unknown name inside a known group (a typo such
/// as robot.radus) and a value the core's validate() rejects all throw ParameterError naming
/// the parameter and the value. Unknown top-level names are reported back, not rejected:
/// the namespace is shared with dynamic_reconfigure (whose flat copies, robot_radius for
/// robot.radius, are skipped silently) and launch tooling.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <xmlrpcpp/XmlRpcValue.h>

#include "dynamic_gap/planner.hpp"
// MarkerSwitches (which marker kinds are built, only while ~markers has a subscriber) and
// RosLayerConfig (the ROS layer's own parameters), generated from parameters.yaml.
#include "dynamic_gap_ros/ros_layer_config.hpp"

namespace ros {
class NodeHandle;
}

namespace dynamic_gap_ros {

/// @brief A parameter has a bad type or value; the message names it and the value.
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// @brief Everything read from a namespace.
struct LoadedParameters {
  dynamic_gap::PlannerConfig planner;  ///< validated
  RosLayerConfig ros;                  ///< validated
  std::vector<std::string> ignored;    ///< top-level names that are neither (for a warning)
};

/// @brief The ROS-layer parameter names with type, default, unit and meaning (generated).
struct RosParameterInfo {
  std::string name, type, default_value, unit, meaning;
};
const std::vector<RosParameterInfo>& ros_parameter_table();

/// @brief Reads a parameter tree (the struct under the private namespace; an invalid value
///        means "nothing set"). `prefix` is prepended to names in messages (e.g. "~").
LoadedParameters load_parameters(const XmlRpc::XmlRpcValue& tree, const std::string& prefix = "~");
/// @brief Reads the tree of a NodeHandle's namespace (a master must be running).
LoadedParameters load_parameters(const ros::NodeHandle& nh);

}  // namespace dynamic_gap_ros
