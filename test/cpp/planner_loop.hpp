/// @file planner_loop.hpp
/// @brief Test utility: the Planner in a closed loop with a perfectly actuated robot in a
///        static synthetic scene (the scan is cast from the robot's true pose, odometry is
///        exact unless the test moves the robot behind the planner's back).
#pragma once

#include <cmath>
#include <utility>

#include "dynamic_gap/planner.hpp"
#include "synthetic_scene.hpp"

namespace dynamic_gap::testing {

/// The pose after holding the body twist `c` for dt from `p`: the exact SE(2) exponential.
inline Pose2 held(const Pose2& p, const Command& c, double dt) {
  const double th = c.angular_velocity * dt;
  const double a = std::abs(th) < 1e-9 ? 1.0 - th * th / 6.0 : std::sin(th) / th;
  const double b = std::abs(th) < 1e-9 ? th / 2.0 : (1.0 - std::cos(th)) / th;
  const Vec2& v = c.linear_velocity;
  const Vec2 d = dt * Vec2(a * v.x() - b * v.y(), b * v.x() + a * v.y());
  return {p.position + rotation(p.yaw) * d, wrap_angle(p.yaw + th)};
}

struct PlannerLoop {
  explicit PlannerLoop(const PlannerConfig& config, Scene world, Vec2 goal)
      : planner(config), world(std::move(world)), goal(goal) {}

  /// One planning cycle at `time` from `pose` moving at `twist` (body frame).
  PlannerOutput cycle() {
    PlannerInput in;
    in.scan = world.seen_from(pose.position, pose.yaw).full_scan(512);
    in.ego.linear_velocity = twist.linear_velocity;
    in.ego.angular_velocity = twist.angular_velocity;
    in.odom_pose = pose;
    in.path = {rotation(-pose.yaw) * (goal - pose.position)};
    in.time = time;
    return planner.update(in);
  }

  /// The robot executes `c` exactly for dt; odometry reports the new twist.
  void hold(const Command& c, double dt) {
    pose = held(pose, c, dt);
    twist = c;
    time += dt;
  }

  Planner planner;
  Scene world;
  Vec2 goal;
  Pose2 pose;     ///< odometry frame = the scene's frame
  Command twist;  ///< current body twist
  double time = 0.0;
};

}  // namespace dynamic_gap::testing
