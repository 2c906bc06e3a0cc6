/// @file costmap_obstacles.hpp
/// @brief The local costmap's lethal cells as obstacles for the planner, free of ROS and
///        costmap_2d: cells -> points -> a scan merged with them.
///
/// Choice: the points are merged into the scan (a virtual scan on the laser's beam geometry,
/// in the base frame, nearest range per beam) rather than handed to scoring and the safety
/// filter as a second obstacle set. Every stage of the core reads the scan - gap detection,
/// the propagated scans that scoring uses, and the projection operator - so one merged scan
/// reaches all of them without a second code path in the core; and the costmap's own
/// footprint and inflation stay the costmap's (only lethal cells are used, as points).
/// A point the scan cannot hold - outside the sensor's field of view (most of the costmap
/// behind a 58 degree depth camera), on a NaN beam, or nearer than range_min - goes to the
/// planner as a remembered obstacle instead (unmerged_points, PlannerInput::remembered):
/// scoring and the safety filter avoid it, gap detection does not see it. A costmap point replaces the
/// laser's reading only when nearer by more than `margin` (the cell's own quantisation), so
/// the laser's fresh returns of a moving obstacle are not overwritten by the costmap's copy
/// of the same return.
#pragma once

#include <cstdint>
#include <vector>

#include "dynamic_gap/planner.hpp"
#include "dynamic_gap/scan.hpp"

namespace dynamic_gap_ros {

/// costmap_2d's LETHAL_OBSTACLE (and NO_INFORMATION = 255 is not an obstacle here).
constexpr std::uint8_t kLethalCost = 254;

/// @brief A copy of a costmap's cells (row-major, x fastest), its geometry in its own frame.
struct CostmapCells {
  unsigned size_x = 0, size_y = 0;
  double resolution = 0.0;             ///< m per cell
  double origin_x = 0.0, origin_y = 0.0;  ///< the corner of cell (0, 0) (m)
  std::vector<std::uint8_t> cost;      ///< size_x * size_y
};

/// @brief Centres of the cells with cost >= kLethalCost (m, the costmap's frame), those within
///        `max_distance` of `centre` only. A size that does not match `cost` gives none.
std::vector<dynamic_gap::Vec2> lethal_points(const CostmapCells& cells, const dynamic_gap::Vec2& centre,
                                             double max_distance);

/// @brief `scan` (base frame) with `points` (base frame) merged: each point goes to the beam
///        nearest its bearing and becomes that beam's range when it lies within
///        [range_min, range_max] and is nearer than the beam's reading by more than `margin`
///        (a no-return or too-far reading counts as infinitely far; a -inf "too close"
///        reading is kept, and a NaN beam takes no point: see unmerged_points).
dynamic_gap::LaserScan merge_points(const dynamic_gap::LaserScan& scan, const std::vector<dynamic_gap::Vec2>& points,
                                    double margin);

/// @brief The points of `points` (base frame) within range_max that merge_points leaves out
///        of `scan`: outside its field of view, on a NaN beam, or nearer than range_min. The
///        planner's remembered obstacles.
std::vector<dynamic_gap::Vec2> unmerged_points(const dynamic_gap::LaserScan& scan,
                                               const std::vector<dynamic_gap::Vec2>& points);

}  // namespace dynamic_gap_ros
