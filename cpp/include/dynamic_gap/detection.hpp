/// @file detection.hpp
/// @brief Gap detection (radial and swept gaps) and gap simplification [paper: Gap
///        Detection, Gap Simplification].
#pragma once

#include <vector>

#include "dynamic_gap/gap.hpp"
#include "dynamic_gap/scan.hpp"

namespace dynamic_gap {

struct DetectionConfig {
  /// Entrance width a gap needs to be kept (m). The authors' code used about three
  /// inscribed radii; 0.6 m is that for the 0.2 m robot of the paper's simulations.
  double min_gap_width = 0.6;
  /// Swept gaps at least this wide (rad) are kept whatever their chord: the robot is in
  /// open space and the whole run is a way out.
  double keep_swept_span = 1.5 * kPi;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Detects raw gaps, ordered counter-clockwise.
///
/// Radial gap: consecutive beams, both returns, whose points are at least min_gap_width
/// apart; its points are those two beams. Swept gap: a maximal run of free beams; its
/// points are the returns that bound the run (or the free beam at the edge of a partial
/// field of view). On a full-circle scan the beam pair (last, first) and runs across the
/// seam are handled like any other.
std::vector<Gap> detect_gaps(const PolarScan& scan, const DetectionConfig& config);

/// @brief Removes redundant gaps by merging.
///
/// A gap whose left end is a near edge merges with the earliest earlier gap whose right end
/// is a near edge when the straight segment between those two points lies in free space
/// (every beam in between ends beyond it), spans less than pi and is at least
/// min_gap_width wide. Everything in between is reachable through that segment, so it is
/// redundant. One pass over the gaps with an early-exit segment check: O(gaps * beams)
/// in the worst case, linear in practice.
std::vector<Gap> simplify_gaps(const PolarScan& scan, const std::vector<Gap>& raw,
                               const DetectionConfig& config);

/// @brief True when every beam strictly between beams a and b (counter-clockwise) ends
///        beyond the segment between their points.
bool segment_is_free(const PolarScan& scan, const GapPoint& a, const GapPoint& b);

}  // namespace dynamic_gap
