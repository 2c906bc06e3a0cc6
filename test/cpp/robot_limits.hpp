/// @file robot_limits.hpp
/// @brief Test utility: the robot of the kinematic-feasibility tests (issue 11), a rollout
///        configuration with acceleration limits whose motion is easy to derive by hand.
#pragma once

#include "dynamic_gap/rollout.hpp"

namespace dynamic_gap::testing {

/// Default horizon and steps (5 s, 0.5 s, integration 0.05 s); `max_speed`, 1 rad/s,
/// 1 m/s^2 and 2 rad/s^2.
inline RolloutConfig accelerating_robot(RobotModel model, double max_speed) {
  RolloutConfig c;
  c.model = model;
  c.max_speed = max_speed;
  c.max_angular_velocity = 1.0;
  c.max_linear_acceleration = 1.0;
  c.max_angular_acceleration = 2.0;
  return c;
}

}  // namespace dynamic_gap::testing
