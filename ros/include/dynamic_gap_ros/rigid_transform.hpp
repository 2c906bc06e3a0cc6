/// @file rigid_transform.hpp
/// @brief geometry_msgs transforms and poses as Eigen isometries, and their planar part.
///
/// tf2 on Debian has no tf2_eigen, so the two conversions the ROS layer needs are here.
#pragma once

#include <Eigen/Geometry>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>

#include "dynamic_gap/planner.hpp"

namespace dynamic_gap_ros {

/// @brief A tf transform (child frame expressed in the parent) as an isometry.
Eigen::Isometry3d to_isometry(const geometry_msgs::Transform& t);
/// @brief A pose (frame expressed in the header's frame) as an isometry.
Eigen::Isometry3d to_isometry(const geometry_msgs::Pose& p);
/// @brief The planar pose of an isometry: its translation's x, y and the heading of its
///        x axis projected onto the parent's xy plane (rad).
dynamic_gap::Pose2 planar(const Eigen::Isometry3d& t);
/// @brief Yaw of a quaternion message (rad), via the projected x axis.
double yaw_of(const geometry_msgs::Quaternion& q);
/// @brief Expresses a point given in the odometry frame in the robot frame at `robot`.
dynamic_gap::Vec2 to_robot_frame(const dynamic_gap::Pose2& robot, const dynamic_gap::Vec2& p);

}  // namespace dynamic_gap_ros
