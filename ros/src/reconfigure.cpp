#include "dynamic_gap_ros/reconfigure.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/any.hpp>
#include <dynamic_reconfigure/BoolParameter.h>
#include <dynamic_reconfigure/DoubleParameter.h>
#include <dynamic_reconfigure/IntParameter.h>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap_ros/parameter_table.hpp"

namespace dynamic_gap_ros {
namespace {

const ParameterInfo& row_for(const std::string& cfg_name) {
  for (const ParameterInfo& row : parameter_table()) {
    std::string flat = row.name;
    std::replace(flat.begin(), flat.end(), '.', '_');
    if (flat == cfg_name && row.run_time != RunTime::Startup) return row;
  }
  throw std::logic_error("cfg/DynamicGap.cfg parameter '" + cfg_name + "' has no run-time row in the parameter table");
}

/// The cfg's value of a row, set into / read from a config (the cfg holds double, int, bool).
void set_from(const ParameterInfo& row, const boost::any& value, dynamic_gap::PlannerConfig& c) {
  switch (row.type) {
    case ParameterType::Double: row.as_double(c) = boost::any_cast<double>(value); return;
    case ParameterType::Int: row.as_int(c) = boost::any_cast<int>(value); return;
    case ParameterType::Bool: row.as_bool(c) = boost::any_cast<bool>(value); return;
    default: throw std::logic_error("parameter '" + row.name + "' cannot be reconfigured (not a number or flag)");
  }
}

template <class Parameter, class Value>
void push(std::vector<Parameter>& list, const std::string& name, Value value) {
  Parameter p;
  p.name = name;
  p.value = value;
  list.push_back(p);
}

void add_to(const ParameterInfo& row, const std::string& cfg_name, dynamic_gap::PlannerConfig& c,
            dynamic_reconfigure::Config& msg) {
  switch (row.type) {
    case ParameterType::Double: return push(msg.doubles, cfg_name, row.as_double(c));
    case ParameterType::Int: return push(msg.ints, cfg_name, row.as_int(c));
    case ParameterType::Bool: return push(msg.bools, cfg_name, row.as_bool(c));
    default: throw std::logic_error("parameter '" + row.name + "' cannot be reconfigured (not a number or flag)");
  }
}

}  // namespace

dynamic_gap::PlannerConfig apply_reconfigure(const dynamic_gap::DynamicGapConfig& values,
                                             dynamic_gap::PlannerConfig config) {
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    boost::any value;
    desc->getValue(values, value);
    set_from(row_for(desc->name), value, config);
  }
  return config;
}

dynamic_gap::DynamicGapConfig reconfigure_values(const dynamic_gap::PlannerConfig& config) {
  dynamic_gap::PlannerConfig c = config;
  dynamic_reconfigure::Config msg;
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    add_to(row_for(desc->name), desc->name, c, msg);
  }
  dynamic_gap::DynamicGapConfig values = dynamic_gap::DynamicGapConfig::__getDefault__();
  values.__fromMessage__(msg);
  return values;
}

bool restarts_tracks(const dynamic_gap::PlannerConfig& before, const dynamic_gap::PlannerConfig& after) {
  for (const ParameterInfo& row : parameter_table()) {
    if (row.run_time == RunTime::RestartsTracks && value_text(row, before) != value_text(row, after)) return true;
  }
  return false;
}

Reconfigurator::Reconfigurator(const ros::NodeHandle& private_nh, const dynamic_gap::PlannerConfig& initial)
    : current_(initial) {
  server_ = std::make_unique<dynamic_reconfigure::Server<dynamic_gap::DynamicGapConfig>>(server_mutex_, private_nh);
  // The server starts from the parameters already read (not the cfg's placeholder defaults),
  // before the callback is set, so its first call changes nothing.
  server_->updateConfig(reconfigure_values(initial));
  server_->setCallback([this](dynamic_gap::DynamicGapConfig& values, uint32_t level) { on_change(values, level); });
}

void Reconfigurator::on_change(dynamic_gap::DynamicGapConfig& values, uint32_t /*level*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  const dynamic_gap::PlannerConfig candidate = apply_reconfigure(values, current_);
  try {
    candidate.validate();
  } catch (const dynamic_gap::InvalidConfig& e) {
    ROS_ERROR("dynamic_gap: reconfiguration rejected, previous values kept: %s", e.what());
    values = reconfigure_values(current_);  // the server publishes what is really in force
    return;
  }
  // The server's first call (from setCallback) repeats the values in force: nothing to do.
  bool changed = false;
  for (const ParameterInfo& row : parameter_table()) changed = changed || value_text(row, candidate) != value_text(row, current_);
  if (!changed) return;
  const bool restart = restarts_tracks(current_, candidate) || (pending_ && pending_->restart_tracks);
  ROS_INFO("dynamic_gap: reconfigured; applied before the next planning cycle (%s)",
           restart ? "a perception parameter changed: the gap tracks restart" : "tracks kept");
  current_ = candidate;
  pending_ = PendingConfig{candidate, restart};
}

std::optional<PendingConfig> Reconfigurator::take_pending() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<PendingConfig> out;
  out.swap(pending_);
  return out;
}

}  // namespace dynamic_gap_ros
