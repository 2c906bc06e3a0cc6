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
  /// Swept gaps at least this wide (rad) are kept whatever their chord. Beyond pi the chord
  /// between the bounding returns passes behind the robot and is not the entrance, so pi is
  /// the default (the authors' code kept only runs over 3*pi/2, and dropped e.g. the 250
  /// degree run left by a box 0.3 m away).
  double keep_swept_span = kPi;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Detects raw gaps, ordered counter-clockwise.
///
/// Radial gap: consecutive beams, both returns, whose ranges differ by at least
/// min_gap_width (the range discontinuity of the paper; the distance between the two points
/// would also fire along a plain wall seen by a coarse scan); its points are those two beams. Swept gap: a maximal run of free beams; its
/// points are the returns that bound the run (or the free beam at the edge of a partial
/// field of view). On a full-circle scan the beam pair (last, first) and runs across the
/// seam are handled like any other.
std::vector<Gap> detect_gaps(const PolarScan& scan, const DetectionConfig& config);
/// @brief detect_gaps() into `gaps` (its capacity reused: no allocation once warm).
void detect_gaps(const PolarScan& scan, const DetectionConfig& config, std::vector<Gap>& gaps);

/// @brief Removes redundant gaps by merging.
///
/// A gap whose left end is a near edge merges with the earliest earlier gap whose right end
/// is a near edge when every beam in between ends beyond both of those two points (so the
/// segment between them is free and what lies between is farther than the opening), the
/// merged gap spans less than pi and is at least min_gap_width wide. Everything in between is reachable through that segment, so it is
/// redundant. On a full circle "earlier" continues round across the start of the list. One
/// pass over the gaps with an early-exit segment check: O(gaps^2 * beams) in the worst
/// case, about linear in practice (merges shrink the list, the check exits early).
std::vector<Gap> simplify_gaps(const PolarScan& scan, const std::vector<Gap>& raw,
                               const DetectionConfig& config);
/// @brief simplify_gaps() into `out` (not `raw`; its capacity reused).
void simplify_gaps(const PolarScan& scan, const std::vector<Gap>& raw, const DetectionConfig& config,
                   std::vector<Gap>& out);

/// @brief True when every beam strictly between beams a and b (counter-clockwise) ends
///        beyond the segment between their points.
bool segment_is_free(const PolarScan& scan, const GapPoint& a, const GapPoint& b);

}  // namespace dynamic_gap
