#include "dynamic_gap/detection.hpp"

#include <algorithm>
#include <cmath>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/small_sort.hpp"

namespace dynamic_gap {
namespace {

GapPoint make_point(const PolarScan& scan, std::size_t beam, bool fov_edge = false) {
  GapPoint p;
  p.beam = beam;
  p.range = scan.range(beam);
  p.bearing = scan.bearing(beam);
  p.position = scan.point(beam);
  p.fov_edge = fov_edge;
  return p;
}

Gap make_gap(const GapPoint& right, const GapPoint& left, GapKind kind) {
  Gap g;
  g.right() = right;
  g.left() = left;
  g.kind = kind;
  return g;
}

/// Counter-clockwise beam offset of beam i from the anchor beam (full circle), or i itself.
std::size_t unrolled(const PolarScan& scan, std::size_t anchor, std::size_t i) {
  const std::size_t n = scan.size();
  return scan.full_circle() ? (i + n - anchor) % n : i;
}

/// Beam where counter-clockwise ordering starts: beam 0 of a partial scan; on a full
/// circle the first free beam after a return, so that no free run is cut (beam 0 when
/// there is no free beam). Merges across the anchor are made by simplify_gaps' wrap pass.
std::size_t ordering_anchor(const PolarScan& scan) {
  const std::size_t n = scan.size();
  if (!scan.full_circle()) return 0;
  bool previous_free = scan.is_free(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const bool free = scan.is_free(i);
    if (!previous_free && free) return i;
    previous_free = free;
  }
  return 0;
}

/// True when the left (or right) end of a gap is a near edge: an obstacle edge that the
/// free space of the gap lies beyond.
bool is_near_edge(const Gap& g, Side s) {
  if (g.point(s).fov_edge) return false;
  return g.kind == GapKind::Swept || g.near_side() == s;
}

/// (i + 1) % n, dividing only past the end (a merge test walks the beams between two gap
/// points, and a division per beam was most of its time).
std::size_t next_beam(std::size_t i, std::size_t n) {
  const std::size_t j = i + 1;
  return j < n ? j : j % n;
}

/// True when every beam strictly between a and b (counter-clockwise) ends at least as far as
/// the farther of the two: what lies between is beyond both ends.
bool beyond_both_ends(const PolarScan& scan, const GapPoint& a, const GapPoint& b) {
  const std::size_t n = scan.size();
  const double radius = std::max(a.range, b.range);
  for (std::size_t i = next_beam(a.beam, n), steps = 0; i != b.beam && steps < n;
       i = next_beam(i, n), ++steps) {
    if (scan.range(i) < radius) return false;
  }
  return true;
}

/// The gap from the right end of `right_of` to the left end of `left_of` when it is a valid
/// merge: both ends near edges, span < pi, wide enough, and every beam in between ends
/// beyond both ends (which makes the straight segment between them free too: it lies inside
/// the disc of the farther end's radius). A free segment alone is not enough: it runs as
/// close as r cos(span / 2) to the robot, so merges on it swallowed moving discs (and the
/// gap points that carry their motion) and joined two doors of a room across the wall
/// corner between them, a "gap" whose far side is that wall; which of two such merges won
/// also flipped as the robot moved, resetting tracks (see the perception tests).
bool try_merge(const PolarScan& scan, const Gap& right_of, const Gap& left_of,
               const DetectionConfig& config, Gap& merged) {
  if (!is_near_edge(right_of, Side::Right) || !is_near_edge(left_of, Side::Left)) return false;
  merged = make_gap(right_of.right(), left_of.left(), GapKind::Swept);
  if (merged.angular_span() >= kPi || merged.width() < config.min_gap_width) return false;
  return beyond_both_ends(scan, merged.right(), merged.left());
}

}  // namespace

void DetectionConfig::validate() const {
  require_config(std::isfinite(min_gap_width) && min_gap_width > 0.0, "detection.min_gap_width",
                 "finite and > 0", min_gap_width);
  require_config(keep_swept_span > 0.0 && keep_swept_span <= kTwoPi, "detection.keep_swept_span",
                 "in (0, 2*pi]", keep_swept_span);
}

std::vector<Gap> detect_gaps(const PolarScan& scan, const DetectionConfig& config) {
  std::vector<Gap> gaps;
  detect_gaps(scan, config, gaps);
  return gaps;
}

void detect_gaps(const PolarScan& scan, const DetectionConfig& config, std::vector<Gap>& gaps) {
  config.validate();
  const std::size_t n = scan.size();
  const bool full = scan.full_circle();
  gaps.clear();

  bool all_free = true;
  for (std::size_t i = 0; i < n && all_free; ++i) all_free = scan.is_free(i);
  if (all_free) {
    // Nothing in range anywhere: the whole field of view is one swept gap.
    gaps.push_back(make_gap(make_point(scan, 0, !full), make_point(scan, n - 1, !full), GapKind::Swept));
    return;
  }

  const std::size_t anchor = ordering_anchor(scan);
  auto beam = [&](std::size_t k) {  // k < 2 n: no division per beam
    std::size_t i = anchor + k;
    if (i >= n) i -= n;
    return i >= n ? i - n : i;
  };
  // Radial gaps: consecutive returns far enough apart.
  const std::size_t pairs = full ? n : n - 1;
  for (std::size_t k = 0; k < pairs; ++k) {
    const std::size_t i = beam(k), j = beam(k + 1);
    if (scan.is_free(i) || scan.is_free(j)) continue;
    if (std::abs(scan.range(j) - scan.range(i)) >= config.min_gap_width) {
      gaps.push_back(make_gap(make_point(scan, i), make_point(scan, j), GapKind::Radial));
    }
  }
  // Swept gaps: maximal runs of free beams. The anchor starts a run (full circle) or is
  // beam 0 (partial), so no run crosses the end of the unrolled order.
  for (std::size_t k = 0; k < n;) {
    if (!scan.is_free(beam(k))) {
      ++k;
      continue;
    }
    std::size_t last = k;
    while (last + 1 < n && scan.is_free(beam(last + 1))) ++last;
    const bool right_edge = !full && k == 0;
    const bool left_edge = !full && last == n - 1;
    const GapPoint right = make_point(scan, right_edge ? beam(k) : beam(k + n - 1), right_edge);
    const GapPoint left = make_point(scan, left_edge ? beam(last) : beam(last + 1), left_edge);
    const Gap g = make_gap(right, left, GapKind::Swept);
    if (g.width() >= config.min_gap_width || g.angular_span() >= config.keep_swept_span) {
      gaps.push_back(g);
    }
    k = last + 1;
  }
  stable_small_sort(gaps.begin(), gaps.end(), [&](const Gap& a, const Gap& b) {
    return unrolled(scan, anchor, a.right().beam) < unrolled(scan, anchor, b.right().beam);
  });
}

bool segment_is_free(const PolarScan& scan, const GapPoint& a, const GapPoint& b) {
  const std::size_t n = scan.size();
  const Vec2 d = b.position - a.position;
  const double num = cross(a.position, d);
  std::size_t i = next_beam(a.beam, n);
  for (std::size_t steps = 0; i != b.beam && steps < n; i = next_beam(i, n), ++steps) {
    const Vec2& u = scan.axis(i);
    const double den = cross(u, d);
    if (den <= 0.0) return false;  // the ray misses the segment: not between a and b
    if (scan.range(i) <= num / den) return false;
  }
  return true;
}

std::vector<Gap> simplify_gaps(const PolarScan& scan, const std::vector<Gap>& raw,
                               const DetectionConfig& config) {
  std::vector<Gap> out;
  simplify_gaps(scan, raw, config, out);
  return out;
}

void simplify_gaps(const PolarScan& scan, const std::vector<Gap>& raw, const DetectionConfig& config,
                   std::vector<Gap>& out) {
  config.validate();
  out.clear();
  Gap m;
  for (const Gap& g : raw) {
    bool merged = false;
    for (std::size_t c = 0; c < out.size() && !merged; ++c) {
      if (!try_merge(scan, out[c], g, config, m)) continue;
      out.erase(out.begin() + static_cast<long>(c), out.end());
      out.push_back(m);
      merged = true;
    }
    if (!merged) out.push_back(g);
  }
  if (!scan.full_circle()) return;
  // Wrap pass. The pass above merges a gap only with gaps before it in the list, so on a
  // full circle an opening across the start of the list (the ordering anchor, or beam 0
  // when nothing is free) was never merged, and the result depended on where the scan
  // starts: the same room turned by 180 degrees gave other gaps. Continue the pass once
  // round: each gap at the start of the list may merge with the earliest gap at the end of
  // the list (counter-clockwise before it, across the start), under the same conditions. The
  // merged gap replaces both ends of the list and goes last (its right end is the latest).
  for (std::size_t k = 0; k < out.size();) {
    bool merged = false;
    for (std::size_t c = k + 1; c < out.size() && !merged; ++c) {
      if (!try_merge(scan, out[c], out[k], config, m)) continue;
      out.erase(out.begin() + static_cast<long>(c), out.end());
      out.erase(out.begin(), out.begin() + static_cast<long>(k) + 1);
      out.push_back(m);
      merged = true;
    }
    k = merged ? 0 : k + 1;  // after a merge the next unvisited gap is first
  }
}

}  // namespace dynamic_gap
