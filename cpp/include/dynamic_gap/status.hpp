/// @file status.hpp
/// @brief Expected outcomes of a cycle, reported with a reason instead of thrown.
#pragma once

#include <string>

namespace dynamic_gap {

enum class Status {
  Ok,
  InvalidScan,       ///< the scan's geometry or size is malformed
  InvalidEgoMotion,  ///< odometry twist or acceleration not finite
  InvalidTime,       ///< time not finite, or not after the previous cycle's
  NoPath,            ///< no global path or goal was given (or it is not finite)
  GoalReached,       ///< the goal is within tolerance: the robot stops
  NoSafeTrajectory,  ///< every candidate collides or none exists: the robot stops
};

/// @brief Lower-case name of a status, as used in logs and Python.
std::string to_string(Status s);

}  // namespace dynamic_gap
