/// @file planner_loop.hpp
/// @brief Test utility: the Planner in a closed loop with a robot that follows its commands
///        within the planner's acceleration limits, in a static synthetic scene (the scan
///        is cast from the robot's true pose, odometry is exact unless the test moves the
///        robot behind the planner's back or lets the twist lag).
#pragma once

#include <algorithm>
#include <cmath>
#include <deque>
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
    const Command& reported = reported_twist();
    in.ego.linear_velocity = reported.linear_velocity;
    in.ego.angular_velocity = reported.angular_velocity;
    in.odom_pose = compose(odometry_jump, pose);
    in.path = {rotation(-pose.yaw) * (goal - pose.position)};
    in.time = time;
    return planner.update(in);
  }

  /// The robot executes `c` for dt, reaching it as fast as the planner's acceleration limits
  /// allow (then holding it: the pose integrates the twist reached); odometry reports it.
  void hold(const Command& c, double dt) {
    past_twists.push_back(twist);
    const ControlConfig& limits = planner.config().control;
    Vec2 dv = c.linear_velocity - twist.linear_velocity;
    const double dv_max = limits.max_linear_acceleration * dt;
    if (dv.norm() > dv_max) dv *= dv_max / dv.norm();
    const double dw_max = limits.max_angular_acceleration * dt;
    twist.linear_velocity += dv;
    twist.angular_velocity += std::clamp(c.angular_velocity - twist.angular_velocity, -dw_max, dw_max);
    pose = held(pose, twist, dt);
    time += dt;
  }

  /// The twist odometry reports: the current one, or the one of `twist_lag` cycles ago (a
  /// latency of the odometry; before the first cycles, the oldest twist known).
  const Command& reported_twist() const {
    if (twist_lag == 0 || past_twists.empty()) return twist;
    const std::size_t lag = static_cast<std::size_t>(twist_lag);
    return lag > past_twists.size() ? past_twists.front() : past_twists[past_twists.size() - lag];
  }

  Planner planner;
  Scene world;
  Vec2 goal;
  Pose2 pose;     ///< odometry frame = the scene's frame
  Command twist;  ///< current body twist
  double time = 0.0;
  int twist_lag = 0;                ///< cycles the reported twist lags the true one
  Pose2 odometry_jump;              ///< the reported pose is this * the true one (a reset, a slip, a correction)
  std::deque<Command> past_twists;  ///< the twist before each hold(), oldest first
};

}  // namespace dynamic_gap::testing
