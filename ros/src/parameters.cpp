#include "dynamic_gap_ros/parameters.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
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

[[noreturn]] void out_of_range(const std::string& name, const std::string& rule, double v) {
  std::ostringstream os;
  os << name << " must be " << rule << " (got " << v << ")";
  throw ParameterError(os.str());
}

void require_range(double v, double low, bool low_open, double high, bool high_open, const std::string& name,
                   const std::string& rule) {
  const bool above = low_open ? v > low : v >= low;
  const bool below = high_open ? v < high : v <= high;
  if (!(std::isfinite(v) && above && below)) out_of_range(name, rule, v);
}

void require_name(const std::string& v, const std::string& name) {
  if (v.empty()) throw ParameterError(name + " must be a frame name (got '')");
}

// ros_setters(), validate_ros_layer() and ros_parameter_rows(), from parameters.yaml.
#include "dynamic_gap_ros/ros_layer_loader.inc"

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
    case ParameterType::Enum: {
      std::string text = as_string(prefix, row.name, v);
      std::transform(text.begin(), text.end(), text.begin(), [](unsigned char ch) { return std::tolower(ch); });
      if (!row.parse_enum(c, text)) fail(prefix, row.name, "one of " + row.choices, v);
      break;
    }
  }
}

}  // namespace

void RosLayerConfig::validate() const { validate_ros_layer(*this); }

const std::vector<RosParameterInfo>& ros_parameter_table() { return ros_parameter_rows(); }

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
  for (const RosParameterInfo& row : ros_parameter_table()) {
    const auto dot = row.name.find('.');
    if (dot != std::string::npos) groups.insert(row.name.substr(0, dot));
  }

  LoadedParameters out;
  for (const auto& [name, value] : leaves) {
    if (const auto it = core.find(name); it != core.end()) {
      set_core(*it->second, out.planner, prefix, value);
    } else if (const auto s = ros_setters().find(name); s != ros_setters().end()) {
      s->second(out.ros, prefix, name, value);
    } else if (groups.count(name.substr(0, name.find('.'))) || core.count(name.substr(0, name.find('.')))) {
      throw ParameterError("unknown parameter '" + prefix + name + "' (a typo? every name is in docs/parameters.md)");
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
