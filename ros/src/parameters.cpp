#include "dynamic_gap_ros/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <ros/node_handle.h>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap_ros/parameter_table.hpp"

namespace dynamic_gap_ros {
namespace {

using XmlRpc::XmlRpcValue;

/// Leaves of a tree under their dotted names; sub-structs are walked.
void flatten(const XmlRpcValue& v, const std::string& name, std::map<std::string, XmlRpcValue>& out) {
  if (v.getType() == XmlRpcValue::TypeStruct) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      flatten(it->second, name.empty() ? it->first : name + "." + it->first, out);
    }
  } else {
    out[name] = v;
  }
}

std::string shown(const XmlRpcValue& v) {
  XmlRpcValue copy = v;  // toXml is not const in xmlrpcpp
  switch (v.getType()) {
    case XmlRpcValue::TypeString: return "'" + static_cast<std::string>(copy) + "'";
    case XmlRpcValue::TypeBoolean: return static_cast<bool>(copy) ? "true" : "false";
    case XmlRpcValue::TypeInt: return std::to_string(static_cast<int>(copy));
    case XmlRpcValue::TypeDouble: {
      std::ostringstream os;
      os << static_cast<double>(copy);
      return os.str();
    }
    case XmlRpcValue::TypeArray: return "a list";
    default: return "a value of another type";
  }
}

[[noreturn]] void fail(const std::string& prefix, const std::string& name, const std::string& rule,
                       const XmlRpcValue& v) {
  throw ParameterError(prefix + name + " must be " + rule + " (got " + shown(v) + ")");
}

double as_double(const std::string& prefix, const std::string& name, const XmlRpcValue& v) {
  XmlRpcValue c = v;
  if (v.getType() == XmlRpcValue::TypeDouble) return static_cast<double>(c);
  if (v.getType() == XmlRpcValue::TypeInt) return static_cast<int>(c);  // YAML "1" for a double
  fail(prefix, name, "a number", v);
}

int as_int(const std::string& prefix, const std::string& name, const XmlRpcValue& v) {
  XmlRpcValue c = v;
  if (v.getType() == XmlRpcValue::TypeInt) return static_cast<int>(c);
  if (v.getType() == XmlRpcValue::TypeDouble) {
    const double d = static_cast<double>(c);
    if (std::isfinite(d) && std::floor(d) == d && std::abs(d) < 1e9) return static_cast<int>(d);
  }
  fail(prefix, name, "an integer", v);
}

bool as_bool(const std::string& prefix, const std::string& name, const XmlRpcValue& v) {
  XmlRpcValue c = v;
  if (v.getType() == XmlRpcValue::TypeBoolean) return static_cast<bool>(c);
  fail(prefix, name, "true or false", v);
}

std::string as_string(const std::string& prefix, const std::string& name, const XmlRpcValue& v) {
  XmlRpcValue c = v;
  if (v.getType() == XmlRpcValue::TypeString) return static_cast<std::string>(c);
  fail(prefix, name, "a string", v);
}

/// Setters of the ROS-layer names.
using RosSetter = std::function<void(RosLayerConfig&, const std::string&, const std::string&, const XmlRpcValue&)>;

const std::map<std::string, RosSetter>& ros_setters() {
  static const std::map<std::string, RosSetter> setters = [] {
    std::map<std::string, RosSetter> s;
    s["base_frame"] = [](RosLayerConfig& c, auto& p, auto& n, auto& v) { c.base_frame = as_string(p, n, v); };
    s["odom_frame"] = [](RosLayerConfig& c, auto& p, auto& n, auto& v) { c.odom_frame = as_string(p, n, v); };
    s["scan_timeout"] = [](RosLayerConfig& c, auto& p, auto& n, auto& v) { c.scan_timeout = as_double(p, n, v); };
    s["odom_timeout"] = [](RosLayerConfig& c, auto& p, auto& n, auto& v) { c.odom_timeout = as_double(p, n, v); };
    s["plan_rate"] = [](RosLayerConfig& c, auto& p, auto& n, auto& v) { c.plan_rate = as_double(p, n, v); };
    s["yaw_goal_tolerance"] = [](RosLayerConfig& c, auto& p, auto& n, auto& v) {
      c.yaw_goal_tolerance = as_double(p, n, v);
    };
    s["transform_tolerance"] = [](RosLayerConfig& c, auto& p, auto& n, auto& v) {
      c.transform_tolerance = as_double(p, n, v);
    };
    const std::pair<const char*, bool MarkerSwitches::*> switches[] = {
        {"markers.enabled", &MarkerSwitches::enabled},
        {"markers.raw_gaps", &MarkerSwitches::raw_gaps},
        {"markers.simplified_gaps", &MarkerSwitches::simplified_gaps},
        {"markers.manipulated_gaps", &MarkerSwitches::manipulated_gaps},
        {"markers.ungaps", &MarkerSwitches::ungaps},
        {"markers.tubes", &MarkerSwitches::tubes},
        {"markers.goals", &MarkerSwitches::goals},
        {"markers.candidates", &MarkerSwitches::candidates},
        {"markers.chosen", &MarkerSwitches::chosen}};
    for (const auto& [name, member] : switches) {
      const auto m = member;
      s[name] = [m](RosLayerConfig& c, auto& p, auto& n, auto& v) { c.markers.*m = as_bool(p, n, v); };
    }
    return s;
  }();
  return setters;
}

void set_core(const ParameterInfo& row, dynamic_gap::PlannerConfig& c, const std::string& prefix,
              const XmlRpcValue& v) {
  switch (row.type) {
    case ParameterType::Double: row.as_double(c) = as_double(prefix, row.name, v); break;
    case ParameterType::Int: row.as_int(c) = as_int(prefix, row.name, v); break;
    case ParameterType::Bool: row.as_bool(c) = as_bool(prefix, row.name, v); break;
    case ParameterType::Mode:
      if (!parse_mode(as_string(prefix, row.name, v), c.mode)) fail(prefix, row.name, "one of dgap+, dgap, static-gap", v);
      break;
    case ParameterType::Model:
      if (!parse_model(as_string(prefix, row.name, v), row.as_model(c))) {
        fail(prefix, row.name, "one of holonomic, differential_drive (diffdrive)", v);
      }
      break;
    case ParameterType::NanMeaning:
      if (!parse_nan_meaning(as_string(prefix, row.name, v), row.as_nan_meaning(c))) {
        fail(prefix, row.name, "one of obstacle, free, unknown", v);
      }
      break;
  }
}

void require_positive(double v, const std::string& prefix, const std::string& name) {
  if (!(std::isfinite(v) && v > 0.0)) {
    std::ostringstream os;
    os << prefix << name << " must be finite and > 0 (got " << v << ")";
    throw ParameterError(os.str());
  }
}

}  // namespace

void RosLayerConfig::validate() const {
  if (base_frame.empty()) throw ParameterError("base_frame must be a frame name (got '')");
  if (odom_frame.empty()) throw ParameterError("odom_frame must be a frame name (got '')");
  require_positive(scan_timeout, "", "scan_timeout");
  require_positive(odom_timeout, "", "odom_timeout");
  require_positive(plan_rate, "", "plan_rate");
  require_positive(yaw_goal_tolerance, "", "yaw_goal_tolerance");
  require_positive(transform_tolerance, "", "transform_tolerance");
}

const std::vector<RosParameterInfo>& ros_parameter_table() {
  static const std::vector<RosParameterInfo> table = {
      {"base_frame", "string", "base_link", "", "robot frame: scans are transformed into it (tf), commands are in it"},
      {"odom_frame", "string", "odom", "", "odometry frame: goals and paths are kept in it (tf)"},
      {"scan_timeout", "double", "0.5", "s", "a scan older than this stops the robot (zero command, reason logged)"},
      {"odom_timeout", "double", "0.5", "s", "odometry older than this stops the robot"},
      {"plan_rate", "double", "10", "Hz", "node only: at most this many planning cycles per second, each right after a scan (every scan is perceived)"},
      {"yaw_goal_tolerance", "double", "0.2", "rad", "plugin only: isGoalReached also needs the yaw within this"},
      {"transform_tolerance", "double", "0.2", "s", "a tf lookup (laser, goal/path frame) may be this much older than the data"},
      {"markers.enabled", "bool", "true", "", "MarkerArray on ~markers (built only while subscribed)"},
      {"markers.raw_gaps", "bool", "true", "", "detected gaps before simplification (grey)"},
      {"markers.simplified_gaps", "bool", "true", "", "simplified, tracked gaps with their velocities (blue)"},
      {"markers.manipulated_gaps", "bool", "true", "", "manipulated (converted, inflated) gaps (green)"},
      {"markers.ungaps", "bool", "true", "", "ungaps (orange; receding ones red)"},
      {"markers.tubes", "bool", "true", "", "gap tubes: each predicted gap at its start time, height = time"},
      {"markers.goals", "bool", "true", "", "gap goals of the feasible tubes and the local waypoint p*"},
      {"markers.candidates", "bool", "true", "", "candidate trajectories (unsafe ones red)"},
      {"markers.chosen", "bool", "true", "", "the tracked trajectory (thick green)"},
  };
  return table;
}

LoadedParameters load_parameters(const XmlRpcValue& tree, const std::string& prefix) {
  std::map<std::string, XmlRpcValue> leaves;
  if (tree.valid()) {
    if (tree.getType() != XmlRpcValue::TypeStruct) {
      throw ParameterError(prefix + " must be a mapping of parameters (got " + shown(tree) + ")");
    }
    flatten(tree, "", leaves);
  }
  std::map<std::string, const ParameterInfo*> core;
  std::set<std::string> groups;  // first components that belong to us: typos inside are errors
  std::set<std::string> flat;    // dynamic_reconfigure's names (dots as underscores): its own copies
  for (const ParameterInfo& row : parameter_table()) {
    core[row.name] = &row;
    std::string f = row.name;
    std::replace(f.begin(), f.end(), '.', '_');
    flat.insert(f);
    const auto dot = row.name.find('.');
    if (dot != std::string::npos) groups.insert(row.name.substr(0, dot));
  }
  groups.insert("markers");

  LoadedParameters out;
  for (const auto& [name, value] : leaves) {
    if (const auto it = core.find(name); it != core.end()) {
      set_core(*it->second, out.planner, prefix, value);
    } else if (const auto s = ros_setters().find(name); s != ros_setters().end()) {
      s->second(out.ros, prefix, name, value);
    } else if (groups.count(name.substr(0, name.find('.'))) || core.count(name.substr(0, name.find('.')))) {
      throw ParameterError("unknown parameter '" + prefix + name + "' (a typo? see the README's parameter table)");
    } else if (!flat.count(name)) {  // the reconfigure server's copies are not ours to read
      out.ignored.push_back(name);
    }
  }
  try {
    out.planner.validate();
    out.ros.validate();
  } catch (const dynamic_gap::InvalidConfig& e) {
    throw ParameterError(prefix + e.what());
  } catch (const ParameterError& e) {
    throw ParameterError(prefix + e.what());
  }
  return out;
}

LoadedParameters load_parameters(const ros::NodeHandle& nh) {
  XmlRpcValue tree;
  if (!nh.getParam(nh.getNamespace(), tree)) tree = XmlRpcValue();  // nothing set: all defaults
  return load_parameters(tree, nh.getNamespace() + "/");
}

}  // namespace dynamic_gap_ros
