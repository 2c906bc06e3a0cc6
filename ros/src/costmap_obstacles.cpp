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

dynamic_gap::LaserScan merge_points(const dynamic_gap::LaserScan& scan, const std::vector<dynamic_gap::Vec2>& points,
                                    double margin) {
  dynamic_gap::LaserScan out = scan;
  const long beams = static_cast<long>(out.ranges.size());
  if (beams == 0 || !(out.angle_increment > 0.0)) return out;
  const bool full_circle = beams * out.angle_increment >= dynamic_gap::kTwoPi - 0.5 * out.angle_increment;
  for (const dynamic_gap::Vec2& p : points) {
    const double r = p.norm();
    if (!(r >= out.range_min && r <= out.range_max)) continue;
    double rel = dynamic_gap::wrap_angle(std::atan2(p.y(), p.x()) - out.angle_min);
    if (rel < -0.5 * out.angle_increment) rel += dynamic_gap::kTwoPi;
    long j = std::lround(rel / out.angle_increment);
    if (full_circle) j %= beams;
    if (j < 0 || j >= beams) continue;  // outside the laser's field of view
    double& reading = out.ranges[static_cast<std::size_t>(j)];
    // -inf (too close) is nearer than any point; NaN (invalid) keeps the core's rule for
    // unknown readings: the costmap, fed by the same sensor, knows no more there.
    if (reading == -std::numeric_limits<double>::infinity() || std::isnan(reading)) continue;
    const bool valid = std::isfinite(reading) && reading >= out.range_min && reading < out.range_max;
    if (!valid || r < reading - margin) reading = r;
  }
  return out;
}

}  // namespace dynamic_gap_ros
