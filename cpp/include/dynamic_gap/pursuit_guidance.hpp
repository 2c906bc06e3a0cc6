/// @file pursuit_guidance.hpp
/// @brief Parallel-navigation (constant-bearing) interception of a moving gap goal
///        [paper: Pursuit Guidance Analysis].
#pragma once

#include <string>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

/// @brief Outcome of the parallel-navigation test for one goal.
struct Interception {
  bool feasible = false;
  std::string reason;           ///< why not, when infeasible
  double heading = 0.0;         ///< gamma_e = beta_g + theta_e: direction to drive (rad)
  double time = 0.0;            ///< t_intercept (s)
  Vec2 point = Vec2::Zero();    ///< where the goal is met: p_g + v_g t_intercept (m)
  double theta_e = 0.0;         ///< robot heading relative to the line of sight (rad)
  double theta_g = 0.0;         ///< goal velocity direction relative to the line of sight (rad)
};

/// @brief Parallel navigation toward a goal at p_g (robot frame, m) moving with the world
///        velocity v_g (m/s), for a robot that drives at constant speed v_e (m/s).
///
/// PN keeps the line of sight fixed (beta_g' = 0) and closes on it (r_g' < 0):
///   v_e sin(theta_e) = v_g sin(theta_g),  v_e cos(theta_e) > v_g cos(theta_g),
///   t_intercept = r_g / (v_e cos(theta_e) - v_g cos(theta_g)),
/// which is the paper's sin(theta_e) = sin(theta_g)/K, cos(theta_e) > cos(theta_g)/K,
/// t = r_g/v_g * 1/(K cos(theta_e) - cos(theta_g)) with K = v_e/v_g, written without the
/// division by v_g so that a static goal (v_g = 0) is the ordinary case t = r_g / v_e.
/// The root with cos(theta_e) >= 0 is taken: it closes fastest.
Interception parallel_navigation(const Vec2& goal, const Vec2& goal_velocity, double robot_speed);

/// @brief parallel_navigation into `out` (every field written; the reason's capacity kept).
void parallel_navigation_into(const Vec2& goal, const Vec2& goal_velocity, double robot_speed,
                              Interception& out);

/// @brief Whether the robot, flying the PN course to the goal kappa p_l + (1-kappa) p_r of
///        two constant-velocity points, meets the line through the points first at the goal.
///
/// Under PN the goal seen from the robot is q_g(t) = p_g (1 - t/t_intercept), so the side of
/// the robot relative to the directed line p_r(t) -> p_l(t) is
///   cross(w(t), p_e(t) - p_r(t)) = (1 - t/t_intercept) cross(p_g, w(t)),  w = p_l - p_r.
/// It stays positive until the intercept, i.e. the robot passes between the points without
/// first going round one, iff cross(p_g, w(t)) > 0 at t = 0 and at t = t_intercept (w is
/// linear in t). Theorem 1 [paper: Proof of Collision-Free Passage] assumes this implicitly:
/// a gap that stays open as seen from the start can still turn its chord past the line of
/// sight before the intercept, and then the robot crosses the chord line outside the gap.
bool passes_between(const Vec2& goal, const Vec2& right, const Vec2& right_velocity,
                    const Vec2& left, const Vec2& left_velocity, double intercept_time);

}  // namespace dynamic_gap
