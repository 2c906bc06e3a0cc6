/// @file path_messages.hpp
/// @brief nav_msgs/Path views of the planner's trajectory (~local_plan), as every move_base
///        local planner publishes them for RViz.
#pragma once

#include <string>

#include <nav_msgs/Path.h>
#include <ros/time.h>

#include "dynamic_gap/trajectory.hpp"

namespace dynamic_gap_ros {

/// @brief The trajectory's points as poses (position, yaw = the point's heading) in `frame`
///        (the robot frame the trajectory was planned in) at `stamp`; empty for an empty one.
nav_msgs::Path trajectory_path(const dynamic_gap::Trajectory& trajectory, const std::string& frame,
                               const ros::Time& stamp);

}  // namespace dynamic_gap_ros
