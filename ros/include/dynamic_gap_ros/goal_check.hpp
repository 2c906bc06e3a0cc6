/// @file goal_check.hpp
/// @brief The plugin's goal bookkeeping for move_base, free of ROS: when a new global plan
///        keeps the goal-reached state, the latched xy tolerance, and the in-place turn onto
///        the goal's heading.
///
/// move_base calls setPlan before isGoalReached in every cycle where the global planner ran,
/// so a flag cleared by every setPlan is never seen set when planner_frequency >=
/// controller_frequency. A new plan that ends at the same goal (same frame, position and
/// heading within kSameGoalPosition / kSameGoalYaw) keeps the state; another goal resets it.
#pragma once

#include <optional>
#include <string>

namespace dynamic_gap_ros {

/// @brief The last pose of a global plan in the plan's own frame (no tf needed to compare).
struct PlanGoal {
  std::string frame;
  double x = 0.0, y = 0.0, yaw = 0.0;
};

/// Two plan ends closer than this (m, rad) are one goal: re-planning from a moving robot
/// reproduces the goal pose exactly, a user's new goal differs by far more.
constexpr double kSameGoalPosition = 1e-3;
constexpr double kSameGoalYaw = 1e-3;

bool same_goal(const PlanGoal& a, const PlanGoal& b);

/// @brief Yaw rate (rad/s) that turns the robot onto the goal's heading once its position
///        is reached: proportional (gain 1/s), at least `min_rate` (a slower turn stalls on a
///        real base), at most `max_rate`; 0 for a zero error.
double align_rate(double yaw_error, double max_rate, double min_rate);

/// @brief What the plugin does at the goal this cycle.
struct GoalDecision {
  bool at_position = false;  ///< within goal.xy_tolerance now, or latched
  bool reached = false;      ///< at_position and the yaw within yaw_goal_tolerance
  double turn_rate = 0.0;    ///< rad/s when at_position and not reached
};

class GoalCheck {
 public:
  struct Settings {
    double yaw_tolerance = 0.2;     ///< rad
    double min_turn_rate = 0.2;     ///< rad/s
    bool latch_xy = false;          ///< once within xy tolerance, stay there for this goal
  };
  explicit GoalCheck(Settings settings) : settings_(settings) {}

  /// @brief A new plan arrived (setPlan): keeps the state when it ends at the same goal.
  void new_plan(const std::optional<PlanGoal>& goal);
  /// @brief One cycle: `position_reached` from the planner (goal.xy_tolerance), the yaw
  ///        error to the goal's heading (rad, none when unknown: counts as aligned) and the
  ///        turn-rate limit. Updates reached().
  GoalDecision update(bool position_reached, std::optional<double> yaw_error, double max_turn_rate);
  /// @brief Forget the state (a refusal: the robot is not known to be at the goal).
  void clear_reached() { reached_ = false; }
  bool reached() const { return reached_; }
  bool xy_latched() const { return latched_; }
  void set_settings(Settings settings) { settings_ = settings; }

 private:
  Settings settings_;
  std::optional<PlanGoal> goal_;
  bool reached_ = false;
  bool latched_ = false;
};

}  // namespace dynamic_gap_ros
