/// @file moving_clearance.hpp
/// @brief How near a trajectory comes to moving obstacles: the planner's trigger for early
///        evasion (issue 12: a robot that waited until nothing else was safe was walked into).
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/swept_collision.hpp"
#include "dynamic_gap/trajectory.hpp"

namespace dynamic_gap {

/// @brief The moving obstacle points of each propagated scan, gathered once per cycle, and
///        the clearance of trajectories to them.
///
/// A point is moving when its beam's velocity model is faster than a threshold (a person, not
/// the static structure around it), and it counts for a pose only while it walks toward the
/// pose faster than that threshold: someone walking ahead of the robot, away or alongside,
/// is no threat to evade (counted, they kept the robot evading in a busy corridor until it
/// timed out). Clearance is measured as scoring measures obstacle distance: from pose k
/// (k >= 1) to the points of L_k, less their reach (unconverged tracks), and between poses
/// as scoring checks collisions (swept_collision.hpp): over the straight step from pose
/// k - 1 to pose k against each point moving at its velocity, where the two close at the
/// step's start (a person who passes the robot between two samples came nearer than either).
/// Buffers are kept across cycles (no allocation once warmed up).
class MovingObstacles {
 public:
  /// @brief Forgets the last cycle's points and gathers those of `scans` whose velocity
  ///        exceeds `min_speed` (m/s); `scans` must outlive the calls to clearance().
  void gather(const PropagatedScans& scans, double min_speed);
  /// @brief The same from the moving points `groups` gathered of `scans` (the scorer's, so
  ///        that a cycle reads the scans' moving beams once); both must outlive clearance().
  void gather(const MovingGroups& groups, const PropagatedScans& scans, double min_speed);
  /// @brief Smallest distance (m) from a pose k >= 1 of `trajectory` at most `until` seconds
  ///        ahead, or from the step that ends there, to a moving point of L_k walking toward
  ///        it, less the point's reach; +inf when no moving point exists (or no such pose).
  double clearance(const Trajectory& trajectory,
                   double until = std::numeric_limits<double>::infinity()) const;
  /// @brief Smallest distance (m) from where `trajectory` leaves the robot to a moving point
  ///        walking toward it, the robot standing there from the first of its last poses at
  ///        rest (or, still moving at its end, from its last pose: past its end a plan is
  ///        taken to stop) until `wait` seconds past the trajectory's end, each point walking
  ///        on at its velocity from the propagated scan of that time, less the point's reach;
  ///        +inf when no moving point walks toward where it stops.
  ///
  /// An escape that retreats along a person's line of motion keeps its distance while it
  /// drives, and is caught up with where it stops: this is what tells it from one that
  /// steps out of the line (corridor_approaching: ranked by the clearance over the
  /// lookahead alone, a robot retreating in front of the person backed down the corridor
  /// until it timed out). A gap tube back down the corridor was such a retreat too.
  double clearance_at_rest(const Trajectory& trajectory, double wait) const;
  /// @brief Moving points gathered in L_k (diagnostics, tests).
  std::size_t count(std::size_t k) const { return begin_[k + 1] - begin_[k]; }
  bool any() const { return !points_.empty(); }

 private:
  const PropagatedScans* scans_ = nullptr;
  std::vector<Vec2> points_;           // all steps' moving points, step by step
  std::vector<double> reach_;          // beside points_
  std::vector<Vec2> velocity_;         // beside points_
  double min_speed_ = 0.0;
  std::vector<std::size_t> begin_;     // K + 2 offsets into points_
  MovingGroups own_;                   // gather(scans, ...) gathers into these
};

}  // namespace dynamic_gap
