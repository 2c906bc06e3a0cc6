#include "dynamic_gap_ros/node.hpp"

#include "dynamic_gap_ros/cycle_schedule.hpp"

#include <chrono>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include "dynamic_gap_ros/cycle_schedule.hpp"
#include "dynamic_gap_ros/markers.hpp"
#include "dynamic_gap_ros/path_messages.hpp"

namespace dynamic_gap_ros {

DynamicGapNode::DynamicGapNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      private_nh_(private_nh),
      params_(load_parameters(private_nh_)),
      tf_listener_(tf_),
      buffer_(params_.ros.scan_timeout, params_.ros.odom_timeout),
      cycle_(params_.planner, buffer_) {
  // Odometry is paired with a scan only within transform_tolerance of its stamp, like tf.
  buffer_.set_pairing_tolerance(params_.ros.transform_tolerance);
  for (const std::string& name : params_.ignored) {
    ROS_WARN("dynamic_gap: parameter %s/%s is not one of ours; ignored", private_nh_.getNamespace().c_str(),
             name.c_str());
  }
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  status_pub_ = private_nh_.advertise<std_msgs::String>("status", 10);
  goal_reached_pub_ = private_nh_.advertise<std_msgs::Bool>("goal_reached", 1, /*latch=*/true);
  markers_pub_ = private_nh_.advertise<visualization_msgs::MarkerArray>("markers", 1);
  local_plan_pub_ = private_nh_.advertise<nav_msgs::Path>("local_plan", 1);
  inputs_ = std::make_unique<InputSubscriber>(nh_, tf_, buffer_, params_.ros, /*with_goal=*/true);
  reconfigure_ = std::make_unique<Reconfigurator>(private_nh_, params_.planner);
  diagnostics_ = std::make_unique<CycleDiagnostics>(nh_, params_.ros.diagnostics_period, 1.0 / params_.ros.plan_rate,
                                                    ros::this_node::getName());
  ROS_INFO("dynamic_gap: mode %s, planning at %.1f Hz in frame %s (odometry frame %s)",
           dynamic_gap::mode_name(params_.planner.mode).c_str(), params_.ros.plan_rate,
           params_.ros.base_frame.c_str(), params_.ros.odom_frame.c_str());
}

DynamicGapNode::~DynamicGapNode() { stop(); }

void DynamicGapNode::start() {
  running_ = true;
  thread_ = std::thread([this] { planning_loop(); });
}

void DynamicGapNode::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void DynamicGapNode::planning_loop() {
  // A cycle starts right after a scan arrives, on a nominal schedule of plan_rate cycles per
  // second of ROS time (CycleSchedule: a scan within half a period of the nominal start starts
  // it at once; without one, half a period late, so that a silent laser still yields a zero
  // command and a reason). Starting on a fixed timer instead would add up to a whole period
  // between a scan and its command. The first cycle runs at once: under use_sim_time the
  // clock may wait for our first command (a simulator that starts when the planner is up).
  constexpr double kWindow = 0.5;  // periods around each nominal start
  CycleSchedule schedule(1.0 / params_.ros.plan_rate, kWindow);
  std::size_t scans_seen = buffer_.scans_accepted();
  while (running_ && ros::ok()) {
    const bool scan_waiting = buffer_.wait_for_scan(std::chrono::milliseconds(5));
    const double now = ros::Time::now().toSec();
    const std::size_t accepted = buffer_.scans_accepted();
    if (accepted != scans_seen) {
      scans_seen = accepted;
      schedule.scan_arrived(now);
    }
    if (!schedule.start(now)) {
      // A scan held for its window: poll at 1 ms for a fresher one (wait_for_scan returns at once).
      if (scan_waiting) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    if (std::optional<PendingConfig> changed = reconfigure_->take_pending()) {
      cycle_.reconfigure(changed->config, changed->restart_tracks);
    }
    const auto started = std::chrono::steady_clock::now();
    cycle_.perceive_pending();
    const CycleResult result = cycle_.plan(now);
    const double cycle_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    publish(result);
    diagnostics_->record(now, result, cycle_ms);
  }
}

void DynamicGapNode::publish(const CycleResult& result) {
  geometry_msgs::Twist cmd;  // zero unless the planner found a safe command
  if (result.planned && result.output.status == dynamic_gap::Status::Ok) {
    cmd.linear.x = result.command.linear_velocity.x();
    cmd.linear.y = result.command.linear_velocity.y();
    cmd.angular.z = result.command.angular_velocity;
  } else if (result.goal_reached()) {
    ROS_INFO_THROTTLE(5.0, "dynamic_gap: goal reached: %s", result.reason.c_str());
  } else {
    ROS_WARN_THROTTLE(1.0, "dynamic_gap: stopping (zero cmd_vel): %s", result.summary().c_str());
  }
  cmd_pub_.publish(cmd);

  std_msgs::String status;
  status.data = result.summary();
  status_pub_.publish(status);

  if (!goal_reached_ || *goal_reached_ != result.goal_reached()) {
    goal_reached_ = result.goal_reached();
    std_msgs::Bool reached;
    reached.data = *goal_reached_;
    goal_reached_pub_.publish(reached);
  }
  if (result.planned && local_plan_pub_.getNumSubscribers() > 0) {
    local_plan_pub_.publish(trajectory_path(result.output.chosen, params_.ros.base_frame, ros::Time(result.scan_stamp)));
  }
  // Markers only for a listener: building them is not free and nobody may be looking.
  if (result.planned && params_.ros.markers.enabled && markers_pub_.getNumSubscribers() > 0) {
    markers_pub_.publish(build_markers(result.output, params_.ros.markers, params_.ros.base_frame,
                                       ros::Time(result.scan_stamp)));
  }
}

}  // namespace dynamic_gap_ros
