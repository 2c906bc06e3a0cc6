/// @file markers.hpp
/// @brief The planner's output as a visualization_msgs/MarkerArray, in the base frame at
///        the planned scan's stamp. One namespace per kind, each switchable; the caller
///        builds it only while someone subscribes, so planning never pays for it otherwise.
#pragma once

#include <string>

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "dynamic_gap/planner.hpp"
#include "dynamic_gap_ros/parameters.hpp"

namespace dynamic_gap_ros {

/// @brief Height per second of prediction used to draw gap tubes (m/s): a predicted gap
///        at time t is drawn t * kTubeTimeScale above the ground, so a tube reads as a
///        stack of gaps rising with time.
constexpr double kTubeTimeScale = 0.2;

/// @brief Markers of one cycle. The array starts with a DELETEALL, so kinds switched off
///        or gaps that disappeared leave nothing behind in RViz.
visualization_msgs::MarkerArray build_markers(const dynamic_gap::PlannerOutput& out, const MarkerSwitches& on,
                                              const std::string& frame, const ros::Time& stamp);

}  // namespace dynamic_gap_ros
