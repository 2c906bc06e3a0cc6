#include "dynamic_gap_ros/reconfigure.hpp"

#include <algorithm>
#include <stdexcept>

#include <boost/any.hpp>
#include <dynamic_reconfigure/DoubleParameter.h>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap_ros/parameter_table.hpp"

namespace dynamic_gap_ros {
namespace {

const ParameterInfo& row_for(const std::string& cfg_name) {
  for (const ParameterInfo& row : parameter_table()) {
    std::string flat = row.name;
    std::replace(flat.begin(), flat.end(), '.', '_');
    if (flat == cfg_name && row.type == ParameterType::Double) return row;
  }
  throw std::logic_error("cfg/DynamicGap.cfg parameter '" + cfg_name + "' has no double row in the parameter table");
}

bool unchanged(const dynamic_gap::DynamicGapConfig& values, const dynamic_gap::PlannerConfig& config) {
  dynamic_gap::PlannerConfig c = config;
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    boost::any value;
    desc->getValue(values, value);
    if (boost::any_cast<double>(value) != row_for(desc->name).as_double(c)) return false;
  }
  return true;
}

}  // namespace

dynamic_gap::PlannerConfig apply_reconfigure(const dynamic_gap::DynamicGapConfig& values,
                                             dynamic_gap::PlannerConfig config) {
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    boost::any value;
    desc->getValue(values, value);
    row_for(desc->name).as_double(config) = boost::any_cast<double>(value);
  }
  return config;
}

dynamic_gap::DynamicGapConfig reconfigure_values(const dynamic_gap::PlannerConfig& config) {
  dynamic_gap::PlannerConfig c = config;
  dynamic_reconfigure::Config msg;
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    dynamic_reconfigure::DoubleParameter p;
    p.name = desc->name;
    p.value = row_for(desc->name).as_double(c);
    msg.doubles.push_back(p);
  }
  dynamic_gap::DynamicGapConfig values = dynamic_gap::DynamicGapConfig::__getDefault__();
  values.__fromMessage__(msg);
  return values;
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
  // The server's first call (from setCallback) repeats the values in force: no new planner
  // (a new planner restarts the tracks).
  if (unchanged(values, current_)) return;
  ROS_INFO("dynamic_gap: reconfigured; applied before the next planning cycle");
  current_ = candidate;
  pending_ = candidate;
}

std::optional<dynamic_gap::PlannerConfig> Reconfigurator::take_pending() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<dynamic_gap::PlannerConfig> out;
  out.swap(pending_);
  return out;
}

}  // namespace dynamic_gap_ros
