#include "dynamic_gap_ros/cycle_diagnostics.hpp"

#include <cstdio>

namespace dynamic_gap_ros {

namespace {

diagnostic_msgs::KeyValue key_value(std::string key, std::string value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = std::move(key);
  kv.value = std::move(value);
  return kv;
}

// Four significant digits: the core's stages take microseconds (0.01 ms), a slow cycle tens
// of milliseconds; a fixed number of decimals would print the fast stages as 0.
std::string ms(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace

std::vector<StageSample> cycle_samples(const CycleResult& result, double cycle_ms) {
  std::vector<StageSample> samples{{"cycle", cycle_ms}};
  if (!result.planned) return samples;  // refused before the core ran: no stage times
  const dynamic_gap::StageTimings& t = result.output.timings;
  // Every field of StageTimings, in pipeline order; a new stage in the core belongs here too.
  for (const StageSample& s : std::vector<StageSample>{{"perception", t.perception},
                                                       {"manipulation", t.manipulation},
                                                       {"propagation", t.propagation},
                                                       {"feasibility", t.feasibility},
                                                       {"rollout", t.rollout},
                                                       {"scan_propagation", t.scan_propagation},
                                                       {"scoring", t.scoring},
                                                       {"control", t.control},
                                                       {"total", t.total}}) {
    samples.push_back(s);
  }
  return samples;
}

diagnostic_msgs::DiagnosticArray diagnostics_message(const WindowSummary& window, double planning_period,
                                                     const std::string& hardware_id, const ros::Time& stamp) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = kCycleStatusName;
  status.hardware_id = hardware_id;
  status.level = diagnostic_msgs::DiagnosticStatus::OK;
  const double period_ms = 1000.0 * planning_period;
  const StageSummary* cycle = nullptr;
  for (const StageSummary& s : window.stages) {
    if (s.name == "cycle") cycle = &s;
  }
  if (!cycle) {
    status.message = "no planning cycle in the window";
  } else if (planning_period > 0.0 && cycle->max > period_ms) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = "slowest cycle " + ms(cycle->max) + " ms exceeds the planning period " + ms(period_ms) + " ms";
  } else {
    status.message = "cycle median " + ms(cycle->median) + " ms, max " + ms(cycle->max) + " ms";
  }
  status.values.push_back(key_value("cycles", std::to_string(window.cycles)));
  status.values.push_back(key_value("window (s)", ms(window.end - window.start)));
  status.values.push_back(key_value("planning period (ms)", ms(period_ms)));
  // "cycle" counts every cycle; the core's stages only those that planned.
  std::size_t planned = 0;
  for (const StageSummary& s : window.stages) {
    if (s.name == "total") planned = s.count;
  }
  status.values.push_back(key_value("planned cycles", std::to_string(planned)));
  for (const StageSummary& s : window.stages) {
    status.values.push_back(key_value(s.name + " median (ms)", ms(s.median)));
    status.values.push_back(key_value(s.name + " max (ms)", ms(s.max)));
  }
  status.values.push_back(key_value("last status", window.last_status));

  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = stamp;
  array.status.push_back(status);
  return array;
}

CycleDiagnostics::CycleDiagnostics(ros::NodeHandle& nh, double period, double planning_period,
                                   std::string hardware_id)
    : planning_period_(planning_period), hardware_id_(std::move(hardware_id)) {
  if (period <= 0.0) return;
  stats_.emplace(period);
  // The absolute name: /diagnostics is where every diagnostics tool looks, whatever the
  // node's namespace.
  pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
}

void CycleDiagnostics::record(double now, const CycleResult& result, double cycle_ms) {
  if (!stats_) return;
  const std::optional<WindowSummary> window = stats_->record(now, cycle_samples(result, cycle_ms), result.summary());
  if (window) pub_.publish(diagnostics_message(*window, planning_period_, hardware_id_, ros::Time(now)));
}

}  // namespace dynamic_gap_ros
