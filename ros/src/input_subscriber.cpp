#include "dynamic_gap_ros/input_subscriber.hpp"

#include <tf2/exceptions.h>

#include "dynamic_gap_ros/odometry.hpp"
#include "dynamic_gap_ros/path_transform.hpp"
#include "dynamic_gap_ros/rigid_transform.hpp"
#include "dynamic_gap_ros/scan_transform.hpp"

namespace dynamic_gap_ros {

InputSubscriber::InputSubscriber(ros::NodeHandle& nh, tf2_ros::Buffer& tf, SnapshotBuffer& buffer,
                                 const RosLayerConfig& config, bool with_goal)
    : tf_(tf), buffer_(buffer), config_(config) {
  // TCP_NODELAY asked of the publishers: a sensor message must not wait in the publisher's
  // socket for Nagle's algorithm (benchmarks/node_latency.py: about 3 ms less from scan to
  // command; docs/benchmarks.md, "End-to-end latency").
  const ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
  scan_sub_ = nh.subscribe("scan", 5, &InputSubscriber::on_scan, this, no_delay);
  odom_sub_ = nh.subscribe("odom", 20, &InputSubscriber::on_odometry, this, no_delay);
  if (with_goal) {
    goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &InputSubscriber::on_goal, this);
    path_sub_ = nh.subscribe("plan", 1, &InputSubscriber::on_path, this);
  }
}

std::optional<Eigen::Isometry3d> InputSubscriber::lookup(const std::string& target, const std::string& source,
                                                         const ros::Time& stamp, std::string& error) const {
  if (source.empty() || source == target) return Eigen::Isometry3d::Identity();
  try {
    if (!stamp.isZero() && tf_.canTransform(target, source, stamp)) {
      return to_isometry(tf_.lookupTransform(target, source, stamp).transform);
    }
    const geometry_msgs::TransformStamped t = tf_.lookupTransform(target, source, ros::Time(0));
    // Static transforms carry stamp 0: always fresh. Others must be near the data's stamp.
    if (!stamp.isZero() && !t.header.stamp.isZero() &&
        (stamp - t.header.stamp).toSec() > config_.transform_tolerance) {
      error = "newest transform " + target + " <- " + source + " is " +
              std::to_string((stamp - t.header.stamp).toSec()) + " s older than the data (transform_tolerance = " +
              std::to_string(config_.transform_tolerance) + " s)";
      return std::nullopt;
    }
    return to_isometry(t.transform);
  } catch (const tf2::TransformException& e) {
    error = "no transform " + target + " <- " + source + ": " + e.what();
    return std::nullopt;
  }
}

void InputSubscriber::on_scan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  std::string error;
  // At the scan's stamp: a static mounting (stamp 0) always applies; a moving one (a pan
  // unit, a laser published from a driver's own tf) must be known within transform_tolerance.
  const auto laser_in_base = lookup(config_.base_frame, msg->header.frame_id, msg->header.stamp, error);
  if (!laser_in_base) {
    ROS_WARN_THROTTLE(1.0, "dynamic_gap: scan dropped: %s", error.c_str());
    buffer_.note_dropped_scan(error);
    return;
  }
  if (!buffer_.offer_scan({scan_in_base_frame(*msg, *laser_in_base), msg->header.stamp.toSec()})) {
    ROS_WARN_THROTTLE(1.0, "dynamic_gap: scan dropped: stamp %.3f s does not advance past the previous scan's",
                      msg->header.stamp.toSec());
  }
}

void InputSubscriber::on_odometry(const nav_msgs::Odometry::ConstPtr& msg) {
  std::string error;
  const auto child_in_base = lookup(config_.base_frame, msg->child_frame_id, msg->header.stamp, error);
  if (!child_in_base) {
    ROS_WARN_THROTTLE(1.0, "dynamic_gap: odometry dropped: %s", error.c_str());
    return;
  }
  if (!msg->header.frame_id.empty() && msg->header.frame_id != config_.odom_frame) {
    ROS_WARN_THROTTLE(5.0, "dynamic_gap: odometry is in frame '%s', odom_frame is '%s'; goals are kept in '%s'",
                      msg->header.frame_id.c_str(), config_.odom_frame.c_str(), config_.odom_frame.c_str());
  }
  if (!buffer_.offer_odometry({from_odometry(*msg, *child_in_base), msg->header.stamp.toSec()})) {
    ROS_WARN_THROTTLE(1.0, "dynamic_gap: odometry dropped: stamp %.3f s does not advance",
                      msg->header.stamp.toSec());
  }
}

bool InputSubscriber::set_path(const std::vector<geometry_msgs::PoseStamped>& poses, const std::string& frame,
                               const ros::Time& stamp, std::string& error) {
  if (poses.empty()) {
    buffer_.clear_path();
    std::lock_guard<std::mutex> lock(goal_mutex_);
    goal_yaw_.reset();
    return true;
  }
  const auto frame_in_odom = lookup(config_.odom_frame, frame, stamp, error);
  if (!frame_in_odom) return false;
  buffer_.set_path({path_in_odom(poses, *frame_in_odom), stamp.toSec()});
  const Eigen::Isometry3d goal = *frame_in_odom * to_isometry(poses.back().pose);
  std::lock_guard<std::mutex> lock(goal_mutex_);
  goal_yaw_ = planar(goal).yaw;
  return true;
}

std::optional<double> InputSubscriber::goal_yaw() const {
  std::lock_guard<std::mutex> lock(goal_mutex_);
  return goal_yaw_;
}

void InputSubscriber::on_goal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  std::string error;
  // A new goal replaces any path: a path to the previous goal no longer applies; without a
  // path the planner follows the straight segment to the goal.
  if (!set_path({*msg}, msg->header.frame_id, msg->header.stamp, error)) {
    ROS_WARN("dynamic_gap: goal ignored: %s", error.c_str());
  }
}

void InputSubscriber::on_path(const nav_msgs::Path::ConstPtr& msg) {
  std::string error;
  if (!set_path(msg->poses, msg->header.frame_id, msg->header.stamp, error)) {
    ROS_WARN("dynamic_gap: path ignored: %s", error.c_str());
  }
}

}  // namespace dynamic_gap_ros
