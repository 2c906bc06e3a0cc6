#include "dynamic_gap_planner.hpp"

#include <algorithm>
#include <cmath>

#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap_ros/markers.hpp"

PLUGINLIB_EXPORT_CLASS(dynamic_gap_ros::DynamicGapPlanner, nav_core::BaseLocalPlanner)

namespace dynamic_gap_ros {

double align_rate(double yaw_error, double max_angular_velocity) {
  const double rate = std::clamp(yaw_error, -max_angular_velocity, max_angular_velocity);
  const double floor = std::min(kMinAlignRate, max_angular_velocity);
  return std::abs(rate) < floor ? std::copysign(floor, yaw_error) : rate;
}

void DynamicGapPlanner::initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* /*costmap*/) {
  if (cycle_) {
    ROS_WARN("dynamic_gap: %s already initialized", name.c_str());
    return;
  }
  ros::NodeHandle private_nh("~/" + name);
  ros::NodeHandle nh;
  try {
    params_ = load_parameters(private_nh);
  } catch (const ParameterError& e) {
    // move_base has no way to refuse a plugin: it stays loaded, never drives, and says why.
    init_error_ = std::string("invalid parameter: ") + e.what();
    ROS_ERROR("dynamic_gap: %s", init_error_.c_str());
    return;
  }
  for (const std::string& ignored : params_->ignored) {
    ROS_WARN("dynamic_gap: parameter %s/%s is not one of ours; ignored", private_nh.getNamespace().c_str(),
             ignored.c_str());
  }
  buffer_ = std::make_unique<SnapshotBuffer>(params_->ros.scan_timeout, params_->ros.odom_timeout);
  cycle_ = std::make_unique<PlanningCycle>(params_->planner, *buffer_);
  inputs_ = std::make_unique<InputSubscriber>(nh, *tf, *buffer_, params_->ros, /*with_goal=*/false);
  reconfigure_ = std::make_unique<Reconfigurator>(private_nh, params_->planner);
  markers_pub_ = private_nh.advertise<visualization_msgs::MarkerArray>("markers", 1);
  status_pub_ = private_nh.advertise<std_msgs::String>("status", 10);
  goal_reached_pub_ = private_nh.advertise<std_msgs::Bool>("goal_reached", 1, /*latch=*/true);
  ROS_INFO("dynamic_gap: %s initialized (mode %s, frames %s / %s)", name.c_str(),
           dynamic_gap::mode_name(params_->planner.mode).c_str(), params_->ros.base_frame.c_str(),
           params_->ros.odom_frame.c_str());
}

bool DynamicGapPlanner::setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) {
  if (!inputs_) {
    ROS_ERROR_THROTTLE(1.0, "dynamic_gap: setPlan before a successful initialize: %s", init_error_.c_str());
    return false;
  }
  set_goal_reached(false);
  std::string error;
  const std::string frame = plan.empty() ? "" : plan.front().header.frame_id;
  // The plan is placed in the odometry frame at the newest transform: the global frame's
  // drift relative to odometry is taken up each time move_base re-plans.
  if (!inputs_->set_path(plan, frame, ros::Time(0), error)) {
    ROS_WARN_THROTTLE(1.0, "dynamic_gap: plan not accepted: %s", error.c_str());
    return false;
  }
  return true;
}

bool DynamicGapPlanner::refuse(geometry_msgs::Twist& cmd_vel, const std::string& why) {
  cmd_vel = geometry_msgs::Twist();
  ROS_WARN_THROTTLE(1.0, "dynamic_gap: no safe command: %s", why.c_str());
  std_msgs::String status;
  status.data = why;
  status_pub_.publish(status);
  return false;
}

bool DynamicGapPlanner::computeVelocityCommands(geometry_msgs::Twist& cmd_vel) {
  if (!cycle_) return refuse(cmd_vel, "not initialized: " + init_error_);
  if (std::optional<PendingConfig> changed = reconfigure_->take_pending()) {
    cycle_->reconfigure(changed->config, changed->restart_tracks);
  }
  cycle_->perceive_pending();
  const CycleResult result = cycle_->plan(ros::Time::now().toSec());
  if (result.planned && params_->ros.markers.enabled && markers_pub_.getNumSubscribers() > 0) {
    markers_pub_.publish(
        build_markers(result.output, params_->ros.markers, params_->ros.base_frame, ros::Time(result.scan_stamp)));
  }
  if (!result.ok()) {
    set_goal_reached(false);
    return refuse(cmd_vel, result.summary());
  }
  std_msgs::String status;
  status.data = result.summary();
  status_pub_.publish(status);
  cmd_vel = geometry_msgs::Twist();
  if (result.goal_reached()) {
    // Position reached: turn in place onto the goal's heading, which the planner (a
    // position planner) does not control. Turning in place is safe for the round robot the
    // planner assumes.
    const std::optional<double> goal_yaw = inputs_->goal_yaw();
    const double error = goal_yaw ? dynamic_gap::wrap_angle(*goal_yaw - result.pose.yaw) : 0.0;
    set_goal_reached(std::abs(error) <= params_->ros.yaw_goal_tolerance);
    if (!goal_reached_) cmd_vel.angular.z = align_rate(error, cycle_->config().robot.max_angular_velocity);
    return true;
  }
  set_goal_reached(false);
  cmd_vel.linear.x = result.command.linear_velocity.x();
  cmd_vel.linear.y = result.command.linear_velocity.y();
  cmd_vel.angular.z = result.command.angular_velocity;
  return true;
}

bool DynamicGapPlanner::isGoalReached() { return goal_reached_; }

void DynamicGapPlanner::set_goal_reached(bool reached) {
  goal_reached_ = reached;
  if (published_goal_reached_ == reached) return;
  published_goal_reached_ = reached;
  std_msgs::Bool msg;
  msg.data = reached;
  goal_reached_pub_.publish(msg);
}

}  // namespace dynamic_gap_ros
