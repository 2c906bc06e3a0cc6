/// @file cycle_diagnostics.hpp
/// @brief The planning cycle's stage timings on /diagnostics (diagnostic_msgs/DiagnosticArray),
///        the topic rqt_robot_monitor and diagnostic_aggregator read; shared by
///        dynamic_gap_node and the move_base plugin, so both publish the same status.
///
/// Called from the planning thread only (after each cycle), like PlanningCycle: no lock.
/// Every `diagnostics_period` s of ROS time one DiagnosticStatus "dynamic_gap: planning
/// cycle" carries the median and max over the window of the whole cycle (the ROS layer's
/// wall time for perceiving every waiting scan and planning) and of each stage of the core's
/// PlannerOutput::timings, the cycles counted and the last status; its level is WARN when a
/// cycle of the window took longer than the planning period.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>

#include "dynamic_gap_ros/cycle_statistics.hpp"
#include "dynamic_gap_ros/planning_cycle.hpp"

namespace dynamic_gap_ros {

/// @brief The DiagnosticStatus name (what a diagnostic_aggregator analyzer matches on).
inline constexpr const char* kCycleStatusName = "dynamic_gap: planning cycle";

/// @brief The samples of one cycle: "cycle" (`cycle_ms`, the ROS layer's whole cycle) and,
///        when it planned, each stage of the core's timings (ms) under its field name.
std::vector<StageSample> cycle_samples(const CycleResult& result, double cycle_ms);

/// @brief The message for one window. `planning_period` (s) is what a cycle must not exceed
///        (1 / plan_rate, or 1 / controller_frequency under move_base); 0: unknown, never WARN.
diagnostic_msgs::DiagnosticArray diagnostics_message(const WindowSummary& window, double planning_period,
                                                     const std::string& hardware_id, const ros::Time& stamp);

class CycleDiagnostics {
 public:
  /// @param period  s of ROS time between publications (the diagnostics_period parameter);
  ///                0: off, nothing is advertised
  /// @param planning_period  s; see diagnostics_message
  /// @param hardware_id  the publisher's name in the message (the node's or plugin's name)
  CycleDiagnostics(ros::NodeHandle& nh, double period, double planning_period, std::string hardware_id);

  /// @brief One cycle finished at `now` (s, ROS time) after `cycle_ms` of wall time;
  ///        publishes when a window is complete.
  void record(double now, const CycleResult& result, double cycle_ms);

 private:
  std::optional<CycleStatistics> stats_;  ///< none when off
  double planning_period_;
  std::string hardware_id_;
  ros::Publisher pub_;
};

}  // namespace dynamic_gap_ros
