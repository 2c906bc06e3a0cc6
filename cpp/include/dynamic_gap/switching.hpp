/// @file switching.hpp
/// @brief Event-based trajectory switching [paper: Gap Trajectory Comparison]: keep the
///        trajectory being tracked unless an event says it must be replaced.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/trajectory.hpp"

namespace dynamic_gap {

struct SwitchingConfig {
  /// The current trajectory is finished when the time since it was planned reaches its
  /// duration minus this margin (s).
  double finish_time_margin = 0.0;
  /// ... or when the robot is within this distance of its last point (m).
  double finish_distance = 0.1;
  /// The kept trajectory is re-scored over at least this long (s): when less of it is
  /// left, it is continued at its final velocity (the robot does not stop at its end).
  /// Re-scored over what was left only, a trajectory in its last tenths of a second was
  /// judged over those and kept while every fresh candidate collided: the robot drove on
  /// at 0.9 m/s into a crossing person (bench envs, Empty, 15 agents, start 3 goal 0).
  /// 0 re-scores the remaining part only.
  double rescore_lookahead = 1.0;
  /// A goal (the path's last point) farther than this (m) from the one the current
  /// trajectory was planned for is a new goal: the trajectory is replaced at once.
  double new_goal_distance = 0.25;
  /// Early evasion (m; 0: off): while the tracked trajectory passes a moving obstacle point
  /// nearer than this (robot centre to point, over its remaining poses), it is replaced by
  /// a candidate or an escape that keeps more clearance, and a new choice prefers clearance
  /// up to this over cost. Waiting until nothing else was safe, the robot was walked into
  /// (bench envs: most contacts were the robot struck; see docs/design.md, "Evasion").
  double evasion_clearance = 0.6;
  /// How far ahead that clearance is measured (s): a threat later than this is left to the
  /// next cycles. Over the whole 5 s horizon, every plan in a busy corridor passed someone
  /// too near and the robot waited on escapes until it timed out (bench envs, Hospital).
  double evasion_lookahead = 2.0;
  /// A moving obstacle point counts for evasion only while it walks toward the trajectory's
  /// pose faster than this (m/s): people walk at 0.5-1 m/s, while the velocity noise on
  /// static structure seen from a moving robot reached the 0.1 m/s of scan propagation's
  /// threshold and set off evasions in an empty Factory, the robot flipping between an
  /// escape and its plan every cycle.
  double evasion_speed = 0.3;
  /// Clearances nearer than this (m) are alike for early evasion: the tracked trajectory is
  /// replaced only by an alternative at least this much clearer, and of the alternatives
  /// within this of the clearest the cheapest is taken. Clearances to a person seen from a
  /// moving robot change by centimetres from one cycle to the next (other parts of them in
  /// view, their velocity re-estimated); replaced by any clearer alternative, the robot
  /// switched between escapes cycle after cycle and drove none (corridor_approaching,
  /// holonomic, seeds 0-3: 29-152 evasions in a trial; see docs/design.md, "Evasion").
  double evasion_tolerance = 0.05;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Why a decision was taken. The first that applies, in this order.
enum class SwitchReason {
  NoCurrent,        ///< nothing is being tracked (or it is empty): take the incoming one
  NewGoal,          ///< the goal moved more than new_goal_distance since it was planned
  FinishedTime,     ///< the current trajectory's time is up
  FinishedDistance, ///< the robot reached the current trajectory's end
  CollisionCourse,  ///< re-scored under the current propagated scans, its cost is not finite
  Evade,            ///< it passes a moving obstacle nearer than evasion_clearance, and another keeps clearer by evasion_tolerance
  Infeasible,       ///< its gap tube / ungap is no longer feasible (pursuit guidance)
  Keep,             ///< none of the above: keep tracking it
};

/// @brief Name of a reason, e.g. "collision_course".
std::string switch_reason_name(SwitchReason reason);

/// @brief The trajectory being tracked, as the planner re-evaluated it this cycle.
struct CurrentTrajectory {
  Trajectory trajectory;  ///< as planned (its own frame and times)
  double elapsed = 0.0;   ///< s since it was planned
  /// Robot position now, in the trajectory's frame (m).
  Vec2 robot_position = Vec2::Zero();
  /// Its cost re-scored against this cycle's propagated scans (the remaining part, in the
  /// current robot frame, continued to rescore_lookahead); +inf or NaN is a collision course.
  double cost = 0.0;
  /// Its gap tube (or ungap) still passes the feasibility analysis now.
  bool feasible = true;
  /// How far the goal has moved since it was planned (m, odometry frame).
  double goal_moved = 0.0;
  /// Its clearance to moving obstacle points (m, see MovingObstacles), and that of the
  /// clearest alternative the planner has (+inf: no moving obstacle, or not measured).
  double moving_clearance = std::numeric_limits<double>::infinity();
  double alternative_clearance = std::numeric_limits<double>::infinity();
};

struct SwitchDecision {
  bool switch_trajectory = true;  ///< true: track the incoming best trajectory
  SwitchReason reason = SwitchReason::NoCurrent;
  std::string detail;             ///< human-readable: the reason with its numbers
};

/// @brief Switch to the incoming best trajectory iff there is no current one, it is
///        finished (time or proximity to its end), on a collision course, or infeasible.
///
/// The incoming trajectory itself does not enter the decision: the paper switches on events
/// only, not because a candidate scores better, which keeps the robot from dithering
/// between near-equal candidates. Whether the incoming one is safe is the planner's call.
SwitchDecision decide_switch(const std::optional<CurrentTrajectory>& current,
                             const SwitchingConfig& config);
/// @brief decide_switch() into `out` (its detail's buffer reused: no allocation once warm).
void decide_switch(const std::optional<CurrentTrajectory>& current, const SwitchingConfig& config,
                   SwitchDecision& out);

}  // namespace dynamic_gap
