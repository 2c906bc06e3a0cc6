/// @file association.hpp
/// @brief Gap association [paper: Gap Association]: gap points of consecutive scans matched
///        as a rectangular assignment on point distances, gated by tau_assoc.
#pragma once

#include <vector>

#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

struct AssociationConfig {
  /// tau_assoc: matches farther apart than this are discarded and a new filter starts (m).
  double max_distance = 1.0;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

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

/// @brief Moves points seen in the previous robot frame into the current one, given the
///        ego twist held over dt: removes the robot's own translation and rotation.
std::vector<Vec2> compensate_ego_motion(const std::vector<Vec2>& previous, const Vec2& velocity,
                                        double omega, double dt);

}  // namespace dynamic_gap
