/// @file gap.hpp
/// @brief Gap, GapPoint and Side: the primitives every stage passes along.
#pragma once

#include <array>
#include <cstddef>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

/// @brief The two ends of a gap. Right is the clockwise end, Left the counter-clockwise one.
enum class Side : int { Right = 0, Left = 1 };

/// @brief The other side.
constexpr Side opposite(Side s) { return s == Side::Right ? Side::Left : Side::Right; }
/// @brief +1 for Left (counter-clockwise), -1 for Right: mirrors left/right logic in one routine.
constexpr double side_sign(Side s) { return s == Side::Left ? 1.0 : -1.0; }
constexpr std::array<Side, 2> kSides{Side::Right, Side::Left};

/// @brief One end of a gap: where it is, and (once tracked) how it moves.
struct GapPoint {
  std::size_t beam = 0;   ///< beam index in the scan it was detected in
  double range = 0.0;     ///< m
  double bearing = 0.0;   ///< rad, robot frame
  Vec2 position = Vec2::Zero();  ///< m, robot frame
  /// True when the point is the edge of a partial field of view, not an obstacle edge.
  bool fov_edge = false;

  // Filled in by estimation (zero / -1 until the point is tracked).
  long track_id = -1;                     ///< identity of the point's filter across scans
  Vec2 relative_velocity = Vec2::Zero();  ///< v_{s/e}: velocity relative to the robot (m/s)
  Vec2 velocity = Vec2::Zero();           ///< gap-only velocity v_{s/e} + v_e: world motion in the robot frame (m/s)
  Vec2 position_std = Vec2::Zero();       ///< posterior standard deviation of x, y (m)
  Vec2 velocity_std = Vec2::Zero();       ///< posterior standard deviation of v_x, v_y (m/s)
  /// Index of the ungap this point belongs to in the scan's ungap list, or -1. Propagation
  /// uses it so that the two ends of one moving obstacle are never read as a gap.
  long ungap_id = -1;
};

/// @brief How a gap was detected.
enum class GapKind {
  Radial,  ///< a range discontinuity between consecutive beams
  Swept,   ///< an angular interval of free beams, or a merged opening between two near edges
};

/// @brief A polar region of free space between a right and a left gap point.
struct Gap {
  std::array<GapPoint, 2> points;  ///< indexed by Side
  GapKind kind = GapKind::Radial;

  GapPoint& point(Side s) { return points[static_cast<int>(s)]; }
  const GapPoint& point(Side s) const { return points[static_cast<int>(s)]; }
  GapPoint& right() { return point(Side::Right); }
  GapPoint& left() { return point(Side::Left); }
  const GapPoint& right() const { return point(Side::Right); }
  const GapPoint& left() const { return point(Side::Left); }

  /// @brief The side whose point is nearer to the robot.
  Side near_side() const { return left().range < right().range ? Side::Left : Side::Right; }
  /// @brief Counter-clockwise angle from the right to the left point, in (0, 2pi] (rad).
  ///
  /// Two ends at the same bearing make a gap all the way round, not an empty one: on a 360
  /// degree scan with a single return (a thin pole in open space) the swept gap starts and
  /// ends at that return. Reporting 0 there made detection drop the only gap of the scan.
  double angular_span() const {
    const double s = wrap_angle(left().bearing - right().bearing);
    return s <= 0.0 ? s + kTwoPi : s;
  }
  /// @brief Euclidean distance between the two gap points (m).
  double width() const { return (left().position - right().position).norm(); }
};

}  // namespace dynamic_gap
