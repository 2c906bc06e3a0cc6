#include "dynamic_gap_ros/goal_check.hpp"

#include <algorithm>
#include <cmath>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap_ros {

bool same_goal(const PlanGoal& a, const PlanGoal& b) {
  return a.frame == b.frame && std::hypot(a.x - b.x, a.y - b.y) <= kSameGoalPosition &&
         std::abs(dynamic_gap::wrap_angle(a.yaw - b.yaw)) <= kSameGoalYaw;
}

double align_rate(double yaw_error, double max_rate, double min_rate) {
  if (yaw_error == 0.0) return 0.0;
  const double rate = std::clamp(yaw_error, -max_rate, max_rate);
  const double floor = std::min(min_rate, max_rate);
  return std::abs(rate) < floor ? std::copysign(floor, yaw_error) : rate;
}

void GoalCheck::new_plan(const std::optional<PlanGoal>& goal) {
  const bool kept = goal && goal_ && same_goal(*goal, *goal_);
  goal_ = goal;
  if (kept) return;
  reached_ = false;
  latched_ = false;
}

GoalDecision GoalCheck::update(bool position_reached, std::optional<double> yaw_error, double max_turn_rate) {
  if (position_reached && settings_.latch_xy) latched_ = true;
  GoalDecision d;
  d.at_position = position_reached || latched_;
  const double error = yaw_error.value_or(0.0);
  d.reached = d.at_position && std::abs(error) <= settings_.yaw_tolerance;
  if (d.at_position && !d.reached) d.turn_rate = align_rate(error, max_turn_rate, settings_.min_turn_rate);
  reached_ = d.reached;
  return d;
}

}  // namespace dynamic_gap_ros
