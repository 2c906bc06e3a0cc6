/// @file gap_tube.hpp
/// @brief Gap tubes [paper: Preliminaries, Gap Tube; Gap Propagation]: how one gap evolves
///        over the planning horizon, as a sequence of (gap, lifespan) pieces.
#pragma once

#include <cstddef>
#include <vector>

#include "dynamic_gap/gap.hpp"

namespace dynamic_gap {

/// @brief One piece of a tube: a gap model valid from `start` for `lifespan` seconds.
///
/// Positions are those at `start`, in the fixed robot frame at planning time; velocities are
/// gap-only (world) velocities, kept from the gap points (the authors' code zeroed them).
struct TubeSegment {
  Gap gap;
  double start = 0.0;     ///< s after planning time
  double lifespan = 0.0;  ///< s; the segments of a tube add up to the horizon (unless truncated)
  /// Right-to-left (free space between the points) vs left-to-right (the gap exists but is
  /// closed, e.g. while two crossing agents overlap; it may reopen later).
  bool available = true;
};

/// @brief T = {(G_0, T_0), ..., (G_{N-1}, T_{N-1})}, T_0 + ... + T_{N-1} = horizon.
struct GapTube {
  std::vector<TubeSegment> segments;
  std::size_t source = 0;  ///< index of the (manipulated) gap at t = 0 that starts the tube
  /// True when propagation stopped at the gap's first change (the earlier version's mode):
  /// the last segment then ends where the gap's dynamics change, not at the horizon.
  bool truncated = false;
  double horizon() const {
    double t = 0.0;
    for (const TubeSegment& s : segments) t += s.lifespan;
    return t;
  }
};

}  // namespace dynamic_gap
