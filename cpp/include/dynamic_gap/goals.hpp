/// @file goals.hpp
/// @brief Gap goal placement [paper: Gap Trajectory Generation, Gap Goal Placement].
#pragma once

#include <optional>

#include "dynamic_gap/gap.hpp"

namespace dynamic_gap {

/// @brief A gap goal state X_g = kappa X_l + (1 - kappa) X_r (robot frame).
struct GapGoal {
  Vec2 position = Vec2::Zero();  ///< p_g (m)
  Vec2 velocity = Vec2::Zero();  ///< v_g, gap-only (world) velocity (m/s)
  double kappa = 0.5;            ///< weight of the Left point, in [0, 1]
};

/// @brief The convex weight kappa of the Left point that biases a goal toward p*.
///
/// Rule: the goal lies on the segment from p_r to p_l at the bearing of the waypoint clamped
/// into [beta_r, beta_l]; on a convex gap the bearing along that segment is monotone, so
/// kappa = cross(p_r, u) / (cross(p_r, u) - cross(p_l, u)) with u the clamped direction.
/// A waypoint outside the gap puts the goal on the nearer (inflated) side point, which
/// inflation already keeps r_infl clear of the obstacle. Without a waypoint kappa = 1/2.
/// Throws InvalidInput when the gap span is not in (0, pi) (reduce it with manipulate_gaps).
double goal_kappa(const GapPoint& right, const GapPoint& left, std::optional<Vec2> waypoint);

/// @brief The gap goal of a manipulated (convex) gap: the convex combination of its side
///        states (position and velocity) with goal_kappa's weight.
GapGoal place_gap_goal(const Gap& gap, std::optional<Vec2> waypoint = std::nullopt);

/// @brief place_gap_goal without the exception: nullopt where it throws InvalidInput (a gap
///        point at the robot or not finite, or a span not in (0, pi)).
std::optional<GapGoal> try_place_gap_goal(const Gap& gap, std::optional<Vec2> waypoint = std::nullopt);

/// @brief The goal of an ungap, from its two points (Right end: the left point of one gap;
///        Left end: the right point of the next gap counter-clockwise).
///
/// The convex combination (goal_kappa's rule) lies on the chord through the obstacle, so it
/// is inflated inward, toward the robot along its line of sight, by r_infl + width/2: for a
/// convex obstacle whose silhouette ends are the ungap points the visible surface lies at
/// most half the chord in front of it (a semicircle), and the robot needs r_infl more. The
/// velocity is the combination's, so the goal follows the receding obstacle.
/// @return nullopt when the ungap is not convex or the retracted goal would be behind the
///         robot (the obstacle is too close to follow safely).
std::optional<GapGoal> place_ungap_goal(const GapPoint& right_end, const GapPoint& left_end,
                                        double inflated_radius,
                                        std::optional<Vec2> waypoint = std::nullopt);

}  // namespace dynamic_gap
