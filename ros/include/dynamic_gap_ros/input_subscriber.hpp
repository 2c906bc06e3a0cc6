/// @file input_subscriber.hpp
/// @brief Subscriptions that turn scan, odometry, goal and path messages into SnapshotBuffer
///        entries (base-frame scan, base odometry, path in the odometry frame), shared by the
///        node and the plugin.
///
/// Runs on roscpp's callback threads and never waits: every tf lookup is at the data's stamp
/// when tf has it, else at the newest transform if that is within transform_tolerance of the
/// stamp (static transforms always apply); a message that cannot be converted is dropped
/// with a throttled warning naming the frames, and a dropped scan is noted in the buffer so
/// that ~status says why no scan arrives.
#pragma once

#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>

#include "dynamic_gap_ros/parameters.hpp"
#include "dynamic_gap_ros/snapshot_buffer.hpp"

namespace dynamic_gap_ros {

class InputSubscriber {
 public:
  /// @param nh           topics are resolved in it (relative names: scan, odom, ...)
  /// @param with_goal    also subscribe to move_base_simple/goal and plan (the node); the
  ///                     plugin gets its plan from move_base instead
  InputSubscriber(ros::NodeHandle& nh, tf2_ros::Buffer& tf, SnapshotBuffer& buffer, const RosLayerConfig& config,
                  bool with_goal);

  /// @brief Stores a path (any frame) in the odometry frame, placed by the transform at
  ///        `stamp` (see lookup); false with `error` when tf cannot place it. An empty path
  ///        clears the path (the robot stops).
  bool set_path(const std::vector<geometry_msgs::PoseStamped>& poses, const std::string& frame,
                const ros::Time& stamp, std::string& error);
  /// @brief Goal yaw in the odometry frame (rad), from the last pose of the last path.
  std::optional<double> goal_yaw() const;
  /// @brief Transform target <- source at `stamp` (the newest one if tf has none at the stamp
  ///        and it is within transform_tolerance; static ones always), or none with `error`.
  std::optional<Eigen::Isometry3d> lookup(const std::string& target, const std::string& source,
                                          const ros::Time& stamp, std::string& error) const;

 private:
  void on_scan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void on_odometry(const nav_msgs::Odometry::ConstPtr& msg);
  void on_goal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void on_path(const nav_msgs::Path::ConstPtr& msg);

  tf2_ros::Buffer& tf_;
  SnapshotBuffer& buffer_;
  RosLayerConfig config_;
  ros::Subscriber scan_sub_, odom_sub_, goal_sub_, path_sub_;
  mutable std::mutex goal_mutex_;
  std::optional<double> goal_yaw_;
};

}  // namespace dynamic_gap_ros
