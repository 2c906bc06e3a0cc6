/// @file dynamic_gap_planner.hpp
/// @brief dynamic_gap/DynamicGapPlanner: the planner as a move_base local planner
///        (nav_core::BaseLocalPlanner), loaded by pluginlib.
///
/// Threads: the scan and odometry callbacks run on move_base's callback queue and only feed
/// the SnapshotBuffer. computeVelocityCommands, on move_base's controller thread, perceives
/// every scan that arrived since the previous call (in stamp order) and plans once on the
/// newest: every stage of a cycle sees one consistent snapshot. Frames come from tf and the
/// parameters (base_frame, odom_frame); the costmap is not used: the planner works on the
/// raw scan, as the paper's planner does.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nav_core/base_local_planner.h>
#include <ros/ros.h>

#include "dynamic_gap_ros/input_subscriber.hpp"
#include "dynamic_gap_ros/parameters.hpp"
#include "dynamic_gap_ros/planning_cycle.hpp"
#include "dynamic_gap_ros/reconfigure.hpp"
#include "dynamic_gap_ros/snapshot_buffer.hpp"

namespace dynamic_gap_ros {

/// @brief Yaw rate that turns the robot onto the goal's heading once its position is
///        reached: proportional (gain 1/s) and at least kMinAlignRate, within the limit.
double align_rate(double yaw_error, double max_angular_velocity);
constexpr double kMinAlignRate = 0.2;  ///< rad/s: slower turns stall on real bases

class DynamicGapPlanner : public nav_core::BaseLocalPlanner {
 public:
  DynamicGapPlanner() = default;
  ~DynamicGapPlanner() override = default;

  void initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros) override;
  bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) override;
  /// @brief False, with a zero command and a throttled reason, when no safe command exists
  ///        (stale or missing data, no safe trajectory), so move_base's recovery can act.
  bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) override;
  /// @brief True when the last cycle found the goal within goal.xy_tolerance and the
  ///        robot's yaw within yaw_goal_tolerance of the goal's.
  bool isGoalReached() override;

 private:
  bool refuse(geometry_msgs::Twist& cmd_vel, const std::string& why);

  std::optional<LoadedParameters> params_;
  std::string init_error_;  ///< why initialize failed ("" when it did not)
  std::unique_ptr<SnapshotBuffer> buffer_;
  std::unique_ptr<PlanningCycle> cycle_;
  std::unique_ptr<InputSubscriber> inputs_;
  std::unique_ptr<Reconfigurator> reconfigure_;
  /// Publishes ~goal_reached when it changes (latched), as the node does.
  void set_goal_reached(bool reached);

  ros::Publisher markers_pub_, status_pub_, goal_reached_pub_;
  bool goal_reached_ = false;
  std::optional<bool> published_goal_reached_;
};

}  // namespace dynamic_gap_ros
