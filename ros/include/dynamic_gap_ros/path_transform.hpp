/// @file path_transform.hpp
/// @brief The global path or goal, kept in the odometry frame, and expressed in the robot
///        frame for each planning cycle.
///
/// Paths and goals arrive in any frame; the caller transforms them into the odometry frame
/// with tf (at their own stamp) once, since the planner only ever needs them relative to the
/// robot and the odometry frame is continuous. Each cycle they are expressed in the robot
/// frame from the robot's odometry pose at the scan's time.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nav_msgs/Path.h>

#include "dynamic_gap/planner.hpp"

namespace dynamic_gap_ros {

/// @brief Spacing of the points of the straight path to a lone goal (m): fine enough that
///        the local waypoint (goal.waypoint_distance along it) is placed to within it.
constexpr double kStraightPathSpacing = 0.1;

/// @brief Points of a path message, each carried into the odometry frame by
///        `frame_in_odom` (the message's frame expressed in the odometry frame).
std::vector<dynamic_gap::Vec2> path_in_odom(const std::vector<geometry_msgs::PoseStamped>& poses,
                                            const Eigen::Isometry3d& frame_in_odom);

/// @brief The planner's path: odometry-frame points expressed in the robot frame at `robot`.
///        A single point (a goal without a path) becomes the straight segment from the robot
///        to it, sampled every kStraightPathSpacing, so the local waypoint lies on it. A
///        longer path starts at its point nearest to the robot (the driven part is dropped).
std::vector<dynamic_gap::Vec2> path_in_robot_frame(const std::vector<dynamic_gap::Vec2>& odom_points,
                                                   const dynamic_gap::Pose2& robot);

}  // namespace dynamic_gap_ros
