/// @file feasibility.hpp
/// @brief Gap tube feasibility [paper: Pursuit Guidance Analysis]: can the robot reach a
///        tube's gap by parallel navigation before the gap dies?
///
/// Rule, per tube: the robot is followed through the tube exactly as rollout_tube drives it.
/// It starts at the origin at t = 0. While a segment is unavailable (closed) it holds its
/// position. When an available segment begins, parallel navigation at robot_speed is solved
/// from where the robot is, toward the segment's gap goal (place_gap_goal at the segment
/// start, moving with the goal's gap-only velocity). The tube is feasible through the first
/// segment whose goal is intercepted no later than the segment's end (minus lifespan_margin):
/// once at the goal the robot is through the gap, so what the tube does afterwards does not
/// matter. If the segment ends first, the robot has flown the PN heading for the segment's
/// lifespan and the next segment is judged from there (a closing is waited out, an
/// interruption re-aimed, a reopening pursued). A segment on the way whose PN has no solution
/// (or whose gap is not convex, or whose course crosses the gap's line outside it) makes the
/// tube infeasible: rollout would fall back to pure pursuit there, which nothing guarantees.
///
/// Deviations from the paper: (1) "a tube is feasible if all gaps within the tube are
/// feasible" is read as all gaps the robot traverses up to the intercept (segments after it
/// are behind the robot); (2) the last segment of an untruncated tube ends at the horizon,
/// not at a death of the gap: an intercept after the horizon is accepted there (a static gap
/// 3 m away stays feasible for a 0.4 m/s robot and a 5 s horizon); reject_beyond_horizon
/// restores the literal t_f = T; (3) the passage check of passes_between (Theorem 1's
/// implicit assumption) is applied, see require_passing.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dynamic_gap/gap_tube.hpp"
#include "dynamic_gap/goals.hpp"
#include "dynamic_gap/pursuit_guidance.hpp"

namespace dynamic_gap {

struct FeasibilityConfig {
  /// The intercept must happen at least this long before the gap dies (s, >= 0).
  double lifespan_margin = 0.0;
  /// Also require that the robot meets the line between the gap points first at the goal
  /// (passes_between), i.e. passes between the points rather than round one of them.
  bool require_passing = true;
  /// Treat the horizon as the end of the last segment's gap (the literal t_f = T).
  bool reject_beyond_horizon = false;

  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Why a tube is infeasible.
enum class Infeasibility {
  None,                ///< feasible
  NoAvailableSegment,  ///< the tube is closed over the whole horizon
  NotConvex,           ///< the segment's gap spans no angle or pi or more: no goal placed
  Kinematic,           ///< the PN conditions cannot be met (goal too fast for the robot)
  ClosesFirst,         ///< PN intercepts only after the gap closes or changes
  PassesOutside,       ///< the PN course crosses the gap's line outside the gap
};

/// @brief Short name ("none", "no_available_segment", "not_convex", "kinematic",
///        "closes_first", "passes_outside").
const char* to_string(Infeasibility reason);

/// @brief The verdict on one tube. When infeasible, segment, goal and interception describe
///        the segment that decided it (for ClosesFirst: the first available segment).
struct FeasibilityResult {
  bool feasible = false;
  Infeasibility failure = Infeasibility::NoAvailableSegment;
  std::string reason;          ///< human-readable, empty when feasible
  long segment = -1;           ///< index of the segment used (tried), -1 if none
  double start_time = 0.0;          ///< s: start of the segment, when this PN course begins
  Vec2 start_position = Vec2::Zero();  ///< robot position at start_time (m, planning frame)
  GapGoal goal;                     ///< gap goal at start_time (robot frame at planning time)
  /// PN from start_position at start_time; time is relative to start_time, point is in the
  /// planning frame (where the goal is met).
  Interception interception;
  /// @brief When the robot reaches the goal (s after planning time).
  double arrival_time() const { return start_time + interception.time; }
};

/// @brief Judges one tube for a robot flying at robot_speed (m/s, > 0), goals biased
///        toward the local waypoint (robot frame) when given.
/// @throws InvalidInput for a non-positive robot_speed.
FeasibilityResult evaluate_tube(const GapTube& tube, double robot_speed,
                                std::optional<Vec2> waypoint = std::nullopt,
                                const FeasibilityConfig& config = {});

/// @brief evaluate_tube for each tube, in order.
std::vector<FeasibilityResult> evaluate_tubes(const std::vector<GapTube>& tubes,
                                              double robot_speed,
                                              std::optional<Vec2> waypoint = std::nullopt,
                                              const FeasibilityConfig& config = {});

/// @brief A tube that passed, with its verdict (the rollout needs both).
struct FeasibleTube {
  GapTube tube;
  FeasibilityResult result;
};

/// @brief Keeps the feasible tubes, in order (T^feas).
/// @throws InvalidInput when the two lists differ in length.
std::vector<FeasibleTube> prune_infeasible(const std::vector<GapTube>& tubes,
                                           const std::vector<FeasibilityResult>& results);

}  // namespace dynamic_gap
