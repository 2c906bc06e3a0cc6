/// @file odometry.hpp
/// @brief nav_msgs/Odometry -> the core's EgoMotion (body twist) and Pose2 (pose in odom).
///
/// ROS defines the odometry pose in header.frame_id and the twist in child_frame_id. When
/// the child frame is the base frame (the usual case) both are taken as they are. When it
/// is another frame rigidly attached to the robot (tf gives it in the base frame), the twist
/// is carried to the base origin as a rigid body's: v_base = R v_child + omega x (0 - t),
/// where R, t place the child frame in the base frame; the pose becomes
/// pose_base = pose_child * inverse(child_in_base).
#pragma once

#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>

#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/planner.hpp"

namespace dynamic_gap_ros {

/// @brief Odometry at one instant, in the core's types.
struct OdometrySample {
  dynamic_gap::EgoMotion ego;   ///< body twist of the base frame (m/s, rad/s)
  dynamic_gap::Pose2 pose;      ///< base pose in the odometry frame (m, m, rad)
};

/// @brief Converts an odometry message; `child_in_base` is the child frame expressed in the
///        base frame (identity when child_frame_id is the base frame).
OdometrySample from_odometry(const nav_msgs::Odometry& msg,
                             const Eigen::Isometry3d& child_in_base = Eigen::Isometry3d::Identity());

}  // namespace dynamic_gap_ros
