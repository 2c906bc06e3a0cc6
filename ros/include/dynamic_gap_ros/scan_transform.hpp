/// @file scan_transform.hpp
/// @brief sensor_msgs/LaserScan -> the core's LaserScan as seen from the base frame.
///
/// The core wants a polar scan about the robot's origin (the base frame). A laser mounted
/// with only a yaw about the base's z axis sees the same rays: the conversion is exact
/// (angle_min + yaw, ranges unchanged). Any other mounting (an offset, an upside-down or
/// tilted laser) is resampled:
///   1. every return becomes a point in the base frame through the full 3D laser->base
///      transform, projected onto the base's xy plane;
///   2. each point goes to the output beam whose bearing (seen from the base origin) is
///      nearest; a beam keeps its nearest hit (conservative where two points share it);
///   3. "no return" rays (+inf, >= range_max) mark their beam free unless a hit landed in
///      it; -inf ("closer than range_min", REP 117) marks it blocked;
///   4. beams that received nothing stay NaN, so the core's own rule for invalid readings
///      applies (short runs take the nearer neighbour, long runs are unknown = obstacle).
/// Output beams keep the laser's increment and beam count (a full circle stays a full
/// circle from -pi); a partial field of view keeps its extent, rotated by the mounting.
/// The range of a hit is exact; its bearing is off by at most half an increment, so a
/// range read at a beam's nominal bearing is off by at most |dr/dbearing| * increment / 2.
/// range_max grows by the laser's planar offset (a hit can be that much farther from the
/// base than from the laser) and range_min shrinks by it, so no valid return is reclassified.
#pragma once

#include <Eigen/Geometry>
#include <sensor_msgs/LaserScan.h>

#include "dynamic_gap/scan.hpp"

namespace dynamic_gap_ros {

/// @brief Offsets below this (m) and tilts below this (cos of the z-axes angle, 1 - x) count
///        as a pure yaw mounting: the exact, non-resampled conversion is used.
constexpr double kPureYawOffset = 1e-4;
constexpr double kPureYawTilt = 1e-9;

/// @brief The scan the base frame would see. `laser_in_base` is the laser frame expressed in
///        the base frame (tf lookup base <- laser). A message with malformed geometry is
///        passed through unchanged, so the core's scan check names the bad field.
dynamic_gap::LaserScan scan_in_base_frame(const sensor_msgs::LaserScan& msg,
                                          const Eigen::Isometry3d& laser_in_base);

/// @brief True when the mounting is a pure yaw (the conversion is exact, no resampling).
bool is_pure_yaw(const Eigen::Isometry3d& laser_in_base);

}  // namespace dynamic_gap_ros
