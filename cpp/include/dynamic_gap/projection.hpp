/// @file projection.hpp
/// @brief The last-resort safety filter on the command [paper: Projection Operator], the
///        potential-gap projection operator of Xu et al. (2021).
///
/// Potential (the paper's commented-out definition, r_min = r_u, r_nom = r_z):
///   psi(d) = (r_u/d - r_u/r_z) / (1 - r_u/r_z),
/// 0 at d = r_z, 1 at d = r_u, growing without bound toward the obstacle; d is the distance
/// from the robot's centre to a scan point. Its gradient with respect to the robot position
/// points toward the obstacle, n = p_obs / |p_obs| (psi depends on d only and decreases in d).
///
/// Distances are to the scan as a surface: consecutive scan points (in beam order, cyclic)
/// closer than join_distance are joined by segments, so a wall is a line and not a row of
/// points. (With bare points the nearest point of a wall is a beam half a spacing off the
/// perpendicular, its direction has a spurious component along the wall, and a
/// differential-drive robot moving parallel to the wall would be slowed or stopped.)
///
/// The law, with lambda = clamp(psi(d_min), 0, 1), n the direction of the nearest surface
/// point and c the command's approach rate toward it:
///  1. holonomic: if c = <v, n> > 0, v <- v - lambda c n. The approach rate is multiplied by
///     (1 - lambda); the tangential part is kept (moving parallel to a wall is unaffected).
///     Differential drive: the only translational input is the forward speed v
///     (dx/dt = v e_x). The holonomic result v e_x - lambda c n is not drivable; its
///     projection onto e_x is: if c = v n_x > 0, v <- v (1 - lambda n_x^2). Head-on
///     (n_x = 1) this is the holonomic law; for an edge beside the path (n_x small) it
///     barely slows. (Scaling v by (1 - lambda) for any n_x > 0 stopped a TurtleBot-sized
///     robot dead in a 1 m doorway whose edge was 0.35 m away at 70 degrees: planner and
///     filter deadlocked.) omega is never changed (a round robot's rotation does not
///     change its distances), so the tracker can still turn the robot away.
///  2. lambda = 1 (d_min <= r_u) removes any approach to the nearest point, to first order
///     (holonomic). The paper stops there; but a command that leaves the nearest point can
///     approach a second surface (a corner), curvature acts at second order, and the
///     differential drive keeps part of its approach (above). So the command is also
///     checked over check_time: if driving it (on the unicycle's arc, or straight) would
///     bring d_min below min(d_min now, r_c), its linear velocity is scaled down
///     (bisection) until it does not. r_c = min_clearance, the planner's inflated radius
///     r_infl: the robot never drives closer than r_infl to an obstacle, and once inside it
///     never closer than it is. (With r_u as that floor, as first built, the filter
///     forbade what the planner's scoring allows, trajectories passing between r_infl and
///     r_u: a differential-drive robot 0.32 m from a table corner, r_infl = 0.3 m,
///     r_u = 0.35 m, had its forward speed zeroed on every gap trajectory and turned in
///     place until the trial timed out; bench envs, 0 agents: 1-9 of 25 Factory and
///     Hospital trials.)
#pragma once

#include <limits>
#include <vector>

#include "dynamic_gap/control.hpp"
#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/rollout.hpp"

namespace dynamic_gap {

struct ProjectionConfig {
  /// Off: the command passes unchanged.
  bool enabled = true;
  /// r_u: inside it no approach at all (m, from the robot centre). DESIGN: 0.35 - 0.5.
  double unsafe_radius = 0.35;
  /// r_z: beyond it the filter does nothing (m).
  double zero_radius = 1.0;
  /// Consecutive scan points closer than this are one surface (m).
  double join_distance = 0.1;
  /// The look-ahead of the check in step 2 (s); about one control period.
  double check_time = 0.2;
  /// r_c: step 2 never lets the robot come closer than this (m). The planner sets it to its
  /// inflated radius r_infl = robot.radius * robot.inflation_ratio (see resolved()).
  double min_clearance = 0.3;
  /// @brief Throws InvalidConfig naming the field and value (0 < r_u < r_z, r_c > 0).
  void validate() const;
};

/// @brief The filtered command and why.
struct ProjectionResult {
  Command command;
  bool active = false;  ///< whether the command was changed
  double nearest_distance = std::numeric_limits<double>::infinity();  ///< d_min (m)
  Vec2 nearest_direction = Vec2::Zero();  ///< n: unit vector toward the nearest surface point
  double psi = 0.0;  ///< psi(d_min), unclipped (negative beyond r_z); 0 without points
};

/// @brief Distance from `position` to the scan as a surface (points joined by segments as
///        described above); +infinity without points.
double scan_distance(const std::vector<Vec2>& scan_points, const Vec2& position,
                     const ProjectionConfig& config);

/// @brief psi(d) = (r_u/d - r_u/r_z) / (1 - r_u/r_z); +infinity for d <= 0.
double projection_potential(double distance, const ProjectionConfig& config);

/// @brief Applies the projection operator to a body-frame command given the scan points in
///        the body frame, in beam order (non-finite points are ignored and break surfaces).
ProjectionResult project_command(const Command& command, const std::vector<Vec2>& scan_points,
                                 RobotModel model, const ProjectionConfig& config);

}  // namespace dynamic_gap
