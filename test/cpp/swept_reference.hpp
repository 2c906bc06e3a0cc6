/// @file swept_reference.hpp
/// @brief Test utility: the between-samples collision of a robot step by brute force, every
///        moving point of the scan (no groups, no bounds), for the references of the scoring tests.
#pragma once

#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/swept_collision.hpp"
#include "dynamic_gap/trajectory.hpp"

namespace dynamic_gap::testing {

/// True when the step from pose k - 1 to pose k of t enters radius of any moving point of
/// L_at (each at its velocity from its position at t_at; static points count at the samples).
inline bool step_enters_any(const PropagatedScans& scans, std::size_t at, const Trajectory& t,
                            std::size_t k, double radius) {
  const RobotStep step{t.points[k - 1].position, t.points[k].position, t.points[k - 1].time,
                       t.points[k].time};
  for (std::size_t b = 0; b < scans.beams(); ++b) {
    if (scans.occupied(at, b) && scans.moved(at)[b] && enters(step, scans.point(at, b), scans.velocity(at, b),
                                        scans.time(at), scans.reach(at, b), radius)) {
      return true;
    }
  }
  return false;
}

}  // namespace dynamic_gap::testing
