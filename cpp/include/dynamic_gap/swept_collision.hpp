/// @file swept_collision.hpp
/// @brief Collisions between a trajectory's samples (issue 12).
///
/// Scoring [paper: Pose-wise Scoring] checks a trajectory at its samples, 0.5 s apart. At
/// the benchmark robot's 1 m/s the robot moves 0.5 m between two of them, and a person
/// crossing its path closes 1-2 m/s: a point 0.35 m away at one sample and 0.35 m on the far
/// side at the next passed through the robot unseen (a trace of the Hospital counted 12 of 676
/// trajectories chosen as safe that touched an agent only between samples). Here the robot
/// moves in a straight line from one sample to the next, and every obstacle point at its
/// constant velocity, as scan propagation moves it; the closest approach of the two over the
/// step is exact for that motion.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/scan_propagation.hpp"

namespace dynamic_gap {

/// @brief The s in [0, 1] that minimises |a + s d| (0 when d = 0): where a relative position
///        that changes uniformly from a to a + d comes closest.
double closest_fraction(const Vec2& a, const Vec2& d);
/// @brief min over s in [0, 1] of |a + s d|: that closest approach.
double closest_approach(const Vec2& a, const Vec2& d);

/// @brief The robot's motion between two samples: from `from` at time t0 to `to` at t1, in a
///        straight line at constant speed.
struct RobotStep {
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
  double t0 = 0.0, t1 = 0.0;
};

/// @brief True when the robot, over `step`, comes within radius of a point (less its reach)
///        that is at q at time tq and moves with velocity v, having been farther than that
///        at the step's start. A step that starts within radius is judged at its samples only
///        (the first step, when the robot stands inside r_infl of something now, may leave).
bool enters(const RobotStep& step, const Vec2& q, const Vec2& v, double tq, double reach,
            double radius);

/// @brief The moving points of every propagated scan in groups of neighbouring beams, each
///        group bounded by a circle, a velocity and a velocity spread, gathered once per cycle,
///        so that a step tests a group before its points (a few people in view: a few groups
///        per scan, of which a step comes near one or none).
///
/// Buffers are kept across cycles: no allocation once warmed up to the scan's size.
class MovingGroups {
 public:
  /// @brief Gathers the moving points of `scans`, which must outlive the calls to entered().
  void gather(const PropagatedScans& scans);
  /// @brief True when the robot's step enters radius of a moving point of L_k, the point
  ///        moving at its velocity from its position at t_k (see enters()).
  bool entered(std::size_t k, const RobotStep& step, double radius) const;
  /// @brief Groups of L_k (diagnostics, tests).
  std::size_t groups(std::size_t k) const { return group_begin_[k + 1] - group_begin_[k]; }
  /// @brief The moving points of L_k are [point_begin(k), point_begin(k + 1)) of points(),
  ///        in beam order, with their velocities and reach beside them.
  std::size_t point_begin(std::size_t k) const { return point_begin_[k]; }
  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<Vec2>& velocities() const { return velocities_; }
  const std::vector<double>& reach() const { return reach_; }

  /// @brief At most this many points per group: a bound stays tight along a person's outline.
  static constexpr std::size_t kGroupSize = 16;

 private:
  struct Group {
    Vec2 center = Vec2::Zero();    ///< of the points' bounding box (m, at t_k)
    Vec2 velocity = Vec2::Zero();  ///< of the velocities' bounding box (m/s)
    double radius = 0.0;           ///< largest distance of a point from center (m)
    double spread = 0.0;           ///< largest difference of a point's velocity from velocity
    double reach = 0.0;            ///< largest reach of a point (m)
    std::uint32_t begin = 0, end = 0;  ///< points [begin, end)
  };
  void close_group(std::uint32_t begin, std::uint32_t end);
  const PropagatedScans* scans_ = nullptr;
  std::vector<Vec2> points_, velocities_;  // [point_begin_.back()] and beyond: unused room
  std::vector<double> reach_;
  std::vector<Group> groups_;           // all steps' groups, step by step
  std::vector<std::size_t> group_begin_;  // K + 2 offsets into groups_
  std::vector<std::size_t> point_begin_;  // K + 2 offsets into points_
};

}  // namespace dynamic_gap
