/// @file planning_cycle.hpp
/// @brief One planning thread's work, shared by the node and the move_base plugin:
///        perceive every waiting scan (with the odometry at its stamp), then plan on the
///        newest perception with the path in that scan's robot frame.
///
/// Not thread-safe by design: exactly one thread (the node's planning thread, or move_base's
/// controller thread for the plugin) calls it; callbacks only feed the SnapshotBuffer.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dynamic_gap/planner.hpp"
#include "dynamic_gap_ros/snapshot_buffer.hpp"

namespace dynamic_gap_ros {

/// @brief What one planning cycle decided.
struct CycleResult {
  bool planned = false;                ///< false: refused before planning (missing or stale data)
  std::string reason;                  ///< the refusal, or the planner's reason
  dynamic_gap::PlannerOutput output;   ///< when planned
  dynamic_gap::Command command;        ///< zero unless planned with status Ok
  double scan_stamp = 0.0;             ///< the scan planned on (s)
  dynamic_gap::Pose2 pose;             ///< odometry pose at that scan (robot frame origin)
  /// True when the command is safe to send (planned and Ok, or the goal reached: zero).
  bool ok() const { return planned && (output.status == dynamic_gap::Status::Ok ||
                                        output.status == dynamic_gap::Status::GoalReached); }
  bool goal_reached() const { return planned && output.status == dynamic_gap::Status::GoalReached; }
  /// "status: reason" for logs and the ~status topic.
  std::string summary() const;
};

class PlanningCycle {
 public:
  PlanningCycle(const dynamic_gap::PlannerConfig& config, SnapshotBuffer& buffer);

  /// @brief Runs perception on every scan waiting in the buffer, oldest first; returns how
  ///        many were perceived (a scan without odometry at its stamp is skipped and noted).
  std::size_t perceive_pending();
  /// @brief Plans at `now` (s) on the newest perception. Refuses, with a zero command and a
  ///        reason, when the newest scan or odometry is stale, or nothing was perceived yet.
  CycleResult plan(double now);
  /// @brief A new (already validated) configuration. With `restart_tracks` the planner is
  ///        replaced (tracks restart, as after a relocalisation); without, Planner::retune
  ///        keeps the tracks, the perception and the tracked trajectory. Throws InvalidConfig.
  void reconfigure(const dynamic_gap::PlannerConfig& config, bool restart_tracks = true);
  /// @brief Obstacle points in the odometry frame (m; the local costmap's lethal cells) that
  ///        every scan perceived from now on is merged with (merge_points, `margin` m), each
  ///        expressed in the robot frame at that scan's odometry pose; those a scan cannot hold
  ///        (unmerged_points) are the planner's remembered obstacles. Empty: scans as received.
  void set_obstacle_points(std::vector<dynamic_gap::Vec2> odom_points, double margin);
  const dynamic_gap::PlannerConfig& config() const { return planner_.config(); }
  /// @brief The latest perceived scan (base frame), for markers.
  const std::optional<StampedScan>& perceived_scan() const { return perceived_scan_; }

 private:
  SnapshotBuffer& buffer_;
  dynamic_gap::Planner planner_;
  std::optional<StampedScan> perceived_scan_;
  OdometrySample perceived_odom_;
  std::string skipped_;  ///< why the last skipped scan was not perceived
  std::vector<dynamic_gap::Vec2> obstacle_points_;  ///< odometry frame
  std::vector<dynamic_gap::Vec2> remembered_;       ///< of the latest plan(): robot frame
  double obstacle_margin_ = 0.0;
};

}  // namespace dynamic_gap_ros
