/// @file reconfigure.hpp
/// @brief dynamic_reconfigure for the run-time tunables (cfg/DynamicGap.cfg: every row of
///        parameters.yaml with run_time keeps_tracks or restarts_tracks): a change is validated
///        as a whole by the core and handed to the planning thread, which applies it between
///        two cycles, restarting the gap tracks only when a restarts_tracks row changed.
///
/// The callback runs on a roscpp thread; it never touches the planner. A change the core
/// rejects is logged with the parameter and value, and the server is set back to the
/// configuration in force, so rqt_reconfigure shows what the planner really uses.
#pragma once

#include <memory>
#include <mutex>
#include <optional>

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>

#include "dynamic_gap/DynamicGapConfig.h"
#include "dynamic_gap/planner.hpp"

namespace dynamic_gap_ros {

/// @brief Copies the cfg's values into a PlannerConfig (names: dots as underscores); throws
///        std::logic_error for a cfg name with no row in the parameter table.
dynamic_gap::PlannerConfig apply_reconfigure(const dynamic_gap::DynamicGapConfig& values,
                                             dynamic_gap::PlannerConfig config);
/// @brief The cfg's values taken from a PlannerConfig.
dynamic_gap::DynamicGapConfig reconfigure_values(const dynamic_gap::PlannerConfig& config);
/// @brief Whether going from `before` to `after` changes a parameter whose run_time is
///        restarts_tracks (a perception parameter: the filters were built with it).
bool restarts_tracks(const dynamic_gap::PlannerConfig& before, const dynamic_gap::PlannerConfig& after);

/// @brief A configuration accepted by the server, for the planning thread.
struct PendingConfig {
  dynamic_gap::PlannerConfig config;
  bool restart_tracks = false;  ///< a new Planner (else Planner::retune, tracks kept)
};

class Reconfigurator {
 public:
  /// @param initial the validated configuration read from the parameters
  Reconfigurator(const ros::NodeHandle& private_nh, const dynamic_gap::PlannerConfig& initial);
  /// @brief The configuration accepted since the last call, if any (planning thread).
  std::optional<PendingConfig> take_pending();

 private:
  void on_change(dynamic_gap::DynamicGapConfig& values, uint32_t level);

  std::mutex mutex_;
  dynamic_gap::PlannerConfig current_;
  std::optional<PendingConfig> pending_;
  boost::recursive_mutex server_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<dynamic_gap::DynamicGapConfig>> server_;
};

}  // namespace dynamic_gap_ros
