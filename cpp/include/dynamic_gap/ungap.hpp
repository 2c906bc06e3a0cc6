/// @file ungap.hpp
/// @brief Ungap detection [paper: Ungap Detection]: adjacent points of different gaps on
///        one moving obstacle.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "dynamic_gap/gap.hpp"

namespace dynamic_gap {

struct UngapConfig {
  /// Speed above which a gap point is dynamic, v_min (m/s).
  double min_speed = 0.1;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief A gap point inside a list of gaps.
struct GapPointRef {
  std::size_t gap = 0;
  Side side = Side::Right;
};

/// @brief A region of obstacle space between two adjacent points of different gaps whose
///        obstacle moves: its Right end is the left point of one gap, its Left end the right
///        point of the next gap counter-clockwise.
struct Ungap {
  std::array<GapPointRef, 2> points;  ///< indexed by Side
  bool receding = false;  ///< both points move away from the robot: passed on to planning
  const GapPointRef& point(Side s) const { return points[static_cast<int>(s)]; }
};

/// @brief Sorts the gap points counter-clockwise by bearing and tests each adjacent pair
///        of points of different gaps, using their gap-only velocities (world motion):
///        ||v_i|| >= v_min and ||v_j|| >= v_min and <v_i, v_j> > 0 makes an ungap; it is
///        receding when <p_i, v_i> > 0 and <p_j, v_j> > 0 (each point, not their mean).
/// @param full_circle whether the pair (last, first) across +/-pi is adjacent too.
std::vector<Ungap> detect_ungaps(const std::vector<Gap>& gaps, bool full_circle,
                                 const UngapConfig& config);
/// @brief detect_ungaps() into `ungaps` (its capacity reused: no allocation once warm).
void detect_ungaps(const std::vector<Gap>& gaps, bool full_circle, const UngapConfig& config,
                   std::vector<Ungap>& ungaps);

}  // namespace dynamic_gap
