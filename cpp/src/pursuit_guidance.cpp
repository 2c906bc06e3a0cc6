#include "dynamic_gap/pursuit_guidance.hpp"

#include <cmath>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

Interception parallel_navigation(const Vec2& goal, const Vec2& goal_velocity, double robot_speed) {
  Interception out;
  parallel_navigation_into(goal, goal_velocity, robot_speed, out);
  return out;
}

void parallel_navigation_into(const Vec2& goal, const Vec2& goal_velocity, double robot_speed,
                              Interception& out) {
  require_input(goal.allFinite(), "goal", "finite", goal.transpose());
  require_input(goal_velocity.allFinite(), "goal_velocity", "finite", goal_velocity.transpose());
  require_input(std::isfinite(robot_speed) && robot_speed > 0.0, "robot_speed", "finite and > 0",
                robot_speed);
  out.feasible = false;
  out.reason.clear();
  out.heading = out.time = out.theta_e = out.theta_g = 0.0;
  out.point = Vec2::Zero();
  const double r = goal.norm();
  const double beta = bearing_of(goal);
  const double vg = goal_velocity.norm();
  out.theta_g = vg > 0.0 ? wrap_angle(bearing_of(goal_velocity) - beta) : 0.0;
  if (r == 0.0) {  // already there
    out.feasible = true;
    out.heading = beta;
    out.point = goal;
    return;
  }
  const double s = vg * std::sin(out.theta_g) / robot_speed;  // sin(theta_e)
  if (std::abs(s) > 1.0) {
    out.reason = "goal crosses the line of sight faster than the robot can follow";
    return;
  }
  out.theta_e = std::asin(s);
  const double closing = robot_speed * std::cos(out.theta_e) - vg * std::cos(out.theta_g);
  if (!(closing > 0.0)) {
    out.reason = "goal recedes along the line of sight faster than the robot closes";
    return;
  }
  out.feasible = true;
  out.heading = wrap_angle(beta + out.theta_e);
  out.time = r / closing;
  out.point = goal + goal_velocity * out.time;
}

bool passes_between(const Vec2& goal, const Vec2& right, const Vec2& right_velocity,
                    const Vec2& left, const Vec2& left_velocity, double intercept_time) {
  const Vec2 w0 = left - right;
  const Vec2 w1 = w0 + (left_velocity - right_velocity) * intercept_time;
  return cross(goal, w0) > 0.0 && cross(goal, w1) > 0.0;
}

}  // namespace dynamic_gap
