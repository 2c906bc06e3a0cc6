#include "dynamic_gap_ros/costmap_obstacles.hpp"

#include <cmath>
#include <limits>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap_ros {

std::vector<dynamic_gap::Vec2> lethal_points(const CostmapCells& cells, const dynamic_gap::Vec2& centre,
                                             double max_distance) {
  std::vector<dynamic_gap::Vec2> out;
  if (cells.cost.size() != static_cast<std::size_t>(cells.size_x) * cells.size_y) return out;
  for (unsigned y = 0; y < cells.size_y; ++y) {
    for (unsigned x = 0; x < cells.size_x; ++x) {
      const std::uint8_t c = cells.cost[static_cast<std::size_t>(y) * cells.size_x + x];
      if (c < kLethalCost || c == 255) continue;  // 255: no information
      const dynamic_gap::Vec2 p(cells.origin_x + (x + 0.5) * cells.resolution,
                                cells.origin_y + (y + 0.5) * cells.resolution);
      if ((p - centre).norm() <= max_distance) out.push_back(p);
    }
  }
  return out;
}

namespace {
/// The beam of `scan` a point at bearing `bearing` falls on, or -1 outside the field of view.
long beam_of(const dynamic_gap::LaserScan& scan, double bearing) {
  const long beams = static_cast<long>(scan.ranges.size());
  if (beams == 0 || !(scan.angle_increment > 0.0)) return -1;
  const bool full_circle = beams * scan.angle_increment >= dynamic_gap::kTwoPi - 0.5 * scan.angle_increment;
  double rel = dynamic_gap::wrap_angle(bearing - scan.angle_min);
  if (rel < -0.5 * scan.angle_increment) rel += dynamic_gap::kTwoPi;
  long j = std::lround(rel / scan.angle_increment);
  if (full_circle) j %= beams;
  return (j < 0 || j >= beams) ? -1 : j;
}

/// A point merge_points writes into the scan (or that the beam's own reading hides): within
/// [range_min, range_max], on a beam of the field of view whose reading is not NaN.
bool scan_can_hold(const dynamic_gap::LaserScan& scan, const dynamic_gap::Vec2& p) {
  const double r = p.norm();
  if (!(r >= scan.range_min && r <= scan.range_max)) return false;
  const long j = beam_of(scan, std::atan2(p.y(), p.x()));
  return j >= 0 && !std::isnan(scan.ranges[static_cast<std::size_t>(j)]);
}
}  // namespace

dynamic_gap::LaserScan merge_points(const dynamic_gap::LaserScan& scan, const std::vector<dynamic_gap::Vec2>& points,
                                    double margin) {
  dynamic_gap::LaserScan out = scan;
  for (const dynamic_gap::Vec2& p : points) {
    if (!scan_can_hold(out, p)) continue;  // outside the field of view, or a NaN beam: unmerged_points
    const long j = beam_of(out, std::atan2(p.y(), p.x()));
    double& reading = out.ranges[static_cast<std::size_t>(j)];
    // -inf (too close) is nearer than any point.
    if (reading == -std::numeric_limits<double>::infinity()) continue;
    const bool valid = std::isfinite(reading) && reading >= out.range_min && reading < out.range_max;
    const double r = p.norm();
    if (!valid || r < reading - margin) reading = r;
  }
  return out;
}

std::vector<dynamic_gap::Vec2> unmerged_points(const dynamic_gap::LaserScan& scan,
                                               const std::vector<dynamic_gap::Vec2>& points) {
  std::vector<dynamic_gap::Vec2> out;
  for (const dynamic_gap::Vec2& p : points) {
    if (p.norm() <= scan.range_max && !scan_can_hold(scan, p)) out.push_back(p);
  }
  return out;
}

}  // namespace dynamic_gap_ros
