/// @file dynamic_gap_planner.hpp
/// @brief dynamic_gap/DynamicGapPlanner: the planner as a move_base local planner
///        (nav_core::BaseLocalPlanner), loaded by pluginlib.
///
/// Threads: the scan and odometry callbacks run on move_base's callback queue and only feed
/// the SnapshotBuffer. computeVelocityCommands, on move_base's controller thread, perceives
/// every scan that arrived since the previous call (in stamp order) and plans once on the
/// newest: every stage of a cycle sees one consistent snapshot. Frames come from tf and the
/// parameters (base_frame, odom_frame). With use_costmap, the local costmap's lethal cells
/// are merged into every scan (costmap_obstacles.hpp): obstacles the laser does not see now
/// (bumper and cliff marks, the static map, what is behind the robot) reach gap detection,
/// scoring and the safety filter, and move_base's clearing recoveries clear what the planner
/// reads.
///
/// What move_base relies on (the ROS-free parts are GoalCheck and RefusalPatience):
/// - setPlan only stores the plan (false only for an empty one); the plan is placed in the
///   odometry frame in computeVelocityCommands, every cycle, so a tf miss is a failed cycle
///   (move_base's recoveries) and not a failed plan (an abort), as in DWA;
/// - a new plan to the same goal keeps the goal-reached state (move_base calls setPlan before
///   isGoalReached);
/// - a refusal is answered with the planner's own stop command for refusal_patience seconds
///   (~status says so) before computeVelocityCommands returns false.
///
/// The cycle timings go to /diagnostics as the node's do (CycleDiagnostics), from the
/// controller thread, so only while move_base is driving to a goal.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nav_core/base_local_planner.h>
#include <ros/ros.h>

#include "dynamic_gap_ros/cycle_diagnostics.hpp"
#include "dynamic_gap_ros/goal_check.hpp"
#include "dynamic_gap_ros/input_subscriber.hpp"
#include "dynamic_gap_ros/parameters.hpp"
#include "dynamic_gap_ros/planning_cycle.hpp"
#include "dynamic_gap_ros/reconfigure.hpp"
#include "dynamic_gap_ros/refusal_patience.hpp"
#include "dynamic_gap_ros/snapshot_buffer.hpp"

namespace dynamic_gap_ros {

class DynamicGapPlanner : public nav_core::BaseLocalPlanner {
 public:
  DynamicGapPlanner() = default;
  ~DynamicGapPlanner() override = default;

  void initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros) override;
  /// @brief Stores the plan for the next cycles; false only for an empty plan or before a
  ///        successful initialize.
  bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) override;
  /// @brief False, with a zero command and a throttled reason, when no safe command exists
  ///        (stale or missing data, the plan cannot be placed with tf, and no safe trajectory
  ///        for longer than refusal_patience), so move_base's recovery can act.
  bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) override;
  /// @brief True when the last cycle found the goal within goal.xy_tolerance (or latched)
  ///        and the robot's yaw within yaw_goal_tolerance of the goal's.
  bool isGoalReached() override;

 private:
  bool refuse(geometry_msgs::Twist& cmd_vel, const std::string& why);
  void publish_status(const std::string& text);
  GoalCheck::Settings goal_settings() const;
  /// Hands the costmap's lethal cells (odometry frame) to the cycle; "" or why not.
  std::string update_costmap_points();

  std::optional<LoadedParameters> params_;
  std::string init_error_;  ///< why initialize failed ("" when it did not)
  std::unique_ptr<SnapshotBuffer> buffer_;
  std::unique_ptr<PlanningCycle> cycle_;
  std::unique_ptr<InputSubscriber> inputs_;
  std::unique_ptr<Reconfigurator> reconfigure_;
  std::unique_ptr<CycleDiagnostics> diagnostics_;
  /// Publishes ~goal_reached when it changes (latched), as the node does.
  void publish_goal_reached(bool reached);

  ros::Publisher markers_pub_, status_pub_, goal_reached_pub_, local_plan_pub_, global_plan_pub_;
  std::vector<geometry_msgs::PoseStamped> plan_;  ///< as move_base gave it (its own frame)
  std::optional<GoalCheck> goal_;
  std::optional<RefusalPatience> patience_;
  std::optional<bool> published_goal_reached_;
  costmap_2d::Costmap2DROS* costmap_ = nullptr;  ///< move_base's local costmap (may be null in tests)
};

}  // namespace dynamic_gap_ros
