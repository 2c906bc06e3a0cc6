/// @file association.hpp
/// @brief Gap association [paper: Gap Association]: gap points of consecutive scans matched
///        as a rectangular assignment on point distances, gated by tau_assoc.
#pragma once

#include <vector>

#include "dynamic_gap/assignment.hpp"

#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

struct AssociationConfig {
  /// tau_assoc: matches farther apart than this are discarded and a new filter starts (m).
  double max_distance = 1.0;
  /// Fastest a gap point moves in the world (m/s); with gate_margin it tightens the gate to
  /// what a point can really travel between two scans (see gate_distance). 0 turns it off.
  double max_point_speed = 3.0;
  /// Measurement slack of the speed gate (m): a gap edge jumps by a beam, more at grazing
  /// incidence.
  double gate_margin = 0.15;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Association gate for scans dt seconds apart (m):
///        min(max_distance, gate_margin + max_point_speed * dt).
///
/// Deviation from the paper, which gates by tau_assoc alone: at 25 Hz a 1 m gate lets a
/// track that loses its corner (the gap structure changed) jump to another corner up to 1 m
/// away, read by the filter as a velocity of up to 25 m/s (6.6 m/s was measured in a static
/// scene, see the perception tests). Such a jump is a different physical point and gets a
/// new filter, as the paper prescribes for far matches.
double gate_distance(const AssociationConfig& config, double dt);

/// @brief Result of associating previous points with current points.
struct PointAssociation {
  std::vector<long> previous_of_current;  ///< matched previous index per current point, or -1
  std::vector<double> distance;           ///< distance of that match (m), or +inf
};

/// @brief Matches previous points to current points: the most pairs within tau_assoc and,
///        among those, the least total distance (pairs over tau are never reported).
/// @throws InvalidConfig for a bad config, InvalidInput for a non-finite point.
/// @param previous points of the previous scan already expressed in the current robot
///        frame (see compensate_ego_motion), so that the robot's own motion between the two
///        scans does not count as distance.
PointAssociation associate_points(const std::vector<Vec2>& previous,
                                  const std::vector<Vec2>& current,
                                  const AssociationConfig& config);
/// @brief The scratch buffers of associate_points, kept by a caller that associates every scan.
struct AssociationWorkspace {
  std::vector<double> distance, cost;  ///< column-major previous x current
  AssignmentWorkspace solver;
  Assignment assignment;
};

/// @brief associate_points() into `out` and a caller-owned workspace (no allocation once they
///        have held as many points).
void associate_points(const std::vector<Vec2>& previous, const std::vector<Vec2>& current,
                      const AssociationConfig& config, AssociationWorkspace& workspace,
                      PointAssociation& out);

/// @brief Moves points seen in the previous robot frame into the current one, given the
///        ego twist held over dt: removes the robot's own translation and rotation.
std::vector<Vec2> compensate_ego_motion(const std::vector<Vec2>& previous, const Vec2& velocity,
                                        double omega, double dt);
/// @brief compensate_ego_motion() into `out` (its capacity reused).
void compensate_ego_motion(const std::vector<Vec2>& previous, const Vec2& velocity, double omega,
                           double dt, std::vector<Vec2>& out);

}  // namespace dynamic_gap
