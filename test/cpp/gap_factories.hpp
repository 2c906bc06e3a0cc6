/// @file gap_factories.hpp
/// @brief Test utility: gap points and gaps built from their geometry, for tests that feed
///        a stage hand-made gaps instead of a scan.
#pragma once

#include <vector>

#include "dynamic_gap/gap.hpp"
#include "dynamic_gap/scan.hpp"

namespace dynamic_gap::testing {

/// A gap point at (range, bearing) with a gap-only velocity and optional track/ungap ids.
inline GapPoint polar_gap_point(double range, double bearing, const Vec2& velocity = Vec2::Zero(),
                                long track = -1, long ungap = -1) {
  GapPoint p;
  p.range = range;
  p.bearing = bearing;
  p.position = polar_point(range, bearing);
  p.velocity = velocity;
  p.track_id = track;
  p.ungap_id = ungap;
  return p;
}

/// The same from a Cartesian position.
inline GapPoint gap_point_at(const Vec2& position, const Vec2& velocity = Vec2::Zero(),
                             long track = -1, long ungap = -1) {
  return polar_gap_point(position.norm(), bearing_of(position), velocity, track, ungap);
}

/// A gap from its right and left points.
inline Gap make_gap(const GapPoint& right, const GapPoint& left, GapKind kind) {
  Gap g;
  g.kind = kind;
  g.right() = right;
  g.left() = left;
  return g;
}

/// The gap point of a scan beam, with a velocity.
inline GapPoint at_beam(const PolarScan& scan, std::size_t beam, const Vec2& velocity) {
  GapPoint p = polar_gap_point(scan.range(beam), scan.bearing(beam), velocity);
  p.beam = beam;
  p.position = scan.point(beam);
  return p;
}

/// The first and last beam of every run of obstacle beams, all with one velocity: the
/// points a tracker would give for obstacles that all move together.
inline std::vector<GapPoint> run_edges(const PolarScan& scan, const Vec2& velocity) {
  std::vector<GapPoint> out;
  const std::size_t n = scan.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (scan.is_free(i)) continue;
    const bool prev_free = i == 0 ? (!scan.full_circle() || scan.is_free(n - 1)) : scan.is_free(i - 1);
    const bool next_free = i + 1 == n ? (!scan.full_circle() || scan.is_free(0)) : scan.is_free(i + 1);
    if (prev_free || next_free) out.push_back(at_beam(scan, i, velocity));
  }
  return out;
}

}  // namespace dynamic_gap::testing
