/// @brief Surfaces of a scan: runs of consecutive returns without a range jump, the unit on
///        which scan propagation decides what moves (a return moves with a tracked point of
///        its own surface) and what a moving surface hides.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/scan.hpp"

namespace dynamic_gap {

/// @brief Counter-clockwise offset of a bearing from the scan's first beam, in [0, 2pi):
///        monotonic in the beam index, so one sweep visits beams and gap points in the same order.
inline double bearing_offset(double bearing, double angle_min) {
  return wrap_angle(bearing - angle_min - kPi) + kPi;
}

/// @brief Whether a beam of this kind holds a point (a return, or a filled short gap).
inline bool returns_point(BeamKind k) { return k == BeamKind::Hit || k == BeamKind::Filled; }

/// @brief Beam adjacency of a scan: the next / previous beam (wrapping on a full circle, -1 past the
/// edge of a partial field of view) and whether two consecutive beams are one surface.
class ScanSurfaces {
 public:
  ScanSurfaces(const PolarScan& scan, double jump) : ScanSurfaces(scan, jump, own_) {}
  /// @brief The adjacency kept in `storage` (a caller's buffer reused across scans).
  ScanSurfaces(const PolarScan& scan, double jump, std::vector<char>& storage)
      : scan_(scan), joined_(storage) {
    joined_.assign(scan.size(), 0);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const long j = next(i);
      if (j < 0) continue;
      const auto u = static_cast<std::size_t>(j);
      // Bitwise, not short-circuit: whether a beam returns alternates along a scan and the
      // branches of && were mispredicted (the range test of a non-return, masked by its kind,
      // reads a double and has no side effect).
      joined_[i] = static_cast<char>(returns_point(scan.kind(i)) & returns_point(scan.kind(u)) &
                                     (std::abs(scan.range(i) - scan.range(u)) < jump));
    }
  }
  ScanSurfaces(const ScanSurfaces&) = delete;
  ScanSurfaces& operator=(const ScanSurfaces&) = delete;
  long next(std::size_t i) const {
    if (i + 1 < scan_.size()) return static_cast<long>(i + 1);
    return scan_.full_circle() ? 0 : -1;
  }
  long prev(std::size_t i) const {
    if (i > 0) return static_cast<long>(i - 1);
    return scan_.full_circle() ? static_cast<long>(scan_.size() - 1) : -1;
  }
  /// Beams i and next(i) are returns of one surface.
  bool joined_next(std::size_t i) const { return joined_[i] != 0; }
  /// Beams i and prev(i) are returns of one surface.
  bool joined_prev(std::size_t i) const {
    const long p = prev(i);
    return p >= 0 && joined_[static_cast<std::size_t>(p)] != 0;
  }

 private:
  const PolarScan& scan_;
  std::vector<char> own_;  // declared before joined_: the one-argument constructor binds it
  std::vector<char>& joined_;
};

}  // namespace dynamic_gap
