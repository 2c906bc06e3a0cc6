/// @file trajectory.hpp
/// @brief A local trajectory: timed robot states in the robot frame at planning time.
#pragma once

#include <optional>
#include <vector>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

/// @brief One state of a trajectory, in the (fixed) robot frame at planning time.
struct TrajectoryPoint {
  double time = 0.0;              ///< s after planning time
  Vec2 position = Vec2::Zero();   ///< m
  double heading = 0.0;           ///< rad; the direction of travel, or the body yaw for a unicycle
  Vec2 velocity = Vec2::Zero();   ///< m/s
};

/// @brief Where a candidate trajectory comes from.
enum class TrajectorySource {
  GapTube,  ///< through a gap tube
  Ungap,    ///< trailing a receding obstacle inside an ungap
  Waypoint, ///< straight to the local waypoint, when the corridor to it is clear in the scan
  Evasive,  ///< a straight escape, when no other candidate is safe (moving people would hit a stopped robot)
  Idle,     ///< standing still (no feasible candidate)
};

/// @brief A candidate or chosen trajectory.
struct Trajectory {
  std::vector<TrajectoryPoint> points;  ///< increasing time, first at time 0 (the robot now)
  TrajectorySource source = TrajectorySource::GapTube;
  long index = -1;  ///< index of the tube or ungap it was built for, -1 for Idle
  /// When the rollout met its goal (gap goal, ungap goal, escape point), s after planning
  /// time; empty when it did not within the horizon (or has no goal: Idle).
  std::optional<double> arrival_time;
  /// The tube segment whose goal was met (0 for a single goal), -1 when none.
  long arrival_segment = -1;
  bool empty() const { return points.empty(); }
  double duration() const { return points.empty() ? 0.0 : points.back().time; }
};

/// @brief The trajectory continued past its end at its final velocity until `duration`,
///        with a point every `step` seconds (on the step grid) and one at `duration`; the
///        trajectory itself when it already lasts that long (or is empty).
Trajectory continued_to(const Trajectory& trajectory, double duration, double step);
/// @brief continued_to() into `out` (its point storage reused).
void continued_to(const Trajectory& trajectory, double duration, double step, Trajectory& out);

}  // namespace dynamic_gap
